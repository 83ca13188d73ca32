#include "wfsim/dependency_graph.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "wfsim/motion_index.hpp"

namespace wfsim {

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
    vertices_.push_back(pts[i].p);
    at_.push_back(at_.back() + len);
    // A jump (no time) is refused by the validator before anything is executed.
    speed_.push_back(span > 0.0 ? len / span : kInfinity);
  }
}

int ProgressPath::segmentAt(double s) const {
  if (speed_.empty()) return -1;
  const auto it = std::upper_bound(at_.begin(), at_.end(), s);
  const int m = static_cast<int>(it - at_.begin()) - 1;
  return std::clamp(m, 0, segments() - 1);
}

Vec2 ProgressPath::position(double s) const {
  if (speed_.empty() || s <= 0.0) return vertices_.front();
  if (s >= length()) return vertices_.back();
  const int m = segmentAt(s);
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

double PlannedProgress::at(double t) const {
  if (t <= t_.front()) return s_.front();
  if (t >= t_.back()) return s_.back();
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t b = static_cast<std::size_t>(it - t_.begin()), a = b - 1;
  if (s_[a] == s_[b]) return s_[a];
  return s_[a] + (s_[b] - s_[a]) * ((t - t_[a]) / (t_[b] - t_[a]));
}

double PlannedProgress::arrive(double s) const {
  const auto it = std::lower_bound(s_.begin(), s_.end(), s);
  if (it == s_.end()) return kInfinity;
  const std::size_t b = static_cast<std::size_t>(it - s_.begin());
  if (b == 0 || s_[b] == s) return t_[b];
  const std::size_t a = b - 1;
  return t_[a] + (t_[b] - t_[a]) * ((s - s_[a]) / (s_[b] - s_[a]));
}

double PlannedProgress::depart(double s) const {
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  if (it == s_.end()) return kInfinity;
  const std::size_t b = static_cast<std::size_t>(it - s_.begin());
  if (b == 0) return t_.front();
  const std::size_t a = b - 1;
  return t_[a] + (t_[b] - t_[a]) * ((s - s_[a]) / (s_[b] - s_[a]));
}

double PlannedProgress::nextKnotAfter(double t) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  return it == t_.end() ? kInfinity : *it;
}

double PlannedProgress::timeAt(double s, double t) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  if (it == t_.begin() || it == t_.end()) return t;
  const std::size_t b = static_cast<std::size_t>(it - t_.begin()), a = b - 1;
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
  for (int i = 0; i < n; ++i) {
    const Trajectory& tr = plan.schedule[i].trajectory;
    paths_.emplace_back(tr);
    planned_.emplace_back(tr, paths_.back());
    reach_.push_back(i < static_cast<int>(scenario.agents.size()) ? scenario.agents[i].radius
                                                                  : kDefaultRadius);
    // The path with arc length as time: each segment is one indexed piece, found by place only.
    Trajectory byLength;
    const ProgressPath& p = paths_.back();
    for (int m = 0; m <= p.segments(); ++m) byLength.points.push_back({p.start(m), p.vertex(m)});
    index.add(i, byLength, reach_.back());
  }
  bySegment_.resize(n);
  for (int i = 0; i < n; ++i) bySegment_[i].resize(std::max(paths_[i].segments(), 0));

  for (int i = 0; i < n; ++i) {
    const ProgressPath& pi = paths_[i];
    for (int m = 0; m < pi.segments(); ++m) {
      const Vec2 a0 = pi.vertex(m), a1 = pi.vertex(m + 1);
      const double lenA = pi.start(m + 1) - pi.start(m);
      index.forEachAlong(
          a0, a1, reach_[i], lenA, -kInfinity, kInfinity, [&](const MotionIndex::Entry& e) {
            const int j = e.agent;
            if (j <= i || !std::isfinite(e.motion.t1))
              return;  // each pair once; rests are vertices
            const ProgressPath& pj = paths_[j];
            const int k = pj.segmentAt(e.motion.t0);
            const Vec2 b0 = pj.vertex(k), b1 = pj.vertex(k + 1);
            const double reach = reach_[i] + reach_[j] - kOrderTolerance;
            const auto [sa, sb] = closestParameters(a0, a1 - a0, b0, b1 - b0);
            const Vec2 pa = a0 + (a1 - a0) * sa, pb = b0 + (b1 - b0) * sb;
            if (!((pa - pb).norm() < reach)) return;
            const double u = pi.start(m) + sa * lenA;
            const double v = pj.start(k) + sb * (pj.start(k + 1) - pj.start(k));
            const PlannedProgress& ti = planned_[i];
            const PlannedProgress& tj = planned_[j];
            bool iFirst;
            if (ti.depart(u) <= tj.arrive(v)) {
              iFirst = true;
            } else if (tj.depart(v) <= ti.arrive(u)) {
              iFirst = false;
            } else {
              ++undecided_;
              iFirst = ti.arrive(u) <= tj.arrive(v);
            }
            const Dependency d = iFirst ? Dependency{i, j, m, k} : Dependency{j, i, k, m};
            bySegment_[d.follower][d.followerSegment].push_back(static_cast<int>(deps_.size()));
            deps_.push_back(d);
          });
    }
  }
  buildSeconds_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
}

double DependencyGraph::criticalPoint(const Dependency& d, double leaderProgress) const {
  const ProgressPath& lp = paths_[d.leader];
  const ProgressPath& fp = paths_[d.follower];
  const int m = d.leaderSegment, k = d.followerSegment;
  if (leaderProgress > lp.start(m + 1)) return kInfinity;
  const Vec2 c0 = lp.position(std::max(leaderProgress, lp.start(m)));
  const Vec2 c1 = lp.vertex(m + 1);
  const double lenB = fp.start(k + 1) - fp.start(k);
  const Vec2 dir = (fp.vertex(k + 1) - fp.vertex(k)) / lenB;
  const double reach = reach_[d.leader] + reach_[d.follower] - kOrderTolerance;
  const std::optional<double> w = firstEntry(fp.vertex(k), dir, lenB, c0, c1, reach);
  if (!w) return kInfinity;
  // A hair before the boundary, so that rounding never lands the disc inside.
  return fp.start(k) + std::max(0.0, *w - 1e-9);
}

}  // namespace wfsim
