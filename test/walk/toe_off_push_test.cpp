// Toe model: when the trailing foot switches to toe-off at the other foot's
// touchdown, its heel part's front row keeps pushing with the toe link
// (toe_off.front_row_release).  On the toe link alone a stiff toe, bent only
// a few hundredths of a radian, cannot hold the load's moment about its
// hinge, and the QP turned the foot's push into a pull for ~20 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "paper_walk_watch.hpp"

namespace hallux {
namespace {

struct PushWatch {
  double least_bw = 1e9;  // smallest commanded fore-aft force in the first 20 ms of a toe-off
  double at = -1.0;
  int switches = 0;
  double since[2] = {-1.0, -1.0};
  controller::FootMode last_mode[2] = {controller::FootMode::Support, controller::FootMode::Support};
};

PushWatch watch_toe_off_push(double front_row_release, double toe_stiffness, bool& completed) {
  controller::ControllerParameters p;
  p.toe_off.front_row_release = front_row_release;
  auto w = std::make_shared<PushWatch>();
  completed = test::watch_paper_walk(
      "toe", p,
      [w](const walk::TickView& v) {
        const controller::WalkingStatus& st = v.controller.walking();
        const double weight = v.plant.model().total_mass() * 9.81, t = v.state.time;
        for (int s = 0; s < 2; ++s) {
          const controller::FootMode mode = st.foot_mode[s];
          if (st.walking && mode == controller::FootMode::ToeOff && w->last_mode[s] == controller::FootMode::Support) {
            w->since[s] = t;
            ++w->switches;
          }
          w->last_mode[s] = mode;
          if (mode != controller::FootMode::ToeOff || w->since[s] < 0.0 || t - w->since[s] > 0.02) continue;
          const double fx = v.controller.whole_body().foot_force[s].x() / weight;
          if (fx < w->least_bw) w->at = t;
          w->least_bw = std::min(w->least_bw, fx);
        }
      },
      toe_stiffness);
  return *w;
}

constexpr double kStiffToe = 300.0;  // N m/rad

TEST(ToeOffPush, TheFrontRowKeepsAStiffToesTrailingFootPushing) {
  bool completed = false;
  const double release = controller::ControllerParameters{}.toe_off.front_row_release;
  const PushWatch row = watch_toe_off_push(release, kStiffToe, completed);
  ASSERT_TRUE(completed);
  EXPECT_GE(row.switches, 5);
  EXPECT_GT(row.least_bw, 0.05) << "least commanded push in a toe-off's first 20 ms, at t = " << row.at;
  const PushWatch toe_only = watch_toe_off_push(0.0, kStiffToe, completed);
  ASSERT_TRUE(completed);
  EXPECT_LT(toe_only.least_bw, 0.0) << "on the toe link alone, at t = " << toe_only.at;
  std::printf(
      "[ measured ] 300 N m/rad: least push %.3f BW at t = %.3f s over %d switches (toe link alone: %.3f BW "
      "at %.3f s)\n",
      row.least_bw, row.at, row.switches, toe_only.least_bw, toe_only.at);
}

// The human-scaled default toe, bent ~0.035 rad at the switch, holds ~2 N m
// about its hinge, so the load the QP puts on the toe link in the switch's
// tick comes with a backward force: the trailing foot pulls a little (about
// 0.04 BW at the first switch, docs/RESULTS.md).  The guard: the pull stays
// under 0.05 BW.
TEST(ToeOffPush, TheDefaultToesSwitchPullsLessThanAGuard) {
  bool completed = false;
  const double release = controller::ControllerParameters{}.toe_off.front_row_release;
  const PushWatch row = watch_toe_off_push(release, plant::PlantOptions{}.toe_stiffness, completed);
  ASSERT_TRUE(completed);
  EXPECT_GE(row.switches, 5);
  EXPECT_GT(row.least_bw, -0.05) << "least commanded push in a toe-off's first 20 ms, at t = " << row.at;
  std::printf("[ measured ] default toe: least push %.3f BW at t = %.3f s over %d switches\n", row.least_bw, row.at,
              row.switches);
}

}  // namespace
}  // namespace hallux
