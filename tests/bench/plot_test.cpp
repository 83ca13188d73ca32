#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "bench_util.hpp"

namespace wfsim {
namespace {

// Runs tools/plot with Debian's Python; standard output and error together.
testing::CliResult runPlot(const std::string& args) {
  return testing::runCommand("/usr/bin/python3 '" +
                             (testing::sourceDir() / "tools" / "plot").string() + "' " + args);
}

bool havePython() {
  return std::filesystem::exists("/usr/bin/python3");
}

const char* kHeader =
    "map,layout,agents,seed,algorithm,solved,runtime,flowtime,makespan,lb_flowtime,lb_makespan,"
    "flowtime_ratio,makespan_ratio,verdict,conflicts,errors,robot_contacts,wall_contacts,"
    "sim_time,wall_time,time_limit_hit,message\n";

std::string row(int seed, bool solved, double runtime, double fr, double mr) {
  const std::string s = std::to_string(seed);
  if (!solved) {
    return "m,random,10," + s + ",c-repair,false," + std::to_string(runtime) + ",,,100,10,,,,,,,," +
           std::to_string(runtime) + ",true,\"time limit, hit\"\n";
  }
  return "m,random,10," + s + ",c-repair,true," + std::to_string(runtime) + ",1,1,100,10," +
         std::to_string(fr) + "," + std::to_string(mr) + ",valid,0,0,0,0,0.5,0.1,false,\n";
}

// The table's figures are medians over the solved runs and the share of runs solved; a run listed
// twice counts once, and a torn last line is ignored.
TEST(Plot, TableHoldsMediansAndSuccessRate) {
  if (!havePython()) GTEST_SKIP() << "no /usr/bin/python3";
  testing::TempDir dir;
  testing::writeText(dir / "r.csv", std::string(kHeader) + row(1, true, 0.001, 1.1, 2.0) +
                                        row(2, true, 0.009, 1.3, 3.0) +
                                        row(3, true, 0.002, 1.2, 2.5) + row(4, false, 30, 0, 0) +
                                        row(3, true, 0.5, 9.0, 9.0) + "m,random,10,5,c-re");
  const auto r = runPlot((dir / "r.csv").string() + " --table");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("| m | 10 | C-Repair | 4 | 75 | 2.00 | 1.200 | 2.500 | 0 | 0 |"),
            std::string::npos)
      << r.out;
}

// The figure of a real sweep's CSV is a PNG; shards are read as one.
TEST(Plot, DrawsTheFigureOfABenchCsv) {
  if (!havePython()) GTEST_SKIP() << "no /usr/bin/python3";
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3-matplotlib is not installed";
  }
  testing::TempDir dir;
  const std::string sweep =
      "bench --maps empty-64-64,warehouse-70x46 --agents 8,16 --seeds 1,2 "
      "--algos naive,c-repair";
  for (int k = 1; k <= 2; ++k) {
    const auto r = testing::runWfsim(sweep + " --shard " + std::to_string(k) + "/2 -o " +
                                     (dir / ("s" + std::to_string(k) + ".csv")).string());
    ASSERT_EQ(r.exitCode, 0) << r.out;
  }
  const std::string png = (dir / "figure.png").string();
  const auto r =
      runPlot((dir / "s1.csv").string() + " " + (dir / "s2.csv").string() + " --table -o " + png);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  // Two maps, two agent counts, two algorithms: eight table rows of two runs each.
  std::size_t rows = 0;
  for (std::size_t at = r.out.find("| 2 | 100 |"); at != std::string::npos;
       at = r.out.find("| 2 | 100 |", at + 1))
    ++rows;
  EXPECT_EQ(rows, 8u) << r.out;
  const std::string bytes = testing::readText(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  // The naive planner has a panel of its own; --no-naive leaves it out, one panel narrower.
  const std::string without = (dir / "without.png").string();
  const auto n = runPlot((dir / "s1.csv").string() + " " + (dir / "s2.csv").string() +
                         " --no-naive -o " + without);
  ASSERT_EQ(n.exitCode, 0) << n.out;
  auto pngWidth = [](const std::string& b) {
    return (static_cast<unsigned char>(b[16]) << 24) | (static_cast<unsigned char>(b[17]) << 16) |
           (static_cast<unsigned char>(b[18]) << 8) | static_cast<unsigned char>(b[19]);
  };
  const std::string narrow = testing::readText(without);
  ASSERT_GT(narrow.size(), 24u);
  EXPECT_NEAR(static_cast<double>(pngWidth(narrow)) / pngWidth(bytes), 4.0 / 5.0, 0.02);
  const auto onlyNaive = runPlot((dir / "s1.csv").string() + " " + (dir / "s2.csv").string() +
                                 " --algos naive --no-naive -o " + without);
  EXPECT_EQ(onlyNaive.exitCode, 2) << onlyNaive.out;
}

std::string withAlgorithm(std::string line, const std::string& algorithm) {
  return line.replace(line.find("c-repair"), 8, algorithm);
}

// Runtime ratios pair the runs of the same instance: seed 1 gives 4, seed 2 gives 2, seed 3 is
// unsolved by one of them and left out; the median of 4 and 2 is 3.
TEST(Plot, RatiosPairTheRunsOfEachInstance) {
  if (!havePython()) GTEST_SKIP() << "no /usr/bin/python3";
  testing::TempDir dir;
  testing::writeText(dir / "r.csv", std::string(kHeader) + row(1, true, 0.001, 1, 1) +
                                        row(2, true, 0.004, 1, 1) + row(3, true, 0.001, 1, 1) +
                                        withAlgorithm(row(1, true, 0.004, 1, 1), "aa-sipp") +
                                        withAlgorithm(row(2, true, 0.008, 1, 1), "aa-sipp") +
                                        withAlgorithm(row(3, false, 30, 0, 0), "aa-sipp"));
  const auto r = runPlot((dir / "r.csv").string() + " --ratio aa-sipp/c-repair");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("| m | 10 | 3.0x (2) |"), std::string::npos) << r.out;
  for (const std::string& bad :
       {std::string("--ratio aa-sipp"), std::string("--ratio ecbs/naive")}) {
    const auto e = runPlot((dir / "r.csv").string() + " " + bad);
    EXPECT_EQ(e.exitCode, 2) << bad << "\n" << e.out;
  }
}

// --growth fits runtime ~ N^k on the solved medians: runtimes of 1, 4 and 16 ms at N = 10, 20, 40
// give k = 2 (an unsolved run at N = 80 has no median and is left out); a second planner growing
// linearly gives k = 1.
TEST(Plot, GrowthExponentIsTheLogLogSlope) {
  if (!havePython()) GTEST_SKIP() << "no /usr/bin/python3";
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3-matplotlib is not installed";
  }
  testing::TempDir dir;
  auto at = [](std::string line, int agents) {
    return line.replace(line.find(",10,"), 4, "," + std::to_string(agents) + ",");
  };
  std::string csv = kHeader;
  const int counts[] = {10, 20, 40};
  for (int i = 0; i < 3; ++i) {
    csv += at(row(1, true, 0.001 * (1 << (2 * i)), 1, 1), counts[i]);
    csv += withAlgorithm(at(row(1, true, 0.003 * (1 << i), 1, 1), counts[i]), "ecbs");
  }
  csv += at(row(1, false, 60, 0, 0), 80);
  testing::writeText(dir / "g.csv", csv);
  const std::string png = (dir / "growth.png").string();
  const auto r = runPlot((dir / "g.csv").string() + " --growth " + png);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("| m | C-Repair | 10, 20, 40 | 2.00 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| m | ECBS | 10, 20, 40 | 1.00 |"), std::string::npos) << r.out;
  EXPECT_EQ(testing::readText(png).substr(1, 3), "PNG");
  EXPECT_EQ(runPlot((dir / "g.csv").string() + " --growth g.svg").exitCode, 2);
}

// A compressed CSV (how the repository keeps its sweep) gives the same table as the plain one;
// a corrupt one is bad input.
TEST(Plot, ReadsACompressedCsv) {
  if (!havePython()) GTEST_SKIP() << "no /usr/bin/python3";
  testing::TempDir dir;
  testing::writeText(dir / "r.csv", std::string(kHeader) + row(1, true, 0.001, 1.1, 2.0) +
                                        row(2, true, 0.003, 1.3, 3.0));
  const std::string plain = (dir / "r.csv").string();
  ASSERT_EQ(testing::runCommand("gzip -k '" + plain + "'").exitCode, 0);
  const auto a = runPlot(plain + " --table");
  const auto b = runPlot(plain + ".gz --table");
  ASSERT_EQ(a.exitCode, 0) << a.out;
  ASSERT_EQ(b.exitCode, 0) << b.out;
  EXPECT_EQ(a.out, b.out);
  testing::writeText(dir / "bad.csv.gz", "not gzip at all");
  const auto c = runPlot((dir / "bad.csv.gz").string() + " --table");
  EXPECT_EQ(c.exitCode, 2) << c.out;
  EXPECT_EQ(std::count(c.out.begin(), c.out.end(), '\n'), 1) << c.out;
}

// A bench --lifelong CSV: the table holds per map, N and rate each planner's medians over seeds
// (service time mean (p95), throughput, ms per task mean (p99)); -o draws the figure of service
// and planning time against the task rate.
TEST(Plot, LifelongTableAndFigureAgainstTheTaskRate) {
  if (!havePython()) GTEST_SKIP() << "no /usr/bin/python3";
  testing::TempDir dir;
  const std::string header =
      "map,agents,task_rate,tasks,parking,seed,algorithm,complete,delivered,throughput,"
      "service_time_mean,service_time_p95,task_makespan,plan_time_per_task_mean,"
      "plan_time_per_task_p99,plan_time_total,parking_moves,verdict,conflicts,errors,"
      "robot_contacts,wall_contacts,sim_time,wall_time,message\n";
  auto row = [](const std::string& algo, double rate, int seed, double service, double ms) {
    std::ostringstream out;
    out << "m,10," << rate << ",50,10," << seed << "," << algo << ",true,50,20," << service << ","
        << 2 * service << ",250," << ms / 1e3 << "," << 3 * ms / 1e3 << ",0.01,0,valid,0,0,,,,"
        << "0.1,\n";
    return out.str();
  };
  std::string text = header;
  for (int seed = 1; seed <= 3; ++seed) {
    for (double rate : {0.5, 2.0}) {
      text += row("c-repair", rate, seed, 10.0 * seed * rate, 0.1 * seed);
      text += row("c-sipp", rate, seed, 5.0 * seed * rate, 0.2 * seed);
    }
  }
  text += row("c-sipp", 2.0, 3, 999, 999);  // listed twice: counts once
  testing::writeText(dir / "l.csv", text);
  const auto t = runPlot((dir / "l.csv").string() + " --table");
  ASSERT_EQ(t.exitCode, 0) << t.out;
  EXPECT_NE(t.out.find("| m | 10 | 2 | 3 | 40 (80) / 20 (40) | 20.0 / 20.0 | 0.20 (0.60) / "
                       "0.40 (1.20) |"),
            std::string::npos)
      << t.out;
  EXPECT_NE(t.out.find("Columns C-Repair / C-SIPP(m)"), std::string::npos) << t.out;
  const auto ratio = runPlot((dir / "l.csv").string() + " --ratio c-repair/c-sipp");
  ASSERT_EQ(ratio.exitCode, 0) << ratio.out;
  EXPECT_NE(ratio.out.find("| m | 10 | 2 | 0.50x | 2.00x | 1.00x |"), std::string::npos)
      << ratio.out;
  const auto bad = runPlot((dir / "l.csv").string() + " --growth g.png");
  EXPECT_EQ(bad.exitCode, 2) << bad.out;
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3-matplotlib is not installed";
  }
  const auto f = runPlot((dir / "l.csv").string() + " -o " + (dir / "l.png").string());
  ASSERT_EQ(f.exitCode, 0) << f.out;
  EXPECT_GT(std::filesystem::file_size(dir / "l.png"), 10000u);
}

// A bench --simulate --execution CSV: the table holds per map, mode and stall level the timed and
// ordered runs with contacts, the ordered runs where every robot arrived and the mean overheads and
// hold time; -o draws its figure.
TEST(Plot, ExecutionTableAndFigurePerStallLevel) {
  if (!havePython()) GTEST_SKIP() << "no /usr/bin/python3";
  testing::TempDir dir;
  std::string text =
      "map,layout,agents,seed,algorithm,solved,runtime,flowtime,makespan,lb_flowtime,lb_makespan,"
      "flowtime_ratio,makespan_ratio,verdict,conflicts,errors,robot_contacts,wall_contacts,"
      "sim_time,wall_time,time_limit_hit,execution,sim_mode,max_accel,max_speed,stall_probability,"
      "stall_min,stall_max,stall_seed,executed_flowtime,executed_makespan,"
      "executed_flowtime_over_planned,executed_makespan_over_planned,held_time,dependencies,"
      "graph_build_time,all_reached,message\n";
  auto row = [](int seed, const std::string& execution, const std::string& p, int contacts,
                double overhead, double held) {
    std::ostringstream out;
    out << "m,random,10," << seed << ",c-repair,true,0.01,100,20,90,18,1.1,1.1,valid,0,0,"
        << contacts << ",0,0.5,0.01,false," << execution << ",detect,0,0," << p << ",1,5," << seed
        << "," << 100 * overhead << ",25," << overhead << ",1.25," << held << ","
        << (execution == "ordered" ? "40,0.001" : ",") << ",true,\n";
    return out.str();
  };
  for (int seed = 1; seed <= 2; ++seed) {
    text += row(seed, "timed", "0.05", seed - 1, 1.0 + 0.1 * seed, 0);
    text += row(seed, "ordered", "0.05", 0, 1.1 + 0.1 * seed, 10.0 * seed);
    text += row(seed, "timed", "0.2", 3, 1.5, 0);
    text += row(seed, "ordered", "0.2", 0, 1.7, 50);
  }
  text += row(2, "ordered", "0.2", 9, 9, 9);  // listed twice: counts once
  testing::writeText(dir / "e.csv", text);
  const auto t = runPlot((dir / "e.csv").string() + " --table");
  ASSERT_EQ(t.exitCode, 0) << t.out;
  EXPECT_NE(t.out.find("| m | detect | 0.05 | [1, 5] | 2 | 1 | 0 | 2/2 | 1.150 | 1.250 | 15.0 |"),
            std::string::npos)
      << t.out;
  EXPECT_NE(t.out.find("| m | detect | 0.2 | [1, 5] | 2 | 2 | 0 | 2/2 | 1.500 | 1.700 | 50.0 |"),
            std::string::npos)
      << t.out;
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3-matplotlib is not installed";
  }
  const auto f = runPlot((dir / "e.csv").string() + " -o " + (dir / "e.png").string());
  ASSERT_EQ(f.exitCode, 0) << f.out;
  EXPECT_GT(std::filesystem::file_size(dir / "e.png"), 10000u);
}

TEST(Plot, BadInputGivesOneLineAndExitTwo) {
  if (!havePython()) GTEST_SKIP() << "no /usr/bin/python3";
  testing::TempDir dir;
  testing::writeText(dir / "other.csv", "a,b\n1,2\n");
  for (const std::string& args :
       {(dir / "missing.csv").string() + " --table", (dir / "other.csv").string() + " --table",
        (dir / "other.csv").string(), (dir / "other.csv").string() + " -o fig.jpg",
        std::string("--no-such-flag x.csv")}) {
    const auto r = runPlot(args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
  }
}

// tools/authors-code without the authors' binary (which CI does not have): a stand-in program
// keeps the input it is given and answers with a hand-made log in the authors' format. The input
// holds the map row by row (x = column) and the agents in order; the log's sections (a wait is a
// section that stays in place, its length the duration) become the plan's waypoints, which
// wfsim validate accepts.
TEST(AuthorsCode, WritesTheirInputAndReadsTheirLog) {
  if (!havePython()) GTEST_SKIP() << "no /usr/bin/python3";
  testing::TempDir dir;
  testing::writeText(dir / "s.yaml",
                     "map:\n  dimensions: [4, 3]\n  obstacles:\n    - [1, 1]\nagents:\n"
                     "  - {name: a, start: [0, 0], goal: [3, 0]}\n"
                     "  - {name: b, start: [0, 2], goal: [3, 2]}\n");
  auto section = [](int k, int sx, int sy, int fx, int fy, const char* len) {
    return "<section number=\"" + std::to_string(k) + "\" start.x=\"" + std::to_string(sx) +
           "\" start.y=\"" + std::to_string(sy) + "\" finish.x=\"" + std::to_string(fx) +
           "\" finish.y=\"" + std::to_string(fy) + "\" length=\"" + len + "\"/>";
  };
  const std::string log =
      "<root><log><agent number=\"0\"><path pathfound=\"true\"><hplevel>" +
      section(0, 0, 0, 0, 0, "0") + section(1, 0, 0, 0, 0, "1.5") + section(2, 0, 0, 3, 0, "3") +
      "</hplevel></path></agent><agent number=\"1\"><path pathfound=\"true\"><hplevel>" +
      section(0, 0, 2, 0, 2, "0") + section(1, 0, 2, 3, 2, "3") +
      "</hplevel></path></agent></log></root>\n";
  testing::writeText(dir / "log.xml", log);
  const std::string fake = (dir / "fake").string();
  testing::writeText(fake, "#!/bin/sh\ncp \"$1\" '" + (dir / "input.xml").string() + "'\ncp '" +
                               (dir / "log.xml").string() +
                               "' \"${1%.xml}_log.xml\"\n"
                               "echo 'Task solved: 1 '; echo 'Planning Time: 0.00125 '\n"
                               "echo 'LOG SAVED'\nexit 1\n");
  ASSERT_EQ(testing::runCommand("chmod +x '" + fake + "'").exitCode, 0);
  const std::string script =
      "/usr/bin/python3 '" + (testing::sourceDir() / "tools" / "authors-code").string() + "' ";
  const std::string plan = (dir / "p.yaml").string();
  const auto r = testing::runCommand(script + "run '" + fake + "' '" + (dir / "s.yaml").string() +
                                     "' --algo aa-repair -o '" + plan + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("planning time 0.001250 s"), std::string::npos) << r.out;
  const std::string input = testing::readText(dir / "input.xml");
  EXPECT_NE(input.find("<width>4</width>"), std::string::npos) << input;
  EXPECT_NE(input.find("<height>3</height>"), std::string::npos) << input;
  EXPECT_NE(input.find("<row>0 0 0 0</row>\n      <row>0 1 0 0</row>"), std::string::npos);
  EXPECT_NE(input.find("<startx>0</startx>\n    <starty>2</starty>\n    <finishx>3</finishx>"),
            std::string::npos)
      << input;
  EXPECT_NE(input.find("<allowanyangle>true</allowanyangle>"), std::string::npos) << input;
  EXPECT_NE(input.find("<prioritization>fifo</prioritization>"), std::string::npos) << input;
  EXPECT_EQ(testing::readText(plan),
            "schedule:\n  a:\n  - {t: 0.0, x: 0.0, y: 0.0}\n  - {t: 1.5, x: 0.0, y: 0.0}\n"
            "  - {t: 4.5, x: 3.0, y: 0.0}\n  b:\n  - {t: 0.0, x: 0.0, y: 2.0}\n"
            "  - {t: 3.0, x: 3.0, y: 2.0}\n");
  const auto v = testing::runWfsim("validate '" + (dir / "s.yaml").string() + "' '" + plan + "'");
  EXPECT_EQ(v.exitCode, 0) << v.out;
  // A program that answers without a log is a failed run (1); a scenario without agents is bad
  // input (2); neither leaves a plan behind.
  testing::writeText(fake, "#!/bin/sh\nexit 1\n");
  std::filesystem::remove(plan);
  EXPECT_EQ(testing::runCommand(script + "run '" + fake + "' '" + (dir / "s.yaml").string() +
                                "' --algo c-repair -o '" + plan + "'")
                .exitCode,
            1);
  testing::writeText(dir / "empty.yaml", "map:\n  dimensions: [4, 3]\n  obstacles: []\n");
  const auto e =
      testing::runCommand(script + "run '" + fake + "' '" + (dir / "empty.yaml").string() +
                          "' --algo c-repair -o '" + plan + "'");
  EXPECT_EQ(e.exitCode, 2) << e.out;
  EXPECT_EQ(std::count(e.out.begin(), e.out.end(), '\n'), 1) << e.out;
  EXPECT_FALSE(std::filesystem::exists(plan));
}

}  // namespace
}  // namespace wfsim
