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
  std::size_t runs = 0;  // rows
  std::size_t solved = 0;
  std::size_t invalid = 0;
  std::size_t contacts = 0;  // rows with any Box2D contact
  // With execution cases: the rows simulated of each execution, and those with contacts.
  std::size_t timedSimulated = 0, timedContacts = 0;
  std::size_t orderedSimulated = 0, orderedContacts = 0;
};

// One run still to do: its plan, and the indices of the settings' cases whose rows are missing
// (with no cases, the run's one row).
struct Work {
  RunKey key;
  std::vector<std::size_t> cases;
};

// A run's rows are appended together, in the order of `runs`. Rethrows the first error of writing
// the output, after every thread stopped.
SweepTotals runSweep(const std::vector<Work>& runs, const Instances& instances,
                     const RunSettings& settings, int jobs, CsvAppender& output,
                     Progress& progress);

}  // namespace wfsim::bench
