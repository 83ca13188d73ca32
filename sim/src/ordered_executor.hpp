#pragma once

// Ordered execution of a plan: every robot advances along its own path (waits removed), never
// ahead of its own schedule, and is held at the critical point of every dependency whose leader
// is behind the plan. Disturbances (stalls, delays, slowdowns) are applied online, step by step.
//
// Exactness: a leader that is exactly on its schedule over a step needs no check, since a
// follower is never ahead of its own schedule and the plan (validated) keeps the two apart; a
// leader behind the plan bounds its followers by the critical point of its progress at the
// start of the step, which only grows during the step. So an undisturbed run reproduces the plan,
// and a disturbed one never brings two discs closer than the dependencies' tolerance.
//
// No deadlock: a robot a limit stops may still go as far as the plan has it when its leader is
// where the leader stands (DependencyGraph::plannedFollower), so a stopped robot is never earlier
// in the plan's time than the robot it waits for, and the holds cannot close a cycle.
//
// Physical mode with limits: the reference moves one speed a step, as the body does, changing it
// by at most 0.75 of the body's acceleration a step and always slow enough to stop, that way, at
// its next stop (a turn, a stall, a wait, the goal or the dependencies' limit), so the body,
// which follows it step for step, stops there too.

#include <vector>

#include "wfsim/dependency_graph.hpp"
#include "wfsim/sim/simulator.hpp"

namespace wfsim::sim {

struct RobotDisturbance {
  std::vector<double> stalls;  // per segment: the stall before that move, 0 for none
  std::vector<Delay> delays;   // sorted by time
  double factor = 1.0;         // slowdown
};

// Physical limits of the reference profile; 0 means none.
struct Limits {
  double maxAccel = 0.0;
  double maxSpeed = 0.0;
  bool active() const { return maxAccel > 0.0 || maxSpeed > 0.0; }
};

class OrderedExecutor {
 public:
  OrderedExecutor(const DependencyGraph& graph, std::vector<RobotDisturbance> disturbances,
                  Limits limits);

  // Advances every robot from t0 to t1. slack[i] (physical mode: how far robot i's body is from
  // its reference) widens the holds; empty for none.
  void step(double t0, double t1, const std::vector<double>& slack);
  Vec2 position(int robot) const { return position_[robot]; }
  // Every robot at its goal and at rest.
  bool done() const { return done_; }
  // No robot has moved for kStuckSeconds while none was stalled or waiting for its schedule.
  static constexpr double kStuckSeconds = 30.0;
  bool stuck() const { return stuckFor_ > kStuckSeconds; }

  // Physical mode with limits: the least time robot i's reference needs for its path, from rest
  // to rest on every run between turns (waits, stalls and holds only add to it).
  double leastProfileTime(int i) const;

  std::vector<Trajectory> executed() const;
  const std::vector<HoldRecord>& holds() const { return holds_; }
  double heldTime(int robot) const { return robots_[robot].held; }
  double arrival(int robot) const { return robots_[robot].arrival; }
  bool reached(int robot) const;

 private:
  struct Knot {
    double t;
    double s;
  };
  struct Robot {
    double s = 0.0;
    double rate = 0.0;     // physical profile: the progress speed over the last step
    bool halting = false;  // physical profile: arrived at a stop, stands for one step
    double pausedUntil = -kInfinity;
    int nextStall = 0;  // the first segment whose stall is still to come
    std::size_t nextDelay = 0;
    double held = 0.0;
    double arrival = 0.0;
    // Cursors into the robot's schedule (by time, by progress) and path (see PlannedProgress).
    std::size_t timeHint = 0, progressHint = 0, segmentHint = 0;
    // The plan's piece the robot follows exactly, and until when nothing else can happen.
    PlannedProgress::Piece piece;
    double pieceUntil = -kInfinity;
  };

  // Exact motion over [t0, t1] of robot i from state r, never beyond limit; appends knots to out
  // when given. Returns whether the robot followed its own schedule exactly the whole step, and
  // sets wanted to whether the limit stopped it.
  bool advanceExact(int i, Robot& r, double t0, double t1, double limit, std::vector<Knot>* out,
                    bool& wanted) const;
  // Physical mode: a profile with bounded acceleration and speed, braking for the next stop.
  void advanceProfile(int i, Robot& r, double t0, double t1, double limit, double slack,
                      bool& wanted) const;
  bool wantsToLeave(int i, Robot& r, double t) const;
  // The motion over [t0, t1] of a robot exactly on its schedule on one linear piece, with no
  // stall, delay or knot of the plan in the step (most robots, most steps): its progress at t1.
  bool advanceOnPiece(int i, Robot& r, double t0, double t1, double& s1) const;
  // The same for a robot stalled the whole step, or behind its schedule driving inside one
  // segment: advanceExact's motion without its knots (s1 its progress at t1).
  bool advanceDriving(int i, Robot& r, double t0, double t1, double& s1) const;
  // Sets bound_[j] and boundBy_[j] from the dependencies of robot j's stretches between its
  // progress and `reach` whose leaders lag; with `cached` also the cache for later steps.
  void bindFollower(int j, double reach, const std::vector<double>& slack, bool cached);
  void pushKnot(int i, double t, double s);
  // A robot's executed motion as knots (t, s), linear between them. A knot is dropped when the
  // piece through its neighbours passes within kMergeTolerance of it and of the knots dropped
  // before it: [lo, hi] are the slopes from the last piece's first knot that do.
  struct KnotLog {
    std::vector<Knot> knots;
    std::size_t hint = 0;  // cursor into the path
    double lo = -kInfinity, hi = kInfinity;
  };
  static void mergeKnot(KnotLog& log, const ProgressPath& path, double t, double s);
  // Robot was held by leader over [from, to] and lost `lost` seconds of driving by it.
  void recordHold(int robot, int leader, double from, double to, double lost);

  const DependencyGraph& graph_;
  std::vector<RobotDisturbance> dist_;
  std::vector<PlannedProgress> own_;  // each robot's own schedule (slowed down when drawn)
  Limits limits_;
  std::vector<Robot> robots_;
  std::vector<KnotLog> knots_;
  std::vector<HoldRecord> holds_;
  std::vector<int> openHold_;  // per robot: index into holds_ of a hold ending now, or -1
  double stuckFor_ = 0.0;
  // Scratch per step.
  std::vector<double> freeEnd_, bound_;
  std::vector<Robot> free_;  // the state each robot reaches unheld
  std::vector<std::vector<Knot>> freeKnots_;
  std::vector<int> boundBy_;
  std::vector<char> lagging_;
  std::vector<char> onPiece_;      // the robot's free motion came from advanceOnPiece
  std::vector<char> driving_;      // or from advanceDriving
  std::vector<char> knotPending_;  // its knot at the end of the last step is still to push
  std::vector<Vec2> position_;
  std::vector<std::size_t> positionHint_;
  bool done_ = false;
  double lastTime_ = 0.0;  // the end of the last step
  // The followers of each robot (any of its dependencies): followers_[followerStart_[i] ..
  // followerStart_[i + 1]).
  std::vector<int> followerStart_, followers_;
  // Detect mode: a robot's limit only grows while its leaders move on, so a lower bound found
  // once holds until one of its leaders starts or stops lagging (cacheValid_ cleared) or it drives
  // beyond the stretches it was computed for (cacheEnd_). minCritical_ per dependency: its
  // critical point with the leader at the start of its stretch, the lowest it can be (NaN until
  // needed).
  std::vector<double> cacheBound_, cacheEnd_, minCritical_;
  std::vector<char> cacheValid_, lastLagging_;
  std::vector<int> queue_;
};

}  // namespace wfsim::sim
