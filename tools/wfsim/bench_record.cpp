#include "bench_record.hpp"

#include <cmath>
#include <functional>
#include <map>

#include "bench_csv.hpp"
#include "sim_flags.hpp"
#include "wfsim/errors.hpp"

namespace wfsim::cli {

namespace {

constexpr const char* kPrefix = "# wfsim bench";

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ",") + item;
  return text;
}

// "1,2,3,7" as "1-3,7": ascending runs of consecutive numbers as ranges.
std::string ranges(const std::vector<std::uint64_t>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size();) {
    std::size_t j = i;
    while (j + 1 < values.size() && values[j + 1] == values[j] + 1) ++j;
    text += (text.empty() ? "" : ",") + std::to_string(values[i]);
    if (j > i) text += "-" + std::to_string(values[j]);
    i = j + 1;
  }
  return text;
}

// A value as a shell reads it back: plain when it is made of safe characters, else quoted.
std::string shellWord(const std::string& value) {
  bool plain = !value.empty();
  for (const char c : value) {
    plain = plain && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      std::string_view("_./:=,+@%-").find(c) != std::string_view::npos);
  }
  if (plain) return value;
  std::string out = "'";
  for (const char c : value) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The words of a line as shellWord writes them (plain, '...' and \x).
std::vector<std::string> shellWords(const std::string& text, const std::string& where) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    std::string word;
    while (i < text.size() && text[i] != ' ') {
      if (text[i] == '\'') {
        const std::size_t close = text.find('\'', i + 1);
        if (close == std::string::npos)
          throw InputError(where, "the sweep record has an open quote");
        word += text.substr(i + 1, close - i - 1);
        i = close + 1;
      } else if (text[i] == '\\' && i + 1 < text.size()) {
        word += text[i + 1];
        i += 2;
      } else {
        word += text[i++];
      }
    }
    words.push_back(std::move(word));
  }
  return words;
}

// A recorded number: finite, the whole text.
double recordedNumber(const std::string& text, const std::string& flag) {
  const double v = parseDoubleField(text, flag, "the value");
  if (!std::isfinite(v)) throw InputError(flag, "the value '" + text + "' is not finite");
  return v;
}

// How each record spells a flag: "--seeds 1-3", "--simulate", "--param a=1 --param b=2" or
// "no --stalls".
std::string spelled(const std::string& flag, const std::vector<std::string>& values) {
  if (values.empty()) return "no " + flag;
  std::string text;
  for (const std::string& v : values) {
    text += (text.empty() ? "" : " ") + flag + (v.empty() ? "" : " " + v);
  }
  return text;
}

}  // namespace

std::vector<RecordedFlag> sweepRecord(const BenchOptions& o) {
  std::vector<RecordedFlag> r;
  const auto add = [&r](const char* flag, std::string value, FlagRole role) {
    r.push_back({flag, std::move(value), role});
  };
  if (!o.scen.empty()) {
    // The files themselves, patterns expanded: the runs they give do not change with the folder.
    add("--scen", joined(bench::parseScenList(o.scen)), FlagRole::kRuns);
    add("--agents", ranges(bench::parseNumberList(o.agents, "--agents")), FlagRole::kRuns);
  } else {
    add("--maps", joined(bench::parseNameList(o.maps, "--maps")), FlagRole::kRuns);
    add("--layout", o.layout, FlagRole::kRuns);
    add("--agents", ranges(bench::parseNumberList(o.agents, "--agents")), FlagRole::kRuns);
    add("--seeds", ranges(bench::parseNumberList(o.seeds, "--seeds")), FlagRole::kRuns);
  }
  add("--algos", joined(bench::parseNameList(o.algos, "--algos")), FlagRole::kRuns);
  add("--time-limit", bench::formatNumber(o.timeLimit), FlagRole::kRows);
  for (const std::string& p : o.params) add("--param", p, FlagRole::kRows);
  if (o.simulate) add("--simulate", "", FlagRole::kRows);
  if (!o.execution.empty()) {
    add("--execution", joined(bench::parseNameList(o.execution, "--execution")), FlagRole::kRuns);
  }
  if (!o.stalls.empty()) {
    add("--stalls", joined(bench::parseNameList(o.stalls, "--stalls")), FlagRole::kRuns);
  }
  if (!o.mode.empty()) add("--mode", o.mode, FlagRole::kRuns);
  if (o.maxAccel != 0.0) add("--max-accel", bench::formatNumber(o.maxAccel), FlagRole::kRuns);
  if (o.maxSpeed != 0.0) add("--max-speed", bench::formatNumber(o.maxSpeed), FlagRole::kRuns);
  const bench::Shard shard = bench::parseShard(o.shard);
  add("--shard", std::to_string(shard.index) + "/" + std::to_string(shard.count), FlagRole::kShard);
  return r;
}

std::string recordLine(const std::vector<RecordedFlag>& record) {
  std::string line = kPrefix;
  for (const RecordedFlag& f : record) {
    line += " " + f.flag;
    if (!f.value.empty()) line += " " + shellWord(f.value);
  }
  return line + "\n";
}

bool isRecordLine(const std::string& line) {
  return line.rfind(kPrefix, 0) == 0 && (line.size() == std::string_view(kPrefix).size() ||
                                         line[std::string_view(kPrefix).size()] == ' ');
}

BenchOptions parseRecordLine(const std::string& line, const std::string& where) {
  if (!isRecordLine(line)) {
    throw InputError(where, "is not a sweep record (a line starting '# wfsim bench')");
  }
  BenchOptions o;
  std::string timeLimit, maxAccel, maxSpeed;
  const std::map<std::string, std::string*> values = {
      {"--maps", &o.maps},          {"--layout", &o.layout},       {"--agents", &o.agents},
      {"--scen", &o.scen},          {"--seeds", &o.seeds},         {"--algos", &o.algos},
      {"--time-limit", &timeLimit}, {"--execution", &o.execution}, {"--stalls", &o.stalls},
      {"--mode", &o.mode},          {"--max-accel", &maxAccel},    {"--max-speed", &maxSpeed},
      {"--shard", &o.shard}};
  const std::vector<std::string> words =
      shellWords(line.substr(std::string_view(kPrefix).size()), where);
  std::map<std::string, int> seen;
  try {
    for (std::size_t i = 0; i < words.size(); ++i) {
      const std::string& flag = words[i];
      if (flag != "--param" && seen[flag]++ > 0) {
        throw InputError(flag, "is recorded twice");
      }
      if (flag == "--simulate") {
        o.simulate = true;
        continue;
      }
      const auto it = values.find(flag);
      if (it == values.end() && flag != "--param") throw InputError(flag, "is not a sweep flag");
      if (i + 1 == words.size()) throw InputError(flag, "has no value");
      const std::string& value = words[++i];
      if (flag == "--param") {
        o.params.push_back(value);
      } else {
        *it->second = value;
      }
    }
    if (!timeLimit.empty()) o.timeLimit = recordedNumber(timeLimit, "--time-limit");
    if (!maxAccel.empty()) o.maxAccel = recordedNumber(maxAccel, "--max-accel");
    if (!maxSpeed.empty()) o.maxSpeed = recordedNumber(maxSpeed, "--max-speed");
    if (o.layout != "random" && o.layout != "warehouse") {
      throw InputError("--layout", "'" + o.layout + "' is not random or warehouse");
    }
    if (!o.mode.empty() && o.mode != "detect" && o.mode != "physical") {
      throw InputError("--mode", "'" + o.mode + "' is not detect or physical");
    }
    (void)parseSweep(o);
    (void)sweepRecord(o);
  } catch (const InputError& e) {
    throw InputError(where, std::string("the sweep record's ") + e.what());
  }
  return o;
}

namespace {

std::optional<FlagDifference> difference(const std::vector<RecordedFlag>& first,
                                         const std::vector<RecordedFlag>& second,
                                         const std::function<bool(const RecordedFlag&)>& compared) {
  // Each flag's values in either record, in the order the flags first appear.
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::string>> a, b;
  const auto gather = [&](const std::vector<RecordedFlag>& record,
                          std::map<std::string, std::vector<std::string>>& into) {
    for (const RecordedFlag& f : record) {
      if (!compared(f)) continue;
      if (!a.count(f.flag) && !b.count(f.flag)) order.push_back(f.flag);
      into[f.flag].push_back(f.value);
    }
  };
  gather(first, a);
  gather(second, b);
  for (const std::string& flag : order) {
    if (a[flag] != b[flag]) return FlagDifference{spelled(flag, a[flag]), spelled(flag, b[flag])};
  }
  return std::nullopt;
}

}  // namespace

std::optional<FlagDifference> firstDifference(const std::vector<RecordedFlag>& first,
                                              const std::vector<RecordedFlag>& second,
                                              FlagRole role) {
  return difference(first, second, [role](const RecordedFlag& f) { return f.role == role; });
}

std::optional<FlagDifference> flagDifference(const std::vector<RecordedFlag>& first,
                                             const std::vector<RecordedFlag>& second,
                                             const std::string& flag) {
  return difference(first, second, [&flag](const RecordedFlag& f) { return f.flag == flag; });
}

}  // namespace wfsim::cli
