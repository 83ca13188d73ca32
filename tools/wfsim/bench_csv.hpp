#pragma once

// The results CSV: one row per run, appended one whole line at a time so that an interrupted
// sweep leaves at most one torn last line, which the next run drops.

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "bench_spec.hpp"
#include "wfsim/output_file.hpp"

namespace wfsim::bench {

struct Row {
  RunKey key;
  bool solved = false;
  double runtime = 0.0;                      // the planner's own figure, seconds
  std::optional<double> flowtime, makespan;  // solved runs only
  double lbFlowtime = 0.0;
  double lbMakespan = 0.0;
  std::optional<double> flowtimeRatio, makespanRatio;
  std::string verdict;  // valid | invalid | empty when unsolved
  std::optional<long long> conflicts, errors;
  std::optional<long long> robotContacts, wallContacts;  // --simulate only
  std::optional<double> simTime;  // wall seconds the simulation took, --simulate only
  double wallTime = 0.0;          // seconds around solve(), measured by the harness
  bool timeLimitHit = false;
  // With execution columns: the row's case and what its execution gave (solved runs).
  std::optional<ExecutionCase> executionCase;
  std::optional<double> executedFlowtime, executedMakespan;
  std::optional<double> plannedFlowtime, plannedMakespan;  // as the simulator measured them
  std::optional<double> heldTime, graphBuildTime;
  std::optional<long long> dependencies;
  std::optional<bool> allReached;
  std::string message;
};

// The columns of a sweep's CSV: without execution cases the former ones, with them the execution
// columns too (before the message); with --scen a `scen` column after `map`, the scenario file.
std::vector<std::string> columns(bool withExecution = false, bool withScen = false);
std::string headerLine(bool withExecution = false, bool withScen = false);  // with the newline
std::string headerLine(const std::vector<std::string>& columnNames);
std::string formatRow(const Row& row);  // one line, with the newline
// The fields joined by commas, with the newline (fields already quoted where needed).
std::string csvLine(const std::vector<std::string>& fields);

// The columns of the checks every row kind records (bench_checks.hpp), in this order, and their
// fields from a row that has them.
const std::vector<std::string>& checkColumns();
template <class RowType>
void appendCheckFields(std::vector<std::string>& fields, const RowType& r);

// Splits one CSV line (RFC 4180 quoting, no embedded newlines).
std::vector<std::string> splitCsvLine(const std::string& line);
// The run a row is of, from its fields map, layout, agents, seed and algorithm at the positions
// `at` (in that order). Throws InputError(where, ...) on a bad agents or seed field.
RunKey rowKey(const std::vector<std::string>& fields, const std::array<std::size_t, 5>& at,
              const std::string& where);
// Reads rows' ids (rowId of their run and case) from the columns of a header, found by name so
// that other columns may come and go; a CSV without execution columns has one row per run.
class RowIdReader {
 public:
  // Throws InputError(where, ...) when a key column is missing.
  RowIdReader(const std::vector<std::string>& header, const std::string& where);
  std::string id(const std::vector<std::string>& fields, const std::string& where) const;

 private:
  std::array<std::size_t, 5> key_{};
  std::optional<std::size_t> scen_;  // the scen column, when there is one
  std::optional<std::array<std::size_t, 8>> case_;
};
// The shortest text that reads back as exactly this double.
std::string formatNumber(double value);

// What an existing output file already holds.
struct ExistingOutput {
  std::set<std::string> done;    // RunKey::id() of every complete row
  std::uintmax_t keepBytes = 0;  // the file up to its last complete line
  bool tornLastLine = false;
  bool hasHeader = false;
  std::optional<std::string> record;  // the first line, when it is a comment: the sweep's record
};

// Reads `path` (missing or empty: nothing done). A first line starting with '#' is the file's
// record, the header follows. Throws InputError when it is not a results CSV of these columns
// (with or without the execution ones) or a complete line is malformed.
ExistingOutput scanOutput(const std::filesystem::path& path, bool withExecution = false,
                          bool withScen = false);
// The same for a CSV whose first line is `header` (with its newline) and whose rows have
// `fieldCount` fields; `idOf(fields, where)` gives a row's run id.
ExistingOutput scanOutput(
    const std::filesystem::path& path, const std::string& header, std::size_t fieldCount,
    const std::function<std::string(const std::vector<std::string>&, const std::string&)>& idOf);

// One CSV field: quoted when it holds a comma or a quote, newlines made spaces.
std::string csvField(const std::string& text);
// An optional figure's field: empty when absent.
std::string optionalNumber(const std::optional<double>& v);
std::string optionalCount(const std::optional<long long>& v);
// A row's message with one more problem: "a; b".
std::string joinMessages(const std::string& a, const std::string& b);

// Appends whole lines with one write(2) each to a file opened O_APPEND, or to a device, a FIFO
// or standard output (wfsim/output_file.hpp).
class CsvAppender {
 public:
  explicit CsvAppender(const OutputTarget& target);
  ~CsvAppender();
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;
  void append(const std::string& line);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool ownsFd_ = true;
};

template <class RowType>
void appendCheckFields(std::vector<std::string>& fields, const RowType& r) {
  for (std::string f : {r.verdict, optionalCount(r.conflicts), optionalCount(r.errors),
                        optionalCount(r.robotContacts), optionalCount(r.wallContacts),
                        optionalNumber(r.simTime), formatNumber(r.wallTime)}) {
    fields.push_back(std::move(f));
  }
}

}  // namespace wfsim::bench
