#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <unordered_map>

#include "bench_csv.hpp"
#include "bench_merge.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/plan.hpp"

namespace wfsim::bench {

namespace {

namespace fs = std::filesystem;

// Where a run's row was found.
struct Found {
  std::size_t file = 0;
  int line = 0;
  std::string text;  // the line as written, without its newline
};

std::string shardName(std::size_t shard, int shards) {
  return "shard " + std::to_string(shard + 1) + "/" + std::to_string(shards);
}

}  // namespace

std::string mergeShards(const std::vector<fs::path>& files, const Sweep& sweep, int shards) {
  if (files.empty()) throw InputError("bench merge", "no shard files given");
  if (shards < 1 || shards > 1'000'000) {
    throw InputError("--shards", "must be between 1 and 1000000");
  }
  // Every row of the sweep in order: a run's rows, one per execution case, share its shard.
  const std::vector<RunKey> sweepRuns = runList(sweep);
  const std::size_t perRun = std::max<std::size_t>(sweep.cases.size(), 1);
  std::vector<std::string> runs;
  for (const RunKey& k : sweepRuns) {
    if (sweep.cases.empty()) runs.push_back(rowId(k, nullptr));
    for (const ExecutionCase& c : sweep.cases) runs.push_back(rowId(k, &c));
  }
  std::unordered_map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < runs.size(); ++i) position.emplace(runs[i], i);
  const auto shardOfRun = [&](std::size_t i) {
    return (i / perRun) % static_cast<std::size_t>(shards);
  };

  std::vector<std::optional<Found>> found(runs.size());
  std::vector<std::optional<std::size_t>> fileOfShard(static_cast<std::size_t>(shards));
  std::string header;                // the first file's, with its newline
  std::vector<std::size_t> rowless;  // files without a complete row
  for (std::size_t fi = 0; fi < files.size(); ++fi) {
    const std::string name = files[fi].string();
    if (fs::is_directory(files[fi])) throw InputError(name, "is a folder, not a shard CSV");
    std::ifstream in(files[fi], std::ios::binary);
    if (!in) throw InputError(name, "cannot read the file");
    std::string line;
    if (!std::getline(in, line) || in.eof()) {
      // Empty, or a torn header: the shard was interrupted before its first row.
      rowless.push_back(fi);
      continue;
    }
    if (header.empty()) {
      header = line + "\n";
    } else if (line + "\n" != header) {
      throw InputError(
          name, "has other columns than " + files[0].string() + ": not shards of the same sweep");
    }
    const std::vector<std::string> columns = splitCsvLine(line);
    const RowIdReader ids(columns, name);
    std::optional<std::size_t> fileShard;
    int lineNo = 1;
    while (std::getline(in, line)) {
      ++lineNo;
      if (in.eof()) break;  // no newline: the torn end of an interrupted write, not a row
      const std::string where = name + ":" + std::to_string(lineNo);
      const std::vector<std::string> fields = splitCsvLine(line);
      if (fields.size() != columns.size()) {
        throw InputError(where, "has " + std::to_string(fields.size()) + " fields, expected " +
                                    std::to_string(columns.size()));
      }
      const std::string id = ids.id(fields, where);
      const auto pos = position.find(id);
      if (pos == position.end()) {
        throw InputError(where, "run " + id +
                                    " is not in this sweep (give merge the sweep's --maps, "
                                    "--agents, --seeds, --algos, --layout and execution flags)");
      }
      std::optional<Found>& slot = found[pos->second];
      if (slot) {
        throw InputError(where, "run " + id + " is duplicated: already in " +
                                    files[slot->file].string() + ":" + std::to_string(slot->line));
      }
      const std::size_t shard = shardOfRun(pos->second);
      if (!fileShard) {
        fileShard = shard;
        std::optional<std::size_t>& owner = fileOfShard[shard];
        if (owner) {
          throw InputError(name, "holds rows of " + shardName(shard, shards) + ", as " +
                                     files[*owner].string() + " does");
        }
        owner = fi;
      } else if (shard != *fileShard) {
        throw InputError(where, "run " + id + " is of " + shardName(shard, shards) +
                                    ", the file's earlier rows of " +
                                    shardName(*fileShard, shards) + " (is --shards " +
                                    std::to_string(shards) + " right?)");
      }
      slot = Found{fi, lineNo, line};
    }
    if (!fileShard) rowless.push_back(fi);
  }

  // Every missing run, counted per shard, in one line.
  std::vector<std::size_t> missing(static_cast<std::size_t>(shards), 0);
  std::vector<std::optional<std::size_t>> firstMissing(static_cast<std::size_t>(shards));
  std::size_t missingTotal = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (found[i]) continue;
    const std::size_t s = shardOfRun(i);
    if (!firstMissing[s]) firstMissing[s] = i;
    ++missing[s];
    ++missingTotal;
  }
  if (missingTotal > 0) {
    std::string report;
    int listed = 0;
    for (std::size_t s = 0; s < missing.size(); ++s) {
      if (missing[s] == 0) continue;
      if (++listed > 4) {
        report += "; and more";
        break;
      }
      report += report.empty() ? "" : "; ";
      if (!fileOfShard[s]) {
        report += shardName(s, shards) + " is missing (no file holds any of its " +
                  std::to_string(missing[s]) + " runs)";
      } else {
        report += files[*fileOfShard[s]].string() + " (" + shardName(s, shards) + ") lacks " +
                  std::to_string(missing[s]) + " runs, the first " + runs[*firstMissing[s]];
      }
    }
    for (std::size_t fi : rowless) report += "; " + files[fi].string() + " holds no row";
    throw InputError("bench merge", std::to_string(missingTotal) + " of " +
                                        std::to_string(runs.size()) + " runs missing: " + report);
  }

  if (header.empty()) throw InputError("bench merge", "none of the files holds a header");
  std::string text = header;
  for (const std::optional<Found>& f : found) text += f->text + "\n";
  return text;
}

}  // namespace wfsim::bench

namespace wfsim::cli {

namespace {

struct MergeOptions {
  std::vector<std::string> files;
  std::string output;
  int shards = 0;
};

}  // namespace

void addBenchMergeCommand(CLI::App& bench, Registry& registry,
                          std::function<bench::Sweep()> sweepOf) {
  auto opt = std::make_shared<MergeOptions>();
  CLI::App* sub = bench.add_subcommand(
      "merge",
      "Join the shard CSVs of one sweep into one CSV in run order, checking that they are the "
      "shards of this sweep (give its --maps, --agents, --seeds, --algos, --layout as to bench) "
      "and that no run is missing or repeated");
  // The sweep's flags are bench's own options; let them through to it.
  sub->fallthrough();
  sub->add_option("files", opt->files, "The shard CSVs, one per shard, in any order")->required();
  sub->add_option("-o,--output", opt->output, "The merged CSV (written whole, atomically)")
      ->required();
  CLI::Option* shardsOption =
      sub->add_option("--shards", opt->shards, "N of --shard K/N (default: the number of files)");
  registry.add(sub, [opt, sweepOf, shardsOption] {
    if (std::filesystem::is_directory(opt->output)) {
      throw InputError("-o", "'" + opt->output + "' is a folder");
    }
    const std::vector<std::filesystem::path> files(opt->files.begin(), opt->files.end());
    const int shards = shardsOption->count() > 0 ? opt->shards : static_cast<int>(files.size());
    const bench::Sweep sweep = sweepOf();
    const std::string text = bench::mergeShards(files, sweep, shards);
    writeFileAtomically(opt->output, text);
    std::cout << "bench merge: "
              << bench::runList(sweep).size() * std::max<std::size_t>(sweep.cases.size(), 1)
              << " runs from " << files.size() << " files (" << shards << " shards) into "
              << opt->output << "\n";
    return kExitOk;
  });
}

}  // namespace wfsim::cli
