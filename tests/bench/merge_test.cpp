#include <gtest/gtest.h>

#include <algorithm>

#include "bench_util.hpp"

namespace wfsim {
namespace {

using testing::countLines;
using testing::runWfsim;

constexpr const char* kFlags =
    "--maps empty-64-64 --agents 8,12 --seeds 1-3 --algos naive,c-repair";
constexpr std::size_t kRuns = 2 * 3 * 2;
constexpr int kShards = 3;

// The sweep as kShards shard files.
class BenchMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int k = 1; k <= kShards; ++k) {
      const auto s = runWfsim(std::string("bench ") + kFlags + " --shard " + std::to_string(k) +
                              "/" + std::to_string(kShards) + " -o " + shard(k));
      ASSERT_EQ(s.exitCode, 0) << s.out;
    }
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string shard(int k) const { return path("shard-" + std::to_string(k) + ".csv"); }
  testing::CliResult merge(const std::string& files, const std::string& flags = kFlags) const {
    return runWfsim("bench merge " + flags + " " + files + " -o " + path("merged.csv"));
  }
  // Bad input: exit 2, one line that names `names`, and no output file.
  void expectRejected(const testing::CliResult& r, const std::string& names) const {
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_EQ(countLines(r.out), 1u) << r.out;
    EXPECT_NE(r.out.find(names), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(path("merged.csv")));
  }

  testing::TempDir dir_;
};

// Shards given in any order come out as the one-process sweep: the same rows in run order, every
// column but the timings equal; and the shard lines themselves are copied unchanged.
TEST_F(BenchMerge, ShardsInAnyOrderGiveTheOneProcessSweep) {
  const auto one = runWfsim(std::string("bench ") + kFlags + " -o " + path("whole.csv"));
  ASSERT_EQ(one.exitCode, 0) << one.out;
  const auto r = merge(shard(3) + " " + shard(1) + " " + shard(2));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const testing::Csv merged = testing::readCsv(path("merged.csv"));
  const testing::Csv whole = testing::readCsv(path("whole.csv"));
  EXPECT_EQ(merged.header, whole.header);
  ASSERT_EQ(merged.rows.size(), kRuns);
  ASSERT_EQ(whole.rows.size(), kRuns);
  for (std::size_t i = 0; i < kRuns; ++i) {
    EXPECT_EQ(testing::runKey(merged.rows[i]), testing::runKey(whole.rows[i]));
    EXPECT_EQ(testing::deterministicPart(merged.rows[i]),
              testing::deterministicPart(whole.rows[i]));
  }
  const std::string text = testing::readText(path("merged.csv"));
  for (int k = 1; k <= kShards; ++k) {
    const std::string part = testing::readText(shard(k));
    std::size_t begin = part.find('\n') + 1;
    while (begin < part.size()) {
      const std::size_t end = part.find('\n', begin) + 1;
      EXPECT_NE(text.find(part.substr(begin, end - begin)), std::string::npos);
      begin = end;
    }
  }
  // The merged file is a finished sweep to bench: resuming into it runs nothing.
  const auto again = runWfsim(std::string("bench ") + kFlags + " -o " + path("merged.csv"));
  EXPECT_NE(again.out.find("0 runs (" + std::to_string(kRuns) + " skipped)"), std::string::npos)
      << again.out;
}

TEST_F(BenchMerge, MissingShardIsNamed) {
  expectRejected(merge(shard(1) + " " + shard(3), "--shards 3 " + std::string(kFlags)),
                 "shard 2/3 is missing");
  // Without --shards, N is the number of files: two files of a 3-shard sweep do not fit.
  expectRejected(merge(shard(1) + " " + shard(3)), "--shards 2 right?");
}

TEST_F(BenchMerge, InterruptedShardIsNamedWithItsFirstMissingRun) {
  // Shard 2 as a killed task leaves it: its header and first row, half of the second row.
  const std::string text = testing::readText(shard(2));
  const std::string lost = testing::runKey(testing::readCsv(shard(2)).rows[1]);
  const std::size_t second = text.find('\n', text.find('\n') + 1) + 1;
  testing::writeText(shard(2), text.substr(0, second + 10));
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3)),
                 shard(2) + " (shard 2/3) lacks 3 runs, the first " + lost);
}

TEST_F(BenchMerge, DuplicatedRowIsNamed) {
  const std::string text = testing::readText(shard(1));
  const std::size_t firstRow = text.find('\n') + 1;
  testing::writeText(shard(1),
                     text + text.substr(firstRow, text.find('\n', firstRow) + 1 - firstRow));
  const std::string first = testing::runKey(testing::readCsv(shard(1)).rows[0]);
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3)),
                 shard(1) + ":6: run " + first + " is duplicated: already in " + shard(1) + ":2");
  // The same file given twice.
  testing::writeText(shard(1), text);
  expectRejected(merge(shard(1) + " " + shard(1) + " " + shard(2) + " " + shard(3),
                       "--shards 3 " + std::string(kFlags)),
                 shard(1) + ":2: run " + first + " is duplicated: already in " + shard(1) + ":2");
}

TEST_F(BenchMerge, ShardsOfAnotherSweepAreRejected) {
  // Shard 2 of a sweep with other seeds: its rows are no runs of this one.
  const std::string other = path("other.csv");
  ASSERT_EQ(runWfsim("bench --maps empty-64-64 --agents 8,12 --seeds 4-6 --algos naive,c-repair "
                     "--shard 2/3 -o " +
                     other)
                .exitCode,
            0);
  expectRejected(merge(shard(1) + " " + other + " " + shard(3)),
                 other + ":2: run empty-64-64,random,8,4,c-repair is not in this sweep");
  // The right rows, but the merge told another sweep.
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3),
                       "--maps empty-64-64 --agents 8 --seeds 1-3 --algos naive,c-repair"),
                 "is not in this sweep");
  // Other columns: not written by the same bench.
  std::string text = testing::readText(shard(2));
  text.replace(0, 3, "MAP");
  testing::writeText(shard(2), text);
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3)),
                 shard(2) + ": has other columns than " + shard(1));
}

TEST_F(BenchMerge, BadArgumentsAreRejected) {
  expectRejected(runWfsim("bench merge " + shard(1) + " " + shard(2) + " " + shard(3)), "output");
  expectRejected(merge(path("none.csv")), path("none.csv") + ": cannot read the file");
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3), "--shards 0"), "--shards");
}

// With execution cases a run's rows (one per case) stay together in its shard, and merge takes the
// sweep's execution flags; without them the rows are not of the sweep.
TEST(BenchMergeExecution, RowsOfARunShareItsShard) {
  testing::TempDir dir;
  const std::string flags =
      "--maps empty-64-64 --agents 8 --seeds 1 --algos aa-repair,c-repair --simulate "
      "--execution timed,ordered --stalls 0.2:1:5:0";
  std::string files;
  for (int k = 1; k <= 2; ++k) {
    const std::string shard = (dir / ("shard-" + std::to_string(k) + ".csv")).string();
    const auto s = runWfsim("bench " + flags + " --shard " + std::to_string(k) + "/2 -o " + shard);
    ASSERT_EQ(s.exitCode, 0) << s.out;
    EXPECT_EQ(testing::readCsv(shard).rows.size(), 2u);
    files = shard + " " + files;
  }
  const std::string merged = (dir / "merged.csv").string();
  const auto r = runWfsim("bench merge " + flags + " " + files + "-o " + merged);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("4 runs from 2 files"), std::string::npos) << r.out;
  const testing::Csv csv = testing::readCsv(merged);
  ASSERT_EQ(csv.rows.size(), 4u);
  const char* expected[][2] = {{"aa-repair", "timed"},
                               {"aa-repair", "ordered"},
                               {"c-repair", "timed"},
                               {"c-repair", "ordered"}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(csv.rows[i].at("algorithm"), expected[i][0]);
    EXPECT_EQ(csv.rows[i].at("execution"), expected[i][1]);
    EXPECT_EQ(csv.rows[i].at("stall_seed"), "1");
  }
  const auto plain = runWfsim(
      "bench merge --maps empty-64-64 --agents 8 --seeds 1 --algos "
      "aa-repair,c-repair " +
      files + "-o " + merged + ".2");
  EXPECT_EQ(plain.exitCode, 2) << plain.out;
  EXPECT_NE(plain.out.find("is not in this sweep"), std::string::npos) << plain.out;
}

}  // namespace
}  // namespace wfsim
