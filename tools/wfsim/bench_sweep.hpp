#pragma once

// Runs a list of runs on a pool of threads, one run per thread at a time, and appends the rows in
// the order of the list (a row waits until every earlier one is written), so that a sweep's CSV
// is the same whatever --jobs is.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bench_csv.hpp"
#include "bench_progress.hpp"
#include "bench_run.hpp"

namespace wfsim::bench {

struct SweepTotals {
  std::size_t runs = 0;
  std::size_t solved = 0;
  std::size_t invalid = 0;
  std::size_t contacts = 0;  // runs with any Box2D contact
};

// `maps` by map name. Rethrows the first error of writing the output, after every thread stopped.
SweepTotals runSweep(const std::vector<RunKey>& runs, const std::map<std::string, LoadedMap>& maps,
                     const RunSettings& settings, int jobs, CsvAppender& output,
                     Progress& progress);

}  // namespace wfsim::bench
