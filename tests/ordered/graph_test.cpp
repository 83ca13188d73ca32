#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "../oracle.hpp"
#include "ordered_test_util.hpp"
#include "wfsim/dependency_graph.hpp"
#include "wfsim/validator.hpp"
#include "wfsim/wfi.hpp"

namespace wfsim {
namespace {

TEST(DependencyGraph, OrdersEachPlaceNotEachPair) {
  const Scenario s = testing::twoCrossings();
  const Plan plan = testing::twoCrossingsPlan(s);
  ASSERT_TRUE(validatePlan(s, plan).valid());
  const DependencyGraph g(s, plan);
  bool zeroFirst = false, oneFirst = false;
  for (const Dependency& d : g.dependencies()) {
    if (d.leader == 0) zeroFirst = true;
    if (d.leader == 1) oneFirst = true;
  }
  EXPECT_TRUE(zeroFirst);
  EXPECT_TRUE(oneFirst);
  EXPECT_EQ(g.undecided(), 0);
  // Agent 1 leads on its first stretch (column 3), agent 0 on agent 1's third (column 7).
  for (const Dependency& d : g.dependencies()) {
    const int stretchOfOne = d.leader == 1 ? d.leaderStretch : d.followerStretch;
    if (stretchOfOne == 0) {
      EXPECT_EQ(d.leader, 1);
    }
    if (stretchOfOne == 2) {
      EXPECT_EQ(d.leader, 0);
    }
  }
}

// A follower driving one cell behind its leader along an aisle may come up to the leader's
// current place, not just to the end of the aisle.
TEST(DependencyGraph, CriticalPointFollowsTheLeader) {
  const Scenario s = testing::openScenario(12, 1, {{{1, 0}, {11, 0}}, {{0, 0}, {10, 0}}});
  const Plan plan = testing::planOf(
      s, {{{0, Vec2(1, 0)}, {10, Vec2(11, 0)}}, {{0, Vec2(0, 0)}, {10, Vec2(10, 0)}}});
  const DependencyGraph g(s, plan);
  ASSERT_EQ(g.dependencies().size(), 1u);
  const Dependency& d = g.dependencies().front();
  EXPECT_EQ(d.leader, 0);
  EXPECT_EQ(d.follower, 1);
  const double reach = 2 * s.agents[0].radius - kOrderTolerance;
  for (double u : {0.0, 2.5, 6.0, 9.5}) {
    // Leader at x = 1 + u; the follower (starting at x = 0) may come to x = 1 + u - reach.
    EXPECT_NEAR(g.criticalPoint(d, u), 1.0 + u - reach, 1e-8) << u;
  }
  // Near the end the follower's own goal, a cell short of the leader's, is clear of it.
  EXPECT_EQ(g.criticalPoint(d, 9.8), kInfinity);
}

TEST(DependencyGraph, FirstEntryAgreesWithSampling) {
  Rng rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 from(rng.uniform(-3, 3), rng.uniform(-3, 3));
    const double angle = rng.uniform(0, 6.283185307179586);
    const Vec2 dir(std::cos(angle), std::sin(angle));
    const double length = rng.uniform(0.1, 6);
    const Vec2 c0(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const Vec2 c1 = trial % 5 == 0 ? c0 : Vec2(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const double reach = rng.uniform(0.2, 1.0);
    auto dist = [&](double w) {
      const Vec2 p = from + dir * w;
      const Vec2 e = c1 - c0;
      const double l2 = e.squaredNorm();
      const double f = l2 > 0 ? std::clamp((p - c0).dot(e) / l2, 0.0, 1.0) : 0.0;
      return (p - (c0 + e * f)).norm();
    };
    std::optional<double> sampled;
    for (int k = 0; k <= 20000; ++k) {
      const double w = length * k / 20000;
      if (dist(w) < reach) {
        sampled = w;
        break;
      }
    }
    const std::optional<double> exact = firstEntry(from, dir, length, c0, c1, reach);
    if (!sampled) {
      // Sampling can miss only a graze thinner than its step.
      if (exact) {
        EXPECT_GT(dist(*exact + 1e-9), reach - 1e-3) << trial;
      }
      continue;
    }
    ASSERT_TRUE(exact) << trial;
    EXPECT_LE(*exact, *sampled + 1e-12) << trial;
    EXPECT_GE(*exact, *sampled - length / 20000 - 1e-12) << trial;
    if (*exact > 0.0) {
      EXPECT_GE(dist(*exact - 1e-9), reach - 1e-7) << trial;
    }
  }
}

// The index finds exactly the stretch pairs an all-pairs test finds, and every dependency is
// ordered as the plan passes it.
TEST(DependencyGraph, IndexFindsWhatAllPairsFind) {
  testing::forEachRandomPlan(
      11, testing::sanitized() ? 2 : 6, 17, 15, 16, 300, {"c-repair", "aa-sipp"},
      [](const Scenario& s, const Plan& plan, const std::string& what) {
        ASSERT_TRUE(validatePlan(s, plan).valid()) << what;
        const DependencyGraph g(s, plan);
        std::set<std::tuple<int, int, int, int>> found, brute;
        for (const Dependency& d : g.dependencies()) {
          const bool lower = d.leader < d.follower;
          found.insert(lower
                           ? std::tuple{d.leader, d.leaderStretch, d.follower, d.followerStretch}
                           : std::tuple{d.follower, d.followerStretch, d.leader, d.leaderStretch});
          // The plan passes the leader first: sampled along the follower's stretch, wherever the
          // follower's disc reaches into the leader's stretch, the leader has left that place.
          const ProgressPath& lp = g.path(d.leader);
          const ProgressPath& fp = g.path(d.follower);
          const double f0 = fp.start(fp.stretchVertex(d.followerStretch));
          const double f1 = fp.start(fp.stretchVertex(d.followerStretch + 1));
          const double l0 = lp.start(lp.stretchVertex(d.leaderStretch));
          const double l1 = lp.start(lp.stretchVertex(d.leaderStretch + 1));
          const double reach = s.agents[d.leader].radius + s.agents[d.follower].radius - 2e-6;
          for (int a = 0; a <= 40; ++a) {
            const double v = f0 + (f1 - f0) * a / 40;
            for (int b = 0; b <= 40; ++b) {
              const double u = l0 + (l1 - l0) * b / 40;
              if ((fp.position(v) - lp.position(u)).norm() >= reach) continue;
              EXPECT_LE(g.planned(d.leader).depart(u), g.planned(d.follower).arrive(v) + 1e-9)
                  << what << " robots " << d.leader << " before " << d.follower;
            }
          }
        }
        for (int i = 0; i < g.robots(); ++i) {
          for (int j = i + 1; j < g.robots(); ++j) {
            for (int m = 0; m < g.path(i).stretches(); ++m) {
              for (int k = 0; k < g.path(j).stretches(); ++k) {
                const ProgressPath& a = g.path(i);
                const ProgressPath& b = g.path(j);
                const Vec2 a0 = a.vertex(a.stretchVertex(m)), a1 = a.vertex(a.stretchVertex(m + 1));
                const Vec2 b0 = b.vertex(b.stretchVertex(k)), b1 = b.vertex(b.stretchVertex(k + 1));
                const double reach = s.agents[i].radius + s.agents[j].radius - kDependencyTolerance;
                const double len = (b1 - b0).norm();
                if (firstEntry(b0, (b1 - b0) / len, len, a0, a1, reach)) brute.insert({i, m, j, k});
              }
            }
          }
        }
        EXPECT_EQ(found, brute) << what;
      });
}

}  // namespace
}  // namespace wfsim
