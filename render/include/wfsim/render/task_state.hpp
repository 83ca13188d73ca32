#pragma once

// What a frame of a lifelong run shows of its tasks: pickups waiting, deliveries pending, the
// robots carrying a load, the count delivered. No GL involved, so it is tested on its own.

#include <vector>

#include "wfsim/lifelong.hpp"
#include "wfsim/render/frame_state.hpp"
#include "wfsim/scenario.hpp"

namespace wfsim::render {

// Adds the tasks at state.t to `state`: a task released and not yet picked up (or never) is a
// pickup marker; picked up and not yet delivered, a delivery marker of its robot, which carries
// it. The log is by task in scenario order (readTaskLog); a shorter log is bad input.
void addTaskState(FrameState& state, const Scenario& scenario, const std::vector<TaskRecord>& log);

}  // namespace wfsim::render
