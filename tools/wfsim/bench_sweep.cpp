#include "bench_sweep.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace wfsim::bench {

namespace {

// The rows finished so far, written out as soon as they form a prefix of the list.
class OrderedWriter {
 public:
  OrderedWriter(std::size_t count, CsvAppender& output, Progress& progress)
      : pending_(count), output_(output), progress_(progress) {}

  void finished(std::size_t index, std::vector<Row> rows) {
    const std::lock_guard lock(mutex_);
    progress_.finished(rows);
    pending_[index] = std::move(rows);
    while (next_ < pending_.size() && pending_[next_]) {
      // A run's rows in one write, so that an interruption tears at most its last line.
      std::string lines;
      for (const Row& r : *pending_[next_]) {
        lines += formatRow(r);
        count(r);
      }
      output_.append(lines);
      pending_[next_].reset();
      ++next_;
    }
  }

  void count(const Row& r) {
    ++totals_.runs;
    if (r.solved) ++totals_.solved;
    if (r.verdict == "invalid") ++totals_.invalid;
    const bool contact = r.robotContacts.value_or(0) + r.wallContacts.value_or(0) > 0;
    if (contact) ++totals_.contacts;
    if (!r.executionCase || !r.robotContacts) return;
    const bool ordered = r.executionCase->execution == "ordered";
    ++(ordered ? totals_.orderedSimulated : totals_.timedSimulated);
    if (contact) ++(ordered ? totals_.orderedContacts : totals_.timedContacts);
  }

  SweepTotals totals() const {
    const std::lock_guard lock(mutex_);
    return totals_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::optional<std::vector<Row>>> pending_;
  std::size_t next_ = 0;
  CsvAppender& output_;
  Progress& progress_;
  SweepTotals totals_;
};

}  // namespace

SweepTotals runSweep(const std::vector<Work>& runs, const Instances& instances,
                     const RunSettings& settings, int jobs, CsvAppender& output,
                     Progress& progress) {
  OrderedWriter writer(runs.size(), output, progress);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex errorMutex;
  std::exception_ptr error;
  auto work = [&] {
    while (!stop) {
      const std::size_t i = next++;
      if (i >= runs.size()) return;
      try {
        const Work& w = runs[i];
        writer.finished(i, runOne(w.key, instances, settings, w.cases));
      } catch (...) {
        const std::lock_guard lock(errorMutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  {
    const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(jobs), runs.size());
    std::vector<std::jthread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(work);
  }  // jthreads join here
  if (error) std::rethrow_exception(error);
  return writer.totals();
}

}  // namespace wfsim::bench
