// The toe-off bound's weight fades out as an unloading toe link nears its tip
// pivot (toe_off.limit_fade), so the pivot's start does not move the load
// between the feet in one tick.  Without the fade the bound, the QP's
// largest cost, went in the tick the pivot started and the leading foot's
// commanded force rose 0.6 BW in that tick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "hallux/walk/walk_runner.hpp"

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
JumpWatch watch_jumps(double limit_fade, bool& completed) {
  walk::WalkOptions o;
  o.model = "toe";
  o.record_ticks = false;
  o.controller.toe_off.limit_fade = limit_fade;
  auto w = std::make_shared<JumpWatch>();
  o.observers.push_back([w](const walk::TickView& v) {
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
  });
  completed = walk::run_walk(o).end == walk::WalkEnd::Completed;
  return *w;
}

TEST(ToeBoundFade, TheTipPivotDoesNotMoveTheLoadInOneTick) {
  bool completed = false;
  const JumpWatch faded = watch_jumps(controller::ControllerParameters{}.toe_off.limit_fade, completed);
  ASSERT_TRUE(completed);
  EXPECT_LT(faded.largest_bw, 0.45) << "largest one-tick change at t = " << faded.at;
  const JumpWatch sudden = watch_jumps(1.0, completed);
  ASSERT_TRUE(completed);
  EXPECT_GT(sudden.largest_bw, 0.55) << "without the fade, at t = " << sudden.at;
  std::printf("[ measured ] largest one-tick change %.3f BW at t = %.3f s (without the fade %.3f BW at %.3f s)\n",
              faded.largest_bw, faded.at, sudden.largest_bw, sudden.at);
}

}  // namespace
}  // namespace hallux
