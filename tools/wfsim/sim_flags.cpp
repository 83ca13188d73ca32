#include "sim_flags.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "wfsim/errors.hpp"

namespace wfsim::cli {

namespace {

template <class T>
T parseNumber(const std::string& text, const std::string& flag, const std::string& what) {
  T v{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || text.empty())
    throw InputError(flag, what + " '" + text + "' is not a number");
  return v;
}

}  // namespace

std::array<std::string, 3> threeFields(const std::string& text, const std::string& flag,
                                       const std::string& form) {
  const std::size_t second = text.rfind(':');
  const std::size_t first =
      second == std::string::npos || second == 0 ? std::string::npos : text.rfind(':', second - 1);
  if (first == std::string::npos)
    throw InputError(flag, "'" + text + "' is not of the form " + form);
  return {text.substr(0, first), text.substr(first + 1, second - first - 1),
          text.substr(second + 1)};
}

double parseDoubleField(const std::string& text, const std::string& flag, const std::string& what) {
  return parseNumber<double>(text, flag, what);
}

std::uint64_t parseSeedField(const std::string& text, const std::string& flag,
                             const std::string& what) {
  return parseNumber<std::uint64_t>(text, flag, what);
}

sim::Stalls parseStalls(const std::string& text) {
  const std::string flag = "--stalls", form = "P:DMIN:DMAX:SEED";
  // Numbers only, so every colon separates: the whole value is named when the count is wrong.
  std::vector<std::string> f{""};
  for (const char c : text) {
    if (c == ':')
      f.emplace_back();
    else
      f.back() += c;
  }
  if (f.size() != 4) {
    throw InputError(flag, "'" + text + "' is not of the form " + form + " (" +
                               std::to_string(f.size()) + " fields, not 4)");
  }
  sim::Stalls st{parseNumber<double>(f[0], flag, "the probability"),
                 parseNumber<double>(f[1], flag, "the shortest stall"),
                 parseNumber<double>(f[2], flag, "the longest stall"),
                 parseNumber<std::uint64_t>(f[3], flag, "the seed")};
  if (!(st.probability >= 0.0 && st.probability <= 1.0))
    throw InputError(flag, "the probability " + f[0] + " must lie in [0, 1]");
  if (!(st.minDuration >= 0.0 && std::isfinite(st.minDuration)))
    throw InputError(flag, "the shortest stall " + f[1] + " must be a finite number >= 0");
  if (!(st.maxDuration >= st.minDuration && std::isfinite(st.maxDuration)))
    throw InputError(flag, "the longest stall " + f[2] + " must be finite and >= DMIN");
  return st;
}

sim::Slowdown parseSlowdown(const std::string& text) {
  const auto f = threeFields(text, "--slowdown", "P:FACTOR:SEED");
  return sim::Slowdown{parseNumber<double>(f[0], "--slowdown", "the probability"),
                       parseNumber<double>(f[1], "--slowdown", "the factor"),
                       parseNumber<std::uint64_t>(f[2], "--slowdown", "the seed")};
}

sim::Execution parseExecution(const std::string& text) {
  if (text == "timed") return sim::Execution::kTimed;
  if (text == "ordered") return sim::Execution::kOrdered;
  throw InputError("--execution", "'" + text + "' is not timed or ordered");
}

}  // namespace wfsim::cli
