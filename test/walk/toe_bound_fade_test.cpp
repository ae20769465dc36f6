// The toe-off bound's weight rises in as the toe angle nears the bound
// (toe_off.limit_onset) and fades out as an unloading toe link nears its tip
// pivot (toe_off.limit_fade), so neither the bound's start nor the pivot's
// moves the load between the feet in one tick.  Without the fade the bound,
// the QP's largest cost, went in the tick the pivot started and the leading
// foot's commanded force rose 0.6 BW in that tick; without the onset the
// bound's start cut a foot's force by 0.4 BW in one tick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "paper_walk_watch.hpp"

namespace hallux {
namespace {

struct JumpWatch {
  double largest_bw = 0.0;  // largest one-tick change of a foot's commanded vertical force
  double at = -1.0;
  double last_fz[2] = {0.0, 0.0};
  controller::FootMode last_mode[2] = {controller::FootMode::Support, controller::FootMode::Support};
  double touchdown[2] = {-1.0, -1.0};
};

bool pushes(controller::FootMode m) { return m == controller::FootMode::Support || m == controller::FootMode::ToeOff; }

// Over the toe model's paper walk, while walking: the largest one-tick change
// of either foot's commanded vertical force, counting only ticks where both
// feet keep their mode and neither landed in the last 20 ms.
JumpWatch watch_jumps(const controller::ToeOffParameters& toe_off, double toe_stiffness, bool& completed) {
  controller::ControllerParameters p;
  p.toe_off = toe_off;
  auto w = std::make_shared<JumpWatch>();
  completed = test::watch_paper_walk(
      "toe", p,
      [w](const walk::TickView& v) {
        const controller::WalkingStatus& st = v.controller.walking();
        const model::RobotModel& m = v.plant.model();
        const double weight = m.total_mass() * 9.81, t = v.state.time;
        const std::vector<Eigen::Vector3d>& f = v.controller.whole_body().contact_forces;
        double fz[2] = {0.0, 0.0};
        for (size_t i = 0; i < m.contacts.size() && i < f.size(); ++i) fz[m.contacts[i].foot] += f[i].z();
        bool steady = st.walking && v.controller.output().qp_ok;
        for (int s = 0; s < 2; ++s) {
          if (pushes(st.foot_mode[s]) && !pushes(w->last_mode[s])) w->touchdown[s] = t;
          steady = steady && st.foot_mode[s] == w->last_mode[s] && t - w->touchdown[s] > 0.02;
        }
        for (int s = 0; s < 2 && steady; ++s) {
          const double jump = std::abs(fz[s] - w->last_fz[s]) / weight;
          if (jump > w->largest_bw) w->at = t;
          w->largest_bw = std::max(w->largest_bw, jump);
        }
        for (int s = 0; s < 2; ++s) {
          w->last_fz[s] = fz[s];
          w->last_mode[s] = st.foot_mode[s];
        }
      },
      toe_stiffness);
  return *w;
}

const controller::ToeOffParameters kDefault = controller::ControllerParameters{}.toe_off;
const double kDefaultToe = plant::PlantOptions{}.toe_stiffness;
// The onset and the fade matter where the bound weighs its full weight
// (toe_off.limit_reference_stiffness and stiffer); on the human-scaled
// default toe it weighs a sixth of that.
constexpr double kStiffToe = 300.0;  // N m/rad

// Item 1 of a walking stance: no commanded jump above 0.3 BW outside a
// touchdown, on the default toe and on a stiff one.
TEST(ToeBoundFade, NoOneTickJumpAboveAThirdOfTheWeight) {
  bool completed = false;
  const JumpWatch smooth = watch_jumps(kDefault, kDefaultToe, completed);
  ASSERT_TRUE(completed);
  EXPECT_LT(smooth.largest_bw, 0.3) << "largest one-tick change at t = " << smooth.at;
  const JumpWatch stiff = watch_jumps(kDefault, kStiffToe, completed);
  ASSERT_TRUE(completed);
  EXPECT_LT(stiff.largest_bw, 0.3) << "largest one-tick change at 300 N m/rad, at t = " << stiff.at;
  controller::ToeOffParameters at_once = kDefault;
  at_once.limit_onset = 0.0;
  const JumpWatch sudden = watch_jumps(at_once, kStiffToe, completed);
  ASSERT_TRUE(completed);
  EXPECT_GT(sudden.largest_bw, 0.35) << "with the bound at full weight from its start, at t = " << sudden.at;
  std::printf(
      "[ measured ] largest one-tick change %.3f BW at t = %.3f s; at 300 N m/rad %.3f BW (the bound at once: "
      "%.3f BW at %.3f s)\n",
      smooth.largest_bw, smooth.at, stiff.largest_bw, sudden.largest_bw, sudden.at);
}

TEST(ToeBoundFade, TheTipPivotDoesNotMoveTheLoadInOneTick) {
  bool completed = false;
  controller::ToeOffParameters unfaded = kDefault;
  unfaded.limit_fade = 1.0;
  const JumpWatch sudden = watch_jumps(unfaded, kStiffToe, completed);
  ASSERT_TRUE(completed);
  // With the fade the largest jump at 300 N m/rad stays below 0.3 BW (the test above).
  EXPECT_GT(sudden.largest_bw, 0.45) << "without the fade, at t = " << sudden.at;
  std::printf("[ measured ] without the fade %.3f BW at %.3f s\n", sudden.largest_bw, sudden.at);
}

}  // namespace
}  // namespace hallux
