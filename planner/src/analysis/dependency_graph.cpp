#include "wfsim/dependency_graph.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "wfsim/motion_index.hpp"

namespace wfsim {

namespace {

// std::upper_bound(v, x) as an index, searched from hint (the answer to an earlier query): a few
// steps forward, then a binary search; the same answer whatever the hint.
std::size_t upperFrom(const std::vector<double>& v, double x, std::size_t& hint) {
  std::size_t i = std::min(hint, v.size());
  if (i > 0 && v[i - 1] > x) i = 0;  // the query went back
  for (int k = 0; k < 4 && i < v.size() && v[i] <= x; ++k) ++i;
  if (i < v.size() && v[i] <= x)
    i = static_cast<std::size_t>(
        std::upper_bound(v.begin() + static_cast<std::ptrdiff_t>(i), v.end(), x) - v.begin());
  hint = i;
  return i;
}

}  // namespace

ProgressPath::ProgressPath(const Trajectory& trajectory) {
  const auto& pts = trajectory.points;
  if (pts.empty()) {
    vertices_.push_back(Vec2::Zero());
    return;
  }
  vertices_.push_back(pts.front().p);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i].p == vertices_.back()) continue;  // a wait
    const double len = (pts[i].p - vertices_.back()).norm();
    const double span = pts[i].t - pts[i - 1].t;
    const Vec2 dir = (pts[i].p - vertices_.back()) / len;
    if (!speed_.empty()) {
      const Vec2 prev = (vertices_.back() - vertices_[vertices_.size() - 2]).normalized();
      if (!(prev.isApprox(dir, 1e-12) && prev.dot(dir) > 0.0))
        firstOfStretch_.push_back(static_cast<int>(speed_.size()));
    }
    stretchOfSegment_.push_back(static_cast<int>(firstOfStretch_.size()) - 1);
    vertices_.push_back(pts[i].p);
    at_.push_back(at_.back() + len);
    // A jump (no time) is refused by the validator before anything is executed.
    speed_.push_back(span > 0.0 ? len / span : kInfinity);
  }
  if (!speed_.empty()) firstOfStretch_.push_back(static_cast<int>(speed_.size()));
}

int ProgressPath::segmentAt(double s, std::size_t& hint) const {
  if (speed_.empty()) return -1;
  const int m = static_cast<int>(upperFrom(at_, s, hint)) - 1;
  return std::clamp(m, 0, segments() - 1);
}

Vec2 ProgressPath::position(double s, std::size_t& hint) const {
  if (speed_.empty() || s <= 0.0) return vertices_.front();
  if (s >= length()) return vertices_.back();
  const int m = segmentAt(s, hint);
  if (s == at_[m]) return vertices_[m];
  const double f = (s - at_[m]) / (at_[m + 1] - at_[m]);
  return vertices_[m] + (vertices_[m + 1] - vertices_[m]) * f;
}

PlannedProgress::PlannedProgress(const Trajectory& trajectory, const ProgressPath& path) {
  const auto& pts = trajectory.points;
  int m = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0 && !(pts[i].p == pts[i - 1].p)) ++m;
    t_.push_back(pts[i].t);
    s_.push_back(path.start(std::min(m, path.segments())));
  }
  if (t_.empty()) {
    t_.push_back(0.0);
    s_.push_back(0.0);
  }
}

double PlannedProgress::at(double t, std::size_t& timeHint) const {
  if (t <= t_.front()) return s_.front();
  if (t >= t_.back()) return s_.back();
  const std::size_t b = upperFrom(t_, t, timeHint), a = b - 1;
  return Piece{t_[a], t_[b], s_[a], s_[b]}.at(t);
}

std::optional<PlannedProgress::Piece> PlannedProgress::pieceHolding(double t0, double t1,
                                                                    std::size_t& timeHint) const {
  if (t0 <= t_.front()) return std::nullopt;
  if (t0 >= t_.back()) {
    if (!(t_.back() < t0)) return std::nullopt;
    return Piece{t_.back(), kInfinity, s_.back(), s_.back()};
  }
  const std::size_t b = upperFrom(t_, t0, timeHint), a = b - 1;
  if (!(t_[a] < t0 && t1 < t_[b])) return std::nullopt;
  return Piece{t_[a], t_[b], s_[a], s_[b]};
}

double PlannedProgress::arrive(double s) const {
  const auto it = std::lower_bound(s_.begin(), s_.end(), s);
  if (it == s_.end()) return kInfinity;
  const std::size_t b = static_cast<std::size_t>(it - s_.begin());
  if (b == 0 || s_[b] == s) return t_[b];
  const std::size_t a = b - 1;
  return t_[a] + (t_[b] - t_[a]) * ((s - s_[a]) / (s_[b] - s_[a]));
}

double PlannedProgress::depart(double s, std::size_t& progressHint) const {
  const std::size_t b = upperFrom(s_, s, progressHint);
  if (b == s_.size()) return kInfinity;
  if (b == 0) return t_.front();
  const std::size_t a = b - 1;
  return t_[a] + (t_[b] - t_[a]) * ((s - s_[a]) / (s_[b] - s_[a]));
}

double PlannedProgress::nextKnotAfter(double t, std::size_t& timeHint) const {
  const std::size_t b = upperFrom(t_, t, timeHint);
  return b == t_.size() ? kInfinity : t_[b];
}

double PlannedProgress::timeAt(double s, double t, std::size_t& timeHint) const {
  const std::size_t b = upperFrom(t_, t, timeHint);
  if (b == 0 || b == t_.size()) return t;
  const std::size_t a = b - 1;
  if (s_[b] == s_[a]) return t;
  return t_[a] + (t_[b] - t_[a]) * ((s - s_[a]) / (s_[b] - s_[a]));
}

PlannedProgress PlannedProgress::scaled(double factor) const {
  PlannedProgress out = *this;
  for (double& t : out.t_) t *= factor;
  return out;
}

double PlannedProgress::arrival() const {
  std::size_t i = s_.size() - 1;
  while (i > 0 && s_[i - 1] == s_.back()) --i;
  return t_[i];
}

namespace {

// Parameters (a, b) in [0, 1]^2 of the closest points of segments p0 + a * d1 and q0 + b * d2,
// both of positive length (Ericson, Real-Time Collision Detection, 5.1.9).
std::pair<double, double> closestParameters(const Vec2& p0, const Vec2& d1, const Vec2& q0,
                                            const Vec2& d2) {
  const Vec2 r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  const double c = d1.dot(r), b = d1.dot(d2);
  const double denom = a * e - b * b;
  double s = denom > 1e-15 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return {s, t};
}

// The w in [lo, hi] with |k * w + h0| < r, as an interval (empty when lo >= hi).
void strip(double h0, double k, double r, double& lo, double& hi) {
  if (std::abs(k) < 1e-15) {
    if (!(std::abs(h0) < r)) hi = lo - 1.0;
    return;
  }
  double a = (-r - h0) / k, b = (r - h0) / k;
  if (a > b) std::swap(a, b);
  lo = std::max(lo, a);
  hi = std::min(hi, b);
}

}  // namespace

std::optional<double> firstEntry(const Vec2& from, const Vec2& dir, double length, const Vec2& c0,
                                 const Vec2& c1, double reach) {
  double best = kInfinity;
  for (const Vec2& c : {c0, c1}) {
    const Vec2 d = from - c;
    const double b = dir.dot(d), disc = b * b - (d.squaredNorm() - reach * reach);
    if (!(disc > 0.0)) continue;
    const double root = std::sqrt(disc);
    const double w1 = -b - root, w2 = -b + root;
    if (w2 > 0.0 && w1 < length) best = std::min(best, std::max(w1, 0.0));
  }
  const Vec2 side = c1 - c0;
  const double len = side.norm();
  if (len > 1e-12) {
    const Vec2 e = side / len, n(-e.y(), e.x());
    const Vec2 d = from - c0;
    double lo = 0.0, hi = length;
    strip(n.dot(d), n.dot(dir), reach, lo, hi);
    // Inside the rectangle along the side: the projection within (0, len).
    strip(e.dot(d) - 0.5 * len, e.dot(dir), 0.5 * len, lo, hi);
    if (lo < hi) best = std::min(best, lo);
  }
  if (!std::isfinite(best)) return std::nullopt;
  return best;
}

DependencyGraph::DependencyGraph(const Scenario& scenario, const Plan& plan) {
  const auto clockStart = std::chrono::steady_clock::now();
  const int n = static_cast<int>(plan.schedule.size());
  paths_.reserve(n);
  planned_.reserve(n);
  MotionIndex index(scenario.map.width(), scenario.map.height());
  std::vector<int> firstEntry(n);
  stretchBase_.resize(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    const Trajectory& tr = plan.schedule[i].trajectory;
    paths_.emplace_back(tr);
    planned_.emplace_back(tr, paths_.back());
    reach_.push_back(i < static_cast<int>(scenario.agents.size()) ? scenario.agents[i].radius
                                                                  : kDefaultRadius);
    // The stretches with arc length as time: each one indexed piece, found by place only.
    const ProgressPath& p = paths_.back();
    Trajectory byLength;
    for (int k = 0; k <= p.stretches(); ++k) {
      const int v = p.stretchVertex(k);
      byLength.points.push_back({p.start(v), p.vertex(v)});
    }
    firstEntry[i] = static_cast<int>(index.entries().size());
    index.add(i, byLength, reach_.back());
    stretchBase_[i + 1] = stretchBase_[i] + std::max(p.stretches(), 0);
  }
  const MotionIndex::Entry* entries = index.entries().data();
  // When each stretch is first entered and last left in the plan: two stretches whose times do
  // not overlap are ordered without looking closer.
  std::vector<double> enter(stretchBase_[n]), leave(stretchBase_[n]);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < paths_[i].stretches(); ++k) {
      enter[stretchBase_[i] + k] = planned_[i].arrive(paths_[i].start(paths_[i].stretchVertex(k)));
      leave[stretchBase_[i] + k] =
          planned_[i].depart(paths_[i].start(paths_[i].stretchVertex(k + 1)));
    }
  }
  deps_.reserve(64 * static_cast<std::size_t>(n));

  for (int i = 0; i < n; ++i) {
    const ProgressPath& pi = paths_[i];
    for (int m = 0; m < pi.stretches(); ++m) {
      const int va = pi.stretchVertex(m), vb = pi.stretchVertex(m + 1);
      const Vec2 a0 = pi.vertex(va), a1 = pi.vertex(vb);
      const double lenA = pi.start(vb) - pi.start(va);
      index.forEachAlong(
          a0, a1, reach_[i], lenA, -kInfinity, kInfinity, [&](const MotionIndex::Entry& e) {
            const int j = e.agent;
            if (j <= i || !std::isfinite(e.motion.t1))
              return;  // each pair once; rests are vertices
            const ProgressPath& pj = paths_[j];
            const int k = static_cast<int>(&e - entries) - firstEntry[j];
            const int wa = pj.stretchVertex(k), wb = pj.stretchVertex(k + 1);
            const Vec2 b0 = pj.vertex(wa), b1 = pj.vertex(wb);
            const double reach = reach_[i] + reach_[j] - kOrderTolerance;
            const auto [sa, sb] = closestParameters(a0, a1 - a0, b0, b1 - b0);
            const Vec2 pa = a0 + (a1 - a0) * sa, pb = b0 + (b1 - b0) * sb;
            if (!((pa - pb).squaredNorm() < reach * reach)) return;
            const int gi = stretchBase_[i] + m, gj = stretchBase_[j] + k;
            const double u = pi.start(va) + sa * lenA;
            const double v = pj.start(wa) + sb * (pj.start(wb) - pj.start(wa));
            const PlannedProgress& ti = planned_[i];
            const PlannedProgress& tj = planned_[j];
            bool iFirst;
            if (leave[gi] <= enter[gj]) {
              iFirst = true;
            } else if (leave[gj] <= enter[gi]) {
              iFirst = false;
            } else if (ti.depart(u) <= tj.arrive(v)) {
              iFirst = true;
            } else if (tj.depart(v) <= ti.arrive(u)) {
              iFirst = false;
            } else {
              ++undecided_;
              iFirst = ti.arrive(u) <= tj.arrive(v);
            }
            deps_.push_back(iFirst ? Dependency{i, j, m, k} : Dependency{j, i, k, m});
          });
    }
  }
  // Counting sort by follower stretch.
  offsets_.assign(stretchBase_[n] + 1, 0);
  for (const Dependency& d : deps_) ++offsets_[stretchBase_[d.follower] + d.followerStretch + 1];
  for (std::size_t g = 1; g < offsets_.size(); ++g) offsets_[g] += offsets_[g - 1];
  byStretch_.resize(deps_.size());
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t idx = 0; idx < deps_.size(); ++idx) {
    const Dependency& d = deps_[idx];
    byStretch_[fill[stretchBase_[d.follower] + d.followerStretch]++] = static_cast<int>(idx);
  }
  buildSeconds_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
}

double DependencyGraph::criticalPoint(const Dependency& d, double leaderProgress,
                                      double margin) const {
  const ProgressPath& lp = paths_[d.leader];
  const ProgressPath& fp = paths_[d.follower];
  const int la = lp.stretchVertex(d.leaderStretch), lb = lp.stretchVertex(d.leaderStretch + 1);
  const int fa = fp.stretchVertex(d.followerStretch), fb = fp.stretchVertex(d.followerStretch + 1);
  if (leaderProgress > lp.start(lb)) return kInfinity;
  const Vec2 c0 = lp.position(std::max(leaderProgress, lp.start(la)));
  const Vec2 c1 = lp.vertex(lb);
  const double lenB = fp.start(fb) - fp.start(fa);
  const Vec2 dir = (fp.vertex(fb) - fp.vertex(fa)) / lenB;
  const double reach = reach_[d.leader] + reach_[d.follower] - kOrderTolerance + margin;
  const std::optional<double> w = firstEntry(fp.vertex(fa), dir, lenB, c0, c1, reach);
  if (!w) return kInfinity;
  // A hair before the boundary, so that rounding never lands the disc inside.
  return fp.start(fa) + std::max(0.0, *w - 1e-9);
}

}  // namespace wfsim
