#pragma once

// Independent collision oracle for tests: positions sampled densely over time, no closed forms.

#include <cmath>
#include <string>

#include "test_util.hpp"
#include "wfsim/grid_map.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim::testing {

struct SampledReport {
  double worstDepth = 0.0;  // deepest overlap seen between two agents, or agent and a wall
  std::string where;
};

inline SampledReport sampledCheck(const Scenario& s, const Plan& plan, double step = 0.01) {
  SampledReport report;
  double horizon = 0.0;
  for (const AgentPlan& a : plan.schedule) horizon = std::max(horizon, a.trajectory.endTime());
  const std::size_t n = plan.schedule.size();
  std::vector<Vec2> pos(n);
  for (double t = 0.0; t <= horizon + step; t += step) {
    for (std::size_t i = 0; i < n; ++i) pos[i] = plan.schedule[i].trajectory.positionAt(t);
    for (std::size_t i = 0; i < n; ++i) {
      const double ri = s.agents[i].radius;
      for (std::size_t j = i + 1; j < n; ++j) {
        const double depth = ri + s.agents[j].radius - (pos[i] - pos[j]).norm();
        if (depth > report.worstDepth) {
          report.worstDepth = depth;
          report.where =
              s.agents[i].name + " and " + s.agents[j].name + " at t = " + std::to_string(t);
        }
      }
      // Walls: the nearest point of each nearby blocked cell's square.
      const int cx = static_cast<int>(std::lround(pos[i].x())),
                cy = static_cast<int>(std::lround(pos[i].y()));
      for (int y = cy - 1; y <= cy + 1; ++y) {
        for (int x = cx - 1; x <= cx + 1; ++x) {
          if (!s.map.blocked({x, y})) continue;
          const Vec2 lo(x - 0.5, y - 0.5), hi(x + 0.5, y + 0.5);
          const double depth = ri - (pos[i] - pos[i].cwiseMax(lo).cwiseMin(hi)).norm();
          if (depth > report.worstDepth) {
            report.worstDepth = depth;
            report.where = s.agents[i].name + " and cell (" + std::to_string(x) + ", " +
                           std::to_string(y) + ") at t = " + std::to_string(t);
          }
        }
      }
    }
  }
  return report;
}

}  // namespace wfsim::testing
