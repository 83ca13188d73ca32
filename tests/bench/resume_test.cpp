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
  EXPECT_EQ(countLines(before), kResumeRuns + 1);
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

  // Keep the header and the first 5 rows whole, and half of the 6th, as a killed run leaves it.
  const std::string text = testing::readText(dir / "full.csv");
  std::size_t cut = 0;
  for (int i = 0; i < 6; ++i) cut = text.find('\n', cut) + 1;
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
  const std::string text = testing::readText(out);
  const std::size_t second = text.find('\n') + 1, third = text.find('\n', second) + 1;
  testing::writeText(out, text + text.substr(second, third - second));
  const auto again = runWfsim(std::string(kResumeSweep) + " -o " + out);
  EXPECT_EQ(again.exitCode, 2) << again.out;
  EXPECT_NE(again.out.find(":" + std::to_string(kResumeRuns + 2) + ": repeats the run of line 2"),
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
  EXPECT_EQ(countLines(runWfsim(std::string(kResumeSweep) + " --list -o " + out).out),
            kResumeRuns - kResumeRuns / 4);
}

}  // namespace
}  // namespace wfsim
