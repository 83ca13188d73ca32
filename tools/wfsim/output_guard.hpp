#pragma once

#include <filesystem>
#include <thread>

namespace wfsim::cli {

// Writers put an output OUT under a hidden temporary ".OUT.XXXXXX" beside it (inside it, for a
// folder of frames) and rename it when done. While a guard lives, SIGINT and SIGTERM remove those
// temporaries before the process ends by the signal; and the guard's construction removes the
// ones an earlier run killed outright (SIGKILL) left behind.
class TemporaryOutputGuard {
 public:
  explicit TemporaryOutputGuard(std::filesystem::path out);
  ~TemporaryOutputGuard();
  TemporaryOutputGuard(const TemporaryOutputGuard&) = delete;
  TemporaryOutputGuard& operator=(const TemporaryOutputGuard&) = delete;

  // Removes every temporary of `out`; returns how many.
  static int removeTemporaries(const std::filesystem::path& out);

 private:
  std::filesystem::path out_;
  std::thread watcher_;
};

}  // namespace wfsim::cli
