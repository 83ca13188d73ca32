#pragma once

#include <compare>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "wfsim/geometry.hpp"

namespace wfsim {

// Cell (x, y) is the unit square centred at the integer point (x, y); x is the column, y the row,
// row 0 at the top (MovingAI convention).
struct Cell {
  int x = 0;
  int y = 0;
  auto operator<=>(const Cell&) const = default;
};

inline Vec2 centerOf(Cell c) {
  return Vec2(c.x, c.y);
}

// "(x, y)", as every message names a cell.
std::string toString(Cell c);

// The most cells a map may have (the inline and the MovingAI reader refuse more), so that a cell
// index always fits an int.
inline constexpr long long kMaxCells = 100'000'000;
// The most cells along one side.
inline constexpr int kMaxSide = 100'000;

class GridMap {
 public:
  GridMap() = default;
  // Throws InputError when the size is negative or above kMaxCells.
  GridMap(int width, int height);
  // Takes the blocked mask row by row (width * height entries, nonzero = blocked).
  GridMap(int width, int height, std::vector<std::uint8_t> blocked);

  int width() const { return width_; }
  int height() const { return height_; }
  int cellCount() const { return width_ * height_; }

  bool inBounds(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  // Out-of-bounds cells count as blocked.
  bool blocked(Cell c) const { return !inBounds(c) || blocked_[index(c)] != 0; }
  bool free(Cell c) const { return !blocked(c); }
  void setBlocked(Cell c, bool value) { blocked_[index(c)] = value ? 1 : 0; }

  // Never overflows: width * height <= kMaxCells < INT_MAX.
  int index(Cell c) const { return c.y * width_ + c.x; }
  Cell cellAt(int index) const { return {index % width_, index / width_}; }

  const std::vector<std::uint8_t>& blockedMask() const { return blocked_; }
  int freeCellCount() const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> blocked_;
};

// MovingAI .map: "type octile", "height H", "width W", "map", then H rows of W characters.
GridMap parseMovingAiMap(std::istream& in, const std::string& fileName);
GridMap loadMovingAiMap(const std::filesystem::path& path);
void writeMovingAiMap(std::ostream& out, const GridMap& map);

}  // namespace wfsim
