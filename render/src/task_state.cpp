#include "wfsim/render/task_state.hpp"

#include "wfsim/errors.hpp"

namespace wfsim::render {

void addTaskState(FrameState& state, const Scenario& scenario, const std::vector<TaskRecord>& log) {
  if (log.size() != scenario.tasks.size()) {
    throw InputError("task log", "has " + std::to_string(log.size()) + " tasks, the scenario " +
                                     std::to_string(scenario.tasks.size()));
  }
  const double t = state.t;
  const int robots = static_cast<int>(state.robots.size());
  state.haveTasks = true;
  state.taskCount = static_cast<int>(log.size());
  state.delivered = 0;
  state.tasks.clear();
  for (std::size_t i = 0; i < log.size(); ++i) {
    const Task& task = scenario.tasks[i];
    const TaskRecord& r = log[i];
    const bool pickedUp = r.robot >= 0 && r.pickedUp >= 0.0 && t >= r.pickedUp;
    const bool delivered = r.robot >= 0 && r.delivered >= 0.0 && t >= r.delivered;
    if (delivered) {
      ++state.delivered;
    } else if (pickedUp) {
      state.tasks.push_back({task.delivery, false, r.robot});
      if (r.robot < robots) state.robots[r.robot].carrying = true;
    } else if (t >= task.release) {
      state.tasks.push_back({task.pickup, true, r.robot});
    }
  }
}

}  // namespace wfsim::render
