// A foot in single support keeps part of the weight on its heel part
// (load.heel_share, a least force on each heel point) while the desired CMP
// is behind its toe hinge, so it cannot pivot onto its toe link unasked.  On
// the toe model's paper walk every stance heel point carries its part;
// without the least force a heel point goes unloaded (the first step from
// rest then slapped the heel down at 1.9 BW).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "paper_walk_watch.hpp"

namespace hallux {
namespace {

struct HeelWatch {
  // Smallest (heel point force x heel points - the least force asked), BW.
  double least_margin_bw = 1e9;
  double worst_time = -1.0;
  long long ticks = 0;  // single-support ticks with the least force asked
  Eigen::Vector2d last_cmp = Eigen::Vector2d::Zero();
  // Each foot's pose where it last landed, as the layer latches it (the
  // first tick counts as a landing: the layer latches both feet there).
  Eigen::Isometry3d hold[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  controller::FootMode last_mode[2] = {controller::FootMode::Landing, controller::FootMode::Landing};
};

constexpr double kShare = 0.1;     // BW (load.heel_share)
constexpr double kRelease = 0.08;  // m (load.heel_release)

// In single support, the QP's normal force on the stance foot's heel-part
// points against the least force the layer asks for (kShare, faded as the
// last tick's desired CMP comes within kRelease of the toe hinge).
HeelWatch watch_heels(double heel_share, bool& completed) {
  controller::ControllerParameters p;
  p.load.heel_share = heel_share;
  auto watch = std::make_shared<HeelWatch>();
  completed = test::watch_paper_walk("toe", p, [watch](const walk::TickView& v) {
    const controller::WalkingStatus& st = v.controller.walking();
    const model::RobotModel& m = v.plant.model();
    const Eigen::Vector2d cmp = watch->last_cmp;
    watch->last_cmp = st.icp.cmp_unclamped;
    for (int side = 0; side < 2; ++side) {
      const controller::FootMode was = watch->last_mode[side], now = st.foot_mode[side];
      const bool landed = now == controller::FootMode::Support &&
                          (was == controller::FootMode::Swing || was == controller::FootMode::Landing);
      if (landed) watch->hold[side] = v.plant.link_pose(m.foot_link[side]);
      watch->last_mode[side] = now;
    }
    if (!st.walking) return;
    const double weight = m.total_mass() * 9.81;
    for (int side = 0; side < 2; ++side) {
      const controller::FootMode other = st.foot_mode[1 - side];
      if (st.foot_mode[side] != controller::FootMode::Support ||
          (other != controller::FootMode::Swing && other != controller::FootMode::Landing))
        continue;
      const Eigen::Isometry3d& foot = watch->hold[side];
      const double hinge = m.joints[m.toe_joint[side]].origin.translation().x();
      const double behind = hinge - (foot.inverse() * Eigen::Vector3d(cmp.x(), cmp.y(), 0.0)).x();
      const double asked = kShare * std::clamp(behind / kRelease, 0.0, 1.0);
      if (asked <= 0.0) continue;
      // Each heel-part point carries its share of the least force.
      int points = 0;
      double least = 1e9;
      const std::vector<Eigen::Vector3d>& f = v.controller.whole_body().contact_forces;
      for (size_t i = 0; i < m.contacts.size() && i < f.size(); ++i)
        if (m.contacts[i].foot == side && !m.contacts[i].on_toe) {
          ++points;
          least = std::min(least, f[i].z());
        }
      if (points == 0) continue;
      const double margin = (least * points) / weight - asked;
      if (margin < watch->least_margin_bw) watch->worst_time = v.state.time;
      watch->least_margin_bw = std::min(watch->least_margin_bw, margin);
      ++watch->ticks;
    }
  });
  return *watch;
}

TEST(HeelLoad, SingleSupportKeepsTheHeelLoadedWhileTheCmpIsBehindTheHinge) {
  bool completed = false;
  const HeelWatch kept = watch_heels(kShare, completed);
  ASSERT_TRUE(completed);
  ASSERT_GT(kept.ticks, 1000) << "single-support ticks";
  // The layer bounds each basis multiplier from below, and the test reads
  // the fade against the foot's pose at touchdown, as the layer latches it.
  EXPECT_GE(kept.least_margin_bw, -1e-4) << "each heel point carries its share of the least force, at t = "
                                         << kept.worst_time;
  std::printf("[ measured ] least heel margin %.5f BW at t = %.3f s over %lld ticks\n", kept.least_margin_bw,
              kept.worst_time, kept.ticks);
  const HeelWatch free = watch_heels(0.0, completed);
  EXPECT_LT(free.least_margin_bw, -0.05) << "without the least force a heel point goes unloaded, at t = "
                                         << free.worst_time;
}

}  // namespace
}  // namespace hallux
