#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "bench_util.hpp"

namespace wfsim {
namespace {

using testing::runWfsim;

constexpr const char* kShardSweep =
    "bench --maps empty-64-64,warehouse-70x46 --agents 8,16 --seeds 1-3 --algos naive,c-repair";
constexpr std::size_t kShardRuns = 2 * 2 * 3 * 2;

std::multiset<std::string> deterministicRows(const testing::Csv& csv) {
  std::multiset<std::string> rows;
  for (const auto& r : csv.rows) rows.insert(testing::deterministicPart(r));
  return rows;
}

// The shards of a sweep, concatenated, give exactly the rows of the whole sweep: the same runs,
// each once, with the same deterministic figures.
TEST(BenchShard, ShardsTogetherGiveTheWholeSweep) {
  testing::TempDir dir;
  const auto whole =
      runWfsim(std::string(kShardSweep) + " --jobs 2 -o " + (dir / "whole.csv").string());
  ASSERT_EQ(whole.exitCode, 0) << whole.out;
  const testing::Csv all = testing::readCsv(dir / "whole.csv");
  ASSERT_EQ(all.rows.size(), kShardRuns);
  EXPECT_EQ(all.malformed, 0);

  constexpr int kShards = 3;
  std::ofstream joined(dir / "joined.csv");
  std::set<std::string> keysSeen;
  std::size_t shardRows = 0;
  for (int k = 1; k <= kShards; ++k) {
    const auto part = dir / ("part" + std::to_string(k) + ".csv");
    const auto r = runWfsim(std::string(kShardSweep) + " --shard " + std::to_string(k) + "/" +
                            std::to_string(kShards) + " -o " + part.string());
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const testing::Csv csv = testing::readCsv(part);
    EXPECT_EQ(csv.header, all.header);
    // The shard records its sweep and its K/N in its first line.
    EXPECT_EQ(csv.record,
              "# wfsim bench --maps empty-64-64,warehouse-70x46 --layout random "
              "--agents 8,16 --seeds 1-3 --algos naive,c-repair --time-limit 30 "
              "--shard " +
                  std::to_string(k) + "/3");
    // Round robin: shard k of 3 holds every third run from the k-th.
    EXPECT_EQ(csv.rows.size(), kShardRuns / kShards);
    for (const auto& row : csv.rows) {
      EXPECT_TRUE(keysSeen.insert(testing::runKey(row)).second)
          << testing::runKey(row) << " is in two shards";
    }
    shardRows += csv.rows.size();
    // Concatenate as a user would: the record and header once, then every shard's rows.
    const std::string text = testing::readText(part);
    joined << (k == 1 ? text : text.substr(text.find('\n', text.find('\n') + 1) + 1));
  }
  joined.close();
  EXPECT_EQ(shardRows, kShardRuns);
  const testing::Csv together = testing::readCsv(dir / "joined.csv");
  EXPECT_EQ(together.malformed, 0);
  EXPECT_EQ(deterministicRows(together), deterministicRows(all));
}

// --jobs changes nothing but the timings, and the rows come in the run list's order.
TEST(BenchShard, ParallelRunsWriteTheSameRowsInOrder) {
  testing::TempDir dir;
  const auto one =
      runWfsim(std::string(kShardSweep) + " --jobs 1 -o " + (dir / "one.csv").string());
  const auto two =
      runWfsim(std::string(kShardSweep) + " --jobs 2 -o " + (dir / "two.csv").string());
  ASSERT_EQ(one.exitCode, 0) << one.out;
  ASSERT_EQ(two.exitCode, 0) << two.out;
  const testing::Csv a = testing::readCsv(dir / "one.csv");
  const testing::Csv b = testing::readCsv(dir / "two.csv");
  ASSERT_EQ(a.rows.size(), kShardRuns);
  ASSERT_EQ(b.rows.size(), kShardRuns);
  const auto list = runWfsim(std::string(kShardSweep) + " --list");
  std::stringstream expected(list.out);
  for (std::size_t i = 0; i < kShardRuns; ++i) {
    std::string key;
    std::getline(expected, key);
    EXPECT_EQ(testing::runKey(a.rows[i]), key);
    EXPECT_EQ(testing::deterministicPart(a.rows[i]), testing::deterministicPart(b.rows[i]));
  }
}

}  // namespace
}  // namespace wfsim
