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
  // Puts a robot that rests on its reference to sleep, which saves Box2D an island per robot and
  // step. World sleeping stays off, so nothing else sleeps; a touch from an awake body (physical
  // mode) or a new velocity wakes it.
  void park(int agent);
  Vec2 position(int agent) const;
  void step(double dt);
  // Every robot-robot and robot-wall pair whose fat bounding boxes overlap (a superset of the
  // pairs that can have touched during the last step) for which wanted(a, b, box) holds.
  template <class Wanted>
  void samplePairs(std::vector<PairSample>& out, Wanted&& wanted) {
    out.clear();
    for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
      PairSample s;
      if (identify(c, s) && wanted(s.a, s.b, s.box)) {
        evaluate(c, s);
        out.push_back(s);
      }
    }
  }
  const std::vector<WallBox>& boxes() const { return boxes_; }

 private:
  // Detect mode: Box2D computes every manifold but applies no impulse.
  class NoResponse : public b2ContactListener {
    void PreSolve(b2Contact* contact, const b2Manifold*) override { contact->SetEnabled(false); }
  };

  // Fills in the pair; false for a pair of two wall boxes.
  static bool identify(b2Contact* contact, PairSample& s);
  // Box2D's own narrow phase, at the positions the last step ended with.
  static void evaluate(b2Contact* contact, PairSample& s);

  NoResponse noResponse_;  // declared before the world, which refers to it
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> robots_;  // owned by world_
  std::vector<WallBox> boxes_;
};

}  // namespace wfsim::sim
