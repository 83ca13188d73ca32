#include "wfsim/trajectory.hpp"

#include <algorithm>
#include <charconv>

namespace wfsim {

std::string beyondTimeRange(const std::string& what, double t) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, t);
  return what + " = " + std::string(text, ec == std::errc() ? end : text) +
         " is beyond the model's time range (at most 1e9)";
}

Vec2 Trajectory::positionAt(double t) const {
  if (points.empty()) return Vec2::Zero();
  if (t <= points.front().t) return points.front().p;
  if (t >= points.back().t) return points.back().p;
  auto it = std::upper_bound(points.begin(), points.end(), t,
                             [](double value, const Waypoint& w) { return value < w.t; });
  const Waypoint& b = *it;
  const Waypoint& a = *(it - 1);
  const double span = b.t - a.t;
  if (span <= 0.0) return b.p;
  return a.p + (b.p - a.p) * ((t - a.t) / span);
}

double Trajectory::arrivalTime() const {
  if (points.empty()) return 0.0;
  std::size_t i = points.size() - 1;
  while (i > 0 && points[i - 1].p == points.back().p) --i;
  return points[i].t;
}

void Trajectory::simplify() {
  if (points.size() < 3) return;
  std::vector<Waypoint> kept{points.front()};
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Waypoint& a = kept.back();
    const Waypoint& m = points[i];
    const Waypoint& b = points[i + 1];
    const double span = b.t - a.t;
    const bool onLine =
        span > 0.0 && (a.p + (b.p - a.p) * ((m.t - a.t) / span) - m.p).norm() < 1e-12;
    if (!onLine) kept.push_back(m);
  }
  kept.push_back(points.back());
  points = std::move(kept);
}

std::vector<Motion> motionsOf(const Trajectory& trajectory, double horizon) {
  std::vector<Motion> motions;
  const auto& pts = trajectory.points;
  if (pts.empty()) return motions;
  motions.reserve(pts.size());
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double span = pts[i + 1].t - pts[i].t;
    if (span <= 0.0) continue;  // a jump; the validator reports it as too fast
    motions.push_back({pts[i].t, pts[i + 1].t, pts[i].p, (pts[i + 1].p - pts[i].p) / span});
  }
  if (horizon > pts.back().t)
    motions.push_back({pts.back().t, horizon, pts.back().p, Vec2::Zero()});
  return motions;
}

}  // namespace wfsim
