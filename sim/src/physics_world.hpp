#pragma once

// The Box2D world of one run: a static body holding the wall boxes (no skin) and one dynamic disc
// per robot, with sleeping and continuous collision off.

#include <box2d/box2d.h>

#include <memory>
#include <vector>

#include "wfsim/scenario.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/sim/wall_boxes.hpp"

namespace wfsim::sim {

// One pair from Box2D's contact list, evaluated at the current positions.
struct PairSample {
  int a = -1;
  int b = -1;                 // -1: a wall box
  int box = -1;               // when b == -1
  double depth = -kInfinity;  // -inf when Box2D finds no manifold point
  Vec2 point = Vec2::Zero();
};

class PhysicsWorld {
 public:
  PhysicsWorld(const Scenario& scenario, const std::vector<Vec2>& starts, Mode mode);
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  void setVelocity(int agent, const Vec2& v);
  Vec2 position(int agent) const;
  void step(double dt);
  // Every robot-robot and robot-wall pair whose fat bounding boxes overlap; a superset of the
  // pairs that can have touched during the last step.
  void samplePairs(std::vector<PairSample>& out);
  const std::vector<WallBox>& boxes() const { return boxes_; }

 private:
  // Detect mode: Box2D computes every manifold but applies no impulse.
  class NoResponse : public b2ContactListener {
    void PreSolve(b2Contact* contact, const b2Manifold*) override { contact->SetEnabled(false); }
  };

  NoResponse noResponse_;  // declared before the world, which refers to it
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> robots_;  // owned by world_
  std::vector<WallBox> boxes_;
};

}  // namespace wfsim::sim
