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
  // The merged file records the whole sweep, as the one-process run does.
  EXPECT_EQ(merged.record, whole.record);
  EXPECT_NE(whole.record.find("--shard 1/1"), std::string::npos) << whole.record;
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
  // N is the files' own: two files of a 3-shard sweep are two of three shards.
  expectRejected(merge(shard(1) + " " + shard(3), ""), "shard 2/3 is missing");
  expectRejected(merge(shard(1) + " " + shard(3), "--shards 2"),
                 "--shards: 2, but " + shard(1) + " records --shard 1/3");
}

// The files alone are enough: each records its sweep (the flags bench was given that decide its
// runs and rows) and its K/N. A sweep with flags other than the defaults merges without them
// (issue 32: merge failed unless every sweep flag was given again).
TEST_F(BenchMerge, ShardsNeedOnlyThemselves) {
  const std::string flags =
      "--maps warehouse-70x46 --agents 6 --seeds 2,4 --algos c-sipp,naive "
      "--layout warehouse --time-limit 20 --param order=longest-first";
  std::string files;
  for (int k = 1; k <= 3; ++k) {
    const std::string file = path("other-" + std::to_string(k) + ".csv");
    ASSERT_EQ(
        runWfsim("bench " + flags + " --shard " + std::to_string(k) + "/3 -o " + file).exitCode, 0);
    files += " " + file;
  }
  const auto r = runWfsim("bench merge" + files + " -o " + path("merged.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("4 runs from 3 files (3 shards)"), std::string::npos) << r.out;
  const testing::Csv merged = testing::readCsv(path("merged.csv"));
  EXPECT_EQ(merged.record,
            "# wfsim bench --maps warehouse-70x46 --layout warehouse --agents 6 --seeds 2,4 "
            "--algos c-sipp,naive --time-limit 20 --param order=longest-first --shard 1/1");
  ASSERT_EQ(merged.rows.size(), 4u);
  EXPECT_EQ(testing::runKey(merged.rows[3]), "warehouse-70x46,warehouse,6,4,naive");
  // A flag given to merge must agree with the records.
  std::filesystem::remove(path("merged.csv"));
  expectRejected(runWfsim("bench merge --seeds 2-4" + files + " -o " + path("merged.csv")),
                 path("other-1.csv") + ": records --seeds 2,4, but merge was given --seeds 2-4");
}

// Shards that disagree are named with the flag, or the shard, they disagree on.
TEST_F(BenchMerge, DisagreeingShardsNameTheCause) {
  const std::string slow = path("slow.csv");
  ASSERT_EQ(
      runWfsim("bench " + std::string(kFlags) + " --time-limit 60 --shard 2/3 -o " + slow).exitCode,
      0);
  expectRejected(merge(shard(1) + " " + slow + " " + shard(3), ""),
                 slow + ": records --time-limit 60, " + shard(1) +
                     " --time-limit 30: not shards of one sweep");
  const std::string four = path("four.csv");
  ASSERT_EQ(runWfsim("bench " + std::string(kFlags) + " --shard 2/4 -o " + four).exitCode, 0);
  expectRejected(merge(shard(1) + " " + four + " " + shard(3), ""),
                 four + ": is shard 2/4, " + shard(1) + " shard 1/3: not shards of one sweep");
  std::filesystem::copy_file(shard(2), path("again.csv"));
  expectRejected(merge(shard(1) + " " + shard(2) + " " + path("again.csv") + " " + shard(3), ""),
                 path("again.csv") + ": is shard 2/3, as " + shard(2) + " is");
}

TEST_F(BenchMerge, InterruptedShardIsNamedWithItsFirstMissingRun) {
  // Shard 2 as a killed task leaves it: its record, header and first row, half of the second row.
  const std::string text = testing::readText(shard(2));
  const std::string lost = testing::runKey(testing::readCsv(shard(2)).rows[1]);
  const std::size_t second = text.find('\n', text.find('\n', text.find('\n') + 1) + 1) + 1;
  testing::writeText(shard(2), text.substr(0, second + 10));
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3)),
                 shard(2) + " (shard 2/3) lacks 3 runs, the first " + lost);
}

TEST_F(BenchMerge, DuplicatedRowIsNamed) {
  const std::string text = testing::readText(shard(1));
  const std::size_t firstRow = text.find('\n', text.find('\n') + 1) + 1;
  testing::writeText(shard(1),
                     text + text.substr(firstRow, text.find('\n', firstRow) + 1 - firstRow));
  const std::string first = testing::runKey(testing::readCsv(shard(1)).rows[0]);
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3)),
                 shard(1) + ":7: run " + first + " is duplicated: already in " + shard(1) + ":3");
  // The same file given twice: its record names one shard twice.
  testing::writeText(shard(1), text);
  expectRejected(merge(shard(1) + " " + shard(1) + " " + shard(2) + " " + shard(3),
                       "--shards 3 " + std::string(kFlags)),
                 shard(1) + ": is shard 1/3, as " + shard(1) + " is");
}

TEST_F(BenchMerge, ShardsOfAnotherSweepAreRejected) {
  // Shard 2 of a sweep with other seeds: its record names another sweep.
  const std::string other = path("other.csv");
  ASSERT_EQ(runWfsim("bench --maps empty-64-64 --agents 8,12 --seeds 4-6 --algos naive,c-repair "
                     "--shard 2/3 -o " +
                     other)
                .exitCode,
            0);
  expectRejected(
      merge(shard(1) + " " + other + " " + shard(3)),
      other + ": records --seeds 4-6, " + shard(1) + " --seeds 1-3: not shards of one sweep");
  // The right files, but the merge told another sweep.
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3),
                       "--maps empty-64-64 --agents 8 --seeds 1-3 --algos naive,c-repair"),
                 shard(1) + ": records --agents 8,12, but merge was given --agents 8");
  // A row that its own record does not have (the file was edited).
  const std::string text = testing::readText(shard(2));
  const std::string edited = path("edited.csv");
  std::string rows = testing::readText(other);
  testing::writeText(edited, text + rows.substr(rows.find('\n', rows.find('\n') + 1) + 1));
  expectRejected(merge(shard(1) + " " + edited + " " + shard(3)),
                 edited +
                     ":7: run empty-64-64,random,8,4,c-repair is not in the sweep the "
                     "records name");
  // Other columns: not written by the same bench.
  std::string changed = text;
  changed.replace(text.find('\n') + 1, 3, "MAP");
  testing::writeText(shard(2), changed);
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3)),
                 shard(2) + ": has other columns than " + shard(1));
}

// Shards of an older version, without records, merge as before: with the sweep's flags.
TEST_F(BenchMerge, ShardsWithoutRecordsNeedTheSweepFlags) {
  for (int k = 1; k <= kShards; ++k) {
    const std::string text = testing::readText(shard(k));
    testing::writeText(shard(k), text.substr(text.find('\n') + 1));
  }
  const std::string files = shard(3) + " " + shard(1) + " " + shard(2);
  const auto r = merge(files);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const testing::Csv merged = testing::readCsv(path("merged.csv"));
  EXPECT_EQ(merged.record, "") << "nothing recorded what the shards do not record";
  EXPECT_EQ(merged.rows.size(), kRuns);
  std::filesystem::remove(path("merged.csv"));
  expectRejected(merge(files, "--maps empty-64-64 --agents 8 --seeds 1-3 --algos naive,c-repair"),
                 "is not in this sweep (give merge the sweep's");
  expectRejected(merge(shard(1) + " " + shard(3)), "--shards 2 right?");
}

TEST_F(BenchMerge, BadArgumentsAreRejected) {
  expectRejected(runWfsim("bench merge " + shard(1) + " " + shard(2) + " " + shard(3)), "output");
  expectRejected(merge(path("none.csv")), path("none.csv") + ": cannot read the file");
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3), "--shards 0"), "--shards");
  // A record that is not one bench writes.
  const std::string text = testing::readText(shard(1));
  testing::writeText(shard(1), "# wfsim bench --bogus 1\n" + text.substr(text.find('\n') + 1));
  expectRejected(merge(shard(1) + " " + shard(2) + " " + shard(3)),
                 shard(1) + ":1: the sweep record's --bogus: is not a sweep flag");
  testing::writeText(shard(1), "# wfsim bench --time-limit soon" + text.substr(text.find('\n')));
  expectRejected(
      merge(shard(1) + " " + shard(2) + " " + shard(3)),
      shard(1) + ":1: the sweep record's --time-limit: the value 'soon' is not a number");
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
  // The records name the execution flags too: the files alone merge to the same.
  const auto alone = runWfsim("bench merge " + files + "-o " + merged + ".2");
  ASSERT_EQ(alone.exitCode, 0) << alone.out;
  EXPECT_EQ(testing::readText(merged + ".2"), testing::readText(merged));
  // Without records, the execution flags must be given.
  for (const char* name : {"shard-1.csv", "shard-2.csv"}) {
    const std::string text = testing::readText(dir / name);
    testing::writeText(dir / name, text.substr(text.find('\n') + 1));
  }
  const auto plain = runWfsim(
      "bench merge --maps empty-64-64 --agents 8 --seeds 1 --algos "
      "aa-repair,c-repair " +
      files + "-o " + merged + ".3");
  EXPECT_EQ(plain.exitCode, 2) << plain.out;
  EXPECT_NE(plain.out.find("is not in this sweep"), std::string::npos) << plain.out;
}

}  // namespace
}  // namespace wfsim
