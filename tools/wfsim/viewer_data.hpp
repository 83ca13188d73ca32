#pragma once

// The run as the `wfsim view` page's DATA: a JSON object whose bulk, the robots' motion, is a
// compact byte stream in base64, so that a page of 10,000 robots over 5,000 steps stays a few
// megabytes and opens in seconds.
//
// The motion stream, per robot: varint(waypoint count), then the first waypoint as three zigzag
// varints (x, y, t in units of 1/q), then one token per piece to the next waypoint:
//   code < 240: kind = code / 40, run L = code % 40 + 1 (cells or time units, q units each):
//     kind 0 a planned wait of L, 1..4 a move of L cells along +x, -x, +y, -y at unit speed
//     (L time units), 5 another stop of L (at the goal, or a disturbance);
//   250: a move, zigzag varints dx, dy, dt;  251: a planned wait, varint dt;  252: another stop,
//   varint dt.
// q is 1 when every coordinate and time is a whole number (grid plans) and 1024 otherwise.

#include <string>
#include <vector>

#include "wfsim/lifelong.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim_result.hpp"

namespace wfsim::cli {

struct ViewerRun {
  const Scenario* scenario = nullptr;
  const Plan* shown = nullptr;    // the motion drawn, in scenario order (as executed with --sim)
  const Plan* planned = nullptr;  // the plan itself, for which stops are planned waits
  const sim::SimResult* result = nullptr;          // contacts and holds, or null
  const std::vector<TaskRecord>* tasks = nullptr;  // a lifelong run's task log, or null
  std::string title;
};

std::string viewerData(const ViewerRun& run);

// The times robot i stands still on purpose: the pieces of its shown motion that rest where its
// plan has it wait, before it has reached its goal for good and away from its goal. Not a stop at
// its goal before it leaves again, not a stop where a disturbance caught it mid-way.
std::vector<bool> plannedWaitPieces(const Trajectory& shown, const Trajectory& planned, Cell goal);

// Standard base64 of `bytes`.
std::string base64(const std::string& bytes);

}  // namespace wfsim::cli
