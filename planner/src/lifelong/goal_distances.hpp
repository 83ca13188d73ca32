#pragma once

// Breadth-first distances to goal cells for lifelong planning: one table per goal, built when a
// robot first heads there, kept while any robot heads there and, within a memory budget, after
// (the least recently used first to go). Tables are indexed by free cell (the blocked ones take
// no room) and hold 16-bit steps, so that a warehouse's 25,000 goals fit in 2 GB.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "discrete/grid_graph.hpp"

namespace wfsim::lifelong {

class GoalDistances {
 public:
  using Dist = std::uint16_t;
  static constexpr Dist kUnreachable = 0xFFFF;
  // Farther than this counts as this far (only maps of more than 65,534 free cells come there).
  static constexpr Dist kFarthest = 0xFFFE;

  GoalDistances(const discrete::GridGraph& graph, std::size_t budgetBytes);

  // The table of `goal` (a free cell), built if need be; a robot heading there holds it, so that
  // it stays. The pointer stays valid while the table is held.
  const Dist* hold(int goal);
  void release(int goal);
  // The table of `goal` for a moment: valid until the next call of hold or peek.
  const Dist* peek(int goal);

  // Steps from `cell` to the table's goal; -1 where it cannot be reached.
  int at(const Dist* table, int cell) const {
    const Dist d = table[free_[cell]];
    return d == kUnreachable ? -1 : d;
  }

  long long built() const { return built_; }
  std::size_t bytes() const { return tables_.size() * tableBytes(); }

 private:
  struct Table {
    std::vector<Dist> d;
    int holders = 0;
    long long lastUse = 0;
  };

  Table& find(int goal);
  std::size_t tableBytes() const { return static_cast<std::size_t>(freeCount_) * sizeof(Dist); }
  void evict();

  const discrete::GridGraph& graph_;
  std::size_t budget_;
  std::vector<int> free_;  // cell -> free index, -1 when blocked
  int freeCount_ = 0;
  std::unordered_map<int, Table> tables_;
  std::vector<int> queue_;
  long long clock_ = 0;
  long long built_ = 0;
};

}  // namespace wfsim::lifelong
