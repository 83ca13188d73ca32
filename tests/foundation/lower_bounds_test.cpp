// The lower bounds: the any-angle distance against an independent oracle (Dijkstra over every
// grid point and cell centre, sight decided by the pieces between grid lines), and against the
// 4-connected distance and the straight line.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "wfsim/lower_bounds.hpp"
#include "wfsim/rng.hpp"

namespace wfsim {
namespace {

GridMap randomMap(Rng& rng, int w, int h, double density) {
  GridMap map(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) map.setBlocked({x, y}, rng.uniform() < density);
  }
  return map;
}

// A point is in the closed free region when a free cell's closed square holds it, unless it is a
// grid point where only two opposite cells are free.
bool inFree(const GridMap& map, double x, double y) {
  const double e = 1e-9;
  const double gx = std::round(x - 0.5) + 0.5, gy = std::round(y - 0.5) + 0.5;
  if (std::abs(x - gx) < e && std::abs(y - gy) < e) {
    const int i = static_cast<int>(std::floor(gx)), j = static_cast<int>(std::floor(gy));
    const bool a = map.free({i, j}), b = map.free({i + 1, j}), c = map.free({i, j + 1});
    const bool d = map.free({i + 1, j + 1});
    if (a == d && b == c && a != b) return false;
  }
  for (int cy = static_cast<int>(std::floor(y - 0.5 - e)); cy <= std::ceil(y + 0.5 + e); ++cy) {
    for (int cx = static_cast<int>(std::floor(x - 0.5 - e)); cx <= std::ceil(x + 0.5 + e); ++cx) {
      if (map.free({cx, cy}) && std::abs(x - cx) <= 0.5 + e && std::abs(y - cy) <= 0.5 + e) {
        return true;
      }
    }
  }
  return false;
}

// The segment cut where it crosses grid lines; every cut and every piece's midpoint must be free.
bool oracleSight(const GridMap& map, double ax, double ay, double bx, double by) {
  std::vector<double> ts{0.0, 1.0};
  for (int axis = 0; axis < 2; ++axis) {
    const double a = axis ? ay : ax, b = axis ? by : bx;
    if (a == b) continue;
    for (double line = std::ceil(std::min(a, b) - 0.5) + 0.5; line < std::max(a, b); line += 1.0) {
      ts.push_back((line - a) / (b - a));
    }
  }
  std::sort(ts.begin(), ts.end());
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double t = ts[i];
    if (!inFree(map, ax + t * (bx - ax), ay + t * (by - ay))) return false;
    if (i + 1 < ts.size()) {
      const double m = 0.5 * (t + ts[i + 1]);
      if (!inFree(map, ax + m * (bx - ax), ay + m * (by - ay))) return false;
    }
  }
  return true;
}

double oracleDistance(const GridMap& map, Cell from, Cell to) {
  std::vector<std::pair<double, double>> points{{from.x, from.y}, {to.x, to.y}};
  for (int y = -1; y < map.height(); ++y) {
    for (int x = -1; x < map.width(); ++x) points.push_back({x + 0.5, y + 0.5});
  }
  std::vector<double> dist(points.size(), kInfinity);
  std::vector<bool> done(points.size(), false);
  dist[0] = 0.0;
  for (;;) {
    std::size_t u = points.size();
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!done[i] && dist[i] < kInfinity && (u == points.size() || dist[i] < dist[u])) u = i;
    }
    if (u == points.size()) return -1.0;
    if (u == 1) return dist[1];
    done[u] = true;
    for (std::size_t v = 0; v < points.size(); ++v) {
      if (done[v]) continue;
      const auto [ux, uy] = points[u];
      const auto [vx, vy] = points[v];
      const double d = std::hypot(vx - ux, vy - uy);
      if (dist[u] + d < dist[v] && oracleSight(map, ux, uy, vx, vy)) dist[v] = dist[u] + d;
    }
  }
}

TEST(AnyAngleDistance, EqualsTheVisibilityOracleOnRandomMaps) {
  Rng rng(11);
  int compared = 0;
  for (int round = 0; round < 60; ++round) {
    const GridMap map = randomMap(rng, 4 + static_cast<int>(rng.below(6)),
                                  4 + static_cast<int>(rng.below(6)), 0.1 + 0.3 * rng.uniform());
    AnyAngleDistance distance(map);
    GridDistance grid(map);
    for (int q = 0; q < 4; ++q) {
      const Cell a{static_cast<int>(rng.below(map.width())),
                   static_cast<int>(rng.below(map.height()))};
      const Cell b{static_cast<int>(rng.below(map.width())),
                   static_cast<int>(rng.below(map.height()))};
      const double d = distance(a, b);
      if (map.blocked(a) || map.blocked(b)) {
        EXPECT_EQ(d, -1.0);
        continue;
      }
      const double expected = oracleDistance(map, a, b);
      ASSERT_NEAR(d, expected, 1e-9)
          << "round " << round << " from " << toString(a) << " to " << toString(b);
      if (d >= 0.0) {
        ++compared;
        EXPECT_LE(d, grid(a, b) + 1e-9);  // a 4-connected path is an any-angle path too
        EXPECT_GE(d, std::hypot(b.x - a.x, b.y - a.y) - 1e-9);
        EXPECT_NEAR(distance(b, a), d, 1e-9);  // and the other way round
      } else {
        EXPECT_EQ(grid(a, b), -1);
      }
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(AnyAngleDistance, WrapsAWallAndPassesAPinch) {
  // A wall of three cells: from (0, 1) to (4, 1) around its end cell (2, 2), by its two corners.
  GridMap wall(5, 4);
  for (int y = 0; y < 3; ++y) wall.setBlocked({2, y}, true);
  EXPECT_NEAR(AnyAngleDistance(wall)({0, 1}, {4, 1}), 2.0 * std::hypot(1.5, 1.5) + 1.0, 1e-12);
  // Two cells touching at a corner close the way through it, as for a disc.
  GridMap pinch(2, 2);
  pinch.setBlocked({1, 0}, true);
  pinch.setBlocked({0, 1}, true);
  EXPECT_EQ(AnyAngleDistance(pinch)({0, 0}, {1, 1}), -1.0);
  EXPECT_FALSE(pointSight(pinch, 0, 0, 2, 2));
  pinch.setBlocked({0, 1}, false);
  EXPECT_TRUE(pointSight(pinch, 0, 0, 2, 2));
  // Along the line between two blocked cells is not free; beside one free cell it is.
  GridMap rows(3, 2);
  rows.setBlocked({1, 0}, true);
  rows.setBlocked({1, 1}, true);
  EXPECT_FALSE(pointSight(rows, 0, 1, 4, 1));
  rows.setBlocked({1, 1}, false);
  EXPECT_TRUE(pointSight(rows, 0, 1, 4, 1));
}

TEST(AnyAngleLowerBounds, SumAndMaximumOverTheAgents) {
  Scenario s;
  s.map = GridMap(6, 3);
  s.agents.push_back({"a", {0, 0}, {3, 0}, kDefaultRadius, 1.0});
  s.agents.push_back({"b", {0, 2}, {4, 0}, kDefaultRadius, 2.0});
  const LowerBounds lb = anyAngleLowerBounds(s);
  EXPECT_NEAR(lb.flowtime, 3.0 + std::hypot(4.0, 2.0) / 2.0, 1e-12);
  EXPECT_NEAR(lb.makespan, 3.0, 1e-12);
}

}  // namespace
}  // namespace wfsim
