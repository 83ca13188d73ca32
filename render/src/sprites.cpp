#include "sprites.hpp"

#include <algorithm>
#include <cmath>

#include "font.hpp"
#include "wfsim/render/style.hpp"

namespace wfsim::render {
DiscSprite::DiscSprite(double pixelRadius) {
  // Sized so a texel is a screen pixel for the usual robot: bilinear sampling then costs llvmpipe
  // half of what trilinear mipmapping does, and discs a little larger or smaller stay smooth.
  size_ = std::clamp(2 * static_cast<int>(std::ceil(pixelRadius + kPad)), 8, 512);
  radius_ = std::min(pixelRadius, size_ / 2.0 - kPad);
  std::vector<std::uint8_t> alpha(static_cast<std::size_t>(size_) * size_);
  for (int y = 0; y < size_; ++y) {
    for (int x = 0; x < size_; ++x) {
      int inside = 0;
      for (int sy = 0; sy < 4; ++sy) {
        for (int sx = 0; sx < 4; ++sx) {
          const double px = x + (sx + 0.5) / 4 - size_ / 2.0;
          const double py = y + (sy + 0.5) / 4 - size_ / 2.0;
          inside += px * px + py * py <= radius_ * radius_;
        }
      }
      alpha[y * size_ + x] = static_cast<std::uint8_t>(std::lround(inside * 255.0 / 16));
    }
  }
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, size_, size_, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
               alpha.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void DiscSprite::disc(TexturedBatch& batch, const Vec2& center, double radius, Rgba color) const {
  const double half = radius * (size_ / 2.0) / radius_;
  batch.quad(center.x() - half, center.y() - half, center.x() + half, center.y() + half, 0, 0, 1, 1,
             color);
}

LabelAtlas::LabelAtlas(const std::vector<std::string>& labels, int scale) {
  // A label is its glyphs with a one-font-pixel halo around them.
  height_ = (font::kGlyphHeight + 2) * scale;
  atlasW_ = 1024;
  int x = 0, y = 0;
  for (const std::string& text : labels) {
    const int w = std::min(atlasW_, (static_cast<int>(text.size()) * font::kAdvance + 1) * scale);
    if (x + w > atlasW_) x = 0, y += height_;
    entries_.push_back({x, y, w});
    x += w;
  }
  atlasH_ = std::max(1, y + height_);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(atlasW_) * atlasH_ * 4, 0);
  const int cols = font::kAdvance * 64 + 2, rows = font::kGlyphHeight + 2;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::string& text = labels[i];
    const Entry& e = entries_[i];
    // Font pixel (fx, fy) of the label, in font pixels with the halo border at 0.
    auto on = [&](int fx, int fy) {
      const int gx = fx - 1, gy = fy - 1;
      if (gx < 0 || gy < 0 || gx >= cols || gy >= rows) return false;
      const int g = gx / font::kAdvance;
      return g < static_cast<int>(text.size()) && font::pixel(text[g], gx % font::kAdvance, gy);
    };
    for (int py = 0; py < height_; ++py) {
      for (int px = 0; px < e.w; ++px) {
        const int fx = px / scale, fy = py / scale;
        bool halo = false;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) halo = halo || on(fx + dx, fy + dy);
        }
        const Rgba c = on(fx, fy) ? kTextColor : (halo ? kHaloColor : Rgba{0, 0, 0, 0});
        std::uint8_t* p = &rgba[((e.y + py) * static_cast<std::size_t>(atlasW_) + e.x + px) * 4];
        p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
      }
    }
  }
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, atlasW_, atlasH_, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               rgba.data());
}

void LabelAtlas::label(TexturedBatch& batch, int i, int x, int y) const {
  const Entry& e = entries_[i];
  batch.quad(x, y, x + e.w, y + height_, double(e.x) / atlasW_, double(e.y) / atlasH_,
             double(e.x + e.w) / atlasW_, double(e.y + height_) / atlasH_,
             Rgba{255, 255, 255, 255});
}

}  // namespace wfsim::render
