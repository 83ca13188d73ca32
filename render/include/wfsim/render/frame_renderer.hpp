#pragma once

#include <memory>

#include "wfsim/lifelong.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/render/frame_state.hpp"
#include "wfsim/render/image.hpp"
#include "wfsim/render/view.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim_result.hpp"

namespace wfsim::render {

// Draws frames of one execution. The static layer (map, starts and goals, each robot's path
// ahead, the legend) is drawn into a texture and redrawn only when the robots have moved less
// than their radius since: the travelled part of a path then stays under its robot. Each frame
// adds the robots, contact markers, labels, the status line and the list of contacts so far.
// With ViewOptions::follow the view moves every frame, so everything is drawn every frame.
// The scenario, plan and contacts must outlive the renderer; the schedule in scenario order.
class FrameRenderer {
 public:
  FrameRenderer(const Scenario& scenario, const Plan& plan, const sim::SimResult* contacts,
                int width, int height, const ViewOptions& options = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // A lifelong run's task log (readTaskLog; it must outlive the renderer): from now on frames
  // drawn by time show its waiting pickups and pending deliveries, the robots carrying a load and
  // the count delivered; parking endpoints replace starts and goals.
  void setTaskLog(const std::vector<TaskRecord>& log);

  int width() const;
  int height() const;
  // The view of the last frame drawn (before the first, of the first frame at t = 0).
  const ViewTransform& view() const;

  // The frame at time t: RGBA8, top row first, width * height * 4 bytes, valid until the next
  // call.
  const std::uint8_t* render(double t);
  Image renderImage(double t);
  // The frame showing `state` (robots in scenario order) instead of the plan's state at state.t;
  // the static layer still follows the plan at state.t. For tests and callers with their own
  // state (held robots, for example).
  const std::uint8_t* render(const FrameState& state);
  Image renderImage(const FrameState& state);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wfsim::render
