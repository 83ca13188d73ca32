#include "bench_options.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "sim_flags.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/planner.hpp"

namespace wfsim::cli {

namespace fs = std::filesystem;

std::string allPlanners() {
  std::string names;
  for (const std::string& n : plannerNames()) names += (names.empty() ? "" : ",") + n;
  return names;
}

bool isMapPath(const std::string& item) {
  return item.find('/') != std::string::npos || fs::path(item).extension() == ".map";
}

bool hasExecutionFlags(const BenchOptions& opt) {
  return !opt.execution.empty() || !opt.stalls.empty() || !opt.mode.empty() ||
         opt.maxAccel != 0.0 || opt.maxSpeed != 0.0;
}

namespace {

// Every stall level (or none) times every execution, the executions of one level next to each
// other; empty without execution flags.
std::vector<bench::ExecutionCase> parseCases(const BenchOptions& opt) {
  if (!hasExecutionFlags(opt)) return {};
  const std::string mode = opt.mode.empty() ? "detect" : opt.mode;
  std::vector<std::string> executions = {"timed"};
  if (!opt.execution.empty()) {
    executions = bench::parseNameList(opt.execution, "--execution");
    for (const std::string& e : executions) (void)parseExecution(e);
  }
  std::vector<std::optional<sim::Stalls>> levels = {std::nullopt};
  if (!opt.stalls.empty()) {
    levels.clear();
    std::vector<std::string> specs = bench::parseNameList(opt.stalls, "--stalls");
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const sim::Stalls st = parseStalls(specs[i]);
      for (std::size_t j = 0; j < i; ++j) {
        const sim::Stalls& o = *levels[j];
        if (o.probability == st.probability && o.minDuration == st.minDuration &&
            o.maxDuration == st.maxDuration && o.seed == st.seed) {
          throw InputError("--stalls", "'" + specs[i] + "' is the level '" + specs[j] + "' again");
        }
      }
      levels.emplace_back(st);
    }
  }
  std::vector<bench::ExecutionCase> cases;
  for (const std::optional<sim::Stalls>& st : levels) {
    for (const std::string& e : executions) {
      bench::ExecutionCase& c = cases.emplace_back();
      c.execution = e;
      c.mode = mode;
      c.maxAccel = opt.maxAccel;
      c.maxSpeed = opt.maxSpeed;
      if (st) {
        c.stalled = true;
        c.stallProbability = st->probability;
        c.stallMin = st->minDuration;
        c.stallMax = st->maxDuration;
        c.stallSeedBase = st->seed;
      }
    }
  }
  return cases;
}

}  // namespace

bench::Sweep parseSweep(const BenchOptions& opt) {
  bench::Sweep sweep;
  if (!opt.scen.empty()) {
    sweep.scenPaths = bench::parseScenList(opt.scen);
    for (const std::string& p : sweep.scenPaths) sweep.scens.push_back(bench::scenName(p));
  } else {
    for (const std::string& item : bench::parseNameList(opt.maps, "--maps")) {
      sweep.maps.push_back(isMapPath(item) ? fs::path(item).stem().string() : item);
    }
  }
  sweep.layout = opt.layout;
  for (std::uint64_t n : bench::parseNumberList(opt.agents, "--agents")) {
    if (n < 1 || n > 1'000'000) {
      throw InputError("--agents", std::to_string(n) + " is not between 1 and 1000000");
    }
    sweep.agents.push_back(static_cast<int>(n));
  }
  sweep.seeds = bench::parseNumberList(opt.seeds, "--seeds");
  sweep.cases = parseCases(opt);
  const std::vector<std::string> known = plannerNames();
  sweep.algorithms = bench::parseNameList(opt.algos, "--algos");
  for (const std::string& a : sweep.algorithms) {
    if (std::find(known.begin(), known.end(), a) == known.end()) {
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      throw InputError("--algos", "unknown algorithm '" + a + "' (one of " + names + ")");
    }
  }
  return sweep;
}

}  // namespace wfsim::cli
