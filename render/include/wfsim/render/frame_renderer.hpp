#pragma once

#include <memory>

#include "wfsim/plan.hpp"
#include "wfsim/render/image.hpp"
#include "wfsim/render/view.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim/simulator.hpp"

namespace wfsim::render {

// Draws frames of one execution. The static layer (map, starts, goals, planned paths) is drawn
// once into a texture; each frame adds the robots, contact markers, labels and the status line.
// The scenario, plan and contacts must outlive the renderer; the schedule in scenario order.
class FrameRenderer {
 public:
  FrameRenderer(const Scenario& scenario, const Plan& plan, const sim::SimResult* contacts,
                int width, int height);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  int width() const;
  int height() const;
  const ViewTransform& view() const;

  // The frame at time t: RGBA8, top row first, width * height * 4 bytes, valid until the next
  // call.
  const std::uint8_t* render(double t);
  Image renderImage(double t);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wfsim::render
