#include <gtest/gtest.h>

#include <optional>
#include <sstream>

#include "../../planner/src/repair/wait_adjust.hpp"
#include "oracle.hpp"
#include "run_planner.hpp"
#include "test_util.hpp"
#include "wfsim/collision.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/grid_search.hpp"
#include "wfsim/lower_bounds.hpp"
#include "wfsim/motion_index.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/rng.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {
namespace {

bool solved(const Plan& p) {
  const StatValue* v = p.stats.find("solved");
  return v && std::get<bool>(*v);
}

// A small random map: open grid with scattered obstacles that leave it connected.
GridMap randomMap(Rng& rng, int w, int h, double density) {
  for (;;) {
    GridMap map(w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (rng.uniform() < density) map.setBlocked({x, y}, true);
      }
    }
    // Keep it only if the free cells are one component.
    Cell first{-1, -1};
    for (int i = 0; i < map.cellCount() && first.x < 0; ++i) {
      if (map.free(map.cellAt(i))) first = map.cellAt(i);
    }
    const auto dist = bfsDistances(map, first);
    bool connected = true;
    for (int i = 0; i < map.cellCount(); ++i)
      connected &= map.blocked(map.cellAt(i)) || dist[i] >= 0;
    if (connected) return map;
  }
}

// A well-formed instance with 10..10+spread-1 by 8..8+spread-1 cells and agents..agents+more-1
// agents on a random map, or nothing when that is too crowded for one.
std::optional<Scenario> randomInstance(Rng& rng, int spread, double density, int agents, int more) {
  const GridMap map = randomMap(rng, 10 + static_cast<int>(rng.below(spread)),
                                8 + static_cast<int>(rng.below(spread)), density);
  try {
    return generateWellFormed(map, "", agents + static_cast<int>(rng.below(more)), rng.next(),
                              Layout::kRandom);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// The validator and the dense sampled oracle both find the plan free of collisions.
void expectCollisionFree(const Scenario& s, const Plan& plan, const std::string& what) {
  const ValidationReport r = validatePlan(s, plan);
  EXPECT_TRUE(r.valid()) << what << ": "
                         << (r.conflicts.empty() ? "" : describe(r.conflicts[0], s));
  const testing::SampledReport o = testing::sampledCheck(s, plan);
  EXPECT_LT(o.worstDepth, 1e-4) << what << ": " << o.where;
}

// The sweep the issue asks for, at CI size: both maps, N = 50..250, a few seeds.
class RepairSweep : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(RepairSweep, EveryInstanceSolvedAndValid) {
  const auto& [mapName, n] = GetParam();
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / mapName);
  const int seeds = testing::sanitized() ? 1 : 3;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Scenario s = generateWellFormed(map, mapName, n, seed, Layout::kRandom);
    for (const char* algo : {"c-repair", "aa-repair"}) {
      Plan plan = testing::runAlgo(algo, s).plan;
      ASSERT_TRUE(solved(plan)) << algo << " seed " << seed;
      const ValidationReport r = validatePlan(s, plan);
      EXPECT_TRUE(r.valid()) << algo << " seed " << seed << ": "
                             << (r.conflicts.empty() ? "" : describe(r.conflicts[0], s));
      EXPECT_TRUE(r.warnings.empty());
      EXPECT_GE(plan.stats.number("flowtime_ratio"), algo[0] == 'a' ? 0.7 : 1.0 - 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothMaps, RepairSweep,
                         ::testing::Combine(::testing::Values("empty-64-64.map",
                                                              "warehouse-70x46.map"),
                                            ::testing::Values(50, 100, 150, 200, 250)));

// Small random well-formed instances: the validator and the dense sampled oracle agree there is
// no collision, for every delta; the naive plan is valid and never cheaper.
TEST(Repair, RandomSmallInstancesAgainstTheSampledOracle) {
  Rng rng(31337);
  const int trials = testing::sanitized() ? 6 : 25;
  int ran = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const std::optional<Scenario> drawn = randomInstance(rng, 6, 0.15, 4, 8);
    if (!drawn) continue;
    const Scenario& s = *drawn;
    ++ran;
    Plan naive = testing::runAlgo("naive", s).plan;
    ASSERT_TRUE(solved(naive));
    EXPECT_TRUE(validatePlan(s, naive).valid()) << "naive, trial " << trial;
    for (const char* algo : {"c-repair", "aa-repair"}) {
      for (double delta : {1.0, 0.1, 0.01}) {
        const testing::ParamList params = {{"delta", std::to_string(delta)},
                                           {"order", trial % 2 ? "random" : "fifo"}};
        Plan plan = testing::runAlgo(algo, s, params, trial).plan;
        ASSERT_TRUE(solved(plan)) << algo << " delta " << delta << " trial " << trial;
        expectCollisionFree(s, plan,
                            std::string(algo) + " delta " + std::to_string(delta) + " trial " +
                                std::to_string(trial));
        if (algo[0] == 'c') {
          EXPECT_GE(naive.stats.number("flowtime") + 1e-9, plan.stats.number("flowtime"))
              << "naive cheaper than " << algo << " delta " << delta << " trial " << trial;
        }
      }
    }
  }
  EXPECT_GE(ran, trials * 2 / 3);
}

// Small crowded maps of the regression tests: an open 16x16 grid and a 18x11 grid with three
// rows of shelves (1 x 6 blocks, aisles between).
GridMap crowdedMap(const std::string& name) {
  if (name == "open16") return GridMap(16, 16);
  GridMap map(18, 11);
  for (int y : {2, 5, 8}) {
    for (int x = 2; x < 16; ++x) {
      if (x < 8 || x >= 10) map.setBlocked({x, y}, true);
    }
  }
  return map;
}

// Crowded instances (`wfsim generate` on these maps) where the repair before the fix waited more
// than necessary; the flowtimes are those of commit 4474f4d. Now: valid by the validator and the
// dense sampled oracle, and below those (by 11-34 % today).
TEST(Repair, CrowdedInstancesWaitNoMoreThanBefore) {
  struct Case {
    const char* map;
    int agents;
    int seed;
    const char* algo;
    double before;
  };
  const std::vector<Case> cases = {
      {"open16", 40, 2, "c-repair", 946.171},    {"open16", 40, 2, "aa-repair", 713.826},
      {"open16", 40, 3, "c-repair", 1339.13},    {"open16", 40, 3, "aa-repair", 1245.99},
      {"shelves18", 20, 5, "c-repair", 665.285}, {"shelves18", 20, 5, "aa-repair", 603.023},
      {"shelves18", 30, 9, "c-repair", 1065.81}, {"shelves18", 30, 9, "aa-repair", 1141.09},
  };
  for (const Case& c : cases) {
    const Scenario s = generateWellFormed(crowdedMap(c.map), "", c.agents, c.seed, Layout::kRandom);
    const std::string what = std::string(c.algo) + " on " + c.map + ", " +
                             std::to_string(c.agents) + " agents, seed " + std::to_string(c.seed);
    const Plan plan = testing::runAlgo(c.algo, s).plan;
    ASSERT_TRUE(solved(plan)) << what;
    expectCollisionFree(s, plan, what);
    EXPECT_LT(plan.stats.number("flowtime"), c.before) << what << ": waits no less than before";
  }
}

// The planner times all agents with one wait adjuster, whose buffers (times, safe intervals) carry
// over from agent to agent; timing each agent afresh against the same fixed trajectories gives the
// same trajectories, to the last digit.
TEST(Repair, OneAdjusterForAllAgentsTimesLikeAFreshOne) {
  const Scenario s = generateWellFormed(crowdedMap("shelves18"), "", 30, 9, Layout::kRandom);
  const Plan plan = testing::runAlgo("c-repair", s).plan;
  ASSERT_TRUE(solved(plan));
  GridSearch search(s.map);
  MotionIndex index(s.map.width(), s.map.height());
  double lastMotion = 0.0;
  long long waited = 0;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {  // fifo order
    const Agent& a = s.agents[i];
    const std::vector<std::uint8_t> mask = endpointMask(s, static_cast<int>(i));
    const std::vector<Cell> path = search.aStar(a.start, a.goal, &mask);
    ASSERT_FALSE(path.empty()) << a.name;
    Trajectory tr;
    std::string failure;
    ASSERT_TRUE(waitAdjustPath(index, a, path, 0.0, 0.1, lastMotion + 1.0, tr, failure)) << failure;
    tr.simplify();
    const std::vector<Waypoint>& want = plan.schedule[i].trajectory.points;
    ASSERT_EQ(tr.points.size(), want.size()) << a.name;
    for (std::size_t k = 0; k < want.size(); ++k) {
      EXPECT_EQ(tr.points[k].t, want[k].t) << a.name << " waypoint " << k;
      EXPECT_EQ(tr.points[k].p, want[k].p) << a.name << " waypoint " << k;
    }
    waited += plan.schedule[i].stats.number("wait_adjustments") > 0;
    lastMotion = std::max(lastMotion, tr.endTime());
    index.add(static_cast<int>(i), tr, a.radius);
  }
  EXPECT_GE(waited, 5) << "too few agents wait for the test to mean anything";
}

// A (4-connected) waits for B at the cell before the crossing; the wait belongs at A's start, where
// it is in nobody's way: the arrival stays the same, and no wait is left in the open.
TEST(Repair, AWaitMovesBackToTheStart) {
  Scenario s;
  s.map = GridMap(7, 5);
  s.agents.push_back({"b", {3, 0}, {3, 4}});
  s.agents.push_back({"a", {1, 2}, {6, 2}});
  for (const char* algo : {"c-repair", "aa-repair"}) {
    const Plan plan = testing::runAlgo(algo, s).plan;
    ASSERT_TRUE(solved(plan)) << algo;
    EXPECT_TRUE(validatePlan(s, plan).valid()) << algo;
    EXPECT_LT(testing::sampledCheck(s, plan).worstDepth, 1e-4) << algo;
    const AgentPlan& a = plan.schedule[1];
    // The any-angle path is one segment, so its wait was at the start all along.
    if (algo[0] == 'c') {
      EXPECT_GE(a.stats.number("waits_moved_back"), 1.0) << algo;
    }
    const std::vector<Waypoint>& pts = a.trajectory.points;
    ASSERT_GE(pts.size(), 3u) << algo;
    EXPECT_EQ(pts[0].p, pts[1].p) << algo << ": A waits at its start";
    EXPECT_GT(pts[1].t, 0.0) << algo;
    for (std::size_t i = 2; i < pts.size(); ++i) {
      EXPECT_NE(pts[i].p, pts[i - 1].p)
          << algo << ": a wait in the open at " << pts[i].p.x() << ", " << pts[i].p.y();
    }
    // Straight on at speed 1 after the wait: the arrival is the wait plus the distance, 5.
    EXPECT_NEAR(pts.back().t - pts[1].t, 5.0, 1e-9) << algo;
  }
}

// Among equally short 4-connected paths A* takes the staircase along the straight start-goal
// line: every cell of it lies within one cell of that line.
TEST(Repair, CardinalPathsFollowTheStartGoalLine) {
  const GridMap map(12, 12);
  GridSearch search(map);
  for (const auto& [from, to] : std::vector<std::pair<Cell, Cell>>{
           {{0, 0}, {7, 4}}, {{11, 1}, {2, 9}}, {{3, 10}, {9, 0}}, {{0, 5}, {11, 6}}}) {
    const std::vector<Cell> path = search.aStar(from, to, nullptr);
    ASSERT_EQ(static_cast<int>(path.size()) - 1, std::abs(to.x - from.x) + std::abs(to.y - from.y));
    for (const Cell& c : path) {
      EXPECT_LT(std::sqrt(pointSegmentDistance2(centerOf(c), centerOf(from), centerOf(to))), 1.0)
          << toString(c) << " on the path " << toString(from) << " -> " << toString(to);
    }
  }
}

// The lower bounds' A* (its f buckets taken deepest first) gives the breadth-first distance on
// random maps, walls cutting some pairs apart (-1 then), one GridDistance for every query.
TEST(Repair, LowerBoundDistancesAreBreadthFirstDistances) {
  Rng rng(2718);
  for (int trial = 0; trial < 12; ++trial) {
    GridMap map(9 + trial, 7 + trial % 5);
    for (int i = 0; i < map.cellCount(); ++i) {
      if (rng.uniform() < 0.3) map.setBlocked(map.cellAt(i), true);
    }
    GridDistance distance(map);
    for (int q = 0; q < 20; ++q) {
      const Cell from = map.cellAt(static_cast<int>(rng.uniform() * map.cellCount()));
      const Cell to = map.cellAt(static_cast<int>(rng.uniform() * map.cellCount()));
      const int expected = map.blocked(to) ? -1 : bfsDistances(map, from)[map.index(to)];
      EXPECT_EQ(distance(from, to), expected) << toString(from) << " -> " << toString(to);
    }
  }
}

// Another agent's endpoint holds a disc, not a blocked square: an any-angle segment may pass it
// touching. The segment (0,0)-(5,2) passes the centre of (2,0) at 0.743 > 2r = 0.707, but cuts
// the square of that cell.
TEST(Repair, AnyAnglePathsPassOtherEndpointsTouching) {
  const GridMap map(6, 3);
  const double r = std::sqrt(2.0) / 4.0;
  std::vector<std::uint8_t> endpoint(map.cellCount(), 0);
  endpoint[map.index({2, 0})] = 1;
  EXPECT_TRUE(discLineOfSightAmongDiscs(map, {0, 0}, {5, 2}, r, endpoint, r));
  EXPECT_FALSE(discLineOfSight(map, {0, 0}, {5, 2}, r, &endpoint));
  GridSearch search(map);
  const std::vector<Cell> touching = search.thetaStar({0, 0}, {5, 2}, r, &endpoint, r);
  const std::vector<Cell> squares = search.thetaStar({0, 0}, {5, 2}, r, &endpoint);
  EXPECT_LT(pathLength(touching), pathLength(squares) - 1e-6);
  for (std::size_t i = 1; i < touching.size(); ++i) {
    EXPECT_TRUE(discLineOfSightAmongDiscs(map, centerOf(touching[i - 1]), centerOf(touching[i]), r,
                                          endpoint, r));
  }
  // Closer than 2r is no longer touching: (2,1) lies 0.186 from the segment.
  std::vector<std::uint8_t> nearer(map.cellCount(), 0);
  nearer[map.index({2, 1})] = 1;
  EXPECT_FALSE(discLineOfSightAmongDiscs(map, {0, 0}, {5, 2}, r, nearer, r));
}

// The authors' Theta* (AA-Repair's `search=authors`) queues a cell under the f of the
// cardinal step even when it takes its parent's parent: here that finds (3,8)-(4,6)-(6,2)-(7,1),
// 8.122 long, although (3,8) sees (7,1) directly (8.062). The expected path is the one an
// independent re-implementation of their findPath (per-row open lists, findMin, addOpen,
// lineofsight.h's checkLine) returns on this map; with f = g + h the same search goes straight.
TEST(Repair, AuthorsThetaQueuesUnderTheCardinalStepsF) {
  GridMap map(10, 10);
  for (Cell c : {Cell{3, 9}, Cell{4, 0}, Cell{6, 5}, Cell{6, 7}, Cell{9, 0}})
    map.setBlocked(c, true);
  std::vector<std::uint8_t> endpoint(map.cellCount(), 0);
  for (Cell c : {Cell{0, 2}, Cell{2, 1}, Cell{3, 3}, Cell{4, 8}, Cell{7, 0}, Cell{8, 0}})
    endpoint[map.index(c)] = 1;
  const double r = kDefaultRadius;
  GridSearch search(map);
  const std::vector<Cell> path =
      search.thetaStar({3, 8}, {7, 1}, r, &endpoint, r, SearchRule::kAuthors);
  const std::vector<Cell> expected = {{3, 8}, {4, 6}, {6, 2}, {7, 1}};
  EXPECT_EQ(path, expected);
  EXPECT_TRUE(discLineOfSightAmongDiscs(map, {3, 8}, {7, 1}, r, endpoint, r, true));
  EXPECT_GT(pathLength(path), (centerOf({7, 1}) - centerOf({3, 8})).norm() + 0.05);
}

// The authors' C-Repair A* (`search=authors`): Manhattan h, so every cell of the bounding box has
// the same f; ties go to the larger g, then to the higher row, so its paths are L-shaped through
// the box's corner in the higher row (not staircases, as wfsim's ties towards the start-goal line
// give).
TEST(Repair, AuthorsAStarTakesTheLThroughTheHigherRow) {
  const GridMap map(5, 4);
  GridSearch search(map);
  const std::vector<Cell> up = search.aStar({0, 0}, {3, 2}, nullptr, SearchRule::kAuthors);
  const std::vector<Cell> upExpected = {{0, 0}, {0, 1}, {0, 2}, {1, 2}, {2, 2}, {3, 2}};
  EXPECT_EQ(up, upExpected);
  const std::vector<Cell> down = search.aStar({0, 2}, {3, 0}, nullptr, SearchRule::kAuthors);
  const std::vector<Cell> downExpected = {{0, 2}, {1, 2}, {2, 2}, {3, 2}, {3, 1}, {3, 0}};
  EXPECT_EQ(down, downExpected);
  EXPECT_NE(search.aStar({0, 0}, {3, 2}, nullptr), upExpected);
}

// Exactly touching (a 45-degree segment passing the centre of a diagonal neighbour's cell at
// 1/sqrt(2) = 2r) the authors' test |cross| / length < 2 (sqrt(2.0) / 4.0) is decided by rounding:
// blocked for the diagonals of length 1, 2, 4 and 5 cells, not for 3, 6 and 7. Without
// authorsTouch a segment may always pass touching.
TEST(Repair, AuthorsLineOfSightDecidesExactTouchingByTheirRounding) {
  const GridMap map(9, 9);
  const double r = kDefaultRadius;
  std::vector<std::uint8_t> endpoint(map.cellCount(), 0);
  endpoint[map.index({1, 0})] = 1;
  for (int k : {1, 2, 3, 4, 5, 6, 7}) {
    const bool blocked = k != 3 && k != 6 && k != 7;
    const Vec2 a(0, 0), b(k, k);
    EXPECT_EQ(discLineOfSightAmongDiscs(map, a, b, r, endpoint, r, true), !blocked) << k;
    EXPECT_TRUE(discLineOfSightAmongDiscs(map, a, b, r, endpoint, r)) << k;
  }
}

// AA-Repair with the authors' search: valid plans (validator and dense sampled oracle) on small
// random crowded instances, every segment in sight by its rule.
TEST(Repair, AuthorsThetaPlansAreValid) {
  Rng rng(977);
  const int trials = testing::sanitized() ? 3 : 8;
  int planned = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const std::optional<Scenario> drawn = randomInstance(rng, 5, 0.1, 10, 8);
    if (!drawn) continue;
    const std::string what = "trial " + std::to_string(trial);
    const Plan plan = testing::runAlgo("aa-repair", *drawn, {{"search", "authors"}}).plan;
    ASSERT_TRUE(solved(plan)) << what;
    expectCollisionFree(*drawn, plan, what);
    ++planned;
  }
  EXPECT_GE(planned, trials / 2);
}

TEST(Repair, AnyAnglePathsAreShorterOnTheWarehouse) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "warehouse-70x46.map");
  const Scenario s = generateWellFormed(map, "w", 100, 4, Layout::kRandom);
  const Plan c = testing::runAlgo("c-repair", s).plan;
  const Plan aa = testing::runAlgo("aa-repair", s).plan;
  const double ratio = aa.stats.number("path_length") / c.stats.number("path_length");
  EXPECT_LT(ratio, 0.97);
  EXPECT_GT(ratio, 0.7);
}

TEST(Repair, SameInputSameOutput) {
  const GridMap map = loadMovingAiMap(testing::scenarioDir() / "empty-64-64.map");
  const Scenario s = generateWellFormed(map, "e", 80, 9, Layout::kRandom);
  auto text = [&](const char* algo, const char* threads = "1") {
    Plan p = testing::runAlgo(algo, s, {{"order", "random"}, {"threads", threads}}, 5).plan;
    p.stats.set("runtime", 0.0);
    p.stats.set("search_time", 0.0);
    p.stats.set("repair_time", 0.0);
    p.stats.set("threads", 0.0);  // the parameter is recorded; the plan must not depend on it
    std::ostringstream out;
    writePlanYaml(out, p);
    return out.str();
  };
  EXPECT_EQ(text("aa-repair"), text("aa-repair"));
  EXPECT_EQ(text("c-repair"), text("c-repair"));
  // The egocentric searches on three threads give the plan of one.
  EXPECT_EQ(text("aa-repair", "3"), text("aa-repair"));
  EXPECT_EQ(text("c-repair", "3"), text("c-repair"));
}

TEST(Repair, NotWellFormedFailsCleanlyNamingTheAgent) {
  // A corridor: b's goal sits between a's start and goal, so a has no path avoiding it.
  testing::TempDir dir;
  testing::writeText(dir / "s.yaml",
                     "map: {dimensions: [6, 1], obstacles: []}\n"
                     "agents:\n  - {name: a, start: [0, 0], goal: [5, 0]}\n  - {name: b, start: "
                     "[1, 0], goal: [3, 0]}\n");
  for (const char* algo : {"c-repair", "aa-repair", "naive"}) {
    const auto r = testing::runWfsim("plan " + (dir / "s.yaml").string() + " --algo " + algo);
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("agent 'a'"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("not well-formed"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}

// The fallback option (not in the paper): agents whose repaired arrival exceeds K times their
// travel time are planned by SIPP against the same fixed trajectories. On small crowded random
// instances the plans stay valid by the validator and the dense sampled oracle, and some agents do
// take the search's trajectory.
TEST(Repair, FallbackPlansAreValidOnCrowdedInstances) {
  Rng rng(4242);
  const int trials = testing::sanitized() ? 4 : 12;
  long long replaced = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const std::optional<Scenario> drawn = randomInstance(rng, 5, 0.1, 12, 8);
    if (!drawn) continue;
    const Scenario& s = *drawn;
    for (const char* algo : {"c-repair", "aa-repair"}) {
      const std::string what = std::string(algo) + " trial " + std::to_string(trial);
      const Plan plan = testing::runAlgo(algo, s, {{"fallback", "1.2"}}).plan;
      ASSERT_TRUE(solved(plan)) << what;
      expectCollisionFree(s, plan, what);
      replaced += static_cast<long long>(plan.stats.number("fallback_replaced"));
    }
  }
  EXPECT_GE(replaced, 10) << "too few fallbacks for the test to mean anything";
}

// Where the repair collapses (a crowded shelf floor, most agents waiting at their starts for
// whole lanes), the fallback lowers the flowtime; off, the plan is the paper's, to the last digit.
TEST(Repair, FallbackHelpsWhereRepairCollapsesAndOffChangesNothing) {
  const Scenario s = generateWellFormed(crowdedMap("shelves18"), "", 30, 9, Layout::kRandom);
  for (const char* algo : {"c-repair", "aa-repair"}) {
    const Plan paper = testing::runAlgo(algo, s).plan;
    const Plan with = testing::runAlgo(algo, s, {{"fallback", "2"}}).plan;
    ASSERT_TRUE(solved(paper) && solved(with)) << algo;
    EXPECT_GT(paper.stats.number("flowtime_ratio"), 1.5) << algo << ": no collapse to repair";
    expectCollisionFree(s, with, algo);
    EXPECT_LT(with.stats.number("flowtime"), paper.stats.number("flowtime")) << algo;
    EXPECT_GE(with.stats.number("fallback_replaced"), 1.0) << algo;
    // A factor no arrival reaches runs the fallback's bookkeeping only: the same trajectories.
    const Plan never = testing::runAlgo(algo, s, {{"fallback", "1e9"}}).plan;
    EXPECT_EQ(never.stats.number("fallback_triggered"), 0.0) << algo;
    ASSERT_EQ(never.schedule.size(), paper.schedule.size());
    for (std::size_t i = 0; i < paper.schedule.size(); ++i) {
      const std::vector<Waypoint>& want = paper.schedule[i].trajectory.points;
      const std::vector<Waypoint>& got = never.schedule[i].trajectory.points;
      ASSERT_EQ(got.size(), want.size()) << algo << " agent " << i;
      for (std::size_t k = 0; k < want.size(); ++k) {
        EXPECT_EQ(got[k].t, want[k].t) << algo << " agent " << i << " waypoint " << k;
        EXPECT_EQ(got[k].p, want[k].p) << algo << " agent " << i << " waypoint " << k;
      }
    }
    EXPECT_EQ(never.stats.number("flowtime"), paper.stats.number("flowtime")) << algo;
    EXPECT_FALSE(paper.stats.find("fallback_triggered")) << algo << ": off records no counts";
  }
}

TEST(Repair, BadFallbackValuesExitTwoNamingTheParameter) {
  testing::TempDir dir;
  testing::writeText(dir / "s.yaml",
                     "map: {dimensions: [4, 1], obstacles: []}\n"
                     "agents:\n  - {name: a, start: [0, 0], goal: [3, 0]}\n");
  for (const char* value : {"-1", "x", "inf", ""}) {
    const auto r = testing::runWfsim("plan " + (dir / "s.yaml").string() +
                                     " --algo c-repair --param fallback=" + value);
    EXPECT_EQ(r.exitCode, 2) << value << ": " << r.out;
    EXPECT_NE(r.out.find("--param fallback"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}

TEST(Repair, CliWritesAPlanThatValidates) {
  testing::TempDir dir;
  const std::string map = (testing::scenarioDir() / "warehouse-70x46.map").string();
  ASSERT_EQ(testing::runWfsim("generate --map " + map + " --agents 60 --seed 3 -o " +
                              (dir / "s.yaml").string())
                .exitCode,
            0);
  const auto plan =
      testing::runWfsim("plan " + (dir / "s.yaml").string() +
                        " --algo aa-repair --order shortest-first -o " + (dir / "p.yaml").string());
  ASSERT_EQ(plan.exitCode, 0) << plan.out;
  EXPECT_NE(plan.out.find("flowtime_ratio"), std::string::npos);
  const auto v =
      testing::runWfsim("validate " + (dir / "s.yaml").string() + " " + (dir / "p.yaml").string());
  EXPECT_EQ(v.exitCode, 0) << v.out;
  EXPECT_NE(v.out.find("valid: 60 agents"), std::string::npos) << v.out;
}

}  // namespace
}  // namespace wfsim
