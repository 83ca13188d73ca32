#pragma once

// `wfsim bench merge`: joins the shard CSVs of one sweep (bench --shard K/N, one file per shard,
// e.g. one per Slurm array task) into the sweep's CSV in run order.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench_spec.hpp"
#include "commands.hpp"

namespace wfsim::bench {

// Reads `files`, checks that they hold the runs of `sweep` split into `shards` shards, one file
// per shard (same columns, every row a run of the sweep, no run twice, no run missing), and returns
// the header and rows in run order. Throws InputError naming the file and line, or the missing
// shard.
std::string mergeShards(const std::vector<std::filesystem::path>& files, const Sweep& sweep,
                        int shards);

}  // namespace wfsim::bench

namespace wfsim::cli {

// Adds `merge` under `bench`. The sweep's flags (--maps, --agents, --seeds, --algos, --layout) are
// bench's own, read by `sweepOf` when merge runs; register before bench's own runner.
void addBenchMergeCommand(CLI::App& bench, Registry& registry,
                          std::function<bench::Sweep()> sweepOf);

}  // namespace wfsim::cli
