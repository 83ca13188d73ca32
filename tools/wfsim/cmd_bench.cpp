#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "bench_csv.hpp"
#include "bench_lifelong.hpp"
#include "bench_merge.hpp"
#include "bench_options.hpp"
#include "bench_progress.hpp"
#include "bench_record.hpp"
#include "bench_run.hpp"
#include "bench_spec.hpp"
#include "bench_sweep.hpp"
#include "commands.hpp"
#include "flag_rules.hpp"
#include "params.hpp"
#include "sim_flags.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"
#include "wfsim/output_file.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::cli {

namespace {

namespace fs = std::filesystem;

// The scenarios/ folder: beside the build folder the binary sits in (build/wfsim ->
// scenarios/), else the one of the source tree this file was compiled from.
fs::path defaultMapDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = exe.parent_path().parent_path() / "scenarios";
    if (fs::is_directory(beside)) return beside;
  }
  const fs::path source = fs::path(__FILE__).parent_path().parent_path().parent_path();
  if (fs::is_directory(source / "scenarios")) return source / "scenarios";
  throw InputError("--map-dir", "no scenarios folder found beside the binary; pass --map-dir");
}

std::map<std::string, bench::LoadedMap> loadMaps(const std::vector<std::string>& items,
                                                 const std::string& mapDir) {
  const fs::path dir = mapDir.empty() ? defaultMapDir() : fs::path(mapDir);
  if (!mapDir.empty() && !fs::is_directory(dir)) {
    throw InputError("--map-dir", "'" + mapDir + "' is not a folder");
  }
  std::map<std::string, bench::LoadedMap> maps;
  for (const std::string& item : items) {
    const fs::path file = isMapPath(item) ? fs::path(item) : dir / (item + ".map");
    if (!fs::is_regular_file(file)) {
      throw InputError("--maps", "no map '" + item + "' (looked for " + file.string() + ")");
    }
    bench::LoadedMap m;
    m.name = file.stem().string();
    m.file = file.filename().string();
    m.map = loadMovingAiMap(file);
    const std::string name = m.name;
    if (!maps.emplace(name, std::move(m)).second) {
      throw InputError("--maps", "two maps are named '" + name + "'");
    }
  }
  return maps;
}

// The map column of a .scen's first row, or nothing when the file has none (then loading it names
// the problem).
std::optional<std::string> firstMapColumn(const fs::path& scen) {
  std::ifstream in(scen, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return std::nullopt;  // the version line
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::size_t a = line.find('\t');
    const std::size_t b = a == std::string::npos ? a : line.find('\t', a + 1);
    if (b == std::string::npos) return std::nullopt;
    return line.substr(a + 1, b - a - 1);
  }
  return std::nullopt;
}

// Every --scen file with the rows of the sweep's largest agent count, its map the one its map
// column names: relative to the .scen, or by file name in --map-dir when given.
std::map<std::string, bench::LoadedScen> loadScens(const bench::Sweep& sweep,
                                                   const std::string& mapDir) {
  if (!mapDir.empty() && !fs::is_directory(mapDir)) {
    throw InputError("--map-dir", "'" + mapDir + "' is not a folder");
  }
  const int rows = *std::max_element(sweep.agents.begin(), sweep.agents.end());
  std::map<std::string, bench::LoadedScen> scens;
  for (std::size_t k = 0; k < sweep.scenPaths.size(); ++k) {
    const fs::path file = sweep.scenPaths[k];
    if (!fs::is_regular_file(file)) {
      throw InputError(file.string(), "cannot open the scenario file");
    }
    fs::path map;
    if (const std::optional<std::string> column = firstMapColumn(file);
        column && !column->empty()) {
      map = mapDir.empty() ? file.parent_path() / *column
                           : fs::path(mapDir) / fs::path(*column).filename();
      if (!fs::is_regular_file(map)) {
        throw InputError(map.string(), "cannot open the map file (the map column of " +
                                           file.string() +
                                           (mapDir.empty() ? ", taken relative to it; "
                                                             "--map-dir DIR looks in DIR)"
                                                           : ", looked for in --map-dir)"));
      }
    }
    bench::LoadedScen scen;
    scen.scenario = loadScenario(file, rows, map);
    scen.map = fs::path(scen.scenario.mapFile).stem().string();
    scens.emplace(sweep.scens[k], std::move(scen));
  }
  return scens;
}

// Fails early, with exit 2, when a map cannot hold a requested number of agents at all.
void probeInstances(const bench::Sweep& sweep,
                    const std::map<std::string, bench::LoadedMap>& maps) {
  const Layout layout = sweep.layout == "warehouse" ? Layout::kWarehouse : Layout::kRandom;
  for (const std::string& name : sweep.maps) {
    const bench::LoadedMap& m = maps.at(name);
    for (int agents : sweep.agents) {
      try {
        (void)generateWellFormed(m.map, m.file, agents, sweep.seeds.front(), layout);
      } catch (const InputError& e) {
        throw InputError("", std::string(e.what()) + " (map " + name + ")");
      }
    }
  }
}

// Every --param is declared by one of the sweep's planners at least and valid for each that
// declares it: checked before the first run.
void checkParams(const std::vector<ParamSetting>& settings,
                 const std::vector<std::string>& algorithms) {
  for (const ParamSetting& s : settings) {
    bool declared = false;
    for (const std::string& a : algorithms) {
      const auto planner = makePlanner(a);
      (void)paramValuesFor(*planner, {s}, true);
      declared = declared || ParamValues(planner->parameters()).declares(s.key);
    }
    if (!declared) {
      throw InputError("--param " + s.key, "no planner of --algos has this parameter");
    }
  }
}

// Whether resuming into a file that holds `existing` keeps it the rows of one sweep: its record
// must name this run's shard and row flags, and every row in it must be one of this run's rows.
// True when the runs differ from the recorded ones (a stall level added, say), so that the record
// is to be rewritten; false for a file without a record (older versions), resumed as before.
bool checkResume(const std::string& file, const bench::ExistingOutput& existing,
                 const std::vector<RecordedFlag>& record, const std::set<std::string>& rowsOfMine) {
  if (!existing.record) return false;
  const std::vector<RecordedFlag> recorded =
      sweepRecord(parseRecordLine(*existing.record, file + ":1"));
  if (const auto d = firstDifference(recorded, record, FlagRole::kShard)) {
    throw InputError(file, "records " + d->first + ", this run is " + d->second +
                               ": each shard writes a file of its own");
  }
  if (const auto d = firstDifference(recorded, record, FlagRole::kRows)) {
    throw InputError(file, "records " + d->first + ", this run has " + d->second +
                               ", which gives other rows: resume with the recorded flags, or "
                               "write to a new file");
  }
  const auto d = firstDifference(recorded, record, FlagRole::kRuns);
  if (!d) return false;
  for (const std::string& id : existing.done) {
    if (!rowsOfMine.contains(id)) {
      throw InputError(file, "records " + d->first + " and holds run " + id + ", which this run (" +
                                 d->second + ") does not have: write to a new file");
    }
  }
  return true;
}

// The file's first line replaced by `record` and the rest kept up to `keepBytes` (whole lines),
// written whole (a temporary renamed over it).
void replaceRecord(const fs::path& file, const std::string& record, std::uintmax_t keepBytes) {
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) throw InputError(file.string(), "cannot read the file");
  text.resize(std::min<std::uintmax_t>(keepBytes, text.size()));
  const std::size_t firstLine = text.find('\n');
  writeOutputFile(file,
                  record + (firstLine == std::string::npos ? "" : text.substr(firstLine + 1)));
}

// bench --lifelong: planners x robots x task rates x seeds of generated lifelong instances. The
// sweep's defaults (maps, agents, seeds, algorithms) are the lifelong ones unless given.
int runLifelongBench(BenchOptions opt, const CLI::App& sub) {
  if (opt.output.empty() && !opt.list) throw InputError("bench", "-o RESULTS.csv is required");
  if (opt.jobs != 1) throw InputError("--jobs", "bench --lifelong runs one run at a time");
  refuseGiven(sub,
              {"--shard", "--param", "--layout", "--time-limit", "--execution", "--stalls",
               "--mode", "--max-accel", "--max-speed", "--scen"},
              "is not an option of bench --lifelong");
  if (opt.tasks < 1) throw InputError("--tasks", "must be positive");
  if (opt.parking < 0) throw InputError("--parking", "must not be negative");
  if (sub.count("--maps") == 0) opt.maps = "ma-warehouse-35x21";
  if (sub.count("--agents") == 0) opt.agents = "10,30,50";
  if (sub.count("--seeds") == 0) opt.seeds = "1";
  bench::LifelongSweep sweep;
  for (const std::string& item : bench::parseNameList(opt.maps, "--maps")) {
    sweep.maps.push_back(isMapPath(item) ? fs::path(item).stem().string() : item);
  }
  for (std::uint64_t n : bench::parseNumberList(opt.agents, "--agents")) {
    if (n < 1 || n > 100'000) {
      throw InputError("--agents", std::to_string(n) + " is not between 1 and 100000");
    }
    sweep.agents.push_back(static_cast<int>(n));
  }
  sweep.taskRates = bench::parseRateList(opt.taskRates, "--task-rates");
  sweep.tasks = opt.tasks;
  sweep.parking = opt.parking;
  sweep.seeds = bench::parseNumberList(opt.seeds, "--seeds");
  const std::vector<std::string> known = lifelongPlannerNames();
  std::string names, tokenPassing;
  for (const std::string& k : known) {
    names += (names.empty() ? "" : ",") + k;
    if (k != "pibt") tokenPassing += (tokenPassing.empty() ? "" : ",") + k;
  }
  // By default Token Passing's four planners, as before PIBT came.
  sweep.algorithms =
      bench::parseNameList(sub.count("--algos") ? opt.algos : tokenPassing, "--algos");
  for (const std::string& a : sweep.algorithms) {
    if (std::find(known.begin(), known.end(), a) == known.end()) {
      throw InputError("--algos", "unknown lifelong planner '" + a + "' (one of " + names + ")");
    }
  }
  const auto maps = loadMaps(bench::parseNameList(opt.maps, "--maps"), opt.mapDir);
  return bench::runLifelongBench(sweep, maps, {opt.output, opt.simulate, opt.list});
}

int runBench(const BenchOptions& opt, const CLI::App& sub) {
  const bool scen = !opt.scen.empty();
  if (scen) {
    refuseGiven(sub, {"--maps", "--layout", "--seeds"},
                "does nothing with --scen: its files name their maps and hold the instances");
  }
  if (opt.output.empty() && !opt.list) throw InputError("bench", "-o RESULTS.csv is required");
  if (!(opt.timeLimit > 0.0) || !std::isfinite(opt.timeLimit)) {
    throw InputError("--time-limit", "must be a positive number of seconds");
  }
  if (opt.jobs < 1 || opt.jobs > 1024) throw InputError("--jobs", "must be between 1 and 1024");
  const bench::Shard shard = bench::parseShard(opt.shard);
  if (hasExecutionFlags(opt) && !opt.simulate) {
    throw InputError(!opt.execution.empty() ? "--execution"
                     : !opt.stalls.empty()  ? "--stalls"
                     : !opt.mode.empty()    ? "--mode"
                     : opt.maxAccel != 0.0  ? "--max-accel"
                                            : "--max-speed",
                     "executes the plans, so it needs --simulate");
  }
  const bench::Sweep sweep = parseSweep(opt);
  bench::Instances instances;
  if (scen) {
    instances.scens = loadScens(sweep, opt.mapDir);
  } else {
    instances.maps = loadMaps(bench::parseNameList(opt.maps, "--maps"), opt.mapDir);
  }
  // The mode and body limits (the same in every case), checked as `simulate` checks them.
  if (!sweep.cases.empty()) sim::checkSimOptions(bench::simOptionsOf(sweep.cases.front(), 0));
  if (!scen) probeInstances(sweep, instances.maps);
  bench::RunSettings settings{opt.timeLimit, opt.simulate, cli::parseParamSettings(opt.params),
                              sweep.cases};
  checkParams(settings.params, sweep.algorithms);
  const std::vector<bench::RunKey> mine = bench::shardOf(bench::runList(sweep), shard);
  const bool withExecution = !sweep.cases.empty();

  const std::vector<RecordedFlag> record = sweepRecord(opt);
  std::optional<OutputTarget> target;
  bench::ExistingOutput existing;
  // Opened, and locked against a second bench process, before it is read.
  std::optional<bench::CsvAppender> output;
  if (!opt.output.empty()) {
    target = outputTarget(opt.output);
    if (!opt.list) output.emplace(*target);
    // A device, a FIFO or standard output holds no rows yet: written straight through.
    if (target->kind == OutputKind::kFile)
      existing = bench::scanOutput(target->path, withExecution, scen);
  }
  // A run is to do when any of its rows is missing; only the missing cases are executed.
  std::vector<bench::Work> todo;
  std::set<std::string> rowsOfMine;
  std::size_t rowsTodo = 0;
  for (const bench::RunKey& k : mine) {
    bench::Work w{k, {}};
    bool missing = false;
    if (!withExecution) {
      const std::string id = bench::rowId(k, nullptr);
      rowsOfMine.insert(id);
      missing = !existing.done.contains(id);
      rowsTodo += missing ? 1 : 0;
    }
    for (std::size_t c = 0; c < sweep.cases.size(); ++c) {
      const std::string id = bench::rowId(k, &sweep.cases[c]);
      rowsOfMine.insert(id);
      if (existing.done.contains(id)) continue;
      w.cases.push_back(c);
      missing = true;
      ++rowsTodo;
    }
    if (missing) todo.push_back(std::move(w));
  }
  const std::size_t rowsMine = rowsOfMine.size();
  const bool newRecord = checkResume(opt.output, existing, record, rowsOfMine);
  if (opt.list) {
    for (const bench::Work& w : todo) {
      if (!withExecution) std::cout << bench::rowId(w.key, nullptr) << "\n";
      for (std::size_t c : w.cases) std::cout << bench::rowId(w.key, &sweep.cases[c]) << "\n";
    }
    return kExitOk;
  }

  if (newRecord) {
    // The file's sweep grew (a new stall level, say): its record is this run's now. The file is
    // replaced whole, so the rows go to (and the lock is taken on) the new one.
    replaceRecord(target->path, recordLine(record), existing.keepBytes);
    output.emplace(*target);
  } else if (existing.tornLastLine) {
    // Keep only whole lines, so that the rows appended next start on a line of their own.
    fs::resize_file(target->path, existing.keepBytes);
  }
  if (existing.tornLastLine) {
    std::cerr << "bench: dropped the torn last line of " << opt.output << "\n";
  }
  // No header: a new file (or one torn inside its header); it starts with the record unless that
  // was kept. A file of an older version, with rows and no record, gets none.
  if (!existing.hasHeader) {
    output->append((existing.record ? "" : recordLine(record)) +
                   bench::headerLine(withExecution, scen));
  }
  const std::size_t skipped = rowsMine - rowsTodo;
  if (skipped > 0) {
    std::cerr << "bench: " << skipped << " of " << rowsMine << " runs already in " << opt.output
              << ", skipped\n";
  }

  bench::Progress progress(std::cerr, todo.size(), stderrIsTerminal());
  const bench::SweepTotals totals =
      bench::runSweep(todo, instances, settings, opt.jobs, *output, progress);
  progress.close();
  std::ostream& report = target->standardOutput ? std::cerr : std::cout;
  report << "bench: " << totals.runs << " runs (" << skipped << " skipped), " << totals.solved
         << " solved, " << totals.invalid << " invalid";
  if (opt.simulate) report << ", " << totals.contacts << " with contacts";
  if (withExecution) {
    report << " (timed " << totals.timedContacts << " of " << totals.timedSimulated
           << " executions, ordered " << totals.orderedContacts << " of " << totals.orderedSimulated
           << ")";
  }
  report << "; rows in " << opt.output << "\n";
  return kExitOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, Registry& registry) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand(
      "bench",
      "Run a sweep of planners over generated well-formed instances (or MovingAI .scen files) "
      "into a CSV");
  sub->add_option("--maps", opt->maps, "Map names in --map-dir, or .map paths")
      ->capture_default_str();
  sub->add_option("--scen", opt->scen,
                  "MovingAI .scen files instead of generated instances: paths or quoted patterns "
                  "('DIR/*.scen'), comma-separated; each run takes a file's first N rows for each "
                  "N of --agents, its map the file's map column (relative to it, or in --map-dir)");
  sub->add_option("--agents", opt->agents, "Agent counts: list and ranges")->capture_default_str();
  sub->add_option("--seeds", opt->seeds, "Instance seeds: list and ranges, e.g. 1-100 or 1,5,9-12")
      ->capture_default_str();
  sub->add_option("--algos,--algo", opt->algos, "Algorithms, comma-separated")
      ->capture_default_str();
  sub->add_option("--time-limit", opt->timeLimit, "Seconds per run")->capture_default_str();
  sub->add_option("--jobs", opt->jobs, "Runs in parallel, one per thread")->capture_default_str();
  sub->add_option("--param", opt->params,
                  "KEY=VALUE: a planner parameter, set on each planner of --algos that has it "
                  "(repeatable; see plan --algo X --help-params)");
  sub->add_flag("--simulate", opt->simulate, "Execute each solved plan in Box2D, count contacts");
  sub->add_option("--execution", opt->execution,
                  "--simulate: timed, ordered or timed,ordered (a row per plan and execution; "
                  "default timed), as simulate --execution");
  sub->add_option("--stalls", opt->stalls,
                  "--simulate: P:DMIN:DMAX:SEED[,P:DMIN:DMAX:SEED...], stall levels as simulate "
                  "--stalls (a row per level); a row's stall seed is SEED + its instance seed");
  sub->add_option("--mode", opt->mode, "--simulate: detect (default) or physical, as simulate")
      ->check(CLI::IsMember({"detect", "physical"}));
  sub->add_option("--max-accel", opt->maxAccel,
                  "--simulate --mode physical: each body's acceleration limit (cells/s^2)");
  sub->add_option("--max-speed", opt->maxSpeed,
                  "--simulate --mode physical: each body's speed limit (cells/s)");
  sub->add_option("--shard", opt->shard,
                  "K/N: run every N-th run of the full list from the K-th (K from 1)")
      ->capture_default_str();
  sub->add_option("--map-dir", opt->mapDir,
                  "Folder of the maps (default: scenarios/; with --scen: where the maps its files "
                  "name are, default beside them)");
  sub->add_option("--layout", opt->layout, "Instance layout, as wfsim generate")
      ->check(CLI::IsMember({"random", "warehouse"}))
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output,
                  "Results CSV, required but with --list; rows already in it are skipped (resume)");
  sub->add_flag("--list", opt->list, "Print the runs still to do, one a line, and stop");
  sub->add_flag("--lifelong", opt->lifelong,
                "Token Passing over generated lifelong instances (planners x --agents x "
                "--task-rates x --seeds); defaults --maps ma-warehouse-35x21, --agents 10,30,50, "
                "--seeds 1, --algos every lifelong planner");
  sub->add_option("--task-rates", opt->taskRates, "--lifelong: tasks released per time unit")
      ->capture_default_str();
  sub->add_option("--tasks", opt->tasks, "--lifelong: tasks per instance")->capture_default_str();
  sub->add_option("--parking", opt->parking,
                  "--lifelong: parking endpoints (default and at least: the robots)");
  // Before bench's runner: `bench merge` marks bench parsed too, and the first parsed one runs.
  addBenchMergeCommand(*sub, registry, opt);
  registry.add(sub, [opt, sub] {
    if (opt->lifelong) return runLifelongBench(*opt, *sub);
    refuseGiven(*sub, {"--task-rates", "--tasks", "--parking"}, "applies to bench --lifelong");
    return runBench(*opt, *sub);
  });
}

}  // namespace wfsim::cli
