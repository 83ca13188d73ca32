#include "wfsim/motion_index.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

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
  if (!byAgent_[agent].empty()) ++removals_;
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

namespace {

// The earliest departure in [earliest, latest] outside every forbidden interval, found over a
// growing window of time: departures up to `until` depend only on the pieces active before
// until + duration, so collect(t, until, forbidden) appends the forbidden departures (those
// ending after t) of the pieces the index keeps for departures in [t, until].
template <class Collect>
std::optional<double> earliestByWindows(double earliest, double latest,
                                        std::vector<Interval>& forbidden, Collect&& collect) {
  double t = earliest;
  for (double window = 2.0;; window *= 4.0) {
    const double until = std::min(latest, t + window);
    forbidden.clear();
    collect(t, until, forbidden);
    // The first departure no interval holds does not depend on the order they were found in.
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

Motion moveOf(const Vec2& a, const Vec2& b, double t0, double duration) {
  const Vec2 v = duration > 0.0 ? Vec2((b - a) / duration) : Vec2::Zero();
  return {t0, t0 + duration, a, v};
}

bool hits(const Motion& mine, double r, const MotionIndex::Entry& e) {
  return firstOverlap(mine, r, e.motion, e.radius, kPlanningTolerance).has_value();
}

}  // namespace

std::optional<double> earliestDeparture(const MotionIndex& index, const Vec2& a, const Vec2& b,
                                        double duration, double r, double earliest, double latest,
                                        std::vector<Interval>* scratch) {
  std::vector<Interval> own;
  return earliestByWindows(
      earliest, latest, scratch ? *scratch : own,
      [&](double t, double until, std::vector<Interval>& forbidden) {
        index.forEachAlong(a, b, r, duration, t, until, [&](const MotionIndex::Entry& e) {
          const Interval iv = forbiddenDepartures(a, b, duration, r, e.motion, e.radius);
          if (!iv.empty() && iv.hi > t) forbidden.push_back(iv);
        });
      });
}

bool moveCollides(const MotionIndex& index, const Vec2& a, const Vec2& b, double t0,
                  double duration, double r) {
  const Motion mine = moveOf(a, b, t0, duration);
  bool hit = false;
  index.forEachAlong(a, b, r, duration, t0, t0, [&](const MotionIndex::Entry& e) {
    hit = hits(mine, r, e);
    return hit;
  });
  return hit;
}

std::size_t MoveQueries::MoveHash::operator()(const MoveKey& k) const {
  std::uint64_t h = 0;
  for (const double x : {k.ax, k.ay, k.bx, k.by, k.duration, k.r}) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 29;
  }
  return static_cast<std::size_t>(h);
}

void MoveQueries::setMove(const Vec2& a, const Vec2& b, double duration, double r) {
  if (index_.removals() != removals_) {
    // Piece ids were reused: what is cached about them is stale.
    removals_ = index_.removals();
    std::fill(cache_.begin(), cache_.end(), Cached{});
    cached_ = 0;
  }
  a_ = a;
  b_ = b;
  duration_ = duration;
  r_ = r;
  move_ = kNoMove;  // numbered when a forbidden interval is first wanted
  filings_.clear();
  coveredLo_ = 1.0;
  coveredHi_ = 0.0;
  if (seen_.size() < index_.entries().size()) seen_.resize(index_.entries().size(), 0);
}

template <class Test>
bool MoveQueries::gather(double lo, double hi, Test&& test) {
  // A window of at least the first one earliestDeparture() looks at, so that a check and the
  // search after it share one walk of the buckets. The filings are tested as they are found
  // (then none is left for the caller to test), the walk goes on to gather them all.
  coveredLo_ = lo;
  coveredHi_ = std::max(hi, lo + 2.0);
  filings_.clear();
  bool done = false;
  index_.forEachFilingAlong(a_, b_, r_, duration_, coveredLo_, coveredHi_,
                            [&](const MotionIndex::Filing& g) {
                              filings_.push_back(g);
                              if (!done) done = test(g);
                              return false;
                            });
  return done;
}

template <class F>
bool MoveQueries::forEachKept(double t0, double t1, F&& f) {
  ++stamp_;
  // The filings forEachAlong() would keep: each one's time window is computed as it does, from
  // the same fractions.
  auto kept = [&](const MotionIndex::Filing& g) {
    if (g.t1 < t0 + g.lo * duration_ || g.t0 > t1 + g.hi * duration_ || seen_[g.id] == stamp_)
      return false;
    seen_[g.id] = stamp_;
    return f(g.id);
  };
  if (!(coveredLo_ <= t0 && t1 <= coveredHi_)) return gather(t0, t1, kept);
  for (const MotionIndex::Filing& g : filings_) {
    if (kept(g)) return true;
  }
  return false;
}

bool MoveQueries::collides(double t0) {
  const Motion mine = moveOf(a_, b_, t0, duration_);
  return forEachKept(t0, t0, [&](int id) { return hits(mine, r_, index_.entries()[id]); });
}

std::optional<double> MoveQueries::earliestDeparture(double earliest, double latest) {
  return earliestByWindows(earliest, latest, forbidden_,
                           [&](double t, double until, std::vector<Interval>& out) {
                             forEachKept(t, until, [&](int id) {
                               const Interval iv = forbidden(id);
                               if (!iv.empty() && iv.hi > t) out.push_back(iv);
                               return false;
                             });
                           });
}

std::size_t MoveQueries::slotOf(std::uint64_t key) const {
  // Linear probing from the key's hash: its slot, or the empty one where it would go.
  const std::size_t mask = cache_.size() - 1;
  std::size_t i = (key * 0x9E3779B97F4A7C15ull) >> 32 & mask;
  while (cache_[i].key != 0 && cache_[i].key != key) i = (i + 1) & mask;
  return i;
}

Interval MoveQueries::forbidden(int id) {
  if (2 * (cached_ + 1) > cache_.size()) {
    // Grow (and rehash) the table at half load.
    std::vector<Cached> old(std::max<std::size_t>(1024, 2 * cache_.size()));
    old.swap(cache_);
    cached_ = 0;
    for (const Cached& c : old) {
      if (c.key == 0) continue;
      cache_[slotOf(c.key)] = c;
      ++cached_;
    }
  }
  if (move_ == kNoMove) {
    move_ = moves_
                .try_emplace(MoveKey{a_.x(), a_.y(), b_.x(), b_.y(), duration_, r_},
                             static_cast<std::uint32_t>(moves_.size()))
                .first->second;
  }
  const std::uint64_t key =
      (static_cast<std::uint64_t>(move_) << 32 | static_cast<std::uint32_t>(id)) + 1;
  const std::size_t i = slotOf(key);
  if (cache_[i].key == key) return cache_[i].iv;
  const MotionIndex::Entry& e = index_.entries()[id];
  cache_[i] = {key, forbiddenDepartures(a_, b_, duration_, r_, e.motion, e.radius)};
  ++cached_;
  return cache_[i].iv;
}

}  // namespace wfsim
