#pragma once

#include <string>

#include "wfsim/render/image.hpp"

namespace wfsim::render {

// The colour scheme. Starts and goals follow the paper's Fig. 1: dark blue and light green.
inline constexpr Rgba kCanvasColor{214, 218, 224, 255};  // outside the map
inline constexpr Rgba kFreeColor{250, 250, 247, 255};    // an empty cell
inline constexpr Rgba kGridColor{226, 228, 230, 255};    // thin cell borders
inline constexpr Rgba kBlockedColor{50, 54, 64, 255};    // an obstacle
inline constexpr Rgba kStartColor{24, 48, 138, 255};     // dark blue
inline constexpr Rgba kGoalColor{158, 228, 148, 255};    // light green
// Toned down once used: a start its robot has left, a goal its robot has reached.
inline constexpr Rgba kStartUsedColor{194, 200, 220, 255};
inline constexpr Rgba kGoalUsedColor{213, 241, 207, 255};
inline constexpr Rgba kContactColor{228, 24, 28, 255};  // a robot in contact, and the marker
inline constexpr Rgba kOutlineColor{28, 30, 36, 255};   // the rim of every robot
inline constexpr Rgba kWaitColor{255, 150, 0, 255};     // the ring around a waiting robot
inline constexpr Rgba kHeldColor{150, 40, 200, 255};    // a robot held for another one
inline constexpr Rgba kFollowColor{20, 22, 28, 255};    // the ring around the followed robot
inline constexpr Rgba kPanelColor{255, 255, 255, 225};  // behind the contact list
// Lifelong runs: a load (a waiting pickup, and the square on a robot carrying one), and the
// parking endpoints, drawn instead of starts and goals.
inline constexpr Rgba kLoadColor{176, 98, 18, 255};  // cardboard brown
inline constexpr Rgba kParkingColor{206, 214, 236, 255};
inline constexpr Rgba kTextColor{20, 22, 28, 255};
inline constexpr Rgba kHaloColor{255, 255, 255, 220};  // behind labels, for legibility

// Robot i's colour: hues spread by the golden angle, keeping clear of the red reserved for
// contacts. Opaque.
Rgba robotColor(int i);

// Robot i's label: the number its name ends in ("agent12" -> "12"), else the name itself (its
// first 8 characters), else the index.
std::string robotLabel(const std::string& name, int index);

}  // namespace wfsim::render
