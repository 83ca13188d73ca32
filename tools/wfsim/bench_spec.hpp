#pragma once

// The run list of a sweep: which (map, layout, agents, seed, algorithm) runs exist, or with --scen
// which (scenario file, agents, algorithm) runs, in which fixed order, and which of them a shard
// takes.

#include <cstdint>
#include <string>
#include <vector>

namespace wfsim::bench {

// One run of the sweep. Its identity is everything that decides the instance and the planner.
struct RunKey {
  std::string map;  // map name, the file stem (of a .scen's map: known once the file is read)
  std::string layout;
  int agents = 0;
  std::uint64_t seed = 0;
  std::string algorithm;
  // --scen: the scenario file's name (without its folder), whose first `agents` rows are the
  // instance; empty for a generated instance. Then layout is "scen" and seed the number the
  // file's name ends in, and the identity is the file, agents and algorithm.
  std::string scen;

  // A stable text form, used to match finished rows on resume.
  std::string id() const;
  bool operator==(const RunKey&) const = default;
};

struct Shard {
  int index = 1;  // 1-based: shard K of N takes runs K, K + N, K + 2N, ... (1-based)
  int count = 1;
};

// "1-100", "1,5,9-12": values in the order given; ranges ascend. Throws InputError(where, ...) on
// empty items, reversed or huge ranges, duplicates and non-numbers.
std::vector<std::uint64_t> parseNumberList(const std::string& text, const std::string& where);
// "a,b,c": non-empty names without duplicates.
std::vector<std::string> parseNameList(const std::string& text, const std::string& where);
// "K/N" with 1 <= K <= N.
Shard parseShard(const std::string& text);

// --scen: each item a .scen path, or a pattern (*, ? or [) expanded into the files it matches in
// natural order (random-2 before random-10); an item that matches nothing, a path with a comma
// (a record could not hold it) or two files of one name is bad input. The filesystem is read only
// to expand patterns.
std::vector<std::string> parseScenList(const std::string& text);
// The file name of a .scen path, and the number it ends in (0 for none): a run's scen and seed.
std::string scenName(const std::string& path);
std::uint64_t scenNumber(const std::string& name);

// One way of executing every solved plan of a sweep (bench --simulate with --execution, --stalls,
// --mode or a body limit): each plan gives one row per case, in the order of the sweep's cases.
struct ExecutionCase {
  std::string execution = "timed";  // timed | ordered
  std::string mode = "detect";      // detect | physical, the same for every case of a sweep
  double maxAccel = 0.0;            // physical mode's body limits, 0 for none (likewise)
  double maxSpeed = 0.0;
  bool stalled = false;
  double stallProbability = 0.0;
  double stallMin = 0.0;
  double stallMax = 0.0;
  std::uint64_t stallSeedBase = 0;  // the SEED of --stalls P:DMIN:DMAX:SEED

  // A row's stalls are drawn with SEED + the instance seed (wrapping): reproducible per row, and
  // the same draws for timed and ordered execution and for every stall level of one instance.
  std::uint64_t stallSeed(std::uint64_t instanceSeed) const { return stallSeedBase + instanceSeed; }
  // The row's execution, sim_mode, max_accel, max_speed, stall_probability, stall_min,
  // stall_max and stall_seed fields, as written (the stall fields are empty when unstalled).
  std::vector<std::string> fields(std::uint64_t instanceSeed) const;
};

// The text that identifies a row: its run's id, then, with execution columns, those fields.
std::string rowId(const RunKey& key, const ExecutionCase* executionCase);

struct Sweep {
  std::vector<std::string> maps;
  // --scen: the scenario files as given, and their names (RunKey::scen), in run order; then maps
  // is empty.
  std::vector<std::string> scenPaths;
  std::vector<std::string> scens;
  std::string layout = "random";
  std::vector<int> agents;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> algorithms;
  // Empty: one row per run and no execution columns (the CSV of bench without them).
  std::vector<ExecutionCase> cases;
};

// Every run, map-major, then agents, seeds and algorithms in the order given (with --scen: file,
// agents and algorithm): the same list on every machine, so shards are disjoint and together
// complete.
std::vector<RunKey> runList(const Sweep& sweep);
std::vector<RunKey> shardOf(const std::vector<RunKey>& runs, Shard shard);

}  // namespace wfsim::bench
