#pragma once

// The exact test of each step's linear motion, run beside Box2D's samples: a shallow graze
// between two samples shows up here and not in Box2D.

#include <vector>

#include "physics_world.hpp"

namespace wfsim::sim {

class SweptCheck {
 public:
  SweptCheck(const Scenario& scenario, const std::vector<WallBox>& boxes, double tolerance);

  // The step took the robots from `from` to `to`; `sampledSaw` says whether Box2D found the
  // pair deeper than the tolerance at either end. Records a disagreement in `result`.
  void check(const PairSample& pair, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
             bool sampledSaw, double stepStart, SimResult& result) const;

 private:
  std::vector<double> radius_;
  const std::vector<WallBox>& boxes_;
  double tolerance_;
};

}  // namespace wfsim::sim
