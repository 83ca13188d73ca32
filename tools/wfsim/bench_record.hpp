#pragma once

// The sweep record: the first line of a bench results CSV, a comment that names the sweep the file
// holds rows of, as a command line of bench flags,
//
//   # wfsim bench --maps empty-64-64 --layout random --agents 8,12 --seeds 1-3 --algos naive
//     --time-limit 30 --shard 2/3
//
// (one line), so that `bench merge` needs only the files, and a resume that would mix sweeps in
// one file is refused. Every flag that decides which runs there are or what their rows hold is
// written, with its value in one canonical spelling (lists of numbers as ranges, --scen's
// patterns as the files they matched), and the shard.

#include <optional>
#include <string>
#include <vector>

#include "bench_options.hpp"

namespace wfsim::cli {

// What a recorded flag decides: which runs the sweep has, what a run's row holds (so that rows
// made under other values differ), or which of the runs the file takes.
enum class FlagRole { kRuns, kRows, kShard };

struct RecordedFlag {
  std::string flag;   // "--seeds"
  std::string value;  // canonical; empty for a switch (--simulate)
  FlagRole role;
};

// The record of the options, flags in a fixed order, --shard last; a flag not given (an execution
// flag, --param) is absent. Throws InputError on a bad value, as bench would.
std::vector<RecordedFlag> sweepRecord(const BenchOptions& options);

// The record as its line, with the newline.
std::string recordLine(const std::vector<RecordedFlag>& record);

// True when a results file's first line is a record (it starts with "# wfsim bench").
bool isRecordLine(const std::string& line);

// The options a record line gives, every flag it lacks at bench's default. Throws
// InputError(where, ...) when the line is not a record of known flags and valid values.
BenchOptions parseRecordLine(const std::string& line, const std::string& where);

// The first flag of the role whose values differ between two records, as each record spells it
// ("--seeds 1-3", "--simulate", "no --stalls"); nothing when they agree.
struct FlagDifference {
  std::string first, second;
};
std::optional<FlagDifference> firstDifference(const std::vector<RecordedFlag>& first,
                                              const std::vector<RecordedFlag>& second,
                                              FlagRole role);
// The same for the one flag `flag`.
std::optional<FlagDifference> flagDifference(const std::vector<RecordedFlag>& first,
                                             const std::vector<RecordedFlag>& second,
                                             const std::string& flag);

}  // namespace wfsim::cli
