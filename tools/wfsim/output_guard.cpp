#include "output_guard.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <string>

namespace wfsim::cli {

namespace {

// ".NAME.XXXXXX": the pattern mkstemp fills in.
bool isTemporaryOf(const std::string& file, const std::string& name) {
  const std::string prefix = "." + name + ".";
  return file.size() == prefix.size() + 6 && file.compare(0, prefix.size(), prefix) == 0;
}

sigset_t guardedSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);  // the guard's own wake-up when it goes
  return set;
}

}  // namespace

int TemporaryOutputGuard::removeTemporaries(const std::filesystem::path& out) {
  std::error_code ec;
  int removed = 0;
  auto sweep = [&](const std::filesystem::path& dir, bool anyName) {
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string file = entry.path().filename().string();
      bool match = false;
      if (anyName) {
        // Inside a frames folder: ".frame_000001.png.XXXXXX" and the like.
        match = file.size() > 8 && file[0] == '.' && file[file.size() - 7] == '.';
      } else {
        match = isTemporaryOf(file, out.filename().string());
      }
      if (match && entry.is_regular_file(ec) && std::filesystem::remove(entry.path(), ec)) {
        ++removed;
      }
    }
  };
  const std::filesystem::path parent = out.has_parent_path() ? out.parent_path() : ".";
  if (out.has_filename()) sweep(parent, false);
  if (std::filesystem::is_directory(out, ec)) sweep(out, true);
  return removed;
}

TemporaryOutputGuard::TemporaryOutputGuard(std::filesystem::path out) : out_(std::move(out)) {
  removeTemporaries(out_);
  // Blocked here, before any other thread or child starts, and taken by the watcher with
  // sigwait: cleaning up is then ordinary code, not a signal handler.
  const sigset_t set = guardedSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  watcher_ = std::thread([path = out_] {
    const sigset_t waitSet = guardedSignals();
    int sig = 0;
    while (sigwait(&waitSet, &sig) == 0) {
      if (sig == SIGUSR1) return;
      removeTemporaries(path);
      // End the way the signal would have: default action, unblocked, raised again.
      ::signal(sig, SIG_DFL);
      sigset_t one;
      sigemptyset(&one);
      sigaddset(&one, sig);
      pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
      ::kill(::getpid(), sig);
      return;
    }
  });
}

TemporaryOutputGuard::~TemporaryOutputGuard() {
  pthread_kill(watcher_.native_handle(), SIGUSR1);
  watcher_.join();
  const sigset_t set = guardedSignals();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace wfsim::cli
