// The `wfsim render` command end to end.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "pixel_util.hpp"
#include "render_fixtures.hpp"
#include "test_util.hpp"
#include "wfsim/render/frame_renderer.hpp"
#include "wfsim/render/png_io.hpp"
#include "wfsim/render/style.hpp"

namespace wfsim {
namespace {

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream out(dir / "s.yaml");
    writeScenarioYaml(out, testing::smallScenario());
    out.close();
    writePlanFile(dir / "p.yaml", testing::smallPlan());
  }
  static int lines(const std::string& s) {
    return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
  }
  // Like testing::runWfsim, with PATH replaced for the child.
  testing::CliResult runWithPath(const std::string& path, const std::string& args) const {
    return testing::runCommand("cd '" + dir.path().string() + "' && PATH='" + path + "' " +
                               testing::wfsimBinary() + " " + args);
  }

  testing::TempDir dir;
};

TEST_F(RenderCli, StillAtT) {
  const auto r = testing::runWfsim("render s.yaml p.yaml --at 2.5 --size 320x200 -o still.png",
                                   dir.path().string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const render::Image img = render::readPng(dir / "still.png");
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 200);
}

// A simulation result carries its run's delays, and the still shows the robot where it stopped
// (robot 0 halts at (2, 4) from t = 1 to 5), not where the plan has it at t = 3, (4, 4).
TEST_F(RenderCli, WithASimResultRobotsAreDrawnAsExecuted) {
  const std::string cwd = dir.path().string();
  ASSERT_EQ(testing::runWfsim("simulate s.yaml p.yaml --delay agent0:1:4 -o r.yaml", cwd).exitCode,
            0);
  const auto withSim = testing::runWfsim(
      "render s.yaml p.yaml --sim r.yaml --at 3 --size 400x300 -o executed.png", cwd);
  ASSERT_EQ(withSim.exitCode, 0) << withSim.out;
  EXPECT_NE(withSim.out.find("executed motion: 1 delay"), std::string::npos) << withSim.out;
  ASSERT_EQ(
      testing::runWfsim("render s.yaml p.yaml --at 3 --size 400x300 -o planned.png", cwd).exitCode,
      0);
  const render::FrameRenderer layout(testing::smallScenario(), testing::smallPlan(), nullptr, 400,
                                     300);
  const render::ViewTransform& v = layout.view();
  const render::Image executed = render::readPng(dir / "executed.png");
  const render::Image planned = render::readPng(dir / "planned.png");
  const render::Rgba robot = render::robotColor(0);
  EXPECT_PRED3(render::near, render::pixelAt(executed, v, Vec2(2, 4)), robot, 0);
  EXPECT_FALSE(render::near(render::pixelAt(executed, v, Vec2(4, 4)), robot, 30));
  EXPECT_PRED3(render::near, render::pixelAt(planned, v, Vec2(4, 4)), robot, 0);
  EXPECT_FALSE(render::near(render::pixelAt(planned, v, Vec2(2, 4)), robot, 30));
}

TEST_F(RenderCli, MissingFfmpegIsOneLineAndExitFive) {
  // A PATH without ffmpeg; the binary is called by its full path.
  const auto r =
      runWithPath("/nonexistent", "render s.yaml p.yaml --size 64x64 --fps 2 -o out.mp4");
  EXPECT_EQ(r.exitCode, 5) << r.out;
  EXPECT_NE(r.out.find("ffmpeg"), std::string::npos) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.mp4"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 2);  // s.yaml and p.yaml only: no temporary left
}

TEST_F(RenderCli, BadOptionsAreOneLineAndExitTwo) {
  for (const std::string args :
       {"--at 1 --size 320by200 -o a.png", "--at 1 -o a.mp4", "-o a.png", "--fps 0 -o a/",
        "--size 4x4 --at 1 -o a.png", "--from 9 -o a/", "-o a.gif"}) {
    const auto r = testing::runWfsim("render s.yaml p.yaml " + args, dir.path().string());
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.out;
    EXPECT_EQ(lines(r.out), 1) << args << "\n" << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
}

TEST_F(RenderCli, ZoomFollowAndFittedSize) {
  // The 10x6 map: a fitted frame is as wide as the map needs, not 1280.
  auto r = testing::runWfsim("render s.yaml p.yaml --at 2 -o fit.png", dir.path().string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const render::Image fit = render::readPng(dir / "fit.png");
  EXPECT_EQ(fit.height, 720);
  EXPECT_LT(fit.width, 1280);
  EXPECT_GE(fit.width, 720);
  r = testing::runWfsim("render s.yaml p.yaml --at 2 --zoom 0:2:5:5 -o zoom.png",
                        dir.path().string());
  EXPECT_EQ(r.exitCode, 0) << r.out;
  r = testing::runWfsim("render s.yaml p.yaml --at 2 --follow agent1 --size 320x240 -o f.png",
                        dir.path().string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  // agent1 at t = 2 leaves (1, 1): in the centre of the frame.
  const render::Image f = render::readPng(dir / "f.png");
  const int band = render::bandHeight(240);
  EXPECT_PRED3(render::near, f.at(160, band + (240 - 2 * band) / 2), render::robotColor(1), 0);
}

TEST_F(RenderCli, BadZoomFollowOrOutputIsOneLineAndExitTwo) {
  for (const std::string args :
       {"--at 1 --zoom 0:0:10:5 -o a.png", "--at 1 --zoom 5:0:2:3 -o a.png",
        "--at 1 --zoom 1:2:3 -o a.png", "--at 1 --follow nobody -o a.png",
        "--at 1 --follow 7 -o a.png", "--at 1 -o no/such/folder/a.png",
        "--to 1 --zoom -1:0:3:3 -o a/"}) {
    const auto r = testing::runWfsim("render s.yaml p.yaml " + args, dir.path().string());
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.out;
    EXPECT_EQ(lines(r.out), 1) << args << "\n" << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
}

TEST_F(RenderCli, OffATerminalProgressIsLogLines) {
  // popen's pipe is no terminal: no carriage-return bar, log lines instead (the first after a
  // few seconds, so a short video may print none).
  const auto r = testing::runWfsim("render s.yaml p.yaml --size 64x48 --fps 10 -o frames/",
                                   dir.path().string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(r.out.find('\r'), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote frames/"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace wfsim

namespace wfsim {
namespace {

// `wfsim view` without a browser (the view suite opens the page in Chromium): here in both build
// trees, so the sanitizers see the page's writer.
TEST(ViewCli, WritesOneSelfContainedPageOrOneLineAndExitTwo) {
  testing::TempDir dir;
  {
    std::ofstream out(dir / "s.yaml");
    writeScenarioYaml(out, testing::smallScenario());
  }
  Plan plan = testing::smallPlan();
  plan.schedule[0].name = "agent0";
  writePlanFile(dir / "p.yaml", plan);
  auto r = testing::runWfsim("view s.yaml p.yaml -o run.html", dir.path().string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::ifstream in(dir / "run.html");
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(page.find("/*WFSIM_DATA*/"), std::string::npos);  // the data went in
  EXPECT_NE(page.find("\"agent1\""), std::string::npos);      // its motion: view_data_test.cpp
  // Nothing fetched from the network: no URL, no external script or style.
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  for (const std::string args : {"-o no/such/folder/run.html", "-o run.html --sim missing.yaml"}) {
    r = testing::runWfsim("view s.yaml p.yaml " + args, dir.path().string());
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
  }
}

TEST(ViewCli, AnOrderedRunsHoldsGoIntoThePage) {
  testing::TempDir dir;
  const std::string map = (testing::scenarioDir() / "warehouse-70x46.map").string();
  for (const std::string& step :
       {"generate --map " + map + " --agents 60 --seed 3 -o s.yaml",
        std::string("plan s.yaml --algo c-repair -o p.yaml"),
        std::string("simulate s.yaml p.yaml --execution ordered --stalls 0.2:1:5:7 -o sim.yaml"),
        std::string("view s.yaml p.yaml --sim sim.yaml -o run.html")}) {
    const auto r = testing::runWfsim(step, dir.path().string());
    ASSERT_EQ(r.exitCode, 0) << step << "\n" << r.out;
  }
  std::ifstream in(dir / "run.html");
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Stalls on this crowded instance hold robots behind their leaders: the page gets the holds.
  EXPECT_NE(page.find("\"holds\":[{\"agent\":"), std::string::npos);
  EXPECT_NE(page.find("\"waitsFor\":"), std::string::npos);
}

}  // namespace
}  // namespace wfsim
