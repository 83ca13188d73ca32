#include "wfsim/render/png_io.hpp"

#include <gtest/gtest.h>

#include "pixel_util.hpp"
#include "render_fixtures.hpp"
#include "test_util.hpp"
#include "wfsim/errors.hpp"
#include "wfsim/render/frame_renderer.hpp"
#include "wfsim/render/renderer.hpp"
#include "wfsim/render/style.hpp"

namespace wfsim::render {
namespace {

int filesIn(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(Png, RoundTripReadsBackWhatWasDrawn) {
  const Scenario s = testing::smallScenario();
  const Plan p = testing::smallPlan();
  FrameRenderer r(s, p, nullptr, 321, 203);  // odd sizes are fine for PNG
  const Image drawn = r.renderImage(1.0);
  testing::TempDir dir;
  writePng(dir / "frame.png", drawn);
  const Image back = readPng(dir / "frame.png");
  ASSERT_EQ(back.width, 321);
  ASSERT_EQ(back.height, 203);
  int differences = 0;
  for (int y = 0; y < back.height; ++y) {
    for (int x = 0; x < back.width; ++x) {
      differences += !near(back.at(x, y), drawn.at(x, y)) || back.at(x, y).a != 255;
    }
  }
  EXPECT_EQ(differences, 0);
  EXPECT_PRED3(near, pixelAt(back, r.view(), Vec2(2, 4)), robotColor(0), 0);
  EXPECT_EQ(filesIn(dir.path()), 1);  // no temporary left behind
}

TEST(Png, RenderStillWritesTheFrameAtT) {
  const Scenario s = testing::smallScenario();
  const Plan p = testing::smallPlan();
  testing::TempDir dir;
  RenderOptions o;
  o.width = 300;
  o.height = 200;
  renderStill(s, p, nullptr, 3.0, o, dir / "still.png");
  const Image img = readPng(dir / "still.png");
  EXPECT_EQ(img.width, 300);
  EXPECT_EQ(img.height, 200);
  FrameRenderer r(s, p, nullptr, 300, 200);
  EXPECT_PRED3(near, pixelAt(img, r.view(), Vec2(4, 4)), robotColor(0), 0);  // robot 0 at t = 3
}

TEST(Png, FailuresLeaveNoFile) {
  testing::TempDir dir;
  Image img(20, 20);
  EXPECT_THROW(writePng(dir / "missing" / "x.png", img), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
  testing::writeText(dir / "not.png", "hello");
  EXPECT_THROW(readPng(dir / "not.png"), InputError);
  EXPECT_THROW(readPng(dir / "absent.png"), InputError);
  EXPECT_EQ(filesIn(dir.path()), 1);
}

}  // namespace
}  // namespace wfsim::render
