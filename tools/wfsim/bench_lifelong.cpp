#include "bench_lifelong.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>

#include "bench_checks.hpp"
#include "bench_csv.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::bench {

std::string LifelongKey::id() const {
  return map + "," + std::to_string(agents) + "," + formatNumber(taskRate) + "," +
         std::to_string(tasks) + "," + std::to_string(parking) + "," + std::to_string(seed) + "," +
         algorithm;
}

std::vector<double> parseRateList(const std::string& text, const std::string& where) {
  std::vector<double> rates;
  std::set<double> seen;
  for (const std::string& item : parseNameList(text, where)) {
    std::size_t used = 0;
    double r = 0.0;
    try {
      r = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !(r > 0.0) || !std::isfinite(r)) {
      throw InputError(where, "'" + item + "' is not a positive number of tasks per time unit");
    }
    if (!seen.insert(r).second) throw InputError(where, "'" + item + "' is given twice");
    rates.push_back(r);
  }
  return rates;
}

std::vector<LifelongKey> lifelongRunList(const LifelongSweep& sweep) {
  std::vector<LifelongKey> runs;
  for (const std::string& map : sweep.maps) {
    for (int agents : sweep.agents) {
      for (double rate : sweep.taskRates) {
        for (std::uint64_t seed : sweep.seeds) {
          for (const std::string& a : sweep.algorithms) {
            runs.push_back(
                {map, agents, rate, sweep.tasks, std::max(sweep.parking, agents), seed, a});
          }
        }
      }
    }
  }
  return runs;
}

const std::vector<std::string>& lifelongColumns() {
  static const std::vector<std::string> kColumns = [] {
    std::vector<std::string> all = {"map",
                                    "agents",
                                    "task_rate",
                                    "tasks",
                                    "parking",
                                    "seed",
                                    "algorithm",
                                    "complete",
                                    "delivered",
                                    "throughput",
                                    "service_time_mean",
                                    "service_time_p95",
                                    "task_makespan",
                                    "plan_time_per_task_mean",
                                    "plan_time_per_task_p99",
                                    "plan_time_total",
                                    "parking_moves"};
    all.insert(all.end(), checkColumns().begin(), checkColumns().end());
    all.push_back("message");
    return all;
  }();
  return kColumns;
}

std::string lifelongHeaderLine() {
  return headerLine(lifelongColumns());
}

std::string formatLifelongRow(const LifelongRow& r) {
  const LifelongMetrics* m = r.metrics ? &*r.metrics : nullptr;
  auto metric = [m](double LifelongMetrics::*field) {
    return m ? formatNumber(m->*field) : std::string();
  };
  auto count = [m](long long LifelongMetrics::*field) {
    return m ? std::to_string(m->*field) : std::string();
  };
  std::vector<std::string> fields = {csvField(r.key.map),
                                     std::to_string(r.key.agents),
                                     formatNumber(r.key.taskRate),
                                     std::to_string(r.key.tasks),
                                     std::to_string(r.key.parking),
                                     std::to_string(r.key.seed),
                                     csvField(r.key.algorithm),
                                     r.complete ? "true" : "false",
                                     count(&LifelongMetrics::delivered),
                                     metric(&LifelongMetrics::throughput),
                                     metric(&LifelongMetrics::serviceMean),
                                     metric(&LifelongMetrics::serviceP95),
                                     metric(&LifelongMetrics::makespan),
                                     metric(&LifelongMetrics::planMean),
                                     metric(&LifelongMetrics::planP99),
                                     metric(&LifelongMetrics::planTotal),
                                     count(&LifelongMetrics::parkingMoves)};
  appendCheckFields(fields, r);
  fields.push_back(csvField(r.message));
  return csvLine(fields);
}

LifelongRow runLifelongOne(const LifelongKey& key, const LoadedMap& map, bool simulate) {
  LifelongRow row;
  row.key = key;
  Scenario s;
  try {
    s = generateLifelong(map.map, map.file, key.agents, key.parking, key.tasks, key.taskRate,
                         key.seed);
  } catch (const std::exception& e) {
    row.message = std::string("generate: ") + e.what();
    return row;
  }
  const WellFormedReport wfi = checkWellFormed(s);
  if (!wfi.wellFormed) {
    row.message = "not well-formed MAPD: " + wfi.problem;
    return row;
  }
  LifelongRun run;
  const auto start = std::chrono::steady_clock::now();
  try {
    LifelongOptions options;
    options.planner = key.algorithm;
    run = runLifelong(s, options);
  } catch (const std::exception& e) {
    row.message = e.what();
    return row;
  }
  row.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.complete = run.complete;
  row.metrics = run.metrics;
  row.message = run.message;
  validateInto(row, s, run.plan);
  if (simulate) simulateInto(row, s, run.plan);
  return row;
}

int runLifelongBench(const LifelongSweep& sweep, const std::map<std::string, LoadedMap>& maps,
                     const LifelongBenchOptions& options) {
  namespace fs = std::filesystem;
  // Fails early, with exit 2, when a map cannot hold an instance at all (no shelves, too few
  // parking cells for the robots).
  for (const std::string& name : sweep.maps) {
    for (int agents : sweep.agents) {
      try {
        const LoadedMap& m = maps.at(name);
        (void)generateLifelong(m.map, m.file, agents, sweep.parking, 1, sweep.taskRates.front(),
                               sweep.seeds.front());
      } catch (const InputError& e) {
        throw InputError("", std::string(e.what()) + " (map " + name + ")");
      }
    }
  }
  const std::vector<LifelongKey> all = lifelongRunList(sweep);
  ExistingOutput existing;
  std::optional<OutputTarget> target;
  if (!options.output.empty()) target = outputTarget(options.output);
  // Opened, and a file locked against a second bench process, before it is read.
  std::optional<CsvAppender> output;
  if (target && !options.list) output.emplace(*target);
  // A device, a FIFO or standard output holds no rows yet: written straight through.
  if (target && target->kind == OutputKind::kFile) {
    existing = scanOutput(target->path, lifelongHeaderLine(), lifelongColumns().size(),
                          [](const std::vector<std::string>& f, const std::string& where) {
                            LifelongKey k;
                            k.map = f[0];
                            try {
                              k.agents = std::stoi(f[1]);
                              k.taskRate = std::stod(f[2]);
                              k.tasks = std::stoi(f[3]);
                              k.parking = std::stoi(f[4]);
                              k.seed = std::stoull(f[5]);
                            } catch (const std::exception&) {
                              throw InputError(where,
                                               "bad agents, task_rate, tasks, parking or "
                                               "seed field");
                            }
                            k.algorithm = f[6];
                            return k.id();
                          });
  }
  std::vector<LifelongKey> todo;
  for (const LifelongKey& k : all) {
    if (!existing.done.contains(k.id())) todo.push_back(k);
  }
  if (options.list) {
    for (const LifelongKey& k : todo) std::cout << k.id() << "\n";
    return kExitOk;
  }
  if (existing.tornLastLine) {
    fs::resize_file(target->path, existing.keepBytes);
    std::cerr << "bench: dropped the torn last line of " << options.output.string() << "\n";
  }
  if (!existing.hasHeader) output->append(lifelongHeaderLine());
  const std::size_t skipped = all.size() - todo.size();
  if (skipped > 0) {
    std::cerr << "bench: " << skipped << " of " << all.size() << " runs already in "
              << options.output.string() << ", skipped\n";
  }
  std::size_t complete = 0, invalid = 0, contacts = 0;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const LifelongKey& k = todo[i];
    const LifelongRow row = runLifelongOne(k, maps.at(k.map), options.simulate);
    output->append(formatLifelongRow(row));
    complete += row.complete;
    invalid += row.verdict != "valid";
    contacts += row.robotContacts.value_or(0) + row.wallContacts.value_or(0) > 0;
    std::cerr << "bench: " << i + 1 << "/" << todo.size() << " " << k.id() << ": "
              << (row.metrics ? std::to_string(row.metrics->delivered) : std::string("0")) << "/"
              << k.tasks << " delivered";
    if (row.metrics) std::cerr << ", " << 1e3 * row.metrics->planMean << " ms per task";
    if (!row.message.empty()) std::cerr << " (" << row.message << ")";
    std::cerr << "\n";
  }
  std::ostream& report = target->standardOutput ? std::cerr : std::cout;
  report << "bench --lifelong: " << todo.size() << " runs (" << skipped << " skipped), " << complete
         << " delivered every task, " << invalid << " invalid";
  if (options.simulate) report << ", " << contacts << " with contacts";
  report << "; rows in " << options.output.string() << "\n";
  return kExitOk;
}

}  // namespace wfsim::bench
