// The SIPP planners' own geometry and interval queries against the core functions they mirror
// and against brute-force oracles.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "../../planner/src/sipp/sipp_geometry.hpp"
#include "random_motion.hpp"
#include "wfsim/rng.hpp"

namespace wfsim {
namespace {

using testing::randomCell;
using testing::randomMap;
using testing::randomTrajectory;

TEST(SippGeometry, ReservedDiscsAgreeWithSampledDistances) {
  Rng rng(5);
  GridMap map(9, 9);
  int hits = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    sipp::ReservedDiscs reserved(map);
    std::vector<std::pair<Vec2, double>> discs;
    for (int k = 0; k < 3; ++k) {
      const Cell c = randomCell(rng, map);
      bool taken = false;
      for (const auto& d : discs) taken = taken || d.first == centerOf(c);
      if (taken) continue;
      const double rc = rng.uniform(0.1, 0.6);
      reserved.reserve(c, rc);
      discs.emplace_back(centerOf(c), rc);
    }
    const Vec2 a(rng.uniform(0, 8), rng.uniform(0, 8)), b(rng.uniform(0, 8), rng.uniform(0, 8));
    const double r = rng.uniform(0.1, 0.6);
    // Oracle: dense samples along the segment; a miss by less than the step is ambiguous.
    const int samples = 4000;
    double closest = kInfinity, slack = 0.0;
    for (const auto& [p, rc] : discs) {
      for (int s = 0; s <= samples; ++s) {
        const double d = (a + (b - a) * (static_cast<double>(s) / samples) - p).norm() - r - rc;
        closest = std::min(closest, d);
      }
      slack = (b - a).norm() / samples;
    }
    const bool overlaps = reserved.overlaps(a, b, r);
    if (closest < -1e-6) {
      EXPECT_TRUE(overlaps) << "trial " << trial;
      ++hits;
    } else if (closest > slack) {
      EXPECT_FALSE(overlaps) << "trial " << trial;
    }
  }
  EXPECT_GT(hits, 100);
}

// Oracle: the deepest overlap of a straight timed move with the indexed pieces, each pair's
// closest approach found from its own quadratic.
double deepestOverlap(const MotionIndex& index, const Vec2& a, const Vec2& b, double t0,
                      double duration, double r) {
  double worst = -kInfinity;
  const Vec2 v = (b - a) / duration;
  for (const MotionIndex::Entry& e : index.entries()) {
    const double lo = std::max(t0, e.motion.t0), hi = std::min(t0 + duration, e.motion.t1);
    if (lo > hi) continue;
    const Vec2 d0 = (a + v * (lo - t0)) - e.motion.at(lo);
    const Vec2 dv = v - e.motion.v;
    double s = 0.0;
    if (dv.squaredNorm() > 0.0) s = std::clamp(-d0.dot(dv) / dv.squaredNorm(), 0.0, hi - lo);
    worst = std::max(worst, r + e.radius - (d0 + dv * s).norm());
  }
  return worst;
}

TEST(SippGeometry, IntervalQueriesEqualTheCoreFunctions) {
  Rng rng(99);
  GridMap map(8, 8);
  sipp::IntervalQueries queries;
  std::vector<Interval> mine;
  int nonTrivial = 0, departures = 0;
  for (int trial = 0; trial < 300; ++trial) {
    MotionIndex index(map.width(), map.height());
    for (int k = 0; k < 6; ++k) index.add(k, randomTrajectory(rng, map), rng.uniform(0.2, 0.5));
    for (int q = 0; q < 10; ++q) {
      const Vec2 p = centerOf(randomCell(rng, map));
      const double r = rng.uniform(0.2, 0.5);
      const double from = rng.uniform(0.0, 3.0);
      mine.clear();
      queries.appendSafeIntervals(index, p, r, from, mine);
      const std::vector<Interval> core = safeIntervals(index, p, r, from);
      ASSERT_EQ(mine.size(), core.size());
      for (std::size_t i = 0; i < core.size(); ++i) {
        EXPECT_EQ(mine[i].lo, core[i].lo);
        EXPECT_EQ(mine[i].hi, core[i].hi);
      }
      nonTrivial += core.size() > 1 ? 1 : 0;

      const Vec2 b = p + Vec2(q % 2 ? 1.0 : 0.0, q % 2 ? 0.0 : 1.0);
      const double earliest = rng.uniform(0.0, 5.0);
      const double latest = q % 3 ? kInfinity : earliest + rng.uniform(0.0, 4.0);
      const auto d1 = queries.earliestDeparture(index, p, b, 1.0, r, earliest, latest);
      const auto d2 = wfsim::earliestDeparture(index, p, b, 1.0, r, earliest, latest);
      ASSERT_EQ(d1.has_value(), d2.has_value());
      if (d1) {
        EXPECT_EQ(*d1, *d2);
        // At the returned departure the discs may touch but overlap by no more than the
        // planning tolerance (the core's moveCollides may call that exact touch either way).
        EXPECT_LE(deepestOverlap(index, p, b, *d1, 1.0, r), kPlanningTolerance + 1e-9);
        departures += *d1 > earliest ? 1 : 0;
      }
    }
  }
  EXPECT_GT(nonTrivial, 100);
  EXPECT_GT(departures, 100);
}

TEST(SippGeometry, DensifiedKeepsTheTimedPath) {
  Trajectory tr;
  tr.points = {{0.0, Vec2(0, 0)}, {3.0, Vec2(0, 0)}, {8.0, Vec2(3, 4)}, {9.0, Vec2(4, 4)}};
  const Trajectory d = sipp::densified(tr);
  EXPECT_EQ(d.points.size(), 8u);  // the length-5 move becomes five pieces
  for (double t = 0.0; t <= 10.0; t += 0.01) {
    EXPECT_NEAR((d.positionAt(t) - tr.positionAt(t)).norm(), 0.0, 1e-12) << t;
  }
  for (std::size_t i = 1; i < d.points.size(); ++i) {
    EXPECT_LE((d.points[i].p - d.points[i - 1].p).norm(), 1.0 + 1e-12);
  }
}

TEST(SippGeometry, CachedIntervalsAtCentresEqualAFreshMergeAsTrajectoriesComeAndGo) {
  Rng rng(314);
  GridMap map(7, 6);
  for (int trial = 0; trial < 40; ++trial) {
    const double r = trial % 2 ? kDefaultRadius : rng.uniform(0.2, 0.5);
    MotionIndex index(map.width(), map.height());
    int split = 0;
    std::set<int> removed;
    for (int k = 0; k < 8; ++k) {
      index.add(k, randomTrajectory(rng, map), rng.uniform(0.2, 0.5));
      if (k % 3 == 2) {
        index.removeAgent(k - 1);
        removed.insert(k - 1);
      }
      for (int c = 0; c < map.cellCount(); ++c) {
        const Vec2 p = centerOf(map.cellAt(c));
        // Oracle: every indexed piece's forbidden times, merged, and the gaps between them.
        std::vector<Interval> forbidden;
        for (const MotionIndex::Entry& e : index.entries()) {
          if (removed.count(e.agent)) continue;  // its slot is free
          const Interval iv = forbiddenDepartures(p, p, 0.0, r, e.motion, e.radius);
          if (!iv.empty()) forbidden.push_back(iv);
        }
        std::sort(forbidden.begin(), forbidden.end(),
                  [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
        std::vector<Interval> expected;
        double t = 0.0;
        for (const Interval& iv : forbidden) {
          if (iv.lo > t) expected.push_back({t, iv.lo});
          t = std::max(t, iv.hi);
        }
        if (std::isfinite(t)) expected.push_back({t, kInfinity});
        const std::vector<Interval> cached = safeIntervals(index, p, r);
        ASSERT_EQ(cached.size(), expected.size()) << "trial " << trial << " cell " << c;
        for (std::size_t i = 0; i < expected.size(); ++i) {
          EXPECT_EQ(cached[i].lo, expected[i].lo);
          EXPECT_EQ(cached[i].hi, expected[i].hi);
        }
        split += expected.size() > 1 ? 1 : 0;
      }
    }
    EXPECT_GT(split, 0);
  }
}

}  // namespace
}  // namespace wfsim
