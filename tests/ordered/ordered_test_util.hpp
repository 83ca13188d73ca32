#pragma once

// The instance the ordered-execution tests share.

#include "../sim/sim_test_util.hpp"

namespace wfsim::testing {

// Agent 0 drives along row 2 from x = 0 to 10; agent 1 goes down column 3, along row 4 and up
// column 7, so it crosses agent 0's path twice: first at (3, 2), where it passes first, then at
// (7, 2), where agent 0 passes first. Ordering the pair rather than the places would make the
// graph cyclic.
inline Scenario twoCrossings() {
  return openScenario(11, 5, {{{0, 2}, {10, 2}}, {{3, 0}, {7, 0}}});
}

inline Plan twoCrossingsPlan(const Scenario& s) {
  return planOf(s, {{{0, Vec2(0, 2)}, {0.5, Vec2(0, 2)}, {10.5, Vec2(10, 2)}},
                    {{0, Vec2(3, 0)}, {4, Vec2(3, 4)}, {8, Vec2(7, 4)}, {12, Vec2(7, 0)}}});
}

}  // namespace wfsim::testing
