#include "goal_distances.hpp"

#include <algorithm>

namespace wfsim::lifelong {

GoalDistances::GoalDistances(const discrete::GridGraph& graph, std::size_t budgetBytes)
    : graph_(graph), budget_(budgetBytes), free_(graph.cells(), -1) {
  for (int c = 0; c < graph.cells(); ++c) {
    if (graph.free(c)) free_[c] = freeCount_++;
  }
}

GoalDistances::Table& GoalDistances::find(int goal) {
  auto it = tables_.find(goal);
  if (it == tables_.end()) {
    if (bytes() + tableBytes() > budget_) evict();
    Table& t = tables_[goal];
    t.d.assign(static_cast<std::size_t>(freeCount_), kUnreachable);
    queue_.clear();
    queue_.push_back(goal);
    t.d[free_[goal]] = 0;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int c = queue_[head];
      const Dist next = std::min<int>(t.d[free_[c]] + 1, kFarthest);
      for (int k = 0; k < 4; ++k) {
        const int n = graph_.next(c, k);
        if (n < 0 || t.d[free_[n]] != kUnreachable) continue;
        t.d[free_[n]] = next;
        queue_.push_back(n);
      }
    }
    ++built_;
    it = tables_.find(goal);
  }
  it->second.lastUse = ++clock_;
  return it->second;
}

const GoalDistances::Dist* GoalDistances::hold(int goal) {
  Table& t = find(goal);
  ++t.holders;
  return t.d.data();
}

void GoalDistances::release(int goal) {
  auto it = tables_.find(goal);
  if (it != tables_.end() && it->second.holders > 0) --it->second.holders;
}

const GoalDistances::Dist* GoalDistances::peek(int goal) {
  return find(goal).d.data();
}

// Drops the least recently used tables no robot holds, down to nine tenths of the budget.
void GoalDistances::evict() {
  std::vector<std::pair<long long, int>> idle;
  for (const auto& [goal, t] : tables_) {
    if (t.holders == 0) idle.push_back({t.lastUse, goal});
  }
  std::sort(idle.begin(), idle.end());
  for (const auto& [use, goal] : idle) {
    if (bytes() + tableBytes() <= budget_ / 10 * 9) break;
    tables_.erase(goal);
  }
}

}  // namespace wfsim::lifelong
