// bench --scen: a sweep of MovingAI scenario files, the first N rows of each, every planner, in
// the usual CSV (a scen column beside the map), resumable, sharded and merged as any sweep.

#include <gtest/gtest.h>

#include <set>

#include "bench_util.hpp"

namespace wfsim {
namespace {

using testing::runWfsim;

constexpr int kFiles = 3;

class BenchScen : public ::testing::Test {
 protected:
  // kFiles .scen files written by generate, as a MovingAI set is laid out: one folder of them,
  // named MAP-random-K.scen, their map elsewhere.
  void SetUp() override {
    std::filesystem::create_directories(dir_ / "scens");
    const std::string map = (testing::scenarioDir() / "warehouse-70x46.map").string();
    for (int k = 1; k <= kFiles; ++k) {
      const auto g = runWfsim("generate --map " + map + " --agents 12 --seed " + std::to_string(k) +
                              " -o " + scen(k));
      ASSERT_EQ(g.exitCode, 0) << g.out;
    }
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string scen(int k) const {
    return path("scens/warehouse-70x46-random-" + std::to_string(k) + ".scen");
  }
  std::string pattern() const { return "'" + path("scens") + "/*.scen'"; }

  testing::TempDir dir_;
};

TEST_F(BenchScen, EveryPlannerOnTheFirstRowsOfEachFile) {
  const auto r = runWfsim("bench --scen " + pattern() + " --agents 4,8 -o " + path("r.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const testing::Csv csv = testing::readCsv(path("r.csv"));
  EXPECT_EQ(csv.malformed, 0);
  ASSERT_GE(csv.header.size(), 2u);
  EXPECT_EQ(csv.header[1], "scen");
  // The record names the files the pattern matched, in their order.
  EXPECT_EQ(csv.record.rfind("# wfsim bench --scen " + scen(1) + "," + scen(2) + "," + scen(3) +
                                 " --agents 4,8 --algos ",
                             0),
            0u)
      << csv.record;
  std::set<std::string> algorithms, files;
  for (const testing::CsvRow& row : csv.rows) {
    EXPECT_EQ(row.at("map"), "warehouse-70x46");
    EXPECT_EQ(row.at("layout"), "scen");
    // The seed column holds the number the file's name ends in.
    EXPECT_EQ("warehouse-70x46-random-" + row.at("seed") + ".scen", row.at("scen"));
    EXPECT_EQ(row.at("solved"), "true") << row.at("algorithm") << ": " << row.at("message");
    EXPECT_EQ(row.at("verdict"), "valid") << row.at("algorithm");
    algorithms.insert(row.at("algorithm"));
    files.insert(row.at("scen"));
  }
  EXPECT_EQ(files.size(), static_cast<std::size_t>(kFiles));
  EXPECT_GE(algorithms.size(), 7u);  // every planner, the default of --algos
  EXPECT_EQ(csv.rows.size(), kFiles * 2 * algorithms.size());

  // A row is the plan of the file's first N rows.
  const auto plan =
      runWfsim("plan " + scen(2) + " --agents 8 --algo c-repair -o " + path("plan.yaml"));
  ASSERT_EQ(plan.exitCode, 0) << plan.out;
  const std::string planText = testing::readText(path("plan.yaml"));
  bool found = false;
  for (const testing::CsvRow& row : csv.rows) {
    if (row.at("scen") != "warehouse-70x46-random-2.scen" || row.at("agents") != "8" ||
        row.at("algorithm") != "c-repair")
      continue;
    found = true;
    EXPECT_NE(planText.find("\n  flowtime: " + row.at("flowtime") + "\n"), std::string::npos)
        << row.at("flowtime");
  }
  EXPECT_TRUE(found);

  // Run again: every row is there already.
  const auto again = runWfsim("bench --scen " + pattern() + " --agents 4,8 -o " + path("r.csv"));
  ASSERT_EQ(again.exitCode, 0) << again.out;
  EXPECT_NE(again.out.find(std::to_string(csv.rows.size()) + " of " +
                           std::to_string(csv.rows.size()) + " runs already in"),
            std::string::npos)
      << again.out;
}

TEST_F(BenchScen, ShardsMergeIntoTheOneProcessSweepAndAFileAddedResumes) {
  const std::string flags = " --agents 4,8 --algos c-repair,lacam,ecbs";
  auto r = runWfsim("bench --scen " + pattern() + flags + " -o " + path("whole.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  for (int k = 1; k <= 2; ++k) {
    r = runWfsim("bench --scen " + pattern() + flags + " --shard " + std::to_string(k) + "/2 -o " +
                 path("shard-" + std::to_string(k) + ".csv"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
  }
  // The shards name their files; merge needs nothing else (not even the files).
  std::filesystem::rename(dir_ / "scens", dir_ / "moved");
  r = runWfsim("bench merge " + path("shard-2.csv") + " " + path("shard-1.csv") + " -o " +
               path("merged.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const testing::Csv merged = testing::readCsv(path("merged.csv"));
  const testing::Csv whole = testing::readCsv(path("whole.csv"));
  EXPECT_EQ(merged.record, whole.record);
  EXPECT_EQ(merged.header, whole.header);
  ASSERT_EQ(merged.rows.size(), whole.rows.size());
  ASSERT_EQ(whole.rows.size(), 3u * 2 * 3);
  for (std::size_t i = 0; i < whole.rows.size(); ++i) {
    EXPECT_EQ(testing::deterministicPart(merged.rows[i]),
              testing::deterministicPart(whole.rows[i]));
  }
  // A fourth file in the folder: the sweep grows, only its runs are done.
  std::filesystem::rename(dir_ / "moved", dir_ / "scens");
  const std::string map = (testing::scenarioDir() / "warehouse-70x46.map").string();
  r = runWfsim("generate --map " + map + " --agents 12 --seed 4 -o " + scen(4));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  r = runWfsim("bench --scen " + pattern() + flags + " -o " + path("whole.csv"));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("bench: 6 runs (18 skipped)"), std::string::npos) << r.out;
  EXPECT_EQ(testing::readCsv(path("whole.csv")).rows.size(), 4u * 2 * 3);
}

// Each is one line, exit 2, before any run, and no results file.
TEST_F(BenchScen, BadSetsAreRefusedUpFront) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--scen " + pattern() + " --agents 13", "asked for 13 agents, the file holds 12"},
      {"--scen '" + path("none") + "/*.scen' --agents 4", "matches no file"},
      {"--scen " + pattern() + " --maps warehouse-70x46 --agents 4", "--maps: does nothing with"},
      {"--scen " + pattern() + " --seeds 1-3 --agents 4", "--seeds: does nothing with --scen"},
      {"--scen " + pattern() + " --agents 4 --map-dir " + path("scens"),
       "warehouse-70x46.map: cannot open the map file (the map column of"},
      {"--scen " + scen(1) + "," + scen(1) + " --agents 4", "'" + scen(1) + "' is listed twice"},
  };
  for (const auto& [flags, expected] : cases) {
    const auto r = runWfsim("bench " + flags + " -o " + path("r.csv"));
    EXPECT_EQ(r.exitCode, 2) << flags << "\n" << r.out;
    EXPECT_EQ(testing::countLines(r.out), 1u) << flags << "\n" << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << flags << "\n" << r.out;
    EXPECT_FALSE(std::filesystem::exists(path("r.csv"))) << flags;
  }
}

}  // namespace
}  // namespace wfsim
