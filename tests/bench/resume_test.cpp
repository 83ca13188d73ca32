#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "bench_util.hpp"

namespace wfsim {
namespace {

using testing::countLines;
using testing::runWfsim;

constexpr const char* kResumeSweep =
    "bench --maps empty-64-64 --agents 8,12 --seeds 1-3 --algos naive,c-repair";
constexpr std::size_t kResumeRuns = 2 * 3 * 2;

// A second run over a finished sweep does nothing and leaves the file as it was.
TEST(BenchResume, FinishedSweepIsSkipped) {
  testing::TempDir dir;
  const std::string out = (dir / "r.csv").string();
  ASSERT_EQ(runWfsim(std::string(kResumeSweep) + " -o " + out).exitCode, 0);
  const std::string before = testing::readText(out);
  EXPECT_EQ(countLines(before), kResumeRuns + 2) << "the record, the header and a line a run";
  const auto again = runWfsim(std::string(kResumeSweep) + " -o " + out);
  EXPECT_EQ(again.exitCode, 0) << again.out;
  EXPECT_NE(again.out.find("0 runs (" + std::to_string(kResumeRuns) + " skipped)"),
            std::string::npos)
      << again.out;
  EXPECT_EQ(testing::readText(out), before);
}

// An interrupted sweep (fewer seeds done, and a torn last line) resumes: the torn line is
// dropped, the missing runs are done once each, and the file ends up with every run exactly once.
TEST(BenchResume, ResumeRunsOnlyTheMissingRowsAndDropsATornLine) {
  testing::TempDir dir;
  const std::string out = (dir / "r.csv").string();
  ASSERT_EQ(runWfsim(std::string(kResumeSweep) + " -o " + (dir / "full.csv").string()).exitCode, 0);
  const testing::Csv full = testing::readCsv(dir / "full.csv");
  ASSERT_EQ(full.rows.size(), kResumeRuns);

  // Keep the record, the header and the first 5 rows whole, and half of the 6th, as a killed run
  // leaves it.
  const std::string text = testing::readText(dir / "full.csv");
  std::size_t cut = 0;
  for (int i = 0; i < 7; ++i) cut = text.find('\n', cut) + 1;
  const std::size_t sixthEnd = text.find('\n', cut);
  testing::writeText(out, text.substr(0, cut) + text.substr(cut, (sixthEnd - cut) / 2));

  const auto r = runWfsim(std::string(kResumeSweep) + " -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("dropped the torn last line"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::to_string(kResumeRuns - 5) + " runs (5 skipped)"), std::string::npos)
      << r.out;
  const testing::Csv resumed = testing::readCsv(out);
  EXPECT_EQ(resumed.malformed, 0);
  ASSERT_EQ(resumed.rows.size(), kResumeRuns);
  std::set<std::string> keys;
  for (const auto& row : resumed.rows) keys.insert(testing::runKey(row));
  EXPECT_EQ(keys.size(), kResumeRuns) << "a run was done twice";
  // The first five rows were kept as they were, timings included.
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(resumed.rows[i], full.rows[i]);
  }
  std::multiset<std::string> a, b;
  for (const auto& row : resumed.rows) a.insert(testing::deterministicPart(row));
  for (const auto& row : full.rows) b.insert(testing::deterministicPart(row));
  EXPECT_EQ(a, b);
  EXPECT_EQ(testing::readText(out).back(), '\n');
}

// Issue 33, 6: a second bench process on the same output is refused while the first holds it
// (both would have written every row), and a file holding a run twice is refused on resume.
TEST(BenchResume, ASecondProcessAndARepeatedRowAreRefused) {
  testing::TempDir dir;
  const std::string out = (dir / "r.csv").string();
  // flock(1) takes the lock bench takes, for as long as its command runs.
  const auto locked = testing::runCommand("flock '" + out + "' " + testing::wfsimBinary() + " " +
                                          kResumeSweep + " -o '" + out + "'");
  EXPECT_EQ(locked.exitCode, 2) << locked.out;
  EXPECT_NE(locked.out.find(out + ": is being written by another bench process"), std::string::npos)
      << locked.out;
  ASSERT_EQ(runWfsim(std::string(kResumeSweep) + " -o " + out).exitCode, 0);
  // The file: the sweep's record, the header, then a row a run; the first row written again.
  const std::string text = testing::readText(out);
  const std::size_t header = text.find('\n') + 1, first = text.find('\n', header) + 1;
  const std::size_t second = text.find('\n', first) + 1;
  testing::writeText(out, text + text.substr(first, second - first));
  const auto again = runWfsim(std::string(kResumeSweep) + " -o " + out);
  EXPECT_EQ(again.exitCode, 2) << again.out;
  EXPECT_NE(again.out.find(":" + std::to_string(kResumeRuns + 3) + ": repeats the run of line 3"),
            std::string::npos)
      << again.out;
}

// A file torn inside its header is started afresh.
TEST(BenchResume, TornHeaderStartsAfresh) {
  testing::TempDir dir;
  const std::string out = (dir / "r.csv").string();
  testing::writeText(out, "map,layout,age");
  const auto r = runWfsim("bench --maps empty-64-64 --agents 8 --seeds 1 --algos naive -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const testing::Csv csv = testing::readCsv(out);
  EXPECT_EQ(csv.header.front(), "map");
  EXPECT_EQ(csv.rows.size(), 1u);
  EXPECT_EQ(csv.malformed, 0);
}

// The runs still to do, as --list prints them, shrink as rows land; a shard resumes on its own.
TEST(BenchResume, ListShowsOnlyTheRunsStillToDo) {
  testing::TempDir dir;
  const std::string out = (dir / "r.csv").string();
  const std::string shard = std::string(kResumeSweep) + " --shard 2/4 -o " + out;
  EXPECT_EQ(countLines(runWfsim(shard + " --list").out), kResumeRuns / 4);
  ASSERT_EQ(runWfsim(shard).exitCode, 0);
  EXPECT_EQ(runWfsim(shard + " --list").out, "");
  // The file records shard 2/4: the whole sweep is not listed (nor run) against it.
  const auto whole = runWfsim(std::string(kResumeSweep) + " --list -o " + out);
  EXPECT_EQ(whole.exitCode, 2) << whole.out;
  EXPECT_NE(whole.out.find(out + ": records --shard 2/4, this run is --shard 1/1"),
            std::string::npos)
      << whole.out;
}

// A file records its sweep in its first line; a resume that would mix two sweeps in it is refused
// with the flag that differs: another shard, flags that change what a row holds (--time-limit,
// --param, --simulate), or runs that drop some of the file's rows. A sweep that grows (more
// seeds, another stall level) resumes and records itself; a file without a record (an older
// version) resumes as before and gets none.
TEST(BenchResume, ResumeKeepsOneSweepInAFile) {
  testing::TempDir dir;
  const std::string out = (dir / "r.csv").string();
  const std::string base = "bench --maps empty-64-64 --agents 8 --algos naive,c-repair";
  ASSERT_EQ(runWfsim(base + " --seeds 1-2 -o " + out).exitCode, 0);
  const std::string before = testing::readText(out);
  const auto refused = [&](const std::string& flags, const std::string& expected) {
    const auto r = runWfsim(base + " " + flags + " -o " + out);
    EXPECT_EQ(r.exitCode, 2) << flags << "\n" << r.out;
    EXPECT_EQ(countLines(r.out), 1u) << r.out;
    EXPECT_NE(r.out.find(out + ": records " + expected), std::string::npos) << flags << "\n"
                                                                            << r.out;
    EXPECT_EQ(testing::readText(out), before) << flags;
  };
  refused("--seeds 1-2 --time-limit 60",
          "--time-limit 30, this run has --time-limit 60, which gives other rows");
  refused("--seeds 1-2 --param order=random", "no --param, this run has --param order=random");
  refused("--seeds 1-2 --simulate", "no --simulate, this run has --simulate");
  refused("--seeds 1-2 --shard 1/2", "--shard 1/1, this run is --shard 1/2");
  refused("--seeds 2-3",
          "--seeds 1-2 and holds run empty-64-64,random,8,1,c-repair, which this run (--seeds 2-3) "
          "does not have");

  // More seeds: the rows are kept, the new ones appended, the record is the new sweep's.
  const auto grown = runWfsim(base + " --seeds 1,2,3 -o " + out);
  ASSERT_EQ(grown.exitCode, 0) << grown.out;
  EXPECT_NE(grown.out.find("2 runs (4 skipped)"), std::string::npos) << grown.out;
  const testing::Csv csv = testing::readCsv(out);
  EXPECT_EQ(csv.record,
            "# wfsim bench --maps empty-64-64 --layout random --agents 8 --seeds 1-3 --algos "
            "naive,c-repair --time-limit 30 --shard 1/1");
  ASSERT_EQ(csv.rows.size(), 6u);
  const std::string rows = before.substr(before.find('\n') + 1);  // the header and the rows
  const std::string now = testing::readText(out);
  EXPECT_EQ(now.substr(now.find('\n') + 1, rows.size()), rows) << "the rows were kept as written";

  // An older file: no record, resumed as before.
  const std::string old = (dir / "old.csv").string();
  testing::writeText(old, before.substr(before.find('\n') + 1));
  const auto resumed = runWfsim(base + " --seeds 1-3 --time-limit 60 -o " + old);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.out;
  const testing::Csv oldCsv = testing::readCsv(old);
  EXPECT_EQ(oldCsv.record, "");
  EXPECT_EQ(oldCsv.rows.size(), 6u);
}

}  // namespace
}  // namespace wfsim
