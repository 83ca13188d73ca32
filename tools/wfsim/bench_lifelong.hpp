#pragma once

// `wfsim bench --lifelong`: Token Passing over generated lifelong instances, planners x robots x
// task rates x seeds, one CSV row a run with the lifelong metrics, every run's plan validated.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench_run.hpp"
#include "wfsim/lifelong.hpp"

namespace wfsim::bench {

// One lifelong run: everything that decides the instance and the planner.
struct LifelongKey {
  std::string map;
  int agents = 0;
  double taskRate = 0.0;
  int tasks = 0;
  int parking = 0;  // parking endpoints, at least `agents`
  std::uint64_t seed = 0;
  std::string algorithm;
  std::string id() const;
};

struct LifelongSweep {
  std::vector<std::string> maps;
  std::vector<int> agents;
  std::vector<double> taskRates;
  int tasks = 500;
  int parking = 0;  // 0: as many as robots
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> algorithms;
};

struct LifelongRow {
  LifelongKey key;
  bool complete = false;  // every task delivered
  std::optional<LifelongMetrics> metrics;
  std::string verdict;  // valid | invalid | empty when the run failed
  std::optional<long long> conflicts, errors;
  std::optional<long long> robotContacts, wallContacts;  // --simulate only
  std::optional<double> simTime;
  double wallTime = 0.0;  // seconds around the run
  std::string message;
};

// "0.2,1,10": positive, finite, distinct rates in the order given.
std::vector<double> parseRateList(const std::string& text, const std::string& where);

// Every run: maps, then robots, rates, seeds and planners, so that the planners of one instance
// are next to each other.
std::vector<LifelongKey> lifelongRunList(const LifelongSweep& sweep);

const std::vector<std::string>& lifelongColumns();
std::string lifelongHeaderLine();
std::string formatLifelongRow(const LifelongRow& row);

// Draws the instance as `wfsim generate --tasks` does, runs Token Passing, validates the plan and
// optionally simulates it. Never throws for a failing run: that is a row.
LifelongRow runLifelongOne(const LifelongKey& key, const LoadedMap& map, bool simulate);

struct LifelongBenchOptions {
  std::filesystem::path output;
  bool simulate = false;
  bool list = false;  // print the runs still to do and stop
};

// Runs the sweep one run at a time, appending to `output` and skipping the rows already in it.
int runLifelongBench(const LifelongSweep& sweep, const std::map<std::string, LoadedMap>& maps,
                     const LifelongBenchOptions& options);

}  // namespace wfsim::bench
