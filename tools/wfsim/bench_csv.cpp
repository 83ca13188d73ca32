#include "bench_csv.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>

#include "wfsim/errors.hpp"

namespace wfsim::bench {

namespace {

std::string quoted(const std::string& text) {
  std::string clean;
  for (char c : text) clean += (c == '\n' || c == '\r') ? ' ' : c;
  if (clean.find_first_of(",\"") == std::string::npos) return clean;
  std::string out = "\"";
  for (char c : clean) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string optionalNumber(const std::optional<double>& v) {
  return v ? formatNumber(*v) : "";
}

std::string optionalCount(const std::optional<long long>& v) {
  return v ? std::to_string(*v) : "";
}

std::string joinMessages(const std::string& a, const std::string& b) {
  return a.empty() ? b : a + "; " + b;
}

const std::vector<std::string>& checkColumns() {
  static const std::vector<std::string> kColumns = {
      "verdict", "conflicts", "errors", "robot_contacts", "wall_contacts", "sim_time", "wall_time"};
  return kColumns;
}

namespace {

const std::vector<std::string>& baseColumns(bool withExecution) {
  static const std::vector<std::string> kColumns = [] {
    std::vector<std::string> all = {"map",           "layout",      "agents",      "seed",
                                    "algorithm",     "solved",      "runtime",     "flowtime",
                                    "makespan",      "lb_flowtime", "lb_makespan", "flowtime_ratio",
                                    "makespan_ratio"};
    all.insert(all.end(), checkColumns().begin(), checkColumns().end());
    all.push_back("time_limit_hit");
    all.push_back("message");
    return all;
  }();
  // The row's case, then what its execution gave against the plan.
  static const std::vector<std::string> kExecution = {"execution",
                                                      "sim_mode",
                                                      "max_accel",
                                                      "max_speed",
                                                      "stall_probability",
                                                      "stall_min",
                                                      "stall_max",
                                                      "stall_seed",
                                                      "executed_flowtime",
                                                      "executed_makespan",
                                                      "executed_flowtime_over_planned",
                                                      "executed_makespan_over_planned",
                                                      "held_time",
                                                      "dependencies",
                                                      "graph_build_time",
                                                      "all_reached"};
  static const std::vector<std::string> kWithExecution = [] {
    std::vector<std::string> all(kColumns.begin(), kColumns.end() - 1);
    all.insert(all.end(), kExecution.begin(), kExecution.end());
    all.push_back(kColumns.back());
    return all;
  }();
  return withExecution ? kWithExecution : kColumns;
}

}  // namespace

std::vector<std::string> columns(bool withExecution, bool withScen) {
  std::vector<std::string> all = baseColumns(withExecution);
  if (withScen) all.insert(all.begin() + 1, "scen");
  return all;
}

std::string csvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + fields[i];
  return line + "\n";
}

std::string headerLine(const std::vector<std::string>& columnNames) {
  return csvLine(columnNames);
}

std::string headerLine(bool withExecution, bool withScen) {
  return headerLine(columns(withExecution, withScen));
}

std::string formatNumber(double value) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, ptr) : "nan";
}

std::string formatRow(const Row& r) {
  std::vector<std::string> fields = {quoted(r.key.map)};
  if (!r.key.scen.empty()) fields.push_back(quoted(r.key.scen));
  fields.insert(fields.end(),
                {r.key.layout, std::to_string(r.key.agents), std::to_string(r.key.seed),
                 quoted(r.key.algorithm), r.solved ? "true" : "false", formatNumber(r.runtime),
                 optionalNumber(r.flowtime), optionalNumber(r.makespan), formatNumber(r.lbFlowtime),
                 formatNumber(r.lbMakespan), optionalNumber(r.flowtimeRatio),
                 optionalNumber(r.makespanRatio)});
  appendCheckFields(fields, r);
  fields.push_back(r.timeLimitHit ? "true" : "false");
  if (r.executionCase) {
    for (const std::string& f : r.executionCase->fields(r.key.seed)) fields.push_back(f);
    const auto over = [](const std::optional<double>& executed,
                         const std::optional<double>& planned) -> std::optional<double> {
      if (!executed || !planned || !(*planned > 0.0)) return std::nullopt;
      return *executed / *planned;
    };
    for (const std::string& f :
         {optionalNumber(r.executedFlowtime), optionalNumber(r.executedMakespan),
          optionalNumber(over(r.executedFlowtime, r.plannedFlowtime)),
          optionalNumber(over(r.executedMakespan, r.plannedMakespan)), optionalNumber(r.heldTime),
          optionalCount(r.dependencies), optionalNumber(r.graphBuildTime),
          r.allReached ? std::string(*r.allReached ? "true" : "false") : ""}) {
      fields.push_back(f);
    }
  }
  fields.push_back(quoted(r.message));
  return csvLine(fields);
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool inQuotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (inQuotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        inQuotes = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      inQuotes = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

RunKey rowKey(const std::vector<std::string>& f, const std::array<std::size_t, 5>& at,
              const std::string& where) {
  RunKey key;
  key.map = f.at(at[0]);
  key.layout = f.at(at[1]);
  try {
    key.agents = std::stoi(f.at(at[2]));
    key.seed = std::stoull(f.at(at[3]));
  } catch (const std::exception&) {
    throw InputError(where, "bad agents or seed field");
  }
  key.algorithm = f.at(at[4]);
  return key;
}

std::string csvField(const std::string& text) {
  return quoted(text);
}

RowIdReader::RowIdReader(const std::vector<std::string>& header, const std::string& where) {
  static const std::array<const char*, 5> kKey = {"map", "layout", "agents", "seed", "algorithm"};
  // In the order of ExecutionCase::fields.
  static const std::array<const char*, 8> kCase = {"execution", "sim_mode",          "max_accel",
                                                   "max_speed", "stall_probability", "stall_min",
                                                   "stall_max", "stall_seed"};
  const auto at = [&](const char* name) -> std::optional<std::size_t> {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) return std::nullopt;
    return static_cast<std::size_t>(it - header.begin());
  };
  for (std::size_t k = 0; k < kKey.size(); ++k) {
    const auto i = at(kKey[k]);
    if (!i) {
      throw InputError(where,
                       std::string("is not a bench results CSV (no '") + kKey[k] + "' column)");
    }
    key_[k] = *i;
  }
  scen_ = at("scen");
  if (!at(kCase[0])) return;
  case_.emplace();
  for (std::size_t k = 0; k < kCase.size(); ++k) {
    const auto i = at(kCase[k]);
    if (!i) throw InputError(where, std::string("has execution columns but no '") + kCase[k] + "'");
    (*case_)[k] = *i;
  }
}

std::string RowIdReader::id(const std::vector<std::string>& fields,
                            const std::string& where) const {
  RunKey key = rowKey(fields, key_, where);
  if (scen_) key.scen = fields.at(*scen_);
  std::string id = key.id();
  if (case_) {
    for (std::size_t i : *case_) id += "," + fields.at(i);
  }
  return id;
}

ExistingOutput scanOutput(const std::filesystem::path& path, bool withExecution, bool withScen) {
  const std::vector<std::string> names = columns(withExecution, withScen);
  const RowIdReader ids(names, path.string());
  return scanOutput(
      path, headerLine(withExecution, withScen), names.size(),
      [&ids](const std::vector<std::string>& f, const std::string& at) { return ids.id(f, at); });
}

ExistingOutput scanOutput(
    const std::filesystem::path& path, const std::string& header, std::size_t fieldCount,
    const std::function<std::string(const std::vector<std::string>&, const std::string&)>& idOf) {
  ExistingOutput out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  const std::string where = path.string();
  std::string line;
  std::uintmax_t offset = 0;
  int lineNo = 0;
  std::map<std::string, int> lineOf;  // each run's row
  while (std::getline(in, line)) {
    ++lineNo;
    if (in.eof()) {  // no newline: the torn end of an interrupted write
      out.tornLastLine = true;
      break;
    }
    const std::uintmax_t next = offset + line.size() + 1;
    if (lineNo == 1 && !line.empty() && line[0] == '#') {
      out.record = line;  // the sweep's record (bench_record.hpp)
    } else if (!out.hasHeader) {
      if (line + "\n" != header) {
        throw InputError(where,
                         "is not a results file of this version (its header differs); "
                         "write to a new file");
      }
      out.hasHeader = true;
    } else {
      const std::vector<std::string> f = splitCsvLine(line);
      if (f.size() != fieldCount) {
        throw InputError(
            where + ":" + std::to_string(lineNo),
            "has " + std::to_string(f.size()) + " fields, expected " + std::to_string(fieldCount));
      }
      const std::string id = idOf(f, where + ":" + std::to_string(lineNo));
      if (const auto [it, fresh] = lineOf.emplace(id, lineNo); !fresh) {
        throw InputError(where + ":" + std::to_string(lineNo),
                         "repeats the run of line " + std::to_string(it->second) + " (" + id +
                             "); keep one of the two rows");
      }
      out.done.insert(id);
    }
    offset = next;
  }
  out.keepBytes = offset;
  return out;
}

CsvAppender::CsvAppender(const OutputTarget& target) : path_(target.path) {
  if (target.standardOutput) {
    std::fflush(stdout);
    fd_ = STDOUT_FILENO;
    ownsFd_ = false;
    return;
  }
  // A file is appended to (resume); a device or a FIFO is written straight through.
  const bool file = target.kind == OutputKind::kFile;
  const int flags =
      file ? O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC : O_WRONLY | O_CLOEXEC | O_NOCTTY;
  fd_ = ::open(path_.c_str(), flags, 0644);
  if (fd_ < 0)
    throw InputError(path_.string(), std::string("cannot open: ") + std::strerror(errno));
  // A file is held until the appender closes: two processes appending the same runs would write
  // every row twice.
  if (file && ::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw InputError(path_.string(),
                       "is being written by another bench process (wait for it to end, or write "
                       "to another file)");
    }
    throw InputError(path_.string(), std::string("cannot lock: ") + std::strerror(error));
  }
}

CsvAppender::~CsvAppender() {
  if (ownsFd_ && fd_ >= 0) ::close(fd_);
}

void CsvAppender::append(const std::string& line) {
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw InputError(path_.string(), std::string("cannot write: ") + std::strerror(errno));
    }
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace wfsim::bench
