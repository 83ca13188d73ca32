// tools/slurm/sweep.sbatch against a real Slurm: a single-node cluster (munged, slurmctld, slurmd)
// started here from a generated slurm.conf, an array job of 4 shards, one task killed midway and
// the array resubmitted, the shards merged and compared with the same sweep run in one process.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <iostream>
#include <thread>

#include "bench/bench_util.hpp"

namespace wfsim {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using testing::CliResult;
using testing::runCommand;

// 24 runs, 6 per shard, each shard a mix of the three planners; AA-SIPP(m) keeps every shard
// busy long enough (about a second) to be killed midway.
constexpr const char* kSweep =
    "--maps warehouse-70x46 --agents 120 --seeds 1-8 --algos aa-sipp,c-sipp,aa-repair";
constexpr int kShards = 4;
constexpr std::size_t kRuns = 24;
constexpr std::size_t kRunsPerShard = kRuns / kShards;

std::string quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Polls `done` until it holds or `limit` passes; every wait of this test is bounded.
bool waitFor(const std::function<bool()>& done, std::chrono::duration<double> limit,
             std::chrono::milliseconds step = 50ms) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(limit);
  for (;;) {
    if (done()) return true;
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(step);
  }
}

std::string tail(const fs::path& file, std::size_t chars = 1500) {
  const std::string text = testing::readText(file);
  return text.size() > chars ? "..." + text.substr(text.size() - chars) : text;
}

// Complete lines of a file (the sweep record, the header and rows).
std::size_t lineCount(const fs::path& file) {
  return testing::countLines(testing::readText(file));
}

// What is missing to run the test; empty when the tools are there. Installs the packages when
// they are missing and this is root on Debian (tools/setup does so too), so that the test skips
// only where they cannot be installed.
std::string missingTools() {
  const char* check =
      "for t in munged munge unmunge slurmctld slurmd sbatch squeue scancel sinfo; do "
      "command -v $t >/dev/null || printf \"%s \" $t; done";
  std::string missing = runCommand(check).out;
  if (missing.empty()) return "";
  if (::geteuid() != 0) return "not root, and " + missing + "missing";
  const CliResult install = runCommand(
      "DEBIAN_FRONTEND=noninteractive timeout 300 apt-get install -y -qq --no-install-recommends "
      "slurmctld slurmd slurm-client munge");
  missing = runCommand(check).out;
  if (missing.empty()) return "";
  return missing + "missing, and apt-get install failed: " +
         install.out.substr(install.out.size() > 300 ? install.out.size() - 300 : 0);
}

// A single-node Slurm in a folder, started and stopped by tools/slurm/local-cluster (munged with
// its own key and a socket under /run/munge, slurmctld and slurmd from a generated slurm.conf).
// Stopped by the daemons' pid files when the object goes, and by a watchdog should this process
// die without unwinding (a ctest timeout kills it).
class Cluster {
 public:
  explicit Cluster(const fs::path& dir) : dir_(dir), conf_(dir / "slurm.conf") {}
  ~Cluster() {
    if (started_) runCommand(script_ + " stop " + quote(dir_));
  }
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  // Empty when the node is up and idle, else what went wrong.
  std::string start() {
    fs::create_directories(dir_ / "jobs");
    started_ = true;
    runCommand("setsid sh -c " +
               quote("while kill -0 " + std::to_string(::getpid()) +
                     " 2>/dev/null; do sleep 1; done; " + script_ + " stop " + quote(dir_)) +
               " </dev/null >/dev/null 2>&1 &");
    const CliResult r = runCommand("timeout 120 " + script_ + " start " + quote(dir_));
    return r.exitCode == 0 ? "" : r.out;
  }

  // A Slurm client command against this cluster, bounded in time.
  CliResult slurm(const std::string& command) const {
    return runCommand("SLURM_CONF=" + quote(conf_) + " timeout 30 " + command);
  }

  // Submits the sweep's array job; its job id, or empty.
  std::string submit(const std::string& array) const {
    // WFSIM reaches the job through sbatch's environment: --export=ALL,WFSIM=... would do too,
    // but makes Slurm 22.05 take about 5 s more to launch each task.
    const CliResult r =
        slurm("env WFSIM=" + quote(testing::wfsimBinary()) + " sbatch --parsable --array=" + array +
              " --cpus-per-task=1 --time=10 --chdir=" + quote(dir_) +
              " --output=" + quote(dir_ / "jobs/%A_%a.out") + " " +
              quote(testing::sourceDir() / "tools/slurm/sweep.sbatch") + " " +
              quote(dir_ / "results") + " " + kSweep);
    if (r.exitCode != 0) {
      ADD_FAILURE() << "sbatch failed: " << r.out;
      return "";
    }
    // --parsable prints "ID" or "ID;CLUSTER" as the last line.
    std::string last = r.out.substr(0, r.out.find_last_not_of(" \n") + 1);
    last = last.substr(last.find_last_of('\n') + 1);
    return last.substr(0, last.find(';'));
  }

  // Waits until no task of the job is pending or running.
  bool waitForJob(const std::string& id, std::chrono::seconds limit) const {
    return waitFor(
        [&] {
          const CliResult r = slurm("squeue -h -j " + id + " -o %T");
          return r.exitCode == 0 ? r.out.find_first_not_of(" \n") == std::string::npos
                                 : r.out.find("Invalid job id") != std::string::npos;
        },
        limit, 200ms);
  }

 private:
  fs::path dir_;
  fs::path conf_;
  std::string script_ = quote(testing::sourceDir() / "tools/slurm/local-cluster");
  bool started_ = false;
};

void expectSameSweep(const fs::path& merged, const fs::path& reference) {
  const testing::Csv a = testing::readCsv(merged);
  const testing::Csv b = testing::readCsv(reference);
  EXPECT_EQ(a.record, b.record) << "the merged file records the whole sweep";
  ASSERT_EQ(a.header, b.header);
  ASSERT_EQ(a.rows.size(), kRuns);
  ASSERT_EQ(b.rows.size(), kRuns);
  EXPECT_EQ(a.malformed, 0);
  for (std::size_t i = 0; i < kRuns; ++i) {
    // Run order, and every column but the timings.
    EXPECT_EQ(testing::runKey(a.rows[i]), testing::runKey(b.rows[i])) << "row " << i + 1;
    EXPECT_EQ(testing::deterministicPart(a.rows[i]), testing::deterministicPart(b.rows[i]))
        << "row " << i + 1;
  }
}

TEST(Slurm, ArraySweepResumesAfterAKillAndMergesToTheOneProcessSweep) {
  const auto testStart = Clock::now();
  if (const std::string why = missingTools(); !why.empty()) {
    GTEST_SKIP() << "Slurm and munge are not available (" << why << ")";
  }
  if (::geteuid() != 0) GTEST_SKIP() << "munged, slurmctld and slurmd are started as root";
  testing::TempDir dir;
  Cluster cluster(dir.path());
  const std::string problem = cluster.start();
  ASSERT_EQ(problem, "");
  const double startup = secondsSince(testStart);

  // The same sweep in one process, the reference.
  const auto oneStart = Clock::now();
  const CliResult one = testing::runWfsim(std::string("bench ") + kSweep + " --jobs 2 -o " +
                                          quote(dir / "one-process.csv"));
  ASSERT_EQ(one.exitCode, 0) << one.out;
  const double oneSeconds = secondsSince(oneStart);

  // The array job; task 2 is cancelled as soon as its first row is written.
  const fs::path results = dir / "results";
  const fs::path killed = results / "shard-2-of-4.csv";
  const auto slurmStart = Clock::now();
  const std::string job = cluster.submit("1-" + std::to_string(kShards));
  ASSERT_FALSE(job.empty());
  ASSERT_TRUE(waitFor([&] { return lineCount(killed) >= 3; }, 60s, 10ms))
      << "task 2 wrote no row within 60 s: " << tail(dir / ("jobs/" + job + "_2.out"))
      << tail(dir / "log/slurmd.log");
  const CliResult cancel = cluster.slurm("scancel " + job + "_2");
  ASSERT_EQ(cancel.exitCode, 0) << cancel.out;
  ASSERT_TRUE(cluster.waitForJob(job, 90s)) << cluster.slurm("squeue").out;
  const double slurmSeconds = secondsSince(slurmStart);
  const std::size_t rowsBeforeKill = lineCount(killed) - 2;
  ASSERT_GE(rowsBeforeKill, 1u);
  ASSERT_LT(rowsBeforeKill, kRunsPerShard)
      << "task 2 finished before the cancel took effect; the sweep is too quick for this machine";
  for (int k : {1, 3, 4}) {
    EXPECT_EQ(lineCount(results / ("shard-" + std::to_string(k) + "-of-4.csv")), kRunsPerShard + 2)
        << tail(dir / ("jobs/" + job + "_" + std::to_string(k) + ".out"));
  }

  // Merging now names the interrupted shard.
  const std::string merge = "WFSIM=" + quote(testing::wfsimBinary()) + " " +
                            quote(testing::sourceDir() / "tools/slurm/merge") + " " +
                            quote(results) + " -o " + quote(dir / "sweep.csv");
  const CliResult early = runCommand(merge);
  EXPECT_EQ(early.exitCode, 2) << early.out;
  EXPECT_NE(early.out.find("shard-2-of-4.csv (shard 2/4) lacks"), std::string::npos) << early.out;
  EXPECT_EQ(testing::countLines(early.out), 1u) << early.out;
  EXPECT_FALSE(fs::exists(dir / "sweep.csv"));

  // The same submission again: the finished shards return at once, task 2 does only the rest.
  const auto resumeStart = Clock::now();
  const std::string again = cluster.submit("1-" + std::to_string(kShards));
  ASSERT_FALSE(again.empty());
  ASSERT_TRUE(cluster.waitForJob(again, 90s)) << cluster.slurm("squeue").out;
  const double resumeSeconds = secondsSince(resumeStart);
  const std::string log2 = testing::readText(dir / ("jobs/" + again + "_2.out"));
  EXPECT_NE(log2.find(std::to_string(rowsBeforeKill) + " of " + std::to_string(kRunsPerShard) +
                      " runs already in"),
            std::string::npos)
      << log2;
  for (int k : {1, 3, 4}) {
    const std::string log =
        testing::readText(dir / ("jobs/" + again + "_" + std::to_string(k) + ".out"));
    EXPECT_NE(log.find("bench: 0 runs (" + std::to_string(kRunsPerShard) + " skipped)"),
              std::string::npos)
        << log;
  }
  for (int k = 1; k <= kShards; ++k) {  // each run once
    EXPECT_EQ(lineCount(results / ("shard-" + std::to_string(k) + "-of-4.csv")), kRunsPerShard + 2);
  }

  const CliResult merged = runCommand(merge);
  ASSERT_EQ(merged.exitCode, 0) << merged.out;
  expectSameSweep(dir / "sweep.csv", dir / "one-process.csv");

  std::cout << "slurm test: cluster up in " << startup << " s; the sweep (" << kRuns
            << " runs) in one process with --jobs 2: " << oneSeconds
            << " s; as a 4-task array (1 CPU each, task 2 cancelled): " << slurmSeconds
            << " s; resubmitted: " << resumeSeconds << " s; whole test " << secondsSince(testStart)
            << " s\n";
}

}  // namespace
}  // namespace wfsim
