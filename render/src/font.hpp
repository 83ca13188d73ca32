#pragma once

// A built-in 5x7 bitmap font for printable ASCII, so labels need no font library.

namespace wfsim::render::font {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kAdvance = 6;  // glyph plus one column of spacing
inline constexpr int kFirst = 32;   // ' '
inline constexpr int kLast = 126;   // '~'

// True when pixel (x, y) of the glyph for c is set (y = 0 is the top row). Characters outside
// the printable range draw as '?'.
bool pixel(char c, int x, int y);

}  // namespace wfsim::render::font
