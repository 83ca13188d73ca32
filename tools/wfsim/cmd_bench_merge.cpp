#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>

#include "bench_csv.hpp"
#include "bench_merge.hpp"
#include "bench_record.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/output_file.hpp"

namespace wfsim::bench {

namespace {

namespace fs = std::filesystem;
using cli::FlagRole;
using cli::RecordedFlag;

// Where a run's row was found.
struct Found {
  std::size_t file = 0;
  int line = 0;
  std::string text;  // the line as written, without its newline
};

// A shard file's record: its sweep's flags and its shard.
struct FileRecord {
  cli::BenchOptions options;
  std::vector<RecordedFlag> flags;
  Shard shard;
};

std::string shardName(std::size_t shard, int shards) {
  return "shard " + std::to_string(shard + 1) + "/" + std::to_string(shards);
}

// The record on the first line of `file`, if it starts with one.
std::optional<FileRecord> readRecord(const fs::path& file) {
  const std::string name = file.string();
  if (fs::is_directory(file)) throw InputError(name, "is a folder, not a shard CSV");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, "cannot read the file");
  std::string line;
  if (!std::getline(in, line) || in.eof() || line.empty() || line[0] != '#') return std::nullopt;
  FileRecord r;
  r.options = cli::parseRecordLine(line, name + ":1");
  r.flags = cli::sweepRecord(r.options);
  r.shard = parseShard(r.options.shard);
  return r;
}

// The sweep of the files' records, checked against each other and against what merge was given.
// Fills `records` (one per file, empty for a file without one); nothing when no file has one.
std::optional<FileRecord> sweepOfRecords(const std::vector<fs::path>& files,
                                         const MergeRequest& request,
                                         std::vector<std::optional<FileRecord>>& records) {
  std::optional<std::size_t> first;
  std::map<int, std::size_t> fileOfShard;
  for (std::size_t fi = 0; fi < files.size(); ++fi) {
    records.push_back(readRecord(files[fi]));
    const std::optional<FileRecord>& r = records.back();
    if (!r) continue;
    const std::string name = files[fi].string();
    if (first) {
      const FileRecord& ref = *records[*first];
      const std::string refName = files[*first].string();
      for (const FlagRole role : {FlagRole::kRuns, FlagRole::kRows}) {
        if (const auto d = cli::firstDifference(r->flags, ref.flags, role)) {
          throw InputError(name, "records " + d->first + ", " + refName + " " + d->second +
                                     ": not shards of one sweep");
        }
      }
      if (r->shard.count != ref.shard.count) {
        throw InputError(name, "is " + shardName(r->shard.index - 1, r->shard.count) + ", " +
                                   refName + " " + shardName(ref.shard.index - 1, ref.shard.count) +
                                   ": not shards of one sweep");
      }
    } else {
      first = fi;
    }
    const auto [at, fresh] = fileOfShard.emplace(r->shard.index, fi);
    if (!fresh) {
      throw InputError(name, "is " + shardName(r->shard.index - 1, r->shard.count) + ", as " +
                                 files[at->second].string() + " is");
    }
  }
  if (!first) return std::nullopt;
  const FileRecord& ref = *records[*first];
  const std::string refName = files[*first].string();
  const std::vector<RecordedFlag> told = cli::sweepRecord(request.options);
  for (const std::string& flag : request.given) {
    if (const auto d = cli::flagDifference(ref.flags, told, flag)) {
      throw InputError(refName, "records " + d->first + ", but merge was given " + d->second);
    }
  }
  if (request.shards && *request.shards != ref.shard.count) {
    throw InputError("--shards", std::to_string(*request.shards) + ", but " + refName +
                                     " records --shard " + std::to_string(ref.shard.index) + "/" +
                                     std::to_string(ref.shard.count));
  }
  return ref;
}

}  // namespace

Merged mergeShards(const std::vector<fs::path>& files, const MergeRequest& request) {
  if (files.empty()) throw InputError("bench merge", "no shard files given");
  std::vector<std::optional<FileRecord>> records;
  const std::optional<FileRecord> recorded = sweepOfRecords(files, request, records);
  const Sweep sweep = cli::parseSweep(recorded ? recorded->options : request.options);
  const int shards =
      recorded ? recorded->shard.count : request.shards.value_or(static_cast<int>(files.size()));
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
  for (std::size_t fi = 0; fi < files.size(); ++fi) {
    if (records[fi]) fileOfShard[static_cast<std::size_t>(records[fi]->shard.index - 1)] = fi;
  }
  std::string header;                // the first file's, with its newline
  std::vector<std::size_t> rowless;  // files without a complete row
  for (std::size_t fi = 0; fi < files.size(); ++fi) {
    const std::string name = files[fi].string();
    std::ifstream in(files[fi], std::ios::binary);
    if (!in) throw InputError(name, "cannot read the file");
    std::string line;
    int lineNo = 1;
    if (records[fi]) {
      std::getline(in, line);  // the record, read above
      ++lineNo;
    }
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
    // A file's shard: its record's, else that of its first row.
    std::optional<std::size_t> fileShard;
    if (records[fi]) fileShard = static_cast<std::size_t>(records[fi]->shard.index - 1);
    bool anyRow = false;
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
        throw InputError(where, "run " + id + " is not in " +
                                    (recorded ? std::string("the sweep the records name")
                                              : std::string("this sweep (give merge the sweep's "
                                                            "--maps, --agents, --seeds, --algos, "
                                                            "--layout and execution flags)")));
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
        throw InputError(
            where,
            "run " + id + " is of " + shardName(shard, shards) +
                (records[fi] ? ", but the file records --shard " + std::to_string(*fileShard + 1) +
                                   "/" + std::to_string(shards)
                             : ", the file's earlier rows of " + shardName(*fileShard, shards) +
                                   " (is --shards " + std::to_string(shards) + " right?)"));
      }
      slot = Found{fi, lineNo, line};
      anyRow = true;
    }
    if (!anyRow) rowless.push_back(fi);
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
    for (std::size_t fi : rowless) {
      if (!records[fi]) report += "; " + files[fi].string() + " holds no row";
    }
    throw InputError("bench merge", std::to_string(missingTotal) + " of " +
                                        std::to_string(runs.size()) + " runs missing: " + report);
  }

  if (header.empty()) throw InputError("bench merge", "none of the files holds a header");
  Merged merged;
  merged.rows = runs.size();
  merged.shards = shards;
  if (recorded) {
    // The merged file is the whole sweep: shard 1/1, as bench writes it in one process.
    cli::BenchOptions whole = recorded->options;
    whole.shard = "1/1";
    merged.text = cli::recordLine(cli::sweepRecord(whole));
  }
  merged.text += header;
  for (const std::optional<Found>& f : found) merged.text += f->text + "\n";
  return merged;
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
                          std::shared_ptr<const BenchOptions> options) {
  auto opt = std::make_shared<MergeOptions>();
  CLI::App* sub = bench.add_subcommand(
      "merge",
      "Join the shard CSVs of one sweep into one CSV in run order, checking that they are the "
      "shards of one sweep (each records its sweep's flags and K/N in its first line) and that no "
      "run is missing or repeated; files without that record need the sweep's flags (--maps, "
      "--agents, --seeds, --algos, --layout, ...) as bench took them");
  // The sweep's flags are bench's own options; let them through to it.
  sub->fallthrough();
  sub->add_option("files", opt->files, "The shard CSVs, one per shard, in any order")->required();
  sub->add_option("-o,--output", opt->output, "The merged CSV (written whole, atomically)")
      ->required();
  CLI::Option* shardsOption = sub->add_option(
      "--shards", opt->shards, "N of --shard K/N (default: as recorded, else the number of files)");
  registry.add(sub, [opt, options, shardsOption, &bench] {
    (void)outputTarget(opt->output);  // refused before reading the shards
    const std::vector<std::filesystem::path> files(opt->files.begin(), opt->files.end());
    bench::MergeRequest request{*options, {}, std::nullopt};
    for (const RecordedFlag& f : sweepRecord(*options)) {
      if (f.role != FlagRole::kShard && bench.count(f.flag) > 0) request.given.push_back(f.flag);
    }
    if (shardsOption->count() > 0) request.shards = opt->shards;
    const bench::Merged merged = bench::mergeShards(files, request);
    writeOutputFile(opt->output, merged.text);
    (isStandardOutput(opt->output) ? std::cerr : std::cout)
        << "bench merge: " << merged.rows << " runs from " << files.size() << " files ("
        << merged.shards << " shards) into " << opt->output << "\n";
    return kExitOk;
  });
}

}  // namespace wfsim::cli
