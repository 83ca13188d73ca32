#include "sipp_search.hpp"

#include <algorithm>
#include <cmath>

#include "discrete/grid_graph.hpp"

namespace wfsim::sipp {

namespace {

// How many expansions pass between two looks at the clock.
constexpr long long kDeadlineStride = 256;

}  // namespace

SafeIntervalSpace::SafeIntervalSpace(const GridMap& map)
    : map_(map),
      cellRun_(map.cellCount(), 0),
      firstState_(map.cellCount(), 0),
      lastState_(map.cellCount(), 0) {}

void SafeIntervalSpace::reset(const MotionIndex& index, const ReservedDiscs& reserved,
                              double radius, double speed) {
  index_ = &index;
  reserved_ = &reserved;
  radius_ = radius;
  speed_ = speed;
  ++run_;
  intervals_.clear();
  cellOfState_.clear();
}

std::pair<int, int> SafeIntervalSpace::intervalsOf(int cell) {
  if (cellRun_[cell] != run_) {
    cellRun_[cell] = run_;
    firstState_[cell] = stateCount();
    const Cell c = map_.cellAt(cell);
    const Vec2 p = centerOf(c);
    // A disc wider than a cell may touch the walls around its own cell even at rest.
    const bool usable = map_.free(c) && !reserved_->overlaps(p, p, radius_) &&
                        (radius_ <= 0.5 || discLineOfSight(map_, p, p, radius_, nullptr));
    // The index keeps the intervals at cell centres for every agent of the first radius asked.
    if (usable) {
      queries_.appendSafeIntervals(*index_, p, radius_, from_, intervals_);
    }
    cellOfState_.resize(intervals_.size(), cell);
    lastState_[cell] = stateCount();
  }
  return {firstState_[cell], lastState_[cell]};
}

bool SafeIntervalSpace::moveClear(int from, int to, bool cardinal) const {
  const Vec2 a = centerOf(map_.cellAt(from)), b = centerOf(map_.cellAt(to));
  // A disc of radius <= 0.5 moving between the centres of two free 4-neighbours stays inside
  // their two squares.
  if ((!cardinal || radius_ > 0.5) && !discLineOfSight(map_, a, b, radius_, nullptr)) return false;
  // Nor can it reach a reserved disc at another cell centre when the two radii sum to at most 1.
  if (cardinal && radius_ + reserved_->maxRadius() <= 1.0) return true;
  return !reserved_->overlaps(a, b, radius_);
}

std::optional<double> SafeIntervalSpace::earliestDeparture(int from, int to, double duration,
                                                           double earliest, double latest) {
  return queries_.earliestDeparture(*index_, centerOf(map_.cellAt(from)), centerOf(map_.cellAt(to)),
                                    duration, radius_, earliest, latest);
}

SippSearch::SippSearch(const GridMap& map, bool anyAngle)
    : map_(map), graph_(map), anyAngle_(anyAngle), distance_(map.cellCount(), -1) {}

void SippSearch::computeDistances(int goal) {
  graph_.breadthFirst(goal, distance_, queue_);
}

double SippSearch::heuristic(int cell) const {
  const double steps = distance_[cell];
  if (!anyAngle_) return steps / speed_;
  // A segment between cell centres that keeps a disc clear of walls crosses |dx| + |dy| cells,
  // at most sqrt(2) times its length: so steps / sqrt(2) bounds any-angle lengths too.
  const Vec2 d = centerOf(map_.cellAt(cell)) - centerOf(map_.cellAt(goal_));
  return std::max(d.norm(), steps * std::sqrt(0.5)) / speed_;
}

void SippSearch::grow(int states) {
  if (static_cast<int>(g_.size()) >= states) return;
  g_.resize(states, kInfinity);
  depart_.resize(states, 0.0);
  parent_.resize(states, -1);
  closed_.resize(states, 0);
}

void SippSearch::push(const OpenNode& node) {
  open_.push_back(node);
  std::push_heap(open_.begin(), open_.end(), later);
}

bool SippSearch::later(const OpenNode& x, const OpenNode& y) {
  // Min-heap on f; ties towards larger g, exact before estimated, then smaller ids, for
  // determinism.
  if (x.f != y.f) return x.f > y.f;
  if (x.g != y.g) return x.g < y.g;
  if (x.exact != y.exact) return y.exact;
  if (x.state != y.state) return x.state > y.state;
  return x.from > y.from;
}

namespace {

// The departures from `here` that rest there safely and arrive while `there` is safe.
struct DepartureWindow {
  double earliest;
  double latest;
};

DepartureWindow departureWindow(double gFrom, const Interval& here, const Interval& there,
                                double duration) {
  return {std::max(gFrom, there.lo - duration), std::min(here.hi, there.hi - duration)};
}

double moveDuration(const SafeIntervalSpace& space, int fromCell, int toCell) {
  const GridMap& map = space.map();
  return (centerOf(map.cellAt(toCell)) - centerOf(map.cellAt(fromCell))).norm() / space.speed();
}

}  // namespace

void SippSearch::relax(SafeIntervalSpace& space, int from, int to) {
  const Interval here = space.interval(from);
  const double duration = moveDuration(space, space.cellOf(from), to);
  const auto [first, last] = space.intervalsOf(to);
  grow(space.stateCount());
  const double h = heuristic(to);
  for (int j = first; j < last; ++j) {
    const Interval there = space.interval(j);
    if (there.lo - duration > here.hi) break;  // sorted: the later ones start later still
    if (closed_[j]) continue;
    const DepartureWindow w = departureWindow(g_[from], here, there, duration);
    const double arrival = w.earliest + duration;
    if (w.earliest > w.latest || arrival >= g_[j]) continue;
    push({arrival + h, arrival, j, from, false});
  }
}

bool SippSearch::evaluate(SafeIntervalSpace& space, const OpenNode& node) {
  const int fromCell = space.cellOf(node.from), toCell = space.cellOf(node.state);
  const double duration = moveDuration(space, fromCell, toCell);
  const DepartureWindow w = departureWindow(g_[node.from], space.interval(node.from),
                                            space.interval(node.state), duration);
  // Only an arrival before the best one known is of use.
  const double latest = std::min(w.latest, g_[node.state] - duration);
  const auto departure = space.earliestDeparture(fromCell, toCell, duration, w.earliest, latest);
  if (!departure) return false;
  const double arrival = *departure + duration;
  if (arrival >= g_[node.state]) return false;
  g_[node.state] = arrival;
  depart_[node.state] = *departure;
  parent_[node.state] = node.from;
  return true;
}

SearchResult SippSearch::run(SafeIntervalSpace& space, Cell start, Cell goal,
                             const Deadline& deadline) {
  return runFrom(space, start, 0.0, goal, true, deadline);
}

SearchResult SippSearch::runFrom(SafeIntervalSpace& space, Cell start, double startTime, Cell goal,
                                 bool restAtGoal, const Deadline& deadline) {
  SearchResult result;
  speed_ = space.speed();
  goal_ = map_.index(goal);
  const int startCell = map_.index(start);
  g_.clear();
  depart_.clear();
  parent_.clear();
  closed_.clear();
  open_.clear();
  computeDistances(goal_);
  auto finish = [&](SearchResult::Status status) {
    result.status = status;
    result.intervals = space.stateCount();
    return result;
  };
  if (distance_[startCell] < 0) return finish(SearchResult::Status::kNoPath);
  const auto [s0, s1] = space.intervalsOf(startCell);
  // The agent is at its start at startTime, so it must be safe there from the first instant (up
  // to rounding: a lifelong robot that has just arrived may find its start's interval opening
  // 1e-14 later, where another robot's planned disc touched it at its arrival).
  constexpr double kStartSlack = 1e-9;
  if (s0 == s1 || space.interval(s0).lo > startTime + kStartSlack) {
    return finish(SearchResult::Status::kNoPath);
  }
  grow(space.stateCount());
  g_[s0] = startTime;
  push({startTime + heuristic(startCell), startTime, s0, -1, true});
  int found = -1;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), later);
    OpenNode node = open_.back();
    open_.pop_back();
    if (node.f >= bound_) break;  // f bounds every arrival left: none beats the bound
    const int s = node.state;
    if (closed_[s]) continue;
    if (!node.exact) {
      if (!evaluate(space, node)) continue;
      node.exact = true;
      // Delayed by the query: back in the queue under its true key.
      if (g_[s] > node.g) {
        node.f += g_[s] - node.g;
        node.g = g_[s];
        push(node);
        continue;
      }
    }
    if (node.g > g_[s]) continue;
    closed_[s] = 1;
    ++result.expansions;
    if (result.expansions % kDeadlineStride == 0 && deadline.passed()) {
      return finish(SearchResult::Status::kTimeLimit);
    }
    const int cell = space.cellOf(s);
    // The agent stays at its goal forever, so only the goal's last, endless interval will do.
    if (cell == goal_ && (!restAtGoal || !std::isfinite(space.interval(s).hi))) {
      found = s;
      break;
    }
    const Cell c = map_.cellAt(cell);
    const int grand = parent_[s];
    for (int k = 0; k < 4; ++k) {
      const Cell n = discrete::neighbour(c, k);
      if (map_.blocked(n)) continue;
      const int ni = map_.index(n);
      if (distance_[ni] < 0) continue;
      if (space.moveClear(cell, ni, true)) relax(space, s, ni);
      // Theta*-style shortcut from the parent's cell, tried besides (not instead of) the
      // cardinal move so that the cardinal search space, complete on well-formed instances, stays.
      if (anyAngle_ && grand >= 0) {
        const int grandCell = space.cellOf(grand);
        if (grandCell != ni && grandCell != cell && space.moveClear(grandCell, ni, false)) {
          relax(space, grand, ni);
        }
      }
    }
  }
  if (found < 0) return finish(SearchResult::Status::kNoPath);

  chain_.clear();
  for (int s = found; s >= 0; s = parent_[s]) chain_.push_back(s);
  std::reverse(chain_.begin(), chain_.end());
  auto& pts = result.trajectory.points;
  pts.push_back({startTime, centerOf(start)});
  for (std::size_t k = 1; k < chain_.size(); ++k) {
    const int s = chain_[k];
    const int p = chain_[k - 1];
    const Vec2 from = centerOf(map_.cellAt(space.cellOf(p)));
    if (depart_[s] > g_[p]) pts.push_back({depart_[s], from});  // the wait, explicitly
    pts.push_back({g_[s], centerOf(map_.cellAt(space.cellOf(s)))});
  }
  return finish(SearchResult::Status::kFound);
}

}  // namespace wfsim::sipp
