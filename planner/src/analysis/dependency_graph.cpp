#include "wfsim/dependency_graph.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "wfsim/collision.hpp"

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
  stretchBase_.resize(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    const Trajectory& tr = plan.schedule[i].trajectory;
    paths_.emplace_back(tr);
    planned_.emplace_back(tr, paths_.back());
    reach_.push_back(i < static_cast<int>(scenario.agents.size()) ? scenario.agents[i].radius
                                                                  : kDefaultRadius);
    stretchBase_[i + 1] = stretchBase_[i] + std::max(paths_.back().stretches(), 0);
  }
  // Every stretch in one flat table, so that a candidate pair reads one record each: its ends,
  // its progress at the start and its length, and when the plan first enters and last leaves it
  // (two stretches whose times do not overlap are ordered without looking closer).
  struct Stretch {
    Vec2 a0, a1;
    double s0, len, enter, leave;
    int robot, k;
  };
  const int total = stretchBase_[n];
  std::vector<Stretch> st(total);
  for (int i = 0; i < n; ++i) {
    const ProgressPath& p = paths_[i];
    for (int k = 0; k < p.stretches(); ++k) {
      const int va = p.stretchVertex(k), vb = p.stretchVertex(k + 1);
      st[stretchBase_[i] + k] = {p.vertex(va),
                                 p.vertex(vb),
                                 p.start(va),
                                 p.start(vb) - p.start(va),
                                 planned_[i].arrive(p.start(va)),
                                 planned_[i].depart(p.start(vb)),
                                 i,
                                 k};
    }
  }
  // A grid of the map's cells, each listing the stretches filed in it: a stretch is filed in the
  // cells whose square grown by its radius it crosses, and looked up in those grown by the other
  // robot's radius. Two discs within the sum of the radii have a point between them within each
  // radius of both, so they share that point's cell. Robots are taken from the last one down,
  // each looked up against the later ones only (each pair met once), then filed.
  const int width = scenario.map.width(), height = scenario.map.height();
  const CellBox box{0, 0, width - 1, height - 1};
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(width) * height);
  std::vector<int> seen(total, -1);
  // The pairs found by each query stretch gi, in found[foundStart[gi] .. foundEnd[gi]): the
  // other stretch, its bits inverted when it leads.
  std::vector<int> found, foundStart(total), foundEnd(total);
  found.reserve(64 * static_cast<std::size_t>(n));
  offsets_.assign(total + 1, 0);
  for (int i = n - 1; i >= 0; --i) {
    const PlannedProgress& ti = planned_[i];
    for (int gi = stretchBase_[i]; gi < stretchBase_[i + 1]; ++gi) {
      const Stretch& A = st[gi];
      foundStart[gi] = static_cast<int>(found.size());
      forEachCellAlong(A.a0, A.a1, reach_[i], box, [&](Cell c) {
        for (const int gj : cells[static_cast<std::size_t>(c.y) * width + c.x]) {
          if (seen[gj] == gi) continue;
          seen[gj] = gi;
          const Stretch& B = st[gj];
          const int j = B.robot;
          const double reach = reach_[i] + reach_[j] - kDependencyTolerance;
          const auto [sa, sb] = closestParameters(A.a0, A.a1 - A.a0, B.a0, B.a1 - B.a0);
          const Vec2 pa = A.a0 + (A.a1 - A.a0) * sa, pb = B.a0 + (B.a1 - B.a0) * sb;
          if (!((pa - pb).squaredNorm() < reach * reach)) continue;
          bool iFirst;
          if (A.leave <= B.enter) {
            iFirst = true;
          } else if (B.leave <= A.enter) {
            iFirst = false;
          } else {
            const double u = A.s0 + sa * A.len, v = B.s0 + sb * B.len;
            const PlannedProgress& tj = planned_[j];
            if (ti.depart(u) <= tj.arrive(v)) {
              iFirst = true;
            } else if (tj.depart(v) <= ti.arrive(u)) {
              iFirst = false;
            } else {
              ++undecided_;
              iFirst = ti.arrive(u) <= tj.arrive(v);
            }
          }
          found.push_back(iFirst ? gj : ~gj);
          ++offsets_[(iFirst ? gj : gi) + 1];
        }
      });
      foundEnd[gi] = static_cast<int>(found.size());
    }
    for (int gi = stretchBase_[i]; gi < stretchBase_[i + 1]; ++gi) {
      forEachCellAlong(st[gi].a0, st[gi].a1, reach_[i], box, [&](Cell c) {
        std::vector<int>& list = cells[static_cast<std::size_t>(c.y) * width + c.x];
        // The walk may visit a cell twice: file once.
        if (list.empty() || list.back() != gi) list.push_back(gi);
      });
    }
  }
  // Sorted by follower stretch (a counting sort), and within each by leader stretch: the executor
  // names the first of equally tight leaders, which is then the lowest one.
  for (std::size_t g = 1; g < offsets_.size(); ++g) offsets_[g] += offsets_[g - 1];
  std::vector<int> byFollower(found.size());
  {
    std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
    for (int gi = 0; gi < total; ++gi) {
      for (int q = foundStart[gi]; q < foundEnd[gi]; ++q) {
        const int gj = found[q];
        if (gj >= 0)
          byFollower[fill[gj]++] = gi;
        else
          byFollower[fill[gi]++] = ~gj;
      }
    }
  }
  std::vector<int>().swap(found);
  // Each stretch's robot, compact (the records are large and met in no order here).
  std::vector<int> robotOf(total);
  for (int i = 0; i < n; ++i)
    std::fill(robotOf.begin() + stretchBase_[i], robotOf.begin() + stretchBase_[i + 1], i);
  deps_.reserve(byFollower.size());
  for (int g = 0; g < total; ++g) {
    const auto first = byFollower.begin() + offsets_[g],
               last = byFollower.begin() + offsets_[g + 1];
    std::sort(first, last);
    const int f = robotOf[g], fk = g - stretchBase_[f];
    for (auto it = first; it != last; ++it) {
      const int l = robotOf[*it];
      deps_.push_back(Dependency{l, f, *it - stretchBase_[l], fk});
    }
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
  // On its stretch's end vertex the leader has left the stretch: the vertex is its next stretch's
  // (whose dependencies hold the robots it leads there), or its goal; either way a valid plan
  // keeps every robot this stretch leads within kContactTolerance of it there.
  if (leaderProgress >= lp.start(lb)) return kInfinity;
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
