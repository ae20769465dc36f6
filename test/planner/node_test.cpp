// PlannerNode over memq://: a WALKING_PLAN for every ROBOT_STATE tick,
// standing then walking, footstep plans accepted, bad input on STATUS.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "hallux/planner/messages.hpp"
#include "hallux/planner/planner_node.hpp"
#include "hallux/status_t.hpp"
#include "hallux/walking_plan_t.hpp"
#include "planner_test_support.hpp"

namespace hallux::planner {
namespace {

struct Recorder {
  explicit Recorder(lcm::LCM& lcm) {
    lcm.subscribe("WALKING_PLAN", &Recorder::on_plan, this);
    lcm.subscribe("STATUS", &Recorder::on_status, this);
  }
  void on_plan(const lcm::ReceiveBuffer*, const std::string&, const walking_plan_t* m) { plans.push_back(*m); }
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const status_t* m) { status.push_back(*m); }
  bool has_status(const std::string& code, const std::string& text) const {
    for (const status_t& s : status)
      if (s.code == code && s.message.find(text) != std::string::npos) return true;
    return false;
  }
  std::vector<walking_plan_t> plans;
  std::vector<status_t> status;
};

// A standing robot's state at `tick` (what hallux-plant sends, without dynamics).
robot_state_t standing_state(const test::Standing& s, int64_t tick) {
  robot_state_t m;
  m.run_id = 3;
  m.plan_tick = -1;
  m.tick = tick;
  m.utime = tick * 1000;
  m.model_name = s.model.name;
  for (int j = 0; j < s.model.num_joints(); ++j) {
    m.joint_name.push_back(s.model.joints[j].name);
    m.q.push_back(s.pose.q[j]);
    m.qd.push_back(0.0);
    m.tau.push_back(0.0);
  }
  m.num_joints = s.model.num_joints();
  const Eigen::Quaterniond q(s.pose.base.linear());
  const double b[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int i = 0; i < 3; ++i) {
    m.base_position[i] = s.pose.base.translation()[i];
    m.base_angular_velocity[i] = m.base_linear_velocity[i] = m.com_velocity[i] = 0.0;
    m.com[i] = s.com[i];
  }
  for (int i = 0; i < 4; ++i) m.base_orientation[i] = b[i];
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < 6; ++i) m.foot_wrench[side][i] = m.toe_wrench[side][i] = 0.0;
    m.foot_contact[side] = true;
    m.toe_contact[side] = false;
  }
  return m;
}

void deliver(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

TEST(PlannerNode, AnswersEveryStateTickWithAPlan) {
  lcm::LCM lcm("memq://");
  const test::Standing& s = test::standing("toe");
  PlannerNodeOptions options;
  options.quiet = true;
  PlannerNode node(lcm, s.model, options);
  Recorder rec(lcm);
  const int ticks = 3000;  // 1 s standing, then the first transfer and swing
  for (int64_t k = 0; k < ticks; ++k) {
    const robot_state_t st = standing_state(s, k);
    lcm.publish("ROBOT_STATE", &st);
    deliver(lcm);
  }
  ASSERT_EQ(rec.plans.size(), static_cast<size_t>(ticks));
  EXPECT_EQ(node.plans_sent(), ticks);
  for (int64_t k = 0; k < ticks; ++k) {
    const walking_plan_t& p = rec.plans[k];
    ASSERT_EQ(p.tick, k);
    EXPECT_EQ(p.utime, k * 1000);
    EXPECT_NEAR(p.omega, std::sqrt(9.81 / s.com.z()), 1e-9);
    if (k < 1000) {
      EXPECT_EQ(p.support, kStanding) << k;
      EXPECT_NEAR(p.icp_des[0], s.com.x(), 1e-9);
      EXPECT_EQ(p.num_footsteps, 4);  // the preview, from the first step
    }
  }
  EXPECT_EQ(rec.plans[1100].support, kDoubleSupport);
  const walking_plan_t& swing = rec.plans[2200];  // initial transfer 0.8 s: swinging from 1.8 s
  EXPECT_EQ(swing.support, kRightSupport);
  EXPECT_EQ(swing.swing_side, kLeft);
  EXPECT_GT(swing.swing_position[2], 0.05);
  ASSERT_GE(swing.num_footsteps, 1);
  EXPECT_EQ(swing.footsteps[0].side, kLeft);
  EXPECT_EQ(node.replans(), 0);  // feet never left the ground: nothing measured
  // A re-sent state (same tick) is answered again, identically.
  const robot_state_t again = standing_state(s, ticks - 1);
  lcm.publish("ROBOT_STATE", &again);
  deliver(lcm);
  ASSERT_EQ(rec.plans.size(), static_cast<size_t>(ticks + 1));
  EXPECT_EQ(rec.plans.back().tick, ticks - 1);
  EXPECT_EQ(rec.plans.back().icp_des[0], rec.plans[ticks - 1].icp_des[0]);
}

TEST(PlannerNode, FootstepPlanBeforeTheFirstStateIsWalked) {
  lcm::LCM lcm("memq://");
  const test::Standing& s = test::standing("flat");
  PlannerNodeOptions options;
  options.quiet = true;
  PlannerNode node(lcm, s.model, options);
  Recorder rec(lcm);
  Footstep step;
  step.foothold.side = kRight;
  step.foothold.position = s.feet[kRight].position + Eigen::Vector3d(0.2, 0, 0);
  const footstep_plan_t fp = to_message({step}, true, 0);
  lcm.publish("FOOTSTEP_PLAN", &fp);
  deliver(lcm);
  const robot_state_t st = standing_state(s, 0);
  lcm.publish("ROBOT_STATE", &st);
  deliver(lcm);
  ASSERT_NE(node.plan(), nullptr);
  ASSERT_EQ(node.plan()->steps().size(), 1u);
  EXPECT_EQ(node.plan()->steps()[0].foothold.side, kRight);
  ASSERT_EQ(rec.plans.size(), 1u);
  EXPECT_EQ(rec.plans[0].num_footsteps, 1);
}

TEST(PlannerNode, BadInputIsReportedOnStatus) {
  lcm::LCM lcm("memq://");
  const test::Standing& s = test::standing("toe");
  PlannerNodeOptions options;
  options.quiet = true;
  PlannerNode node(lcm, s.model, options);
  Recorder rec(lcm);
  robot_state_t bad = standing_state(s, 0);
  bad.com[0] = std::nan("");
  lcm.publish("ROBOT_STATE", &bad);
  deliver(lcm);
  EXPECT_TRUE(rec.plans.empty());
  EXPECT_TRUE(rec.has_status("bad_state", "NaN"));

  robot_state_t flat_state = standing_state(test::standing("flat"), 0);  // the toe joints are missing
  lcm.publish("ROBOT_STATE", &flat_state);
  deliver(lcm);
  EXPECT_TRUE(rec.has_status("bad_state", "lacks joint 'l_leg_toe'"));

  footstep_plan_t fp = to_message({Footstep{}}, true, 0);
  fp.steps[0].side = 7;
  lcm.publish("FOOTSTEP_PLAN", &fp);
  deliver(lcm);
  EXPECT_TRUE(rec.has_status("bad_footsteps", "side must be 0 (left) or 1 (right)"));
  EXPECT_EQ(node.rejected(), 3);
  EXPECT_EQ(node.plan(), nullptr);
}

TEST(PlannerNode, ReplansFromAMeasuredTouchdown) {
  // The left foot leaves contact in its swing (1.8..2.5 s) and is back down
  // in the next transfer.  The synthetic robot never really steps, and from
  // touchdown its base (so every foot) is 3 cm further back: the measured
  // left foothold is its start minus 3 cm, 0.53 m short of the plan.
  lcm::LCM lcm("memq://");
  const test::Standing& s = test::standing("toe");
  PlannerNodeOptions options;
  options.quiet = true;
  PlannerNode node(lcm, s.model, options);
  Recorder rec(lcm);
  for (int64_t k = 0; k < 2700; ++k) {
    robot_state_t st = standing_state(s, k);
    if (k >= 1900 && k < 2500) st.foot_contact[kLeft] = false;
    if (k >= 2500) st.base_position[0] -= 0.03;
    lcm.publish("ROBOT_STATE", &st);
    deliver(lcm);
  }
  EXPECT_EQ(node.replans(), 1);
  ASSERT_EQ(rec.plans.size(), 2700u);
  const double measured_x = s.feet[kLeft].position.x() - 0.03;
  const double planned_x = 0.5 + 0.5 * (s.feet[0].position.x() + s.feet[1].position.x());
  EXPECT_NEAR(node.plan()->steps()[0].foothold.position.x(), measured_x, 1e-6);
  EXPECT_NEAR(node.plan()->steps()[2].foothold.position.x(), planned_x + 1.0 - (planned_x - measured_x), 1e-6);
  // The published reference stays C1 through the replan tick: each 1 ms move
  // is what its velocities say (trapezoid residual, as in icp_test).
  for (size_t k = 2400; k < 2700; ++k) {
    const walking_plan_t &a = rec.plans[k - 1], &b = rec.plans[k];
    const double rx = b.icp_des[0] - a.icp_des[0] - 0.5e-3 * (a.icp_vel_des[0] + b.icp_vel_des[0]);
    const double ry = b.icp_des[1] - a.icp_des[1] - 0.5e-3 * (a.icp_vel_des[1] + b.icp_vel_des[1]);
    EXPECT_LT(std::hypot(rx, ry), 1e-5) << "tick " << k;
  }
}

TEST(PlannerNode, AStepOutOfReachIsRefused) {
  lcm::LCM lcm("memq://");
  const test::Standing& s = test::standing("flat");
  PlannerNodeOptions options;
  options.quiet = true;
  PlannerNode node(lcm, s.model, options);
  Recorder rec(lcm);
  const robot_state_t st = standing_state(s, 0);
  lcm.publish("ROBOT_STATE", &st);
  deliver(lcm);
  ASSERT_NE(node.plan(), nullptr);
  const size_t steps = node.plan()->steps().size();
  Footstep far;
  far.foothold.side = kRight;
  far.foothold.position = Eigen::Vector3d(1e300, 0.0, 0.0);
  const footstep_plan_t far_plan = to_message({far}, true, 0);
  lcm.publish("FOOTSTEP_PLAN", &far_plan);
  Footstep near = far, jump = far;
  near.foothold.position = s.feet[kRight].position + Eigen::Vector3d(0.4, 0, 0);
  jump.foothold.side = kLeft;
  jump.foothold.position = near.foothold.position + Eigen::Vector3d(2.0, 0.2, 0);
  const footstep_plan_t jump_plan = to_message({near, jump}, true, 0);
  lcm.publish("FOOTSTEP_PLAN", &jump_plan);
  deliver(lcm);
  EXPECT_TRUE(rec.has_status("bad_footsteps", "step 0 at (1e+300, 0, 0) is 1e+300 m across"));
  EXPECT_TRUE(rec.has_status("bad_footsteps", "step 1 at"));
  EXPECT_TRUE(rec.has_status("bad_footsteps", "within 1.5 m across and 0.5 m up or down"));
  EXPECT_EQ(node.plan()->steps().size(), steps) << "a refused plan changed the steps";
  EXPECT_EQ(node.rejected(), 2);
}

// The plant sends a state again when a plan or a command is missing; the
// planner then sends the plan that state names (the controller's) and its own.
TEST(PlannerNode, ASentAgainStateGetsThePlansItNamesAgain) {
  lcm::LCM lcm("memq://");
  const test::Standing& s = test::standing("toe");
  PlannerNodeOptions options;
  options.quiet = true;
  PlannerNode node(lcm, s.model, options);
  Recorder rec(lcm);
  for (int64_t k = 0; k < 1500; ++k) {
    robot_state_t st = standing_state(s, k);
    st.plan_tick = k - 1;
    lcm.publish("ROBOT_STATE", &st);
    deliver(lcm);
  }
  ASSERT_EQ(rec.plans.size(), 1500u);
  robot_state_t again = standing_state(s, 1499);
  again.plan_tick = 1498;
  lcm.publish("ROBOT_STATE", &again);
  deliver(lcm);
  ASSERT_EQ(rec.plans.size(), 1502u);
  EXPECT_EQ(rec.plans[1500].tick, 1498);
  EXPECT_EQ(rec.plans[1501].tick, 1499);
  EXPECT_EQ(rec.plans[1500].icp_des[0], rec.plans[1498].icp_des[0]);
  EXPECT_NE(rec.plans[1498].icp_des[0], rec.plans[1499].icp_des[0]) << "the plan moves at 1.5 s";
  EXPECT_EQ(node.plans_resent(), 2);
}

TEST(PlannerNode, BadGaitOptionsThrowAtConstruction) {
  lcm::LCM lcm("memq://");
  PlannerNodeOptions options;
  options.gait.swing_time = -1.0;
  EXPECT_THROW(PlannerNode(lcm, test::standing("toe").model, options), ConfigError);
}

}  // namespace
}  // namespace hallux::planner
