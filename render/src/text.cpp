#include "text.hpp"

#include <vector>

#include "font.hpp"

namespace wfsim::render {
namespace {

// Each glyph sits at (1, 1) in an 8x10 cell; 16 cells a row; the halo set follows below.
constexpr int kCellW = 8, kCellH = 10, kColumns = 16;
constexpr int kGlyphs = font::kLast - font::kFirst + 1;
constexpr int kRows = (kGlyphs + kColumns - 1) / kColumns;
constexpr int kAtlasW = kCellW * kColumns, kAtlasH = 2 * kCellH * kRows;

}  // namespace

TextPainter::TextPainter() {
  std::vector<std::uint8_t> alpha(kAtlasW * kAtlasH, 0);
  for (int g = 0; g < kGlyphs; ++g) {
    const char c = static_cast<char>(font::kFirst + g);
    const int cx = (g % kColumns) * kCellW, cy = (g / kColumns) * kCellH;
    for (int y = 0; y < kCellH; ++y) {
      for (int x = 0; x < kCellW; ++x) {
        const bool on = font::pixel(c, x - 1, y - 1);
        bool near = false;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) near = near || font::pixel(c, x - 1 + dx, y - 1 + dy);
        }
        alpha[(cy + y) * kAtlasW + cx + x] = on ? 255 : 0;
        alpha[(cy + kRows * kCellH + y) * kAtlasW + cx + x] = near ? 255 : 0;
      }
    }
  }
  glBindTexture(GL_TEXTURE_2D, atlas_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, kAtlasW, kAtlasH, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
               alpha.data());
}

int TextPainter::width(const std::string& text, int scale) {
  return text.empty() ? 0 : (static_cast<int>(text.size()) * font::kAdvance - 1) * scale;
}

void TextPainter::text(TexturedBatch& glyphs, TexturedBatch* halos, const std::string& text, int x,
                       int y, int scale, Rgba color, Rgba halo) const {
  int pen = x;
  for (char ch : text) {
    int g = static_cast<unsigned char>(ch) - font::kFirst;
    if (g < 0 || g >= kGlyphs) g = '?' - font::kFirst;
    if (ch != ' ') {
      const int cx = (g % kColumns) * kCellW, cy = (g / kColumns) * kCellH;
      const double x0 = pen - scale, y0 = y - scale;
      const double x1 = x0 + kCellW * scale, y1 = y0 + kCellH * scale;
      const double u0 = double(cx) / kAtlasW, u1 = double(cx + kCellW) / kAtlasW;
      const double v0 = double(cy) / kAtlasH, v1 = double(cy + kCellH) / kAtlasH;
      glyphs.quad(x0, y0, x1, y1, u0, v0, u1, v1, color);
      if (halos) halos->quad(x0, y0, x1, y1, u0, v0 + 0.5, u1, v1 + 0.5, halo);
    }
    pen += font::kAdvance * scale;
  }
}

}  // namespace wfsim::render
