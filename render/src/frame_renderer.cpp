#include "wfsim/render/frame_renderer.hpp"

// glBlendFuncSeparate is GL 1.4: libOSMesa exports it, gl.h declares it only on request.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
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
#include "wfsim/render/task_state.hpp"

namespace wfsim::render {
namespace {

constexpr int kMinSize = 16, kMaxSize = 8192;
// Above this many robots labels are left out: colour alone tells them apart.
constexpr std::size_t kMaxLabelled = 1000;
// Lines of the contact list in the status corner; the rest are counted.
constexpr int kContactLines = 8;
// The followed robot's window: this many cells across the shorter side, unless --zoom says.
constexpr double kFollowCells = 14.0;
// How far ahead (time units) the paths of a LoRR run's robots are drawn, and up to how many
// robots: at 10,000 robots on a 500x140 map a frame's cells are 4 pixels wide and the lines were
// a third of the frame's time.
constexpr double kLorrPathAhead = 10.0;
constexpr int kLorrPathRobots = 1000;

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

// Which pixels hold a label already, at a resolution of kCell pixels: labels give way.
class Occupancy {
 public:
  static constexpr int kCell = 2;
  void reset(int width, int height) {
    cols_ = (width + kCell - 1) / kCell;
    rows_ = (height + kCell - 1) / kCell;
    bits_.assign(static_cast<std::size_t>(cols_) * rows_, 0);
  }
  // Claims the box when no part of it is taken (or outside the frame); false otherwise.
  bool claim(int x0, int y0, int x1, int y1) {
    if (x0 < 0 || y0 < 0) return false;
    const int a = x0 / kCell, b = y0 / kCell, c = (x1 - 1) / kCell, d = (y1 - 1) / kCell;
    if (c >= cols_ || d >= rows_) return false;
    for (int y = b; y <= d; ++y) {
      for (int x = a; x <= c; ++x) {
        if (bits_[static_cast<std::size_t>(y) * cols_ + x]) return false;
      }
    }
    mark(x0, y0, x1, y1);
    return true;
  }
  void mark(int x0, int y0, int x1, int y1) {
    const int a = std::max(0, x0 / kCell), b = std::max(0, y0 / kCell);
    const int c = std::min(cols_ - 1, (x1 - 1) / kCell), d = std::min(rows_ - 1, (y1 - 1) / kCell);
    for (int y = b; y <= d; ++y) {
      std::fill_n(bits_.begin() + static_cast<std::ptrdiff_t>(y) * cols_ + a,
                  std::max(0, c - a + 1), std::uint8_t{1});
    }
  }

 private:
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint8_t> bits_;
};

}  // namespace

struct FrameRenderer::Impl {
  Impl(const Scenario& s, const Plan& p, const sim::SimResult* c, int w, int h,
       const ViewOptions& o)
      : scenario(s), plan(p), contacts(c), options(o), context(makeOffscreenContext(w, h)) {}

  const Scenario& scenario;
  const Plan& plan;
  const sim::SimResult* contacts;
  const std::vector<TaskRecord>* taskLog = nullptr;  // a lifelong run's, when drawn
  ViewOptions options;
  // Declared before every GL object, so the context outlives them.
  std::unique_ptr<OffscreenContext> context;
  ViewTransform view;
  double followScale = 0.0;
  int hudScale = 1;
  int hudHeight = 0;
  int legendHeight = 0;
  int labelScale = 1;
  bool drawLabels = true;
  std::string algorithm;
  std::vector<std::string> labels;
  std::vector<Rgba> colors;
  std::vector<double> departure;  // when each robot first leaves its start
  // The static layer shows each path from where its robot was at bakeTime; redrawn once the
  // robots may have moved bakeInterval further, which keeps the travelled part under the disc.
  double bakeTime = std::numeric_limits<double>::quiet_NaN();
  double bakeInterval = 0.0;
  std::unique_ptr<TextPainter> text;
  std::unique_ptr<DiscSprite> discs;
  std::unique_ptr<LabelAtlas> labelAtlas;
  std::unique_ptr<GlTexture> mapLayer;    // drawMapLayer's picture
  std::unique_ptr<GlTexture> background;  // the static layer at bakeTime
  ShapeBatch shapes;
  LineBatch pathLines;
  TexturedBatch restore, sprites, labelQuads, glyphs, halos;
  Occupancy occupancy;
  // Pixel boxes drawn over the background last frame: only they are restored, since a full-frame
  // copy costs more than everything else in a frame.
  std::vector<Box> dirty;
  bool fullRedraw = true;

  int width() const { return context->width(); }
  int height() const { return context->height(); }
  bool following() const { return options.follow >= 0; }
  // The frame state at time t, with the tasks when a task log is set.
  FrameState stateAt(double t) const;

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

  // Map drawing stays between the status band and the legend band (a zoomed map reaches past).
  void clipToMapArea(bool on) const {
    if (on) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(0, legendHeight, width(), std::max(0, height() - hudHeight - legendHeight));
    } else {
      glDisable(GL_SCISSOR_TEST);
    }
  }

  double radiusPx(int i) const { return scenario.agents[i].radius * view.scale; }

  const Trajectory& trajectory(int i) const { return plan.schedule[i].trajectory; }

  void followView(double t) {
    const Vec2 p = trajectory(options.follow).empty()
                       ? centerOf(scenario.agents[options.follow].start)
                       : trajectory(options.follow).positionAt(t);
    view.scale = followScale;
    const double midY = hudHeight + 0.5 * (height() - hudHeight - legendHeight);
    view.offsetX = 0.5 * width() - p.x() * followScale;
    view.offsetY = midY - p.y() * followScale;
  }

  // The legend in the bottom band: what each mark means.
  void drawLegend() {
    if (legendHeight <= 0) return;
    // The items' width at scale 1: seven swatches, their gaps and 37 characters of words; a
    // lifelong run's eight and 50.
    const int unit = taskLog ? 8 * (10 + 4 + 12) + 50 * font::kAdvance + 8
                             : 7 * (10 + 4 + 12) + 37 * font::kAdvance + 8;
    const int scale = hudScale > 1 && unit * hudScale > width() ? 1 : hudScale;
    const double y = height() - 0.5 * legendHeight;
    const double sw = 5.0 * scale;  // half a swatch
    double x = 8.0 * scale;
    glyphs.clear();
    shapes.clear();
    auto word = [&](const char* w) {
      text->text(glyphs, nullptr, w, static_cast<int>(x + 2 * sw + 4 * scale),
                 static_cast<int>(y - 0.5 * font::kGlyphHeight * scale), scale, kTextColor);
      x += 2 * sw + 4 * scale + TextPainter::width(w, scale) + 12 * scale;
    };
    auto square = [&](Rgba c) { shapes.rect(x, y - sw, x + 2 * sw, y + sw, c); };
    auto ring = [&](Rgba c, double width) {
      shapes.disc(Vec2(x + sw, y), sw - width, robotColor(0));
      shapes.ring(Vec2(x + sw, y), sw - width, sw + 0.5, c);
    };
    if (taskLog) {
      square(kParkingColor);
      word("parking");
    } else {
      square(kStartColor);
      word("start");
      square(kGoalColor);
      word("goal");
      square(kStartUsedColor);
      shapes.rect(x + sw, y - sw, x + 2 * sw, y + sw, kGoalUsedColor);
      word("used");
    }
    shapes.line(Vec2(x, y), Vec2(x + 2 * sw, y), std::max(1.2, 0.8 * scale),
                withAlpha(robotColor(0), 0.6));
    word("path ahead");
    ring(kWaitColor, 1.6 * scale);
    word("waiting");
    ring(kHeldColor, 1.6 * scale);
    word("held");
    shapes.ring(Vec2(x + sw, y), sw - 1.5 * scale, sw + 0.5, kContactColor);
    word("contact");
    if (taskLog) {
      shapes.rect(x + 0.2 * sw, y - 0.8 * sw, x + 1.8 * sw, y + 0.8 * sw, kLoadColor);
      word("pickup");
      squareOutline(Vec2(x + sw, y), sw, std::max(1.5, 0.3 * sw), robotColor(0));
      word("delivery");
      ring(kOutlineColor, 0.0);
      shapes.rect(x + 0.55 * sw, y - 0.45 * sw, x + 1.45 * sw, y + 0.45 * sw, kLoadColor);
      word("loaded");
    }
    shapes.draw();
    glyphs.draw(text->texture());
  }

  // Map, grid, blocked cells and the legend: what never changes in a view.
  void drawMapLayer() {
    glClearColor(kCanvasColor.r / 255.f, kCanvasColor.g / 255.f, kCanvasColor.b / 255.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    clipToMapArea(true);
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
    for (int i = 0; i < map.cellCount(); ++i) {
      const Cell c = map.cellAt(i);
      if (map.blocked(c)) cellRect(c, kBlockedColor);
    }
    shapes.draw();
    clipToMapArea(false);
    drawLegend();
  }

  // A square's outline: centre c, half side h, `w` wide inwards.
  void squareOutline(const Vec2& c, double h, double w, Rgba color) {
    shapes.rect(c.x() - h, c.y() - h, c.x() + h, c.y() - h + w, color);
    shapes.rect(c.x() - h, c.y() + h - w, c.x() + h, c.y() + h, color);
    shapes.rect(c.x() - h, c.y() - h + w, c.x() - h + w, c.y() + h - w, color);
    shapes.rect(c.x() + h - w, c.y() - h + w, c.x() + h, c.y() + h - w, color);
  }

  // A lifelong run's waiting pickups (a load on the floor) and pending deliveries (the outline of
  // where the load goes, in its robot's colour), under the robots.
  void drawTaskMarkers(const FrameState& state) {
    if (state.tasks.empty()) return;
    const double s = view.scale;
    const int n = static_cast<int>(colors.size());
    shapes.clear();
    for (const TaskMarker& m : state.tasks) {
      if (!m.pickup) continue;
      const Vec2 c = view.toPixel(centerOf(m.cell));
      const double h = std::max(1.5, 0.3 * s);
      shapes.rect(c.x() - h, c.y() - h, c.x() + h, c.y() + h, kLoadColor);
      touch(c, h + 1.0);
    }
    for (const TaskMarker& m : state.tasks) {
      if (m.pickup) continue;
      const Vec2 c = view.toPixel(centerOf(m.cell));
      const double h = std::max(2.0, 0.4 * s);
      squareOutline(c, h, std::max(1.5, 0.12 * s),
                    m.robot >= 0 && m.robot < n ? colors[m.robot] : kLoadColor);
      touch(c, h + 1.0);
    }
    shapes.draw();
  }

  void cellRect(Cell c, Rgba color) {
    const Vec2 p = view.toPixel(Vec2(c.x - 0.5, c.y - 0.5));
    shapes.rect(p.x(), p.y(), p.x() + view.scale, p.y() + view.scale, color);
  }

  // The frame so far into `texture` (its first row the frame's top), from OSMesa's buffer: far
  // cheaper in llvmpipe than glCopyTexSubImage2D.
  void capture(std::unique_ptr<GlTexture>& texture) {
    const std::uint8_t* pixels = context->finishFrame();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (!texture) {
      texture = std::make_unique<GlTexture>();
      glBindTexture(GL_TEXTURE_2D, texture->id());
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width(), height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   pixels);
    } else {
      glBindTexture(GL_TEXTURE_2D, texture->id());
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width(), height(), GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    }
  }

  // Copies boxes of `texture` (a captured frame) onto the frame, unblended.
  void blit(const GlTexture& texture, const std::vector<Box>& boxes) {
    restore.clear();
    const double w = width(), h = height();
    for (const Box& b : boxes) {
      restore.quad(b.x0, b.y0, b.x1, b.y1, b.x0 / w, b.y0 / h, b.x1 / w, b.y1 / h, Rgba{});
    }
    glDisable(GL_BLEND);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    restore.draw(texture.id());
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_BLEND);
  }

  // The map layer, starts and goals (toned down once used), each path ahead of its robot at
  // time t. Captured as the background unless the view follows a robot.
  void drawStaticLayer(double t) {
    if (following()) {
      drawMapLayer();
    } else {
      if (!mapLayer) {
        drawMapLayer();
        capture(mapLayer);
      } else {
        blit(*mapLayer, {Box{0, 0, width(), height()}});
      }
    }
    clipToMapArea(true);
    const double s = view.scale;
    const int n = static_cast<int>(scenario.agents.size());
    shapes.clear();
    // A lifelong robot's start is its goal, and it comes back to parking time and again: the
    // parking endpoints are drawn instead.
    if (taskLog) {
      for (const Cell& c : scenario.parking) cellRect(c, kParkingColor);
    }
    // Used ones first, so a pending start or goal is never hidden under a used one.
    for (int i = 0; i < n && !taskLog; ++i) {
      if (t >= departure[i]) cellRect(scenario.agents[i].start, kStartUsedColor);
    }
    for (int i = 0; i < n && !taskLog; ++i) {
      if (t >= trajectory(i).arrivalTime()) cellRect(scenario.agents[i].goal, kGoalUsedColor);
    }
    for (int i = 0; i < n && !taskLog; ++i) {
      if (t < departure[i]) cellRect(scenario.agents[i].start, kStartColor);
    }
    for (int i = 0; i < n && !taskLog; ++i) {
      if (t < trajectory(i).arrivalTime()) cellRect(scenario.agents[i].goal, kGoalColor);
    }
    shapes.draw();
    shapes.clear();
    pathLines.clear();
    const double lineWidth = std::max(1.2, 0.07 * s);
    const double pathAhead = !scenario.lorr         ? kInfinity
                             : n <= kLorrPathRobots ? kLorrPathAhead
                                                    : 0.0;
    for (int i = 0; i < n && pathAhead > 0.0; ++i) {
      const auto& pts = trajectory(i).points;
      if (pts.empty() || t >= trajectory(i).arrivalTime()) continue;
      const bool followed = i == options.follow;
      const double w = followed ? 2.5 * lineWidth : lineWidth;
      const Rgba color = withAlpha(colors[i], followed ? 0.8 : 0.45);
      auto next = std::upper_bound(pts.begin(), pts.end(), t,
                                   [](double value, const Waypoint& p) { return value < p.t; });
      Vec2 from = view.toPixel(trajectory(i).positionAt(t));
      for (; next != pts.end(); ++next) {
        // A LoRR run's robots go on for thousands of steps: only their next ones are drawn.
        const bool last = next->t > t + pathAhead;
        const Vec2 to = view.toPixel(last ? trajectory(i).positionAt(t + pathAhead) : next->p);
        if (last) next = std::prev(pts.end());
        if ((to - from).squaredNorm() < 1e-12) continue;
        if (w <= 1.5) {
          pathLines.line(from, to, color);
        } else {
          shapes.line(from, to, w, color);
        }
        from = to;
      }
    }
    shapes.draw();
    pathLines.draw();
    clipToMapArea(false);
    if (following()) return;
    capture(background);
    bakeTime = t;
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

  // The background under last frame's robots and text, or a new static layer when the robots
  // have moved too far from where it shows their paths beginning.
  void prepareBackground(double t) {
    if (following()) {
      followView(t);
      drawStaticLayer(t);
      dirty.clear();
      return;
    }
    if (std::isnan(bakeTime) || t < bakeTime || t - bakeTime > bakeInterval) {
      drawStaticLayer(t);  // leaves the frame holding exactly the background
      dirty.clear();
      fullRedraw = false;
      return;
    }
    if (fullRedraw) dirty.assign(1, Box{0, 0, width(), height()});
    blit(*background, dirty);
    fullRedraw = false;
    dirty.clear();
  }

  void drawRobots(const FrameState& state) {
    clipToMapArea(true);
    drawTaskMarkers(state);
    sprites.clear();
    shapes.clear();
    const double s = view.scale;
    const double ring = std::max(1.5, 0.1 * s);
    const int n = static_cast<int>(state.robots.size());
    for (int i = 0; i < n; ++i) {
      const RobotState& r = state.robots[i];
      const Vec2 c = view.toPixel(r.position);
      const double radius = radiusPx(i);
      const double rim = std::clamp(0.12 * radius, 0.8, 2.5);
      // Rings outside the disc, innermost first: waiting or held, then contact, then followed;
      // drawn outermost first, each as a disc the next one covers.
      struct RingMark {
        double outer;
        Rgba color;
      };
      RingMark marks[3];
      int count = 0;
      double outer = radius + 0.5;
      if (r.heldBy >= 0 && r.heldBy < n) {
        outer += ring;
        marks[count++] = {outer, kHeldColor};
        const Vec2 other = view.toPixel(state.robots[r.heldBy].position);
        shapes.line(c, other, std::max(1.0, 0.05 * s), withAlpha(kHeldColor, 0.85));
        touch(std::min(c.x(), other.x()), std::min(c.y(), other.y()), std::max(c.x(), other.x()),
              std::max(c.y(), other.y()));
      } else if (r.waiting) {
        outer += ring;
        marks[count++] = {outer, kWaitColor};
      }
      if (r.inContact) {
        // Both robots of a contact outlined in red, wider than any other ring.
        outer += std::max(2.5, 0.16 * s);
        marks[count++] = {outer, kContactColor};
      }
      if (i == options.follow) {
        outer += 1.0 + std::max(3.0, 0.15 * s);
        marks[count++] = {outer, kFollowColor};
      }
      for (int k = count - 1; k >= 0; --k) discs->disc(sprites, c, marks[k].outer, marks[k].color);
      // With a contact or follow ring, a gap of floor keeps the rings apart from the disc.
      if (count > 0 && (marks[0].color == kContactColor || marks[0].color == kFollowColor)) {
        discs->disc(sprites, c, radius + 0.5 + 0.5 * ring, kFreeColor);
      }
      Rgba fill = colors[i];
      if (r.finished && !r.inContact) fill = mix(fill, kFreeColor, 0.45);
      if (radius > 2.0 * rim) {
        discs->disc(sprites, c, radius, kOutlineColor);
        discs->disc(sprites, c, radius - rim, fill);
      } else {
        discs->disc(sprites, c, radius, fill);  // a few pixels across: colour only, no rim
      }
      if (r.carrying) {
        // Its load on top, a square inside the disc.
        const double h = std::max(1.0, 0.55 * (radius - rim));
        shapes.rect(c.x() - h, c.y() - h, c.x() + h, c.y() + h, kLoadColor);
      }
      touch(c, std::max(outer, radius + ring) + 2.0);
    }
    sprites.draw(discs->texture());
    for (const ContactMarker& m : state.markers) {
      // Larger than the robots, a ring (it hides neither) with four ticks pointing in.
      const Vec2 c = view.toPixel(m.position);
      const double size = markerSize(m);
      const Rgba color = withAlpha(kContactColor, m.strength);
      const double w = std::max(2.0, 0.1 * s);
      shapes.ring(c, size - w, size, color);
      for (const Vec2& d : {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)}) {
        shapes.line(c + d * (size + 0.6 * size), c + d * (size - 0.5 * w), w, color);
      }
      touch(c, 1.6 * size + w + 1.0);
    }
    shapes.draw();
    clipToMapArea(false);
  }

  // A contact marker's radius in pixels: well beyond the two robots' discs.
  double markerSize(const ContactMarker& m) const {
    const int n = static_cast<int>(scenario.agents.size());
    const double r = m.a >= 0 && m.a < n ? radiusPx(m.a) : 0.35 * view.scale;
    return std::max(14.0, 3.2 * r);
  }

  std::string nameOf(int agent) const {
    return agent >= 0 && agent < static_cast<int>(scenario.agents.size())
               ? scenario.agents[agent].name
               : std::string("wall");
  }

  // The pair's names over each contact marker, robot labels where they do not overlap, the
  // status line and the list of contacts so far.
  void drawText(const FrameState& state) {
    labelQuads.clear();
    glyphs.clear();
    halos.clear();
    occupancy.reset(width(), height());
    occupancy.mark(0, 0, width(), hudHeight);
    occupancy.mark(0, height() - legendHeight, width(), height());
    const Box panel = drawContactList(state);
    occupancy.mark(panel.x0, panel.y0, panel.x1, panel.y1);
    // The pair's names as large as the status line: they are what a viewer looks for.
    const int ps = hudScale;
    const int glyphH = font::kGlyphHeight * ps;
    for (const ContactMarker& m : state.markers) {
      if (m.strength < 0.3) continue;
      const std::string pair = nameOf(m.a) + " x " + nameOf(m.b);
      const Vec2 c = view.toPixel(m.position);
      const double size = markerSize(m);
      const int w = TextPainter::width(pair, ps);
      const int x = static_cast<int>(std::lround(c.x() - 0.5 * w));
      for (const int y :
           {static_cast<int>(c.y() - 1.7 * size) - glyphH, static_cast<int>(c.y() + 1.7 * size)}) {
        if (!occupancy.claim(x - 2 * ps, y - 2 * ps, x + w + 2 * ps, y + glyphH + 2 * ps)) continue;
        text->text(glyphs, &halos, pair, x, y, ps, kContactColor, kHaloColor);
        touch(x - 2 * ps, y - 2 * ps, x + w + 2 * ps, y + glyphH + 2 * ps);
        break;
      }
    }
    const int ls = labelScale;
    if (drawLabels) {
      const int n = static_cast<int>(state.robots.size());
      // The followed robot and robots in contact claim their place first.
      auto place = [&](int i) {
        const Vec2 c = view.toPixel(state.robots[i].position);
        if (c.x() < 0 || c.y() < hudHeight || c.x() > width() || c.y() > height() - legendHeight) {
          return;
        }
        const double r = radiusPx(i);
        const int w = labelAtlas->width(i), h = labelAtlas->height();
        const int right = static_cast<int>(std::lround(c.x() + 0.75 * r)) - ls;
        const int left = static_cast<int>(std::lround(c.x() - 0.75 * r)) + ls - w;
        const int up = static_cast<int>(std::lround(c.y() - 0.75 * r)) - h + ls;
        const int down = static_cast<int>(std::lround(c.y() + 0.75 * r)) - ls;
        // Up and to the right of the disc first, clear of its centre; then the other corners.
        const int xs[] = {right, left, right, left}, ys[] = {up, up, down, down};
        for (int k = 0; k < 4; ++k) {
          if (!occupancy.claim(xs[k], ys[k], xs[k] + w, ys[k] + h)) continue;
          labelAtlas->label(labelQuads, i, xs[k], ys[k]);
          touch(xs[k], ys[k], xs[k] + w, ys[k] + h);
          return;
        }
      };
      if (options.follow >= 0) place(options.follow);
      for (int i = 0; i < n; ++i) {
        if (state.robots[i].inContact && i != options.follow) place(i);
      }
      for (int i = 0; i < n; ++i) {
        if (!state.robots[i].inContact && i != options.follow) place(i);
      }
    }
    char done[64];
    if (state.haveTasks) {
      std::snprintf(done, sizeof done, "delivered %d/%d", state.delivered, state.taskCount);
    } else {
      std::snprintf(done, sizeof done, "finished %d/%zu", state.finished, state.robots.size());
    }
    char line[256];
    std::snprintf(line, sizeof line, "t = %.2f s   %s   %s   contacts %s", state.t,
                  algorithm.c_str(), done,
                  state.haveContacts ? std::to_string(state.contactsSoFar).c_str() : "-");
    std::string status = line;
    if (following()) status += "   following " + scenario.agents[options.follow].name;
    const int pad = (hudHeight - font::kGlyphHeight * hudScale) / 2;
    text->text(glyphs, nullptr, status, pad + 2, pad, hudScale, kTextColor);
    touch(0, 0, width(), hudHeight);
    halos.draw(text->texture());
    labelQuads.draw(labelAtlas->texture());
    glyphs.draw(text->texture());
  }

  // Every contact begun by now, in the top right corner under the status band: it stays for the
  // rest of the video. Returns the panel's box (empty when there is none).
  Box drawContactList(const FrameState& state) {
    if (!contacts || state.contactsSoFar == 0) return {0, 0, 0, 0};
    std::vector<std::string> lines;
    lines.push_back("contacts: " + std::to_string(state.contactsSoFar));
    int shown = 0;
    for (const sim::ContactRecord& c : contacts->contacts) {
      if (c.start > state.t) continue;
      if (shown == kContactLines) break;
      char at[32];
      std::snprintf(at, sizeof at, "%.2f s  ", c.start);
      lines.push_back(at + nameOf(c.a) + " x " + nameOf(c.b));
      ++shown;
    }
    if (state.contactsSoFar > shown) {
      lines.push_back("+ " + std::to_string(state.contactsSoFar - shown) + " more");
    }
    const int scale = hudScale;
    const int lineH = (font::kGlyphHeight + 3) * scale;
    int w = 0;
    for (const std::string& l : lines) w = std::max(w, TextPainter::width(l, scale));
    const int pad = 4 * scale;
    const Box b{width() - w - 3 * pad, hudHeight, width() - pad,
                hudHeight + 2 * pad + lineH * static_cast<int>(lines.size())};
    shapes.clear();
    shapes.rect(b.x0, b.y0, b.x1, b.y1, kPanelColor);
    shapes.rect(b.x0, b.y0, b.x0 + scale, b.y1, kContactColor);
    shapes.draw();
    for (std::size_t k = 0; k < lines.size(); ++k) {
      text->text(glyphs, nullptr, lines[k], b.x0 + 2 * pad,
                 b.y0 + pad + lineH * static_cast<int>(k), scale,
                 k == 0 ? kContactColor : kTextColor);
    }
    touch(b.x0, b.y0, b.x1, b.y1);
    return b;
  }
};

FrameRenderer::FrameRenderer(const Scenario& scenario, const Plan& plan,
                             const sim::SimResult* contacts, int width, int height,
                             const ViewOptions& options) {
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
  if (options.follow >= static_cast<int>(n)) {
    throw InputError("--follow", "robot " + std::to_string(options.follow) + " does not exist");
  }
  impl_ = std::make_unique<Impl>(scenario, plan, contacts, width, height, options);
  Impl& m = *impl_;
  m.hudScale = height >= 480 ? 2 : 1;
  m.hudHeight = bandHeight(height);
  m.legendHeight = height >= 120 ? m.hudHeight : 0;
  const Region region = options.zoom.value_or(mapRegion(scenario.map));
  m.view = fitRegion(region, width, height, m.hudHeight, m.legendHeight);
  if (m.following()) {
    const double areaW = width, areaH = std::max(1, height - m.hudHeight - m.legendHeight);
    m.followScale =
        options.zoom ? m.view.scale : std::max(m.view.scale, std::min(areaW, areaH) / kFollowCells);
    m.view.scale = m.followScale;
  }
  m.labelScale = m.view.scale >= 40.0 ? 2 : 1;
  // Below 8 pixels a cell a label would hide its robot; at thousands colour alone is clearer.
  m.drawLabels = m.view.scale >= 8.0 && n <= kMaxLabelled;
  m.algorithm = algorithmOf(plan);
  double maxSpeed = 0.0, minRadius = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    m.labels.push_back(robotLabel(scenario.agents[i].name, static_cast<int>(i)));
    m.colors.push_back(robotColor(static_cast<int>(i)));
    minRadius = std::min(minRadius, scenario.agents[i].radius);
    const auto& pts = plan.schedule[i].trajectory.points;
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const double dt = pts[k].t - pts[k - 1].t;
      if (dt > 1e-12) maxSpeed = std::max(maxSpeed, (pts[k].p - pts[k - 1].p).norm() / dt);
    }
    m.departure.push_back(departureTime(plan.schedule[i].trajectory));
  }
  // A path's travelled part stays under 80 % of its robot's radius.
  m.bakeInterval = maxSpeed > 0.0 && std::isfinite(minRadius) ? 0.8 * minRadius / maxSpeed
                                                              : std::numeric_limits<double>::max();
  m.context->makeCurrent();
  m.setUpGl();
  m.text = std::make_unique<TextPainter>();
  m.discs = std::make_unique<DiscSprite>(n > 0 ? m.radiusPx(0) : 8.0);
  m.labelAtlas = std::make_unique<LabelAtlas>(m.labels, m.labelScale);
  if (m.following()) m.followView(0.0);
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

void FrameRenderer::setTaskLog(const std::vector<TaskRecord>& log) {
  Impl& m = *impl_;
  // A LoRR run's log is by task revealed, as many as it revealed.
  if (log.size() != m.scenario.tasks.size() && !m.scenario.lorr) {
    throw InputError("task log", "has " + std::to_string(log.size()) + " tasks, the scenario " +
                                     std::to_string(m.scenario.tasks.size()));
  }
  m.taskLog = &log;
  // The legend and the starts change: both layers are drawn anew.
  m.context->makeCurrent();
  m.mapLayer.reset();
  m.bakeTime = std::numeric_limits<double>::quiet_NaN();
  m.fullRedraw = true;
}

FrameState FrameRenderer::Impl::stateAt(double t) const {
  FrameState state = frameStateAt(scenario, plan, contacts, t);
  if (taskLog) addTaskState(state, scenario, *taskLog);
  return state;
}

const std::uint8_t* FrameRenderer::render(double t) {
  return render(impl_->stateAt(t));
}

const std::uint8_t* FrameRenderer::render(const FrameState& state) {
  Impl& m = *impl_;
  if (state.robots.size() != m.scenario.agents.size()) {
    throw InputError("frame state", "has " + std::to_string(state.robots.size()) +
                                        " robots, the scenario " +
                                        std::to_string(m.scenario.agents.size()));
  }
  m.context->makeCurrent();
  m.prepareBackground(state.t);
  m.drawRobots(state);
  m.drawText(state);
  return m.context->finishFrame();
}

Image FrameRenderer::renderImage(double t) {
  return renderImage(impl_->stateAt(t));
}

Image FrameRenderer::renderImage(const FrameState& state) {
  const std::uint8_t* pixels = render(state);
  Image image(width(), height());
  std::memcpy(image.pixels.data(), pixels, image.pixels.size());
  return image;
}

}  // namespace wfsim::render
