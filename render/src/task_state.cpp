#include "wfsim/render/task_state.hpp"

#include "wfsim/errors.hpp"

namespace wfsim::render {

void addTaskState(FrameState& state, const Scenario& scenario, const std::vector<TaskRecord>& log) {
  if (log.size() < scenario.tasks.size() && !scenario.lorr) {
    throw InputError("task log", "has " + std::to_string(log.size()) + " tasks, the scenario " +
                                     std::to_string(scenario.tasks.size()));
  }
  const double t = state.t;
  const int robots = static_cast<int>(state.robots.size());
  state.haveTasks = true;
  state.taskCount = static_cast<int>(log.size());
  state.delivered = 0;
  state.tasks.clear();
  for (const TaskRecord& r : log) {
    if (r.task < 0 || r.task >= static_cast<int>(scenario.tasks.size())) continue;
    const Task& task = taskOf(scenario, r);
    // The errands reached by t; the task is shown at its next one.
    std::size_t done = 0;
    while (r.robot >= 0 && done < r.reached.size() && t >= r.reached[done]) ++done;
    if (done == task.errands.size()) {
      ++state.delivered;
    } else if (done > 0) {
      state.tasks.push_back({task.errands[done], false, r.robot});
      if (r.robot < robots) state.robots[r.robot].carrying = true;
    } else if (t >= r.released && r.released >= 0.0) {
      state.tasks.push_back({task.errands.front(), true, r.robot});
    }
  }
}

}  // namespace wfsim::render
