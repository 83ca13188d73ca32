#pragma once

#include "wfsim/render/image.hpp"

namespace wfsim::render {

// The colour scheme. Starts and goals follow the paper's Fig. 1: dark blue and light green.
inline constexpr Rgba kCanvasColor{214, 218, 224, 255};  // outside the map
inline constexpr Rgba kFreeColor{250, 250, 247, 255};    // an empty cell
inline constexpr Rgba kGridColor{226, 228, 230, 255};    // thin cell borders
inline constexpr Rgba kBlockedColor{50, 54, 64, 255};    // an obstacle
inline constexpr Rgba kStartColor{24, 48, 138, 255};     // dark blue
inline constexpr Rgba kGoalColor{158, 228, 148, 255};    // light green
inline constexpr Rgba kContactColor{228, 24, 28, 255};   // a robot in contact, and the marker
inline constexpr Rgba kOutlineColor{28, 30, 36, 255};    // the rim of every robot
inline constexpr Rgba kWaitColor{255, 150, 0, 255};      // the ring around a waiting robot
inline constexpr Rgba kTextColor{20, 22, 28, 255};
inline constexpr Rgba kHaloColor{255, 255, 255, 220};  // behind labels, for legibility

// Robot i's colour: hues spread by the golden angle, keeping clear of the red reserved for
// contacts. Opaque.
Rgba robotColor(int i);

}  // namespace wfsim::render
