#pragma once

// `wfsim bench merge`: joins the shard CSVs of one sweep (bench --shard K/N, one file per shard,
// e.g. one per Slurm array task) into the sweep's CSV in run order.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "commands.hpp"

namespace wfsim::bench {

// What merge was told besides the files: bench's flags, of which `given` were on its command line
// (the others hold bench's defaults), and --shards when given.
struct MergeRequest {
  cli::BenchOptions options;
  std::vector<std::string> given;  // "--seeds", ...
  std::optional<int> shards;
};

struct Merged {
  std::string text;  // the sweep's record (when the shards carry one), header and rows
  std::size_t rows = 0;
  int shards = 0;
};

// Reads `files` and checks that they are the shards of one sweep, one file per shard (same
// columns, every row a run of the sweep, no run twice, no run missing); returns them joined in run
// order. The sweep and N come from the files' records (their first lines, bench_record.hpp), which
// must agree with each other and with any sweep flag or --shards given; files without a record
// (older versions) need the sweep's flags given. Throws InputError naming the file and line, the
// disagreeing flag, or the missing shard.
Merged mergeShards(const std::vector<std::filesystem::path>& files, const MergeRequest& request);

}  // namespace wfsim::bench

namespace wfsim::cli {

// Adds `merge` under `bench`. The sweep's flags are bench's own options, read from `options` when
// merge runs; register before bench's own runner.
void addBenchMergeCommand(CLI::App& bench, Registry& registry,
                          std::shared_ptr<const BenchOptions> options);

}  // namespace wfsim::cli
