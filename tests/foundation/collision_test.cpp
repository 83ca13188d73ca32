#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "random_motion.hpp"
#include "wfsim/collision.hpp"
#include "wfsim/motion_index.hpp"
#include "wfsim/rng.hpp"

namespace wfsim {
namespace {

// Independent oracle: the smallest sampled distance between two motions over their common window.
double sampledMinDistance(const Motion& a, const Motion& b, int samples) {
  const double lo = std::max(a.t0, b.t0), hi = std::min(a.t1, b.t1);
  double best = kInfinity;
  for (int k = 0; k <= samples; ++k) {
    const double t = lo + (hi - lo) * k / samples;
    best = std::min(best, (a.at(t) - b.at(t)).norm());
  }
  return best;
}

Motion randomMotion(Rng& rng, double t0, double t1) {
  Motion m;
  m.t0 = t0;
  m.t1 = t1;
  m.p0 = Vec2(rng.uniform(-2, 2), rng.uniform(-2, 2));
  const double kind = rng.uniform();
  if (kind < 0.15) {
    m.v = Vec2::Zero();  // stationary
  } else {
    m.v = Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
  }
  return m;
}

TEST(Collision, ClosedFormAgreesWithDenseSamplingOn10000RandomPairs) {
  Rng rng(12345);
  const int samples = 4000;
  int agreeHit = 0, agreeMiss = 0, ambiguous = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const double a0 = rng.uniform(0, 2), a1 = a0 + rng.uniform(0, 3);
    const double b0 = rng.uniform(0, 2), b1 = b0 + rng.uniform(0, 3);
    Motion a = randomMotion(rng, a0, a1);
    Motion b = randomMotion(rng, b0, b1);
    if (trial % 7 == 0) b.v = a.v;  // parallel motion
    const double ra = rng.uniform(0.1, 0.6), rb = rng.uniform(0.1, 0.6);
    const double lo = std::max(a0, b0), hi = std::min(a1, b1);
    const bool closed = firstOverlap(a, ra, b, rb).has_value();
    if (lo > hi) {
      EXPECT_FALSE(closed);
      continue;
    }
    const double sampled = sampledMinDistance(a, b, samples);
    // Sampling can overestimate the minimum by at most half a step times the relative speed.
    const double slack = (a.v - b.v).norm() * (hi - lo) / samples;
    const double R = ra + rb - kContactTolerance;
    if (sampled < R - 1e-12) {
      EXPECT_TRUE(closed) << "trial " << trial << ": sampled " << sampled << " < " << R;
      ++agreeHit;
    } else if (sampled > R + slack + 1e-12) {
      EXPECT_FALSE(closed) << "trial " << trial << ": sampled " << sampled << " > " << R;
      ++agreeMiss;
    } else {
      ++ambiguous;
    }
  }
  EXPECT_GT(agreeHit, 500);
  EXPECT_GT(agreeMiss, 1000);
  EXPECT_LT(ambiguous, 50);
}

TEST(Collision, FirstOverlapTimeIsTheFirstSampledOverlap) {
  Rng rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const Motion a = randomMotion(rng, 0.0, 3.0);
    const Motion b = randomMotion(rng, 0.0, 3.0);
    const double reach = 0.7;
    auto t = firstOverlap(a, 0.35, b, 0.35);
    if (!t) continue;
    const double R = reach - kContactTolerance;
    // Just after t they overlap; before t they never did.
    const double after = std::min(*t + 1e-7, 3.0);
    if ((a.at(*t) - b.at(*t)).norm() < R - 1e-9) {
      EXPECT_NEAR(*t, 0.0, 1e-12);  // overlapping from the start
    } else {
      EXPECT_LT((a.at(after) - b.at(after)).norm(), R + 1e-9);
    }
    for (int k = 0; k < 200 && *t > 0.0; ++k) {
      const double s = *t * k / 200.0;
      EXPECT_GE((a.at(s) - b.at(s)).norm(), R - 1e-9) << "overlap before the reported time";
    }
  }
}

TEST(Collision, HeadOn) {
  const Motion a{0.0, 4.0, Vec2(0, 0), Vec2(1, 0)};
  const Motion b{0.0, 4.0, Vec2(4, 0), Vec2(-1, 0)};
  auto t = firstOverlap(a, 0.5, b, 0.5);
  ASSERT_TRUE(t);
  // Centres 4 apart closing at 2: they touch at distance 1 at t = 1.5.
  EXPECT_NEAR(*t, 1.5, 1e-5);
}

TEST(Collision, ExactTouchingIsNotACollision) {
  // Parallel lanes exactly 2r apart.
  const double r = kDefaultRadius;
  const Motion a{0.0, 5.0, Vec2(0, 0), Vec2(1, 0)};
  const Motion b{0.0, 5.0, Vec2(5, 2 * r), Vec2(-1, 0)};
  EXPECT_FALSE(firstOverlap(a, r, b, r));
  // A resting disc passed at exactly 2r (a diagonal neighbour's centre).
  const Motion rest{0.0, kInfinity, Vec2(1, 1), Vec2::Zero()};
  const Motion diag{0.0, 1.0, Vec2(0, 1), Vec2(1, -1)};  // (0,1) -> (1,0), passes at sqrt(2)/2
  EXPECT_FALSE(firstOverlap(diag, r, rest, r));
  // A hair deeper than the tolerance is.
  const Motion closer{0.0, 5.0, Vec2(5, 2 * r - 2 * kContactTolerance), Vec2(-1, 0)};
  EXPECT_TRUE(firstOverlap(a, r, closer, r));
}

TEST(Collision, BothStationary) {
  const Motion a{0.0, 2.0, Vec2(0, 0), Vec2::Zero()};
  const Motion b{1.0, 3.0, Vec2(0.5, 0), Vec2::Zero()};
  auto t = firstOverlap(a, 0.3, b, 0.3);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 1.0);  // from the start of the common window
  const Motion far{1.0, 3.0, Vec2(0.6, 0), Vec2::Zero()};
  EXPECT_FALSE(firstOverlap(a, 0.3, far, 0.3));
}

TEST(Collision, PartlyOverlappingWindows) {
  // b passes through a's position, but only after a's window has ended.
  const Motion a{0.0, 1.0, Vec2(0, 0), Vec2::Zero()};
  const Motion b{0.5, 3.0, Vec2(-3, 0), Vec2(1, 0)};  // at x = 0 at t = 3.5
  EXPECT_FALSE(firstOverlap(a, 0.4, b, 0.4));
  const Motion b2{0.5, 3.0, Vec2(-1, 0), Vec2(1, 0)};  // reaches -0.8 at t = 0.7
  auto t = firstOverlap(a, 0.4, b2, 0.4);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 0.7, 1e-5);
}

TEST(Collision, ZeroLengthSegments) {
  const Motion point{2.0, 2.0, Vec2(0, 0), Vec2::Zero()};
  const Motion near{0.0, 4.0, Vec2(0.1, 0), Vec2::Zero()};
  EXPECT_TRUE(firstOverlap(point, 0.3, near, 0.3));
  const Motion later{2.5, 4.0, Vec2(0.1, 0), Vec2::Zero()};
  EXPECT_FALSE(firstOverlap(point, 0.3, later, 0.3));
}

TEST(Collision, TrajectoriesRestForeverAtTheGoal) {
  // a reaches (2, 0) at t = 2 and stays; b arrives there much later.
  Trajectory a{{{0.0, Vec2(0, 0)}, {2.0, Vec2(2, 0)}}};
  Trajectory b{{{0.0, Vec2(2, 5)}, {10.0, Vec2(2, 5)}, {15.0, Vec2(2, 0)}}};
  auto c = firstContact(a, kDefaultRadius, b, kDefaultRadius);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->t, 15.0 - 2 * kDefaultRadius, 1e-5);
  EXPECT_NEAR(c->depth, 2 * kDefaultRadius, 1e-9);
}

// The forbidden departures of a move, checked departure by departure against firstOverlap.
TEST(Collision, ForbiddenDeparturesMatchesDirectChecks) {
  Rng rng(99);
  int nonEmpty = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec2 from(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const Vec2 to = from + Vec2(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const double duration = trial % 10 == 0 ? 0.0 : rng.uniform(0.2, 3.0);
    Motion other = randomMotion(rng, rng.uniform(0, 3), 0.0);
    other.t1 = trial % 5 == 0 ? kInfinity : other.t0 + rng.uniform(0.0, 4.0);
    if (!std::isfinite(other.t1)) other.v = Vec2::Zero();
    const double r = 0.35, ro = 0.35;
    const Interval iv = forbiddenDepartures(from, to, duration, r, other, ro, kContactTolerance);
    nonEmpty += !iv.empty();
    const Vec2 v = duration > 0 ? Vec2((to - from) / duration) : Vec2::Zero();
    for (int k = 0; k < 60; ++k) {
      const double t0 = rng.uniform(-4, 10);
      const Motion mine{t0, t0 + duration, from, v};
      const bool hit = firstOverlap(mine, r, other, ro).has_value();
      const bool inside = !iv.empty() && t0 > iv.lo + 1e-7 && t0 < iv.hi - 1e-7;
      const bool outside = iv.empty() || t0 < iv.lo - 1e-7 || t0 > iv.hi + 1e-7;
      if (inside) {
        EXPECT_TRUE(hit) << "trial " << trial << " t0 " << t0 << " in [" << iv.lo << ", " << iv.hi
                         << "]";
      }
      if (outside) {
        EXPECT_FALSE(hit) << "trial " << trial << " t0 " << t0 << " outside [" << iv.lo << ", "
                          << iv.hi << "]";
      }
    }
  }
  EXPECT_GT(nonEmpty, 300);
}

TEST(MotionIndex, SafeIntervalsOfACrossedCell) {
  MotionIndex index(10, 10);
  // An agent crosses (5, 5) from left to right, at x = 5 at t = 5, then goes on.
  index.add(0, Trajectory{{{0.0, Vec2(0, 5)}, {9.0, Vec2(9, 5)}}}, kDefaultRadius);
  const auto safe = safeIntervals(index, Vec2(5, 5), kDefaultRadius);
  ASSERT_EQ(safe.size(), 2u);
  EXPECT_NEAR(safe[0].hi, 5.0 - 2 * kDefaultRadius, 1e-5);
  EXPECT_NEAR(safe[1].lo, 5.0 + 2 * kDefaultRadius, 1e-5);
  EXPECT_EQ(safe[1].hi, kInfinity);
  // Its goal (9, 5) is unsafe forever from just before its arrival.
  const auto goal = safeIntervals(index, Vec2(9, 5), kDefaultRadius);
  ASSERT_EQ(goal.size(), 1u);
  EXPECT_NEAR(goal[0].hi, 9.0 - 2 * kDefaultRadius, 1e-5);
}

TEST(MotionIndex, EarliestDepartureWaitsForTheCrossing) {
  MotionIndex index(10, 10);
  // Passes (5, 5) at t = 2 going down the lane x = 5.
  index.add(0, Trajectory{{{0.0, Vec2(5, 3)}, {6.0, Vec2(5, 9)}}}, kDefaultRadius);
  // Crossing the lane from (4, 5) to (6, 5) in 2 time units, at x = 5 one unit after departure.
  EXPECT_TRUE(moveCollides(index, Vec2(4, 5), Vec2(6, 5), 1.0, 2.0, kDefaultRadius));
  auto t = earliestDeparture(index, Vec2(4, 5), Vec2(6, 5), 2.0, kDefaultRadius, 1.0, 100.0);
  ASSERT_TRUE(t);
  EXPECT_GT(*t, 1.0);
  EXPECT_FALSE(moveCollides(index, Vec2(4, 5), Vec2(6, 5), *t, 2.0, kDefaultRadius));
  EXPECT_TRUE(moveCollides(index, Vec2(4, 5), Vec2(6, 5), *t - 0.01, 2.0, kDefaultRadius));
}

// The walk along a move reads only the cells near it, each over the times the disc can be near
// it; every piece that forbids some departure in the window must still be visited, once.
TEST(MotionIndex, AlongAMoveEveryPieceThatCanHitIsVisitedOnce) {
  Rng rng(77);
  const GridMap map(12, 10);
  int hits = 0, skipped = 0;
  for (int trial = 0; trial < 400; ++trial) {
    MotionIndex index(map.width(), map.height());
    for (int k = 0; k < 10; ++k) {
      index.add(k, testing::randomTrajectory(rng, map), rng.uniform(0.2, 0.5));
    }
    const Vec2 a = centerOf(testing::randomCell(rng, map));
    const Vec2 b = trial % 4 ? centerOf(testing::randomCell(rng, map)) : a;  // some waits
    const double r = rng.uniform(0.2, 0.5);
    const double duration = std::max((b - a).norm(), 0.5) * rng.uniform(0.7, 1.5);
    const double t0 = rng.uniform(0.0, 8.0), t1 = t0 + rng.uniform(0.0, 3.0);
    std::map<const MotionIndex::Entry*, int> visits;
    index.forEachAlong(a, b, r, duration, t0, t1,
                       [&](const MotionIndex::Entry& e) { ++visits[&e]; });
    for (const MotionIndex::Entry& e : index.entries()) {
      const Interval iv = forbiddenDepartures(a, b, duration, r, e.motion, e.radius);
      const bool inWindow = !iv.empty() && iv.lo < t1 && iv.hi > t0;
      if (inWindow) {
        EXPECT_EQ(visits[&e], 1) << "trial " << trial;
        ++hits;
      } else if (visits[&e] == 0) {
        ++skipped;
      }
      EXPECT_LE(visits[&e], 1) << "trial " << trial;
    }
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(skipped, 10000);  // and most pieces are not read at all
}

// The repair asks one move several times (a check, the first free departure, the check of the
// departure rounded up); MoveQueries answers from one gathering of the buckets and cached
// forbidden departures, and must give the free functions' answers bit for bit, also after
// pieces left the index and their ids were reused.
TEST(MotionIndex, MoveQueriesGiveTheAnswersOfTheFreeFunctions) {
  Rng rng(4242);
  const GridMap map(10, 10);
  int collisions = 0, waits = 0, none = 0;
  for (int trial = 0; trial < 150; ++trial) {
    MotionIndex index(map.width(), map.height());
    MoveQueries queries(index);
    for (int k = 0; k < 12; ++k) {
      index.add(k, testing::randomTrajectory(rng, map), rng.uniform(0.2, 0.5));
    }
    struct Move {
      Vec2 a, b;
      double duration, r;
    };
    std::vector<Move> moves;
    for (int q = 0; q < 12; ++q) {
      const Vec2 a = centerOf(testing::randomCell(rng, map));
      const Vec2 b = q % 3 ? centerOf(testing::randomCell(rng, map))
                           : a + Vec2(q % 2 ? 1.0 : 0.0, q % 2 ? 0.0 : 1.0);
      const double r = q % 2 ? kDefaultRadius : rng.uniform(0.2, 0.5);
      moves.push_back({a, b, std::max((b - a).norm(), 0.3) * rng.uniform(0.7, 1.5), r});
    }
    for (int round = 0; round < 2; ++round) {
      if (round == 1) {  // replace some agents: their ids are reused, the moves asked again
        for (int k : {1, 3, 5, 7, 9}) {
          index.removeAgent(k);
          index.add(k, testing::randomTrajectory(rng, map), rng.uniform(0.2, 0.5));
        }
      }
      for (const auto& [a, b, duration, r] : moves) {
        queries.setMove(a, b, duration, r);
        double t = rng.uniform(0.0, 6.0);
        for (int step = 0; step < 6; ++step) {
          const bool hit = moveCollides(index, a, b, t, duration, r);
          ASSERT_EQ(queries.collides(t), hit) << "trial " << trial << " t " << t;
          collisions += hit ? 1 : 0;
          const double latest = step % 3 ? kInfinity : t + rng.uniform(0.0, 5.0);
          const auto mine = queries.earliestDeparture(t, latest);
          const auto core = earliestDeparture(index, a, b, duration, r, t, latest);
          ASSERT_EQ(mine.has_value(), core.has_value()) << "trial " << trial;
          if (!core) {
            ++none;
            break;
          }
          EXPECT_EQ(*mine, *core) << "trial " << trial;
          waits += *core > t ? 1 : 0;
          // Next: at that departure exactly, or a little later or earlier.
          t = *core + (step % 2 ? 0.0 : rng.uniform(-0.5, 3.0));
          t = std::max(t, 0.0);
        }
      }
    }
  }
  EXPECT_GT(collisions, 300);
  EXPECT_GT(waits, 300);
  EXPECT_GT(none, 10);
}

TEST(CellWalk, VisitsEveryCellNearTheSegmentOnceAndTellsItsPart) {
  Rng rng(2024);
  int near = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec2 a(rng.uniform(-2, 12), rng.uniform(-2, 9));
    const Vec2 b = trial % 7 == 0 ? a : Vec2(rng.uniform(-2, 12), rng.uniform(-2, 9));
    const double r = trial % 3 == 0 ? kDefaultRadius : rng.uniform(0.0, 1.2);
    const CellBox box = trial % 2 ? CellBox{} : CellBox{0, 0, 9, 7};
    std::map<std::pair<int, int>, int> plain, parts;
    forEachCellAlong(a, b, r, box, [&](Cell c) { ++plain[{c.x, c.y}]; });
    forEachCellAlong(a, b, r, box, [&](Cell c, double lo, double hi) {
      ++parts[{c.x, c.y}];
      // The segment lies within the grown square over [lo, hi] (checked at three points).
      EXPECT_LE(lo, hi);
      for (double s : {lo, hi, 0.5 * (lo + hi)}) {
        const Vec2 p = a + (b - a) * s;
        EXPECT_LE(std::abs(p.x() - c.x), 0.5 + r + 1e-9) << "trial " << trial;
        EXPECT_LE(std::abs(p.y() - c.y), 0.5 + r + 1e-9) << "trial " << trial;
      }
    });
    // Oracle: every cell of the box whose square lies within r of the segment (with a margin
    // for the boundary), by its distance.
    for (int y = -4; y <= 12; ++y) {
      for (int x = -4; x <= 15; ++x) {
        if (x < box.x0 || x > box.x1 || y < box.y0 || y > box.y1) continue;
        if (segmentCellDistance(a, b, {x, y}) >= r - 1e-9) continue;
        ++near;
        const std::pair<int, int> cell{x, y};
        EXPECT_EQ(plain[cell], 1) << "trial " << trial << " cell " << x << "," << y;
        EXPECT_EQ(parts[cell], 1) << "trial " << trial << " cell " << x << "," << y;
      }
    }
    for (const auto& [cell, count] : parts) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(plain.count(cell), 1u) << "the walk with parts visits a subset";
    }
  }
  EXPECT_GT(near, 20000);
}

TEST(CellWalk, LineOfSightAgreesWithEveryCellOfTheMap) {
  Rng rng(41);
  int blocked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const GridMap map = testing::randomMap(rng, 14, 11, 0.12);
    const double r = trial % 3 == 0 ? kDefaultRadius : rng.uniform(0.05, 0.8);
    Vec2 a = centerOf(testing::randomCell(rng, map)), b = centerOf(testing::randomCell(rng, map));
    if (trial % 4 == 1) {  // off-centre points and points outside the map as well
      a += Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
      b += Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    }
    if (trial % 9 == 0) b = a;
    // Oracle: every cell of the map and a border of outside cells, by its distance.
    double deepest = -kInfinity;
    for (int y = -3; y < map.height() + 3; ++y) {
      for (int x = -3; x < map.width() + 3; ++x) {
        if (map.blocked({x, y})) deepest = std::max(deepest, r - segmentCellDistance(a, b, {x, y}));
      }
    }
    const bool clear = deepest <= kPlanningTolerance;
    EXPECT_EQ(discLineOfSight(map, a, b, r, nullptr), clear) << "trial " << trial;
    const WallPenetration w = wallPenetration(map, a, b, r, nullptr);
    if (deepest > 0.0) {
      EXPECT_DOUBLE_EQ(w.depth, deepest) << "trial " << trial;
    } else {
      EXPECT_LE(w.depth, 0.0) << "trial " << trial;
    }
    blocked += clear ? 0 : 1;
  }
  // Both answers occur often enough for the comparison to mean something.
  EXPECT_GT(blocked, 3000 / 5);
  EXPECT_LT(blocked, 3000 * 9 / 10);
}

}  // namespace
}  // namespace wfsim
