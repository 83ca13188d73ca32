#pragma once

// The flags of `wfsim bench` and the sweep they describe: shared by bench, bench merge and the
// sweep record a results CSV starts with (bench_record.hpp).

#include <string>
#include <vector>

#include "bench_spec.hpp"

namespace wfsim::cli {

// The default --algos: every registered planner.
std::string allPlanners();

struct BenchOptions {
  std::string maps = "empty-64-64,warehouse-70x46";
  // --scen: MovingAI scenario files (and patterns) to take the instances from instead of
  // generating them on --maps; empty when not given.
  std::string scen;
  std::string agents = "50,100,150,200,250";
  std::string seeds = "1-100";
  std::string algos = allPlanners();
  std::string layout = "random";
  std::string mapDir;
  std::string shard = "1/1";
  std::string output;
  double timeLimit = 30.0;
  int jobs = 1;
  bool simulate = false;
  // --simulate's execution cases: empty when not given.
  std::string execution;
  std::string stalls;
  std::string mode;
  double maxAccel = 0.0;
  double maxSpeed = 0.0;
  bool list = false;
  std::vector<std::string> params;
  // --lifelong: Token Passing over task streams instead of one-shot instances.
  bool lifelong = false;
  std::string taskRates = "0.2,1,10";
  int tasks = 500;
  int parking = 0;
};

// A --maps item is a name in the map folder ("warehouse-70x46") or a path to a .map file.
bool isMapPath(const std::string& item);

// True when any execution flag (--execution, --stalls, --mode, a body limit) is given.
bool hasExecutionFlags(const BenchOptions& opt);

// The sweep of the flags: its maps (by name), layout, agents, seeds, or with --scen its scenario
// files, then algorithms and execution cases. Throws InputError naming the flag of a bad value.
bench::Sweep parseSweep(const BenchOptions& opt);

}  // namespace wfsim::cli
