#include "bench_spec.hpp"

#include <glob.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <set>

#include "bench_csv.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::bench {

namespace {

// Guards against "1-1000000000000" filling the memory.
constexpr std::uint64_t kMaxListSize = 1'000'000;

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    items.push_back(text.substr(begin, comma - begin));
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

std::uint64_t parseNumber(const std::string& text, const std::string& where,
                          const std::string& item) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw InputError(where, "'" + item + "' is not a non-negative integer or range A-B");
  }
  return value;
}

}  // namespace

std::string RunKey::id() const {
  if (!scen.empty()) return scen + "," + std::to_string(agents) + "," + algorithm;
  return map + "," + layout + "," + std::to_string(agents) + "," + std::to_string(seed) + "," +
         algorithm;
}

std::vector<std::string> ExecutionCase::fields(std::uint64_t instanceSeed) const {
  std::vector<std::string> f = {execution, mode, formatNumber(maxAccel), formatNumber(maxSpeed)};
  if (!stalled) {
    f.insert(f.end(), 4, "");
  } else {
    f.insert(f.end(), {formatNumber(stallProbability), formatNumber(stallMin),
                       formatNumber(stallMax), std::to_string(stallSeed(instanceSeed))});
  }
  return f;
}

std::string rowId(const RunKey& key, const ExecutionCase* executionCase) {
  std::string id = key.id();
  if (executionCase) {
    for (const std::string& f : executionCase->fields(key.seed)) id += "," + f;
  }
  return id;
}

std::vector<std::uint64_t> parseNumberList(const std::string& text, const std::string& where) {
  if (text.empty()) throw InputError(where, "the list is empty");
  std::vector<std::uint64_t> values;
  std::set<std::uint64_t> seen;
  for (const std::string& item : splitCommas(text)) {
    if (item.empty()) throw InputError(where, "empty item in '" + text + "'");
    const std::size_t dash = item.find('-', 1);
    const std::uint64_t lo = parseNumber(item.substr(0, dash), where, item);
    const std::uint64_t hi =
        dash == std::string::npos ? lo : parseNumber(item.substr(dash + 1), where, item);
    if (hi < lo) throw InputError(where, "range '" + item + "' runs backwards");
    if (hi - lo >= kMaxListSize || values.size() + (hi - lo) >= kMaxListSize) {
      throw InputError(where, "more than " + std::to_string(kMaxListSize) + " values");
    }
    for (std::uint64_t v = lo;; ++v) {
      if (!seen.insert(v).second) {
        throw InputError(where, std::to_string(v) + " is listed twice");
      }
      values.push_back(v);
      if (v == hi) break;
    }
  }
  return values;
}

std::vector<std::string> parseNameList(const std::string& text, const std::string& where) {
  if (text.empty()) throw InputError(where, "the list is empty");
  std::vector<std::string> names = splitCommas(text);
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (name.empty()) throw InputError(where, "empty item in '" + text + "'");
    if (!seen.insert(name).second) throw InputError(where, "'" + name + "' is listed twice");
  }
  return names;
}

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const std::string usage = "'" + text + "' is not K/N with 1 <= K <= N";
  if (slash == std::string::npos) throw InputError("--shard", usage);
  std::uint64_t k = 0, n = 0;
  try {
    k = parseNumber(text.substr(0, slash), "--shard", text);
    n = parseNumber(text.substr(slash + 1), "--shard", text);
  } catch (const InputError&) {
    throw InputError("--shard", usage);
  }
  if (k < 1 || n < 1 || k > n || n > 1'000'000) throw InputError("--shard", usage);
  return Shard{static_cast<int>(k), static_cast<int>(n)};
}

namespace {

// "a2" < "a10": runs of digits compared as numbers.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = a[i] >= '0' && a[i] <= '9', db = b[j] >= '0' && b[j] <= '9';
    if (da && db) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && a[ie] >= '0' && a[ie] <= '9') ++ie;
      while (je < b.size() && b[je] >= '0' && b[je] <= '9') ++je;
      const std::string na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      const std::size_t za = na.find_first_not_of('0'), zb = nb.find_first_not_of('0');
      const std::string ta = za == std::string::npos ? "" : na.substr(za);
      const std::string tb = zb == std::string::npos ? "" : nb.substr(zb);
      if (ta.size() != tb.size()) return ta.size() < tb.size();
      if (ta != tb) return ta < tb;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::vector<std::string> expandPattern(const std::string& pattern) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), GLOB_NOSORT, nullptr, &g);
  std::vector<std::string> files;
  if (rc == 0) {
    for (std::size_t k = 0; k < g.gl_pathc; ++k) files.emplace_back(g.gl_pathv[k]);
  }
  ::globfree(&g);
  if (rc == GLOB_NOSPACE) throw InputError("--scen", "'" + pattern + "': out of memory");
  std::sort(files.begin(), files.end(), naturalLess);
  return files;
}

}  // namespace

std::string scenName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::uint64_t scenNumber(const std::string& name) {
  const std::string stem = std::filesystem::path(name).stem().string();
  std::size_t begin = stem.size();
  while (begin > 0 && stem[begin - 1] >= '0' && stem[begin - 1] <= '9') --begin;
  // At most 18 digits: the number always fits.
  begin = std::max(begin, stem.size() > 18 ? stem.size() - 18 : 0);
  std::uint64_t value = 0;
  for (std::size_t k = begin; k < stem.size(); ++k) value = 10 * value + (stem[k] - '0');
  return value;
}

std::vector<std::string> parseScenList(const std::string& text) {
  std::vector<std::string> paths;
  std::set<std::string> names;
  for (const std::string& item : parseNameList(text, "--scen")) {
    const bool pattern = item.find_first_of("*?[") != std::string::npos;
    const std::vector<std::string> files = pattern ? expandPattern(item) : std::vector{item};
    if (files.empty()) throw InputError("--scen", "'" + item + "' matches no file");
    for (const std::string& f : files) {
      if (f.find(',') != std::string::npos) {
        throw InputError("--scen", "'" + f + "': a scenario path must not hold a comma");
      }
      if (!names.insert(scenName(f)).second) {
        throw InputError("--scen", "two scenario files are named '" + scenName(f) + "'");
      }
      paths.push_back(f);
    }
  }
  return paths;
}

std::vector<RunKey> runList(const Sweep& sweep) {
  std::vector<RunKey> runs;
  for (const std::string& scen : sweep.scens) {
    for (int agents : sweep.agents) {
      for (const std::string& algorithm : sweep.algorithms) {
        runs.push_back(RunKey{"", "scen", agents, scenNumber(scen), algorithm, scen});
      }
    }
  }
  for (const std::string& map : sweep.maps) {
    for (int agents : sweep.agents) {
      for (std::uint64_t seed : sweep.seeds) {
        for (const std::string& algorithm : sweep.algorithms) {
          runs.push_back(RunKey{map, sweep.layout, agents, seed, algorithm, ""});
        }
      }
    }
  }
  return runs;
}

std::vector<RunKey> shardOf(const std::vector<RunKey>& runs, Shard shard) {
  std::vector<RunKey> mine;
  for (std::size_t i = static_cast<std::size_t>(shard.index - 1); i < runs.size();
       i += static_cast<std::size_t>(shard.count)) {
    mine.push_back(runs[i]);
  }
  return mine;
}

}  // namespace wfsim::bench
