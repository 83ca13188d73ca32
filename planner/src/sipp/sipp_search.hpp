#pragma once

// SIPP (Phillips & Likhachev 2011) in continuous time for one agent against fixed trajectories:
// the domain (SafeIntervalSpace: safe intervals of cells and earliest timed moves) is kept apart
// from the search (SippSearch: A* over (cell, safe interval) states).

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "discrete/grid_graph.hpp"
#include "sipp_geometry.hpp"
#include "wfsim/grid_map.hpp"
#include "wfsim/motion_index.hpp"
#include "wfsim/planner.hpp"
#include "wfsim/trajectory.hpp"

namespace wfsim::sipp {

// One agent's states: every safe interval of every cell, created the first time the cell is
// reached. A state's id indexes flat arrays; a cell's intervals have consecutive ids.
class SafeIntervalSpace {
 public:
  explicit SafeIntervalSpace(const GridMap& map);

  // Starts a new agent against `index` (higher-priority trajectories) and `reserved` (start
  // discs of the agents not yet planned); both must outlive the agent's search.
  void reset(const MotionIndex& index, const ReservedDiscs& reserved, double radius, double speed);

  // Safe intervals start at this time (0 unless set; lifelong planning starts later).
  void setStartTime(double t) { from_ = t; }

  const GridMap& map() const { return map_; }
  double radius() const { return radius_; }
  double speed() const { return speed_; }

  // The ids [first, last) of the safe intervals of a cell, sorted by time.
  std::pair<int, int> intervalsOf(int cell);
  const Interval& interval(int id) const { return intervals_[id]; }
  int cellOf(int id) const { return cellOfState_[id]; }
  int stateCount() const { return static_cast<int>(intervals_.size()); }

  // Whether the swept disc of a straight move keeps clear of walls and reserved discs.
  bool moveClear(int from, int to, bool cardinal) const;
  // The earliest departure in [earliest, latest] from cell `from` to cell `to` taking `duration`
  // that is collision-free against the fixed trajectories.
  std::optional<double> earliestDeparture(int from, int to, double duration, double earliest,
                                          double latest);

 private:
  const GridMap& map_;
  const MotionIndex* index_ = nullptr;
  const ReservedDiscs* reserved_ = nullptr;
  double radius_ = 0.0;
  double speed_ = 1.0;
  double from_ = 0.0;
  std::uint32_t run_ = 0;
  std::vector<std::uint32_t> cellRun_;  // by cell: the run its intervals belong to
  std::vector<int> firstState_;         // by cell
  std::vector<int> lastState_;          // by cell
  std::vector<Interval> intervals_;     // by state
  std::vector<int> cellOfState_;        // by state
  IntervalQueries queries_;
};

struct SearchResult {
  enum class Status { kFound, kNoPath, kTimeLimit };
  Status status = Status::kNoPath;
  Trajectory trajectory;  // waypoints at cell centres, waits as two equal consecutive positions
  long long expansions = 0;
  long long intervals = 0;  // safe intervals created for this agent
};

// A* over (cell, safe interval) states. c-sipp moves between 4-neighbours; any-angle adds
// Theta*-style moves from a state's parent to the neighbour, when the disc sees it. Buffers are
// reused from one agent to the next.
//
// Moves are evaluated lazily: a successor enters the open list keyed by the earliest arrival the
// intervals allow, and the costly earliest-departure query runs only when that entry is popped
// (re-queued when the query delays it). The keys are lower bounds, so the search stays optimal,
// and most successors are never queried at all.
class SippSearch {
 public:
  SippSearch(const GridMap& map, bool anyAngle);

  SearchResult run(SafeIntervalSpace& space, Cell start, Cell goal, const Deadline& deadline);
  // The same from `start` at startTime (the space's start time, setStartTime); with restAtGoal
  // false any safe interval of the goal will do (a pickup passed on the way), otherwise only its
  // last, endless one.
  SearchResult runFrom(SafeIntervalSpace& space, Cell start, double startTime, Cell goal,
                       bool restAtGoal, const Deadline& deadline);
  // From now on the searches give up (kNoPath) once no arrival before `bound` is left; infinite
  // unless set (repair's fallback knows the arrival it must beat).
  void setArrivalBound(double bound) { bound_ = bound; }

 private:
  struct OpenNode {
    double f;
    double g;  // arrival: a lower bound until evaluated, then exact
    int state;
    int from;  // the state the move departs from
    bool exact;
  };
  void computeDistances(int goal);
  double heuristic(int cell) const;
  void grow(int states);
  void relax(SafeIntervalSpace& space, int from, int to);
  // The move's exact arrival, recorded in g_/depart_/parent_ when it improves on them.
  bool evaluate(SafeIntervalSpace& space, const OpenNode& node);
  void push(const OpenNode& node);
  static bool later(const OpenNode& x, const OpenNode& y);

  const GridMap& map_;
  discrete::GridGraph graph_;
  bool anyAngle_;
  double speed_ = 1.0;
  double bound_ = kInfinity;
  int goal_ = -1;
  std::vector<int> distance_;  // 4-connected steps to the goal, -1 when unreachable
  std::vector<int> queue_;
  std::vector<double> g_;       // best exact arrival found, by state
  std::vector<double> depart_;  // departure from the parent's cell, by state
  std::vector<int> parent_;     // by state
  std::vector<std::uint8_t> closed_;
  std::vector<OpenNode> open_;  // binary heap
  std::vector<int> chain_;
};

}  // namespace wfsim::sipp
