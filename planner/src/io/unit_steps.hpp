#pragma once

// The compact form of a trajectory of unit steps (a lifelong PIBT run's): one string
// "steps of T from X,Y: R5 W3 D2 ..." where each token is a move repeated N times, one step of T
// time units each (R: x + 1, L: x - 1, D: y + 1, U: y - 1, W: wait). A 10,000-robot run of 5,000
// steps is about a tenth of its waypoint list.

#include <optional>
#include <string>
#include <string_view>

#include "wfsim/trajectory.hpp"

namespace wfsim {

// The compact form when every waypoint of `tr` lies on a cell centre at a whole number of steps
// from 0 and every piece moves one cell per step along an axis or waits; nothing otherwise.
std::optional<std::string> unitStepText(const Trajectory& tr, double step);

// The trajectory (its corners and waits) of a compact form; nothing when `text` is not one.
std::optional<Trajectory> parseUnitSteps(std::string_view text);

}  // namespace wfsim
