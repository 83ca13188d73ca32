#include "wfsim/render/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace wfsim::render {
namespace {

TEST(Progress, LineShowsFramesRateAndTimeLeft) {
  const std::string l = ProgressBar::line(50, 200, 2.0, 10);
  EXPECT_EQ(l, "[##........] 50/200 frames  25.0 fps  0:06 left");
  EXPECT_EQ(ProgressBar::line(0, 10, 0.0, 4), "[....] 0/10 frames  0.0 fps  ? left");
}

TEST(Progress, DisabledBarWritesNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(10, false, f);
    for (int i = 1; i <= 10; ++i) bar.update(i);
  }
  EXPECT_EQ(std::ftell(f), 0);
  {
    ProgressBar bar(10, true, f);
    bar.update(10);
  }
  EXPECT_GT(std::ftell(f), 0);  // enabled: the line and its end
  std::fclose(f);
}

}  // namespace
}  // namespace wfsim::render
