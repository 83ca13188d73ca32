#include <gtest/gtest.h>

#include "sim_test_util.hpp"
#include "wfsim/sim/wall_boxes.hpp"

namespace wfsim::sim {
namespace {

// Every blocked cell and every cell of the ring around the map is in exactly one box, no free
// cell in any.
TEST(WallBoxes, CoverTheBlockedCellsAndTheBorderExactlyOnce) {
  Rng rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + static_cast<int>(rng.below(12)), h = 1 + static_cast<int>(rng.below(12));
    const GridMap map = testing::clutteredMap(w, h, rng.uniform(0.0, 0.8), rng);
    const std::vector<WallBox> boxes = wallBoxes(map);
    for (int y = -1; y <= h; ++y) {
      for (int x = -1; x <= w; ++x) {
        int covering = 0;
        for (const WallBox& b : boxes) covering += b.contains({x, y});
        EXPECT_EQ(covering, map.blocked({x, y}) ? 1 : 0) << "cell " << x << "," << y;
      }
    }
    int blocked = 0;
    for (int i = 0; i < map.cellCount(); ++i) blocked += map.blockedMask()[i];
    EXPECT_LE(static_cast<int>(boxes.size()), blocked + 4);
  }
}

TEST(WallBoxes, MergesRunsAndColumns) {
  GridMap map(6, 6);
  for (int y = 1; y <= 4; ++y) {
    for (int x = 1; x <= 3; ++x) map.setBlocked({x, y}, true);
  }
  const auto boxes = wallBoxes(map);
  ASSERT_EQ(boxes.size(), 5u);  // the 3x4 block and the four ring pieces
  EXPECT_EQ(boxes[0].lo, (Cell{1, 1}));
  EXPECT_EQ(boxes[0].hi, (Cell{3, 4}));
}

// Against the core's segment-to-cell distance on unit boxes, and against the minimum over a
// box's cells on larger ones.
TEST(WallBoxes, SegmentDistanceMatchesTheCellDistance) {
  Rng rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 a(rng.uniform(-3, 8), rng.uniform(-3, 8));
    const Vec2 b = rng.below(4) == 0 ? a : Vec2(rng.uniform(-3, 8), rng.uniform(-3, 8));
    const Cell lo{static_cast<int>(rng.below(5)), static_cast<int>(rng.below(5))};
    const Cell hi{lo.x + static_cast<int>(rng.below(3)), lo.y + static_cast<int>(rng.below(3))};
    double expected = kInfinity;
    for (int y = lo.y; y <= hi.y; ++y) {
      for (int x = lo.x; x <= hi.x; ++x)
        expected = std::min(expected, segmentCellDistance(a, b, {x, y}));
    }
    EXPECT_NEAR(segmentBoxDistance(a, b, {lo, hi}), expected, 1e-12);
  }
}

TEST(WallBoxes, NearestCellIsTheOneUnderTheClosestPoint) {
  const WallBox box{{2, 2}, {4, 3}};
  EXPECT_EQ(nearestCell(box, Vec2(0, 0)), (Cell{2, 2}));
  EXPECT_EQ(nearestCell(box, Vec2(3.2, 10)), (Cell{3, 3}));
  EXPECT_EQ(nearestCell(box, Vec2(9, 2.2)), (Cell{4, 2}));
  EXPECT_EQ(nearestCell(box, Vec2(3, 2.9)), (Cell{3, 3}));
}

}  // namespace
}  // namespace wfsim::sim
