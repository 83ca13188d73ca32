#include "wfsim/render/frame_renderer.hpp"

// glBlendFuncSeparate is GL 1.4: libOSMesa exports it, gl.h declares it only on request.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "draw_batch.hpp"
#include "font.hpp"
#include "gl_texture.hpp"
#include "sprites.hpp"
#include "text.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/render/frame_state.hpp"
#include "wfsim/render/offscreen_context.hpp"
#include "wfsim/render/style.hpp"

namespace wfsim::render {
namespace {

constexpr int kMinSize = 16, kMaxSize = 8192;

// A robot's label: the number its name ends in ("agent12" -> "12"), else the name itself.
std::string labelOf(const std::string& name, int index) {
  std::size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
  if (digits < name.size()) return name.substr(digits);
  if (name.empty()) return std::to_string(index);
  return name.substr(0, 8);
}

Rgba withAlpha(Rgba c, double alpha) {
  c.a = static_cast<std::uint8_t>(std::lround(std::clamp(alpha, 0.0, 1.0) * 255.0));
  return c;
}

Rgba mix(Rgba a, Rgba b, double t) {
  auto m = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (y - x) * t));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), m(a.a, b.a)};
}

std::string algorithmOf(const Plan& plan) {
  if (const StatValue* v = plan.stats.find("algorithm")) {
    if (const auto* s = std::get_if<std::string>(v)) return *s;
  }
  return "plan";
}

struct Box {
  int x0, y0, x1, y1;
};

}  // namespace

struct FrameRenderer::Impl {
  Impl(const Scenario& s, const Plan& p, const sim::SimResult* c, int w, int h)
      : scenario(s), plan(p), contacts(c), context(makeOffscreenContext(w, h)) {}

  const Scenario& scenario;
  const Plan& plan;
  const sim::SimResult* contacts;
  // Declared before every GL object, so the context outlives them.
  std::unique_ptr<OffscreenContext> context;
  ViewTransform view;
  int hudScale = 1;
  int hudHeight = 0;
  int labelScale = 1;
  bool drawLabels = true;
  std::string algorithm;
  std::vector<std::string> labels;
  std::vector<Rgba> colors;
  std::unique_ptr<TextPainter> text;
  std::unique_ptr<DiscSprite> discs;
  std::unique_ptr<LabelAtlas> labelAtlas;
  std::unique_ptr<GlTexture> background;
  ShapeBatch shapes;
  TexturedBatch restore, sprites, labelQuads, glyphs;
  // Pixel boxes drawn over the background last frame: only they are restored, since a full-frame
  // copy costs more than everything else in a frame.
  std::vector<Box> dirty;
  bool fullRedraw = true;

  int width() const { return context->width(); }
  int height() const { return context->height(); }

  void setUpGl() const {
    glViewport(0, 0, width(), height());
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    // Pixel coordinates, y down: row 0 of the picture is the top.
    glOrtho(0, width(), height(), 0, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    // Blend colour, keep the destination's alpha at 1: the frame stays opaque.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }

  double radiusPx(int i) const { return scenario.agents[i].radius * view.scale; }

  // Map, starts, goals and planned paths: drawn once, then copied into a texture.
  void drawStaticLayer() {
    glClearColor(kCanvasColor.r / 255.f, kCanvasColor.g / 255.f, kCanvasColor.b / 255.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    const GridMap& map = scenario.map;
    const double s = view.scale;
    const Vec2 topLeft = view.toPixel(Vec2(-0.5, -0.5));
    const Vec2 bottomRight = view.toPixel(Vec2(map.width() - 0.5, map.height() - 0.5));
    shapes.clear();
    shapes.rect(topLeft.x(), topLeft.y(), bottomRight.x(), bottomRight.y(), kFreeColor);
    if (s >= 6.0) {
      for (int x = 1; x < map.width(); ++x) {
        const double px = topLeft.x() + x * s;
        shapes.rect(px - 0.5, topLeft.y(), px + 0.5, bottomRight.y(), kGridColor);
      }
      for (int y = 1; y < map.height(); ++y) {
        const double py = topLeft.y() + y * s;
        shapes.rect(topLeft.x(), py - 0.5, bottomRight.x(), py + 0.5, kGridColor);
      }
    }
    auto cell = [&](Cell c, Rgba color) {
      const Vec2 p = view.toPixel(Vec2(c.x - 0.5, c.y - 0.5));
      shapes.rect(p.x(), p.y(), p.x() + s, p.y() + s, color);
    };
    for (int i = 0; i < map.cellCount(); ++i) {
      const Cell c = map.cellAt(i);
      if (map.blocked(c)) cell(c, kBlockedColor);
    }
    for (const Agent& a : scenario.agents) cell(a.start, kStartColor);
    for (const Agent& a : scenario.agents) cell(a.goal, kGoalColor);
    shapes.draw();
    shapes.clear();
    const double lineWidth = std::max(1.2, 0.07 * s);
    for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
      const auto& pts = plan.schedule[i].trajectory.points;
      for (std::size_t k = 1; k < pts.size(); ++k) {
        shapes.line(view.toPixel(pts[k - 1].p), view.toPixel(pts[k].p), lineWidth,
                    withAlpha(colors[i], 0.45));
      }
    }
    shapes.draw();
    background = std::make_unique<GlTexture>();
    glBindTexture(GL_TEXTURE_2D, background->id());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, width(), height(), 0);
  }

  // Marks the pixels around (x0, y0)-(x1, y1) for restoring next frame.
  void touch(double x0, double y0, double x1, double y1) {
    const int a = std::max(0, static_cast<int>(std::floor(x0)) - 1);
    const int b = std::max(0, static_cast<int>(std::floor(y0)) - 1);
    const int c = std::min(width(), static_cast<int>(std::ceil(x1)) + 1);
    const int d = std::min(height(), static_cast<int>(std::ceil(y1)) + 1);
    if (a < c && b < d) dirty.push_back({a, b, c, d});
  }
  void touch(const Vec2& c, double r) { touch(c.x() - r, c.y() - r, c.x() + r, c.y() + r); }

  void restoreBackground() {
    restore.clear();
    const double w = width(), h = height();
    // The texture's first row is the bottom of the window.
    auto box = [&](double x0, double y0, double x1, double y1) {
      restore.quad(x0, y0, x1, y1, x0 / w, 1 - y0 / h, x1 / w, 1 - y1 / h, Rgba{});
    };
    if (fullRedraw) {
      box(0, 0, w, h);
    } else {
      for (const Box& b : dirty) box(b.x0, b.y0, b.x1, b.y1);
    }
    fullRedraw = false;
    dirty.clear();
    glDisable(GL_BLEND);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    restore.draw(background->id());
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_BLEND);
  }

  void drawRobots(const FrameState& state) {
    sprites.clear();
    const double s = view.scale;
    const double ring = std::max(1.5, 0.1 * s);
    for (std::size_t i = 0; i < state.robots.size(); ++i) {
      const RobotState& r = state.robots[i];
      const Vec2 c = view.toPixel(r.position);
      const double radius = radiusPx(static_cast<int>(i));
      const double rim = std::clamp(0.12 * radius, 0.8, 2.5);
      if (r.waiting && !r.inContact) discs->disc(sprites, c, radius + 0.5 + ring, kWaitColor);
      Rgba fill = r.inContact ? kContactColor : colors[i];
      if (r.finished && !r.inContact) fill = mix(fill, kFreeColor, 0.45);
      if (radius > 2.0 * rim) {
        discs->disc(sprites, c, radius, kOutlineColor);
        discs->disc(sprites, c, radius - rim, fill);
      } else {
        discs->disc(sprites, c, radius, fill);  // a few pixels across: colour only, no rim
      }
      touch(c, radius + ring + 2.0);
    }
    sprites.draw(discs->texture());
    shapes.clear();
    for (const ContactMarker& m : state.markers) {
      const Vec2 c = view.toPixel(m.position);
      const double size = std::max(4.0, 0.28 * s);
      const Rgba color = withAlpha(kContactColor, m.strength);
      const double w = std::max(1.5, 0.06 * s);
      shapes.ring(c, size - w, size, color);
      shapes.line(c - Vec2(size, size) * 0.6, c + Vec2(size, size) * 0.6, w, color);
      shapes.line(c - Vec2(size, -size) * 0.6, c + Vec2(size, -size) * 0.6, w, color);
      touch(c, size + w + 1.0);
    }
    shapes.draw();
  }

  void drawText(const FrameState& state) {
    labelQuads.clear();
    glyphs.clear();
    if (drawLabels) {
      for (std::size_t i = 0; i < state.robots.size(); ++i) {
        const Vec2 c = view.toPixel(state.robots[i].position);
        const double r = radiusPx(static_cast<int>(i));
        // Up and to the right of the disc, clear of its centre.
        const int x = static_cast<int>(std::lround(c.x() + 0.75 * r)) - labelScale;
        const int y =
            static_cast<int>(std::lround(c.y() - 0.75 * r)) - labelAtlas->height() + labelScale;
        labelAtlas->label(labelQuads, static_cast<int>(i), x, y);
        touch(x, y, x + labelAtlas->width(static_cast<int>(i)), y + labelAtlas->height());
      }
    }
    char line[256];
    std::snprintf(line, sizeof line, "t = %.2f s   %s   finished %d/%zu   contacts %s", state.t,
                  algorithm.c_str(), state.finished, state.robots.size(),
                  state.haveContacts ? std::to_string(state.contactsSoFar).c_str() : "-");
    const int pad = (hudHeight - font::kGlyphHeight * hudScale) / 2;
    text->text(glyphs, nullptr, line, pad + 2, pad, hudScale, kTextColor);
    touch(0, 0, width(), hudHeight);
    labelQuads.draw(labelAtlas->texture());
    glyphs.draw(text->texture());
  }
};

FrameRenderer::FrameRenderer(const Scenario& scenario, const Plan& plan,
                             const sim::SimResult* contacts, int width, int height) {
  if (width < kMinSize || height < kMinSize || width > kMaxSize || height > kMaxSize) {
    throw InputError("render size", std::to_string(width) + "x" + std::to_string(height) +
                                        " is outside 16..8192 pixels");
  }
  const std::size_t n = scenario.agents.size();
  if (plan.schedule.size() != n) {
    throw InputError("plan", "has " + std::to_string(plan.schedule.size()) +
                                 " agents, the scenario " + std::to_string(n));
  }
  if (contacts) {
    for (const sim::ContactRecord& c : contacts->contacts) {
      if (c.a < 0 || c.a >= static_cast<int>(n) || c.b < -1 || c.b >= static_cast<int>(n)) {
        throw InputError("simulation result", "a contact names a robot the scenario lacks");
      }
    }
  }
  impl_ = std::make_unique<Impl>(scenario, plan, contacts, width, height);
  Impl& m = *impl_;
  m.hudScale = height >= 480 ? 2 : 1;
  m.hudHeight = font::kGlyphHeight * m.hudScale + 8 * m.hudScale;
  m.view = fitView(scenario.map, width, height, m.hudHeight);
  m.labelScale = m.view.scale >= 40.0 ? 2 : 1;
  m.drawLabels = m.view.scale >= 8.0;  // below that a label would hide its robot
  m.algorithm = algorithmOf(plan);
  for (std::size_t i = 0; i < n; ++i) {
    m.labels.push_back(labelOf(scenario.agents[i].name, static_cast<int>(i)));
    m.colors.push_back(robotColor(static_cast<int>(i)));
  }
  m.context->makeCurrent();
  m.setUpGl();
  m.text = std::make_unique<TextPainter>();
  m.discs = std::make_unique<DiscSprite>(n > 0 ? m.radiusPx(0) : 8.0);
  m.labelAtlas = std::make_unique<LabelAtlas>(m.labels, m.labelScale);
  m.drawStaticLayer();
}

FrameRenderer::~FrameRenderer() {
  // GL objects are released with the context current.
  if (impl_) impl_->context->makeCurrent();
}

int FrameRenderer::width() const {
  return impl_->width();
}
int FrameRenderer::height() const {
  return impl_->height();
}
const ViewTransform& FrameRenderer::view() const {
  return impl_->view;
}

const std::uint8_t* FrameRenderer::render(double t) {
  Impl& m = *impl_;
  m.context->makeCurrent();
  const FrameState state = frameStateAt(m.scenario, m.plan, m.contacts, t);
  m.restoreBackground();
  m.drawRobots(state);
  m.drawText(state);
  return m.context->finishFrame();
}

Image FrameRenderer::renderImage(double t) {
  const std::uint8_t* pixels = render(t);
  Image image(width(), height());
  std::memcpy(image.pixels.data(), pixels, image.pixels.size());
  return image;
}

}  // namespace wfsim::render
