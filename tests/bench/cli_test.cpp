#include <gtest/gtest.h>

#include <algorithm>

#include "bench_util.hpp"

namespace wfsim {
namespace {

using testing::runWfsim;

// Each bad flag or value: exit 2 and exactly one line naming the problem.
TEST(BenchCli, BadFlagsGiveOneLineAndExitTwo) {
  testing::TempDir dir;
  const std::string out = " -o " + (dir / "r.csv").string();
  const std::string base = "bench --maps empty-64-64 --agents 10 --algos naive";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {base + " --seeds 5-1" + out, "runs backwards"},
      {base + " --seeds x" + out, "not a non-negative integer"},
      {base + " --seeds 1,,2" + out, "empty item"},
      {base + " --seeds 1,3,1-2" + out, "1 is listed twice"},
      {base + " --seeds 1-100000000" + out, "more than"},
      {base + " --seeds 1 --shard 0/2" + out, "--shard"},
      {base + " --seeds 1 --shard 3/2" + out, "--shard"},
      {base + " --seeds 1 --shard 1" + out, "--shard"},
      {base + " --seeds 1 --shard a/b" + out, "--shard"},
      {"bench --maps empty-64-64 --agents 0 --seeds 1 --algos naive" + out, "--agents"},
      {"bench --maps empty-64-64 --agents -3 --seeds 1 --algos naive" + out, "--agents"},
      {"bench --maps empty-64-64 --agents 5000 --seeds 1 --algos naive" + out, "free cells"},
      {"bench --maps empty-64-64 --agents 10 --seeds 1 --algos foo" + out, "unknown algorithm"},
      {"bench --maps empty-64-64 --agents 10 --seeds 1 --algos naive,naive" + out, "twice"},
      {"bench --maps nosuch --agents 10 --seeds 1 --algos naive" + out, "no map 'nosuch'"},
      {base + " --seeds 1 --jobs 0" + out, "--jobs"},
      {base + " --seeds 1 --time-limit -1" + out, "--time-limit"},
      {base + " --seeds 1 --time-limit 0" + out, "--time-limit"},
      {base + " --seeds 1 --layout spiral" + out, "--layout"},
      {base + " --seeds 1 --map-dir /nonexistent/maps" + out, "--map-dir"},
      {base + " --seeds 1", "-o"},
      {base + " --seeds 1 --no-such-flag" + out, "no-such-flag"},
      {base + " --seeds 1 --param delta=0.2" + out,
       "--param delta: no planner of --algos has this parameter"},
      {base + " --seeds 1 --param order=sideways" + out, "--param order: 'sideways' is not one of"},
      {base + " --seeds 1 --param order" + out, "--param: 'order' is not KEY=VALUE"},
      {base + " --seeds 1 -o " + dir.path().string(), "is a folder"},
      // The execution flags: simulate's forms and messages.
      {base + " --seeds 1 --execution ordered" + out, "--execution: executes the plans"},
      {base + " --seeds 1 --simulate --execution sideways" + out, "--execution: 'sideways'"},
      {base + " --seeds 1 --simulate --stalls 0.1:1:5" + out,
       "--stalls: '0.1:1:5' is not of the form P:DMIN:DMAX:SEED (3 fields, not 4)"},
      {base + " --seeds 1 --simulate --stalls 1.5:1:5:1" + out, "--stalls: the probability"},
      {base + " --seeds 1 --simulate --stalls 0.1:1:inf:1" + out, "--stalls: the longest"},
      {base + " --seeds 1 --simulate --stalls 0.1:1:5:1,0.10:1:5:1" + out,
       "level '0.1:1:5:1' again"},
      {base + " --seeds 1 --simulate --max-accel 1" + out, "--max-accel: limits a body's"},
  };
  for (const auto& [args, expected] : cases) {
    const auto r = runWfsim(args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos)
        << args << "\nexpected: " << expected << "\ngot: " << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "r.csv")) << "a failed start wrote output";
}

// A results file with other columns is not appended to.
TEST(BenchCli, RefusesAForeignOutputFile) {
  testing::TempDir dir;
  testing::writeText(dir / "r.csv", "a,b,c\n1,2,3\n");
  const auto r = runWfsim("bench --maps empty-64-64 --agents 10 --seeds 1 --algos naive -o " +
                          (dir / "r.csv").string());
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("header differs"), std::string::npos) << r.out;
  EXPECT_EQ(testing::readText(dir / "r.csv"), "a,b,c\n1,2,3\n");
}

// Lists and ranges of seeds expand in order; the run list is map-major, then agents, seeds and
// algorithms.
TEST(BenchCli, ListsAndRangesExpandInOrder) {
  const auto r = runWfsim(
      "bench --list --maps empty-64-64,warehouse-70x46 --agents 10,20 --seeds 1,5,9-12 "
      "--algos naive,c-repair");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::vector<std::string> lines;
  std::stringstream ss(r.out);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 2u * 2u * 6u * 2u) << r.out;
  EXPECT_EQ(lines[0], "empty-64-64,random,10,1,naive");
  EXPECT_EQ(lines[1], "empty-64-64,random,10,1,c-repair");
  EXPECT_EQ(lines[2], "empty-64-64,random,10,5,naive");
  EXPECT_EQ(lines[4], "empty-64-64,random,10,9,naive");
  EXPECT_EQ(lines[11], "empty-64-64,random,10,12,c-repair");
  EXPECT_EQ(lines[12], "empty-64-64,random,20,1,naive");
  EXPECT_EQ(lines[24], "warehouse-70x46,random,10,1,naive");
  EXPECT_EQ(lines.back(), "warehouse-70x46,random,20,12,c-repair");
}

// A map given as a path works like a name in the map folder, and --map-dir is honoured.
TEST(BenchCli, MapsByPathAndByFolder) {
  const std::string dir = testing::scenarioDir().string();
  const auto byPath = runWfsim("bench --list --maps " + dir +
                               "/empty-64-64.map --agents 10 --seeds 3 --algos naive");
  EXPECT_EQ(byPath.exitCode, 0) << byPath.out;
  EXPECT_EQ(byPath.out, "empty-64-64,random,10,3,naive\n");
  const auto byDir = runWfsim("bench --list --map-dir " + dir +
                              " --maps warehouse-70x46 --agents 10 --seeds 3 --algos naive "
                              "--layout warehouse");
  EXPECT_EQ(byDir.exitCode, 0) << byDir.out;
  EXPECT_EQ(byDir.out, "warehouse-70x46,warehouse,10,3,naive\n");
}

}  // namespace
}  // namespace wfsim
