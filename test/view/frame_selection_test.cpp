// Which logged states become frames: exact states, one per grid tick.
#include <gtest/gtest.h>

#include "hallux/view/frame_selection.hpp"

using hallux::view::select_frames;

namespace {
std::vector<double> ticks(int n, double dt = 1e-3, double t0 = 0) {
  std::vector<double> t;
  for (int k = 0; k < n; ++k) t.push_back(t0 + k * dt);  // as the logs: utime * 1e-6
  return t;
}
}  // namespace

TEST(FrameSelection, OneStateEveryTenthOfATickAt100Hz) {
  const auto t = ticks(2501);  // 0 .. 2.5 s
  const auto f = select_frames(t, 100.0);
  ASSERT_EQ(f.size(), 251u);
  for (size_t i = 0; i < f.size(); ++i) EXPECT_EQ(f[i], 10 * i) << i;
}

TEST(FrameSelection, KeepsTheLastStateAndStartsAtTheFirst) {
  const auto t = ticks(1234, 1e-3, 0.5);
  const auto f = select_frames(t, 100.0);
  EXPECT_EQ(f.front(), 0u);
  EXPECT_EQ(f.back(), t.size() - 1);
  EXPECT_EQ(f[f.size() - 2], 1230u);
}

TEST(FrameSelection, AGapTakesTheFirstStateAfterIt) {
  std::vector<double> t = {0.0, 0.001, 0.002, 0.035, 0.036, 0.041};
  const auto f = select_frames(t, 100.0);
  // Slots 0, 3 (0.035: 0.01-0.03 had no state), 4 (0.041).
  EXPECT_EQ(f, (std::vector<size_t>{0, 3, 5}));
}

TEST(FrameSelection, EveryStateAtOrAboveTheLogRate) {
  const auto t = ticks(100);
  EXPECT_EQ(select_frames(t, 1000.0).size(), 100u);
  EXPECT_TRUE(select_frames({}, 100.0).empty());
}
