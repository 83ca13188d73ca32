#pragma once

// One run of a sweep: draw the instance exactly as `wfsim generate` does (or take the first rows
// of its .scen), plan, validate and optionally simulate, once per execution case. Never throws for
// a failing planner or simulator: that is a row.

#include <map>
#include <string>

#include "bench_csv.hpp"
#include "params.hpp"
#include "wfsim/grid_map.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim/simulator.hpp"

namespace wfsim::bench {

struct RunSettings {
  double timeLimit = 30.0;  // seconds
  bool simulate = false;
  // --param: each set on the planners that declare it.
  std::vector<cli::ParamSetting> params;
  // Empty: one row per run, timed, undisturbed, without execution columns.
  std::vector<ExecutionCase> cases;
};

// The map of a run, loaded once and shared read-only by every thread.
struct LoadedMap {
  std::string name;  // file stem, the CSV's map column
  std::string file;  // the name a generated scenario refers to
  GridMap map;
};

// A --scen file, read once with as many rows as the sweep's largest agent count, and shared
// read-only by every thread.
struct LoadedScen {
  std::string map;  // the map's name, the file stem of the .scen's map column: the CSV's map
  Scenario scenario;
};

// What the runs' instances are made from: maps by name, or --scen files by file name.
struct Instances {
  std::map<std::string, LoadedMap> maps;
  std::map<std::string, LoadedScen> scens;
};

// The simulator's options of a case, for the instance of that seed.
sim::SimOptions simOptionsOf(const ExecutionCase& c, std::uint64_t instanceSeed);

// The rows of one run: one, or with settings.cases one per case index of `cases` (the plan is
// made once), in that order.
std::vector<Row> runOne(const RunKey& key, const Instances& instances, const RunSettings& settings,
                        const std::vector<std::size_t>& cases = {});

}  // namespace wfsim::bench
