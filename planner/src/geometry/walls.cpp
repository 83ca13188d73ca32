// Segments against the grid: distances to cells and boxes, the walls' check and disc line of
// sight, all on the one cell walk (forEachCellAlong).

#include <algorithm>
#include <cmath>

#include "wfsim/collision.hpp"

namespace wfsim {

double segmentBoxDistance(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  // Liang-Barsky clip: does the segment enter the box?
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  bool hits = true;
  for (int axis = 0; axis < 2 && hits; ++axis) {
    if (std::abs(d[axis]) < 1e-15) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) hits = false;
    } else {
      double ta = (lo[axis] - a[axis]) / d[axis];
      double tb = (hi[axis] - a[axis]) / d[axis];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) hits = false;
    }
  }
  if (hits) return 0.0;
  // Apart, the nearest points are an endpoint of one and a point of the other.
  auto pointBox = [&](const Vec2& p) { return (p - p.cwiseMax(lo).cwiseMin(hi)).norm(); };
  auto pointSegment = [&](const Vec2& p) { return std::sqrt(pointSegmentDistance2(p, a, b)); };
  double best = std::min(pointBox(a), pointBox(b));
  for (const Vec2& corner :
       {Vec2(lo.x(), lo.y()), Vec2(lo.x(), hi.y()), Vec2(hi.x(), lo.y()), Vec2(hi.x(), hi.y())}) {
    best = std::min(best, pointSegment(corner));
  }
  return best;
}

double segmentCellDistance(const Vec2& a, const Vec2& b, Cell c) {
  const Vec2 p = centerOf(c);
  return segmentBoxDistance(a, b, p.array() - 0.5, p.array() + 0.5);
}

WallPenetration wallPenetration(const GridMap& map, const Vec2& a, const Vec2& b, double r,
                                const std::vector<std::uint8_t>* extraBlocked) {
  WallPenetration worst;
  forEachCellAlong(a, b, r, CellBox{}, [&](Cell c) {
    if (map.blocked(c) || (extraBlocked && (*extraBlocked)[map.index(c)])) {
      const double depth = r - segmentCellDistance(a, b, c);
      if (depth > worst.depth) worst = {depth, c};
    }
  });
  return worst;
}

bool discLineOfSight(const GridMap& map, const Vec2& a, const Vec2& b, double r,
                     const std::vector<std::uint8_t>* extraBlocked) {
  return !forEachCellAlong(a, b, r, CellBox{}, [&](Cell c) {
    return (map.blocked(c) || (extraBlocked && (*extraBlocked)[map.index(c)])) &&
           r - segmentCellDistance(a, b, c) > kPlanningTolerance;
  });
}

bool discLineOfSightAmongDiscs(const GridMap& map, const Vec2& a, const Vec2& b, double r,
                               const std::vector<std::uint8_t>& occupied, double occupantRadius,
                               bool authorsTouch) {
  const double clearance = r + occupantRadius;
  const Vec2 d = b - a;
  const double length2 = d.squaredNorm();
  // Their radius sqrt(2.0) / 4.0 is one unit in the last place above kDefaultRadius.
  const double authorsClearance = authorsTouch ? std::nextafter(clearance, kInfinity) : clearance;
  // The authors' distance: the perpendicular one where the centre projects onto the segment.
  auto occupantBlocks = [&](Cell c) {
    const Vec2 p = centerOf(c);
    if (!authorsTouch)
      return clearance - std::sqrt(pointSegmentDistance2(p, a, b)) > kPlanningTolerance;
    const Vec2 w = p - a;
    const double along = w.dot(d);
    if (along <= 0.0 || along >= length2 || length2 == 0.0)
      return std::sqrt(pointSegmentDistance2(p, a, b)) < authorsClearance;
    return std::abs(d.x() * w.y() - d.y() * w.x()) / std::sqrt(length2) < authorsClearance;
  };
  // Theta*'s inner loop: read the masks directly, one bounds test per cell.
  const unsigned width = static_cast<unsigned>(map.width());
  const unsigned height = static_cast<unsigned>(map.height());
  const std::uint8_t* blocked = map.blockedMask().data();
  const std::uint8_t* occ = occupied.data();
  return !forEachCellAlong(a, b, r + std::max(0.0, occupantRadius - 0.5), CellBox{}, [&](Cell c) {
    const bool inside = static_cast<unsigned>(c.x) < width && static_cast<unsigned>(c.y) < height;
    const std::size_t i = inside ? static_cast<std::size_t>(c.y) * width + c.x : 0;
    if (!inside || blocked[i]) return r - segmentCellDistance(a, b, c) > kPlanningTolerance;
    return occ[i] && occupantBlocks(c);
  });
}

}  // namespace wfsim
