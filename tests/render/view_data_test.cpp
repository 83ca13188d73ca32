// The motion stream of a `wfsim view` page (tools/wfsim/viewer_data.hpp), read back by a decoder
// of its own: every robot's waypoints as the plan has them (straight runs at one speed joined),
// whole-number plans exactly and others to 1/2048, and which stops are planned waits.

#include <gtest/gtest.h>

#include <array>
#include <fstream>

#include "render_fixtures.hpp"
#include "test_util.hpp"
#include "wfsim/rng.hpp"

namespace wfsim {
namespace {

struct Piece {
  double x, y, t;
  int kind;  // of the piece from this waypoint on: 0 planned wait, 1 move, 2 other stop; -1 last
};

struct Motion {
  double q = 0.0;
  std::vector<std::vector<Piece>> robots;
};

std::string between(const std::string& text, const std::string& before, const std::string& after) {
  const std::size_t a = text.find(before);
  if (a == std::string::npos) return "";
  const std::size_t b = text.find(after, a + before.size());
  return text.substr(a + before.size(), b - a - before.size());
}

std::vector<unsigned char> unbase64(const std::string& text) {
  std::vector<unsigned char> out;
  unsigned value = 0;
  int bits = 0;
  for (const char c : text) {
    int v = c >= 'A' && c <= 'Z'   ? c - 'A'
            : c >= 'a' && c <= 'z' ? c - 'a' + 26
            : c >= '0' && c <= '9' ? c - '0' + 52
            : c == '+'             ? 62
            : c == '/'             ? 63
                                   : -1;
    if (v < 0) continue;
    value = value << 6 | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>(value >> bits & 255));
    }
  }
  return out;
}

Motion decode(const std::string& page, int robots) {
  Motion m;
  m.q = std::stod(between(page, "\"motion\":{\"q\":", ","));
  const std::vector<unsigned char> b = unbase64(between(page, "\"bytes\":\"", "\""));
  std::size_t p = 0;
  const auto unsignedValue = [&] {
    long long v = 0, scale = 1;
    for (;;) {
      const unsigned char c = b.at(p++);
      v += (c & 127) * scale;
      scale *= 128;
      if (!(c & 128)) return v;
    }
  };
  const auto signedValue = [&] {
    const long long u = unsignedValue();
    return u % 2 ? -(u + 1) / 2 : u / 2;
  };
  for (int i = 0; i < robots; ++i) {
    std::vector<Piece>& w = m.robots.emplace_back();
    const long long n = unsignedValue();
    if (n == 0) continue;
    long long x = signedValue(), y = signedValue(), t = signedValue();
    w.push_back({x / m.q, y / m.q, t / m.q, -1});
    for (long long k = 1; k < n; ++k) {
      const int code = b.at(p++);
      int kind = 1;
      if (code < 240) {
        const long long d = (code % 40 + 1) * static_cast<long long>(m.q);
        const int what = code / 40;
        t += d;
        x += what == 1 ? d : what == 2 ? -d : 0;
        y += what == 3 ? d : what == 4 ? -d : 0;
        kind = what == 0 ? 0 : what == 5 ? 2 : 1;
      } else if (code == 250) {
        x += signedValue();
        y += signedValue();
        t += signedValue();
      } else {
        EXPECT_TRUE(code == 251 || code == 252) << code;
        t += unsignedValue();
        kind = code == 251 ? 0 : 2;
      }
      w.back().kind = kind;
      w.push_back({x / m.q, y / m.q, t / m.q, -1});
    }
  }
  EXPECT_EQ(p, b.size()) << "bytes left over";
  return m;
}

std::string viewPage(const testing::TempDir& dir, const Scenario& s, const Plan& p) {
  {
    std::ofstream out(dir / "s.yaml");
    writeScenarioYaml(out, s);
  }
  writePlanFile(dir / "p.yaml", p);
  const auto r = testing::runWfsim("view s.yaml p.yaml -o run.html", dir.path().string());
  EXPECT_EQ(r.exitCode, 0) << r.out;
  return testing::readText(dir / "run.html");
}

TEST(ViewData, AGridPlanIsExactAndItsWaitsArePlanned) {
  testing::TempDir dir;
  const std::string page = viewPage(dir, testing::smallScenario(), testing::smallPlan());
  const Motion m = decode(page, 2);
  EXPECT_EQ(m.q, 1.0);
  // agent0 drives (1, 4) -> (8, 4) in 7 s; agent1 waits at its start, then moves.
  ASSERT_EQ(m.robots[0].size(), 2u);
  EXPECT_EQ(m.robots[0][1].x, 8.0);
  EXPECT_EQ(m.robots[0][1].t, 7.0);
  EXPECT_EQ(m.robots[0][0].kind, 1);
  ASSERT_EQ(m.robots[1].size(), 3u);
  EXPECT_EQ(m.robots[1][0].kind, 0);
  EXPECT_EQ(m.robots[1][1].t, 2.0);
  EXPECT_EQ(m.robots[1][2].x, 3.0);
  EXPECT_EQ(m.robots[1][2].t, 4.0);
  EXPECT_NE(page.find("\"names\":[\"agent0\",\"agent1\"]"), std::string::npos);
}

// Random continuous-time trajectories (any direction, any speed up to the robot's, waits at the
// goal and elsewhere): the page's waypoints are the plan's, to 1/2048 of a cell and a second.
TEST(ViewData, RandomTrajectoriesComeBackToWithinTheQuantum) {
  Rng rng(31);
  for (int round = 0; round < 5; ++round) {
    testing::TempDir dir;
    Scenario s;
    s.map = GridMap(40, 30);
    Plan p;
    p.stats.set("algorithm", std::string("random"));
    const int n = 12;
    for (int i = 0; i < n; ++i) {
      const Cell start{i, 0}, goal{39 - i, 29};
      s.agents.push_back({"agent" + std::to_string(i), start, goal});
      std::vector<Waypoint> w = {{0.0, centerOf(start)}};
      for (int k = 0; k < 8; ++k) {
        const Waypoint& last = w.back();
        const bool wait = rng.uniform() < 0.3;
        const Vec2 to = wait ? last.p : Vec2(rng.uniform(0, 39), rng.uniform(0, 29));
        const double t = last.t + (to - last.p).norm() * rng.uniform(1.0, 3.0) + (wait ? 0.7 : 0);
        w.push_back({t, to});
      }
      const Waypoint last = w.back();
      w.push_back({last.t + (centerOf(goal) - last.p).norm() + 0.25, centerOf(goal)});
      w.push_back({w.back().t + 5.0, centerOf(goal)});  // a rest at the goal
      p.schedule.push_back(testing::straight(s.agents.back().name, w));
    }
    const Motion m = decode(viewPage(dir, s, p), n);
    EXPECT_EQ(m.q, 1024.0);
    for (int i = 0; i < n; ++i) {
      Trajectory t = p.schedule[i].trajectory;
      t.simplify();
      ASSERT_EQ(m.robots[i].size(), t.points.size()) << "robot " << i;
      for (std::size_t k = 0; k < t.points.size(); ++k) {
        const Piece& got = m.robots[i][k];
        EXPECT_NEAR(got.x, t.points[k].p.x(), 0.5 / 1024) << i << " " << k;
        EXPECT_NEAR(got.y, t.points[k].p.y(), 0.5 / 1024) << i << " " << k;
        EXPECT_NEAR(got.t, t.points[k].t, 0.5 / 1024) << i << " " << k;
        if (k + 1 == t.points.size()) continue;
        const bool still = t.points[k].p == t.points[k + 1].p;
        const bool atGoal = t.points[k].p == centerOf(s.agents[i].goal);
        EXPECT_EQ(got.kind, still ? (atGoal ? 2 : 0) : 1) << i << " " << k;
      }
    }
  }
}

}  // namespace
}  // namespace wfsim
