#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "bench_util.hpp"
#include "wfsim/planner.hpp"

namespace wfsim {
namespace {

using testing::runWfsim;

// The CI check of the issue: a small sweep (both maps, 50 agents, 2 seeds) of every registered
// planner; every row is solved and its plan valid.
TEST(BenchSweep, SmallSweepOfEveryPlannerIsSolvedAndValid) {
  testing::TempDir dir;
  const std::vector<std::string> planners = plannerNames();
  const std::string out = (dir / "ci.csv").string();
  // Without --algos: every registered planner.
  const auto r = runWfsim(
      "bench --maps empty-64-64,warehouse-70x46 --agents 50 --seeds 1-2 --jobs 2 "
      // Generous: sanitizer builds plan a hundred times slower; this checks results, not speed.
      "--time-limit 600 -o " +
      out);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const testing::Csv csv = testing::readCsv(out);
  EXPECT_EQ(csv.malformed, 0);
  ASSERT_EQ(csv.rows.size(), 2u * 2u * planners.size());
  std::set<std::string> seen;
  for (const auto& row : csv.rows) seen.insert(row.at("algorithm"));
  EXPECT_EQ(seen, std::set<std::string>(planners.begin(), planners.end()));
  for (const auto& row : csv.rows) {
    const std::string key = testing::runKey(row);
    EXPECT_EQ(row.at("solved"), "true") << key << ": " << row.at("message");
    EXPECT_EQ(row.at("verdict"), "valid") << key << ": " << row.at("message");
    EXPECT_EQ(row.at("conflicts"), "0") << key;
    EXPECT_EQ(row.at("errors"), "0") << key;
    EXPECT_EQ(row.at("time_limit_hit"), "false") << key;
    if (row.at("solved") != "true") continue;
    // Any-angle plans may beat the 4-connected bounds, so only check the ratios' arithmetic.
    const double flowtime = std::stod(row.at("flowtime"));
    const double lb = std::stod(row.at("lb_flowtime"));
    EXPECT_GT(lb, 0.0) << key;
    EXPECT_NEAR(std::stod(row.at("flowtime_ratio")), flowtime / lb, 1e-9) << key;
    EXPECT_NEAR(std::stod(row.at("makespan_ratio")),
                std::stod(row.at("makespan")) / std::stod(row.at("lb_makespan")), 1e-9)
        << key;
    EXPECT_EQ(row.at("agents"), "50");
    // Without --simulate there are no contact figures.
    EXPECT_EQ(row.at("robot_contacts"), "") << key;
  }
}

// Runs that fail (a stub planner, or here a time limit no planner can meet) are unsolved rows
// with their message, and the sweep goes on to the other runs.
TEST(BenchSweep, UnsolvedRunsAreRowsWithTheirMessage) {
  testing::TempDir dir;
  const std::string out = (dir / "all.csv").string();
  const auto r = runWfsim(
      "bench --maps warehouse-70x46 --agents 20 --seeds 1,2 --algos c-repair,naive "
      "--time-limit 0.000000001 -o " +
      out);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("4 runs (0 skipped), 0 solved"), std::string::npos) << r.out;
  const testing::Csv csv = testing::readCsv(out);
  ASSERT_EQ(csv.rows.size(), 4u);
  for (const auto& row : csv.rows) {
    const std::string key = testing::runKey(row);
    EXPECT_EQ(row.at("solved"), "false") << key;
    EXPECT_EQ(row.at("time_limit_hit"), "true") << key;
    EXPECT_FALSE(row.at("message").empty()) << key;
    EXPECT_EQ(row.at("verdict"), "") << key;
    EXPECT_EQ(row.at("flowtime"), "") << key;
    EXPECT_EQ(row.at("flowtime_ratio"), "") << key;
    // The lower bounds belong to the instance, not to the planner.
    EXPECT_GT(std::stod(row.at("lb_flowtime")), 0.0) << key;
  }
  EXPECT_EQ(csv.rows[0].at("lb_flowtime"), csv.rows[1].at("lb_flowtime"));
  EXPECT_NE(csv.rows[0].at("lb_flowtime"), csv.rows[2].at("lb_flowtime"));
}

// A row is reproducible alone: `wfsim generate` with the row's seed and `wfsim plan` give the
// same flowtime as the sweep.
TEST(BenchSweep, RowIsReproducibleWithGenerateAndPlan) {
  testing::TempDir dir;
  const std::string algo = "aa-repair";
  const std::string out = (dir / "one.csv").string();
  ASSERT_EQ(
      runWfsim("bench --maps warehouse-70x46 --agents 15 --seeds 7 --algos " + algo + " -o " + out)
          .exitCode,
      0);
  const testing::Csv csv = testing::readCsv(out);
  ASSERT_EQ(csv.rows.size(), 1u);
  const std::string scenario = (dir / "s.yaml").string();
  ASSERT_EQ(runWfsim("generate --map " + (testing::scenarioDir() / "warehouse-70x46.map").string() +
                     " --agents 15 --seed 7 -o " + scenario)
                .exitCode,
            0);
  const std::string plan = (dir / "p.yaml").string();
  ASSERT_EQ(runWfsim("plan " + scenario + " --algo " + algo + " -o " + plan).exitCode, 0);
  const auto v = runWfsim("validate -q " + scenario + " " + plan);
  EXPECT_EQ(v.exitCode, 0) << v.out;
  // validate prints the flowtime with the stream's default 6 significant digits.
  std::ostringstream expected;
  expected << "flowtime " << std::stod(csv.rows[0].at("flowtime")) << ",";
  EXPECT_NE(v.out.find(expected.str()), std::string::npos)
      << algo << ": bench " << csv.rows[0].at("flowtime") << " vs " << v.out;
}

// With --simulate every solved row carries Box2D contact counts, and a valid plan has none.
TEST(BenchSweep, SimulateFillsTheContactColumns) {
  testing::TempDir dir;
  std::vector<std::string> planners = plannerNames();
  // The naive plan is long to execute; the others suffice here.
  std::erase(planners, "naive");
  const std::string out = (dir / "sim.csv").string();
  const auto r = runWfsim("bench --simulate --maps empty-64-64 --agents 10 --seeds 1 --algos " +
                          testing::joined(planners) + " -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const testing::Csv csv = testing::readCsv(out);
  ASSERT_EQ(csv.rows.size(), planners.size());
  for (const auto& row : csv.rows) {
    const std::string key = testing::runKey(row);
    ASSERT_EQ(row.at("solved"), "true") << key;
    EXPECT_EQ(row.at("robot_contacts"), "0") << key << ": " << row.at("message");
    EXPECT_EQ(row.at("wall_contacts"), "0") << key << ": " << row.at("message");
  }
  EXPECT_NE(r.out.find("0 with contacts"), std::string::npos) << r.out;
}

// bench --simulate --execution timed,ordered --stalls: a row per plan and case. Undisturbed, both
// executions are the plan; under stalls that make this instance's timed run collide, ordered
// execution holds instead (no contact, every robot arrives, later than planned). A row is
// reproducible with simulate and the stall seed SEED + instance seed; a new level resumes.
TEST(BenchSweep, ExecutionColumnsCompareTimedAndOrderedUnderStalls) {
  testing::TempDir dir;
  const std::string out = (dir / "exec.csv").string();
  const std::string sweep =
      "bench --maps empty-64-64 --agents 12 --seeds 3 --algos c-repair --simulate "
      "--execution timed,ordered -o " +
      out + " --stalls 0:2:6:0,0.3:2:6:0";
  const auto r = runWfsim(sweep);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("(timed 1 of 2 executions, ordered 0 of 2)"), std::string::npos) << r.out;
  const testing::Csv csv = testing::readCsv(out);
  EXPECT_EQ(csv.malformed, 0);
  ASSERT_EQ(csv.rows.size(), 4u);
  EXPECT_EQ(csv.header.back(), "message");
  const char* executions[] = {"timed", "ordered", "timed", "ordered"};
  for (std::size_t i = 0; i < 4; ++i) {
    const testing::CsvRow& row = csv.rows[i];
    const std::string what = row.at("execution") + " P " + row.at("stall_probability");
    ASSERT_EQ(row.at("solved"), "true") << what;
    EXPECT_EQ(row.at("execution"), executions[i]);
    EXPECT_EQ(row.at("sim_mode"), "detect");
    EXPECT_EQ(row.at("max_accel"), "0");
    EXPECT_EQ(row.at("stall_probability"), i < 2 ? "0" : "0.3");
    EXPECT_EQ(row.at("stall_min"), "2");
    EXPECT_EQ(row.at("stall_max"), "6");
    EXPECT_EQ(row.at("stall_seed"), "3") << "SEED 0 + instance seed 3";
    EXPECT_EQ(row.at("all_reached"), "true") << what;
    EXPECT_EQ(row.at("wall_contacts"), "0") << what;
    const double planned = std::stod(row.at("flowtime"));
    const double executed = std::stod(row.at("executed_flowtime"));
    EXPECT_NEAR(std::stod(row.at("executed_flowtime_over_planned")), executed / planned, 1e-9);
    EXPECT_NEAR(std::stod(row.at("executed_makespan_over_planned")),
                std::stod(row.at("executed_makespan")) / std::stod(row.at("makespan")), 1e-9);
    const bool ordered = row.at("execution") == "ordered";
    EXPECT_EQ(row.at("dependencies").empty(), !ordered) << what;
    EXPECT_EQ(row.at("graph_build_time").empty(), !ordered) << what;
    if (ordered) {
      EXPECT_GT(std::stoll(row.at("dependencies")), 0) << what;
      EXPECT_GT(std::stod(row.at("graph_build_time")), 0.0) << what;
      EXPECT_EQ(row.at("robot_contacts"), "0") << what;
    }
    if (i < 2) {
      EXPECT_NEAR(executed, planned, 1e-6) << what;
      EXPECT_EQ(row.at("robot_contacts"), "0") << what;
      EXPECT_EQ(std::stod(row.at("held_time")), 0.0) << what;
    } else {
      EXPECT_GT(executed, planned + 1.0) << what;
      EXPECT_EQ(std::stod(row.at("held_time")) > 0.0, ordered) << what;
    }
  }
  EXPECT_GT(std::stoll(csv.rows[2].at("robot_contacts")), 0) << "the stalled timed run collides";

  // The ordered stalled row again, by hand.
  const std::string scenario = (dir / "s.yaml").string(), plan = (dir / "p.yaml").string(),
                    result = (dir / "r.yaml").string();
  ASSERT_EQ(runWfsim("generate --map " + (testing::scenarioDir() / "empty-64-64.map").string() +
                     " --agents 12 --seed 3 -o " + scenario)
                .exitCode,
            0);
  ASSERT_EQ(runWfsim("plan " + scenario + " --algo c-repair -o " + plan).exitCode, 0);
  const auto sim = runWfsim("simulate " + scenario + " " + plan +
                            " --execution ordered --stalls 0.3:2:6:3 -o " + result);
  ASSERT_EQ(sim.exitCode, 0) << sim.out;
  const std::string yaml = testing::readText(result);
  const std::size_t at = yaml.find("\nexecuted_flowtime: ");
  ASSERT_NE(at, std::string::npos) << yaml.substr(0, 400);
  EXPECT_NEAR(std::stod(yaml.substr(at + 20)), std::stod(csv.rows[3].at("executed_flowtime")),
              1e-9);

  // Another level: only its rows are executed and appended.
  const auto more = runWfsim(sweep + ",0.1:2:6:0");
  ASSERT_EQ(more.exitCode, 0) << more.out;
  EXPECT_NE(more.out.find("2 runs (4 skipped)"), std::string::npos) << more.out;
  const testing::Csv after = testing::readCsv(out);
  ASSERT_EQ(after.rows.size(), 6u);
  EXPECT_EQ(after.rows[4].at("stall_probability"), "0.1");
  EXPECT_EQ(after.rows[5].at("execution"), "ordered");
}

// bench --lifelong: planners x robots x task rates x seeds, every task delivered and every plan
// valid; a row is the `wfsim lifelong` run of the scenario `generate --tasks` draws; a finished
// sweep is skipped when run again.
TEST(BenchSweep, LifelongSweepDeliversEveryTaskValidatesAndResumes) {
  testing::TempDir dir;
  const std::string out = (dir / "lifelong.csv").string();
  const std::string sweep =
      "bench --lifelong --maps ma-warehouse-35x21 --agents 3,6 --task-rates 0.5,4 --tasks 12 "
      "--seeds 1,2 -o " +
      out;
  const auto r = runWfsim(sweep);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const testing::Csv csv = testing::readCsv(out);
  EXPECT_EQ(csv.malformed, 0);
  ASSERT_EQ(csv.rows.size(), 2u * 2u * 2u * 4u);
  std::set<std::string> planners;
  for (const auto& row : csv.rows) {
    const std::string key = row.at("agents") + "," + row.at("task_rate") + "," + row.at("seed") +
                            "," + row.at("algorithm");
    planners.insert(row.at("algorithm"));
    EXPECT_EQ(row.at("complete"), "true") << key << ": " << row.at("message");
    EXPECT_EQ(row.at("delivered"), "12") << key;
    EXPECT_EQ(row.at("verdict"), "valid") << key << ": " << row.at("message");
    EXPECT_EQ(row.at("conflicts"), "0") << key;
    EXPECT_GT(std::stod(row.at("throughput")), 0.0) << key;
    EXPECT_LE(std::stod(row.at("service_time_mean")), std::stod(row.at("service_time_p95")) + 1e-9)
        << key;
    EXPECT_LE(std::stod(row.at("plan_time_per_task_mean")),
              std::stod(row.at("plan_time_total")) + 1e-12)
        << key;
  }
  EXPECT_EQ(planners, (std::set<std::string>{"c-repair", "aa-repair", "c-sipp", "aa-sipp"}));
  EXPECT_NE(r.out.find("32 delivered every task, 0 invalid"), std::string::npos) << r.out;
  const auto again = runWfsim(sweep);
  ASSERT_EQ(again.exitCode, 0) << again.out;
  EXPECT_NE(again.out.find("0 runs (32 skipped)"), std::string::npos) << again.out;
  EXPECT_EQ(testing::readCsv(out).rows.size(), 32u);

  // The row of 6 robots, rate 4, seed 2, aa-sipp against generate and lifelong.
  const testing::CsvRow* row = nullptr;
  for (const auto& x : csv.rows) {
    if (x.at("agents") == "6" && x.at("task_rate") == "4" && x.at("seed") == "2" &&
        x.at("algorithm") == "aa-sipp")
      row = &x;
  }
  ASSERT_NE(row, nullptr);
  const std::string scenario = (dir / "s.yaml").string();
  ASSERT_EQ(
      runWfsim("generate --map " + (testing::scenarioDir() / "ma-warehouse-35x21.map").string() +
               " --agents 6 --tasks 12 --task-rate 4 --seed 2 -o " + scenario)
          .exitCode,
      0);
  const auto l = runWfsim("lifelong " + scenario + " --planner aa-sipp");
  ASSERT_EQ(l.exitCode, 0) << l.out;
  std::ostringstream expected;
  expected << "service time mean " << std::stod(row->at("service_time_mean")) << " p95 "
           << std::stod(row->at("service_time_p95")) << ", makespan "
           << std::stod(row->at("task_makespan"));
  EXPECT_NE(l.out.find(expected.str()), std::string::npos) << expected.str() << " vs " << l.out;
  // Bad flags: one line, exit 2.
  for (const char* flags : {"--task-rates 0,1", "--task-rates 1,1", "--algos ecbs", "--shard 1/2",
                            "--jobs 2", "--maps empty-64-64"}) {
    const auto bad = runWfsim(std::string("bench --lifelong --agents 2 --tasks 3 ") + flags +
                              " -o " + (dir / "bad.csv").string());
    EXPECT_EQ(bad.exitCode, 2) << flags << ": " << bad.out;
    EXPECT_EQ(std::count(bad.out.begin(), bad.out.end(), '\n'), 1) << flags << ": " << bad.out;
  }
}

}  // namespace
}  // namespace wfsim
