#pragma once

#include <vector>

#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim_result.hpp"

namespace wfsim::render {

// A contact marker stays this long after its contact ends, fading out (the status corner's list
// keeps every contact for the rest of the video).
inline constexpr double kContactHold = 3.0;
// Even a contact of one physics step keeps the robots red this long, so a video shows it.
inline constexpr double kMinContactShow = 0.25;

struct RobotState {
  Vec2 position = Vec2::Zero();
  bool waiting = false;   // resting before its goal
  bool finished = false;  // at its goal for good
  bool inContact = false;
  int heldBy = -1;        // the robot it waits for under ordered execution, or -1
  bool carrying = false;  // lifelong: it has picked up a task it has not yet delivered
};

struct ContactMarker {
  Vec2 position = Vec2::Zero();
  double strength = 1.0;  // 1 during the contact, fading to 0 over kContactHold
  int a = -1;             // the robots in contact; b is -1 for a wall
  int b = -1;
};

// A lifelong task at time t: a pickup released and waiting, or a delivery its robot is carrying
// to (robot >= 0).
struct TaskMarker {
  Cell cell;
  bool pickup = true;
  int robot = -1;
};

// What one frame shows; no GL involved, so it is tested on its own.
struct FrameState {
  double t = 0.0;
  std::vector<RobotState> robots;  // scenario order
  std::vector<ContactMarker> markers;
  int finished = 0;
  int contactsSoFar = 0;      // contact records begun by time t
  bool haveContacts = false;  // a simulation result was given
  // Lifelong runs (addTaskState): the tasks waiting at time t, and how many are delivered.
  std::vector<TaskMarker> tasks;
  int delivered = 0;
  int taskCount = 0;
  bool haveTasks = false;
};

// The schedule must be in scenario order (matchScheduleToScenario); contacts may be null.
FrameState frameStateAt(const Scenario& scenario, const Plan& plan, const sim::SimResult* contacts,
                        double t);

// True when the trajectory rests (two equal consecutive waypoints) at t before its arrival.
bool waitingAt(const Trajectory& trajectory, double t);

// The last waypoint time over the plan: where a video ends by default.
double planEndTime(const Plan& plan);

// When the trajectory first leaves its first position (infinity if it never moves): its start is
// used from then on.
double departureTime(const Trajectory& trajectory);

}  // namespace wfsim::render
