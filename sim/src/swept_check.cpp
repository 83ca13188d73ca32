#include "swept_check.hpp"

#include "wfsim/collision.hpp"

namespace wfsim::sim {

SweptCheck::SweptCheck(const Scenario& scenario, const std::vector<WallBox>& boxes,
                       double tolerance)
    : boxes_(boxes), tolerance_(tolerance) {
  for (const Agent& a : scenario.agents) radius_.push_back(a.radius);
}

void SweptCheck::check(const PairSample& pair, const std::vector<Vec2>& from,
                       const std::vector<Vec2>& to, bool sampledSaw, double stepStart,
                       SimResult& result) const {
  const int a = pair.a;
  const bool aMoved = from[a] != to[a];
  double depth;
  bool sweptSaw;
  if (pair.b >= 0) {
    const int b = pair.b;
    if (!aMoved && from[b] == to[b]) return;  // nothing moved: the samples are exact
    // Relative motion over the step, parameterised by s in [0, 1].
    const Vec2 d0 = from[a] - from[b];
    const Vec2 dv = (to[a] - from[a]) - (to[b] - from[b]);
    const double reach = radius_[a] + radius_[b];
    sweptSaw = firstOverlap(d0, dv, 0.0, 1.0, reach, tolerance_).has_value();
    depth = reach - closestApproach(d0, dv, 0.0, 1.0).distance;
  } else {
    if (!aMoved) return;
    depth = radius_[a] - segmentBoxDistance(from[a], to[a], boxes_[pair.box]);
    sweptSaw = depth > tolerance_;
  }
  if (sweptSaw == sampledSaw) return;
  ++result.disagreements;
  if (result.disagreementList.size() >= kMaxListedDisagreements) return;
  Disagreement d;
  d.t = stepStart;
  d.a = a;
  d.b = pair.b;
  if (pair.b < 0) d.wallCell = nearestCell(boxes_[pair.box], to[a]);
  d.sweptSaw = sweptSaw;
  d.sweptDepth = depth;
  d.sampledDepth = pair.depth;
  result.disagreementList.push_back(d);
}

}  // namespace wfsim::sim
