#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "bench_csv.hpp"
#include "bench_lifelong.hpp"
#include "bench_merge.hpp"
#include "bench_progress.hpp"
#include "bench_run.hpp"
#include "bench_spec.hpp"
#include "bench_sweep.hpp"
#include "commands.hpp"
#include "params.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/lifelong.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim::cli {

namespace {

namespace fs = std::filesystem;

// The default --algos: every registered planner.
std::string allPlanners() {
  std::string names;
  for (const std::string& n : plannerNames()) names += (names.empty() ? "" : ",") + n;
  return names;
}

struct BenchOptions {
  std::string maps = "empty-64-64,warehouse-70x46";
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
  bool list = false;
  std::vector<std::string> params;
  // --lifelong: Token Passing over task streams instead of one-shot instances.
  bool lifelong = false;
  std::string taskRates = "0.2,1,10";
  int tasks = 500;
  int parking = 0;
};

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

// A --maps item is a name in the map folder ("warehouse-70x46") or a path to a .map file.
bool isMapPath(const std::string& item) {
  return item.find('/') != std::string::npos || fs::path(item).extension() == ".map";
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

bench::Sweep parseSweep(const BenchOptions& opt) {
  bench::Sweep sweep;
  for (const std::string& item : bench::parseNameList(opt.maps, "--maps")) {
    sweep.maps.push_back(isMapPath(item) ? fs::path(item).stem().string() : item);
  }
  sweep.layout = opt.layout;
  for (std::uint64_t n : bench::parseNumberList(opt.agents, "--agents")) {
    if (n < 1 || n > 1'000'000) {
      throw InputError("--agents", std::to_string(n) + " is not between 1 and 1000000");
    }
    sweep.agents.push_back(static_cast<int>(n));
  }
  sweep.seeds = bench::parseNumberList(opt.seeds, "--seeds");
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

// bench --lifelong: planners x robots x task rates x seeds of generated lifelong instances. The
// sweep's defaults (maps, agents, seeds, algorithms) are the lifelong ones unless given.
int runLifelongBench(BenchOptions opt, const CLI::App& sub) {
  if (opt.output.empty() && !opt.list) throw InputError("bench", "-o RESULTS.csv is required");
  if (opt.jobs != 1) throw InputError("--jobs", "bench --lifelong runs one run at a time");
  for (const char* flag : {"--shard", "--param", "--layout", "--time-limit"}) {
    if (sub.count(flag) > 0) throw InputError(flag, "is not an option of bench --lifelong");
  }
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
  std::string names;
  for (const std::string& k : known) names += (names.empty() ? "" : ",") + k;
  sweep.algorithms = bench::parseNameList(sub.count("--algos") ? opt.algos : names, "--algos");
  for (const std::string& a : sweep.algorithms) {
    if (std::find(known.begin(), known.end(), a) == known.end()) {
      throw InputError("--algos", "unknown lifelong planner '" + a + "' (one of " + names + ")");
    }
  }
  const auto maps = loadMaps(bench::parseNameList(opt.maps, "--maps"), opt.mapDir);
  return bench::runLifelongBench(sweep, maps, {opt.output, opt.simulate, opt.list});
}

int runBench(const BenchOptions& opt) {
  if (opt.output.empty() && !opt.list) throw InputError("bench", "-o RESULTS.csv is required");
  if (!(opt.timeLimit > 0.0) || !std::isfinite(opt.timeLimit)) {
    throw InputError("--time-limit", "must be a positive number of seconds");
  }
  if (opt.jobs < 1 || opt.jobs > 1024) throw InputError("--jobs", "must be between 1 and 1024");
  const bench::Shard shard = bench::parseShard(opt.shard);
  const auto maps = loadMaps(bench::parseNameList(opt.maps, "--maps"), opt.mapDir);
  const bench::Sweep sweep = parseSweep(opt);
  probeInstances(sweep, maps);
  bench::RunSettings settings{opt.timeLimit, opt.simulate, cli::parseParamSettings(opt.params)};
  checkParams(settings.params, sweep.algorithms);
  const std::vector<bench::RunKey> mine = bench::shardOf(bench::runList(sweep), shard);

  bench::ExistingOutput existing;
  if (!opt.output.empty()) {
    if (fs::is_directory(opt.output)) throw InputError("-o", "'" + opt.output + "' is a folder");
    existing = bench::scanOutput(opt.output);
  }
  std::vector<bench::RunKey> todo;
  for (const bench::RunKey& k : mine) {
    if (!existing.done.contains(k.id())) todo.push_back(k);
  }
  if (opt.list) {
    for (const bench::RunKey& k : todo) std::cout << k.id() << "\n";
    return kExitOk;
  }

  if (existing.tornLastLine) {
    // Keep only whole lines, so that the rows appended next start on a line of their own.
    fs::resize_file(opt.output, existing.keepBytes);
    std::cerr << "bench: dropped the torn last line of " << opt.output << "\n";
  }
  bench::CsvAppender output(opt.output);
  if (!existing.hasHeader) output.append(bench::headerLine());
  const std::size_t skipped = mine.size() - todo.size();
  if (skipped > 0) {
    std::cerr << "bench: " << skipped << " of " << mine.size() << " runs already in " << opt.output
              << ", skipped\n";
  }

  bench::Progress progress(std::cerr, todo.size(), stderrIsTerminal());
  const bench::SweepTotals totals =
      bench::runSweep(todo, maps, settings, opt.jobs, output, progress);
  progress.close();
  std::cout << "bench: " << totals.runs << " runs (" << skipped << " skipped), " << totals.solved
            << " solved, " << totals.invalid << " invalid";
  if (opt.simulate) std::cout << ", " << totals.contacts << " with contacts";
  std::cout << "; rows in " << opt.output << "\n";
  return kExitOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, Registry& registry) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand(
      "bench", "Run a sweep of planners over generated well-formed instances into a CSV");
  sub->add_option("--maps", opt->maps, "Map names in --map-dir, or .map paths")
      ->capture_default_str();
  sub->add_option("--agents", opt->agents, "Agent counts: list and ranges")->capture_default_str();
  sub->add_option("--seeds", opt->seeds, "Instance seeds: list and ranges, e.g. 1-100 or 1,5,9-12")
      ->capture_default_str();
  sub->add_option("--algos", opt->algos, "Algorithms")->capture_default_str();
  sub->add_option("--time-limit", opt->timeLimit, "Seconds per run")->capture_default_str();
  sub->add_option("--jobs", opt->jobs, "Runs in parallel, one per thread")->capture_default_str();
  sub->add_option("--param", opt->params,
                  "KEY=VALUE: a planner parameter, set on each planner of --algos that has it "
                  "(repeatable; see plan --algo X --help-params)");
  sub->add_flag("--simulate", opt->simulate, "Execute each solved plan in Box2D, count contacts");
  sub->add_option("--shard", opt->shard,
                  "K/N: run every N-th run of the full list from the K-th (K from 1)")
      ->capture_default_str();
  sub->add_option("--map-dir", opt->mapDir, "Folder of the maps (default: scenarios/)");
  sub->add_option("--layout", opt->layout, "Instance layout, as wfsim generate")
      ->check(CLI::IsMember({"random", "warehouse"}))
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output,
                  "Results CSV; rows already in it are skipped (resume)");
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
  addBenchMergeCommand(*sub, registry, [opt] { return parseSweep(*opt); });
  registry.add(
      sub, [opt, sub] { return opt->lifelong ? runLifelongBench(*opt, *sub) : runBench(*opt); });
}

}  // namespace wfsim::cli
