#include "wfsim/motion_index.hpp"

#include <algorithm>
#include <cmath>

namespace wfsim {

MotionIndex::MotionIndex(int width, int height)
    : width_(width),
      height_(height),
      buckets_(static_cast<std::size_t>(width) * height),
      folded_(buckets_.size(), 0),
      unsafe_(buckets_.size()) {}

namespace {

// Inserts iv into the sorted, disjoint list, merging what it overlaps.
void insertMerged(std::vector<Interval>& list, Interval iv) {
  auto first = std::lower_bound(list.begin(), list.end(), iv.lo,
                                [](const Interval& x, double lo) { return x.hi < lo; });
  auto last = first;
  while (last != list.end() && last->lo <= iv.hi) {
    iv.lo = std::min(iv.lo, last->lo);
    iv.hi = std::max(iv.hi, last->hi);
    ++last;
  }
  first = list.erase(first, last);
  list.insert(first, iv);
}

}  // namespace

const std::vector<Interval>* MotionIndex::unsafeAtCentre(Cell cell, double r) const {
  if (r >= 0.5 || cell.x < 0 || cell.y < 0 || cell.x >= width_ || cell.y >= height_) return nullptr;
  if (cachedRadius_ < 0.0) cachedRadius_ = r;
  if (r != cachedRadius_) return nullptr;
  // A disc of radius < 0.5 at the centre stays inside its cell, so every piece that can reach it
  // is filed in this cell's bucket.
  const int c = cell.y * width_ + cell.x;
  const std::vector<Filed>& bucket = buckets_[c];
  const Vec2 p = centerOf(cell);
  for (std::size_t k = folded_[c]; k < bucket.size(); ++k) {
    const Entry& e = entries_[bucket[k].id];
    const Interval iv = forbiddenDepartures(p, p, 0.0, r, e.motion, e.radius);
    if (!iv.empty()) insertMerged(unsafe_[c], iv);
  }
  folded_[c] = static_cast<std::uint32_t>(bucket.size());
  return &unsafe_[c];
}

int MotionIndex::clampX(double x) const {
  return std::clamp(static_cast<int>(std::floor(x + 0.5)), 0, width_ - 1);
}
int MotionIndex::clampY(double y) const {
  return std::clamp(static_cast<int>(std::floor(y + 0.5)), 0, height_ - 1);
}

void MotionIndex::reserve(std::size_t pieces) {
  entries_.reserve(pieces);
  seen_.reserve(pieces);
}

void MotionIndex::add(int agent, const Trajectory& trajectory, double radius) {
  maxRadius_ = std::max(maxRadius_, radius);
  for (const Motion& m : motionsOf(trajectory, kInfinity)) {
    int id = static_cast<int>(entries_.size());
    if (!freeIds_.empty()) {
      id = freeIds_.back();
      freeIds_.pop_back();
      entries_[id] = {m, radius, agent};
    } else {
      entries_.push_back({m, radius, agent});
      seen_.push_back(0);
    }
    if (agent >= 0) {
      if (static_cast<int>(byAgent_.size()) <= agent) byAgent_.resize(agent + 1);
      byAgent_[agent].push_back(id);
    }
    forEachCellOf(m, radius, [&](int c) {
      std::vector<Filed>& bucket = buckets_[c];
      if (bucket.empty()) bucket.reserve(8);  // skips the first reallocations of every bucket
      bucket.push_back({m.t0, m.t1, id});
    });
  }
}

void MotionIndex::removeAgent(int agent) {
  if (agent < 0 || agent >= static_cast<int>(byAgent_.size())) return;
  for (const int id : byAgent_[agent]) {
    const Entry& e = entries_[id];
    forEachCellOf(e.motion, e.radius, [&](int c) {
      std::vector<Filed>& bucket = buckets_[c];
      bucket.erase(
          std::remove_if(bucket.begin(), bucket.end(), [&](const Filed& f) { return f.id == id; }),
          bucket.end());
      // The cell's cached unsafe times held the piece: fold the bucket afresh when next asked.
      folded_[c] = 0;
      unsafe_[c].clear();
    });
    freeIds_.push_back(id);
  }
  byAgent_[agent].clear();
}

void appendSafeIntervals(const MotionIndex& index, const Vec2& p, double r, double from,
                         std::vector<Interval>& out, std::vector<Interval>* scratch) {
  const Cell cell{static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))};
  const std::vector<Interval>* cached =
      centerOf(cell) == p ? index.unsafeAtCentre(cell, r) : nullptr;
  std::vector<Interval> own;
  std::vector<Interval>& fresh = scratch ? *scratch : own;
  if (!cached) {
    fresh.clear();
    const Vec2 lo = p.array() - r, hi = p.array() + r;
    index.forEachNear(lo, hi, from, kInfinity, [&](const MotionIndex::Entry& e) {
      const Interval iv = forbiddenDepartures(p, p, 0.0, r, e.motion, e.radius);
      if (!iv.empty() && iv.hi > from) fresh.push_back(iv);
    });
    std::sort(fresh.begin(), fresh.end(),
              [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  }
  double t = from;
  for (const Interval& iv : cached ? *cached : fresh) {
    if (iv.lo > t) out.push_back({t, iv.lo});
    t = std::max(t, iv.hi);
  }
  if (std::isfinite(t)) out.push_back({t, kInfinity});
}

std::vector<Interval> safeIntervals(const MotionIndex& index, const Vec2& p, double r,
                                    double from) {
  std::vector<Interval> safe;
  appendSafeIntervals(index, p, r, from, safe);
  return safe;
}

std::optional<double> earliestDeparture(const MotionIndex& index, const Vec2& a, const Vec2& b,
                                        double duration, double r, double earliest, double latest,
                                        std::vector<Interval>* scratch) {
  std::vector<Interval> own;
  std::vector<Interval>& forbidden = scratch ? *scratch : own;
  // Departures up to `until` depend only on the pieces active before until + duration, so look
  // at a growing window of time rather than at every later piece filed near the move.
  double t = earliest;
  for (double window = 2.0;; window *= 4.0) {
    const double until = std::min(latest, t + window);
    forbidden.clear();
    index.forEachAlong(a, b, r, duration, t, until, [&](const MotionIndex::Entry& e) {
      const Interval iv = forbiddenDepartures(a, b, duration, r, e.motion, e.radius);
      if (!iv.empty() && iv.hi > t) forbidden.push_back(iv);
    });
    std::sort(forbidden.begin(), forbidden.end(),
              [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
    for (const Interval& iv : forbidden) {
      if (iv.lo >= t) break;
      t = std::max(t, iv.hi);
    }
    if (t <= until) return t;
    // Every departure before t is forbidden; none is allowed after `latest`.
    if (t > latest || !std::isfinite(t) || until >= latest) return std::nullopt;
  }
}

bool moveCollides(const MotionIndex& index, const Vec2& a, const Vec2& b, double t0,
                  double duration, double r) {
  const Vec2 v = duration > 0.0 ? Vec2((b - a) / duration) : Vec2::Zero();
  const Motion mine{t0, t0 + duration, a, v};
  bool hit = false;
  index.forEachAlong(a, b, r, duration, t0, t0, [&](const MotionIndex::Entry& e) {
    hit = firstOverlap(mine, r, e.motion, e.radius, kPlanningTolerance).has_value();
    return hit;
  });
  return hit;
}

}  // namespace wfsim
