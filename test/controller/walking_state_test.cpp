// The knee state machine and the foot modes on a synthetic gait: a fixed
// sequence of plan phases and measured contacts, stepped at 1 kHz, with the
// transition times checked against the paper's fractions of swing time.
#include <gtest/gtest.h>

#include <vector>

#include "hallux/controller/foot_modes.hpp"
#include "hallux/controller/knee_state_machine.hpp"

namespace hallux::controller {
namespace {

constexpr double kDt = 1e-3, kSwing = 0.7, kTransfer = 0.25;

struct Transition {
  double t;
  KneeState to;
};

// Left leg through: standing, left swing (0.7 s, lands at its end), transfer,
// right swing, transfer.  Events follow the paper's wording: the left leg's
// own lift-off and touchdown, and the right foot's touchdown.
std::vector<Transition> run_left_knee() {
  KneeStateMachine knee;
  knee.reset(KneeState::Straight, 0.0);
  std::vector<Transition> seen;
  KneeState last = knee.state();
  const double t_swing_l = 0.5, t_land_l = t_swing_l + kSwing;
  const double t_swing_r = t_land_l + kTransfer, t_land_r = t_swing_r + kSwing;
  for (double t = 0.0; t < t_land_r + 0.3; t += kDt) {
    const bool left_swing = t >= t_swing_l && t < t_land_l;
    const bool right_swing = t >= t_swing_r && t < t_land_r;
    if (std::abs(t - t_swing_l) < kDt / 2) knee.own_liftoff(t);
    if (std::abs(t - t_land_l) < kDt / 2) knee.own_touchdown(t);
    if (std::abs(t - t_land_r) < kDt / 2) knee.other_touchdown(t);
    knee.update(t, kSwing, left_swing ? (t - t_swing_l) / kSwing : -1.0, right_swing ? (t - t_swing_r) / kSwing : -1.0);
    if (knee.state() != last) seen.push_back({t, knee.state()});
    last = knee.state();
  }
  return seen;
}

TEST(KneeStateMachine, TransitionsAtThePapersFractionsOfSwingTime) {
  const std::vector<Transition> seen = run_left_knee();
  const double t_swing_l = 0.5, t_land_l = 1.2, t_swing_r = 1.45, t_land_r = 2.15;
  const std::vector<Transition> expected = {
      {t_swing_l, KneeState::Bent},                     // swing starts Bent
      {t_swing_l + 0.4 * kSwing, KneeState::Straight},  // Bent -> Straight at 40 % of swing
      {t_land_l, KneeState::Straighten},                // heel strike
      {t_land_l + 0.2 * kSwing, KneeState::Straight},   // Straighten -> Straight after 20 % of swing time
      {t_swing_r + 0.5 * kSwing, KneeState::Collapse},  // late stance: the other leg half way through its swing
      {t_land_r, KneeState::Bent},                      // the other heel strikes in double support
  };
  ASSERT_EQ(seen.size(), expected.size());
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].to, expected[i].to) << "transition " << i;
    EXPECT_NEAR(seen[i].t, expected[i].t, 1.5 * kDt) << "transition " << i << " to " << to_string(expected[i].to);
  }
}

TEST(KneeStateMachine, DesiredAnglesAreThePapers) {
  KneeStateMachine knee;
  const double want[4] = {0.0, 0.0, 0.3, 1.5};
  for (int s = 0; s < 4; ++s) {
    knee.reset(static_cast<KneeState>(s), 0.0);
    EXPECT_DOUBLE_EQ(knee.desired_knee(), want[s]) << to_string(static_cast<KneeState>(s));
  }
}

TEST(KneeStateMachine, CollapseOnlyLeavesOnTheOtherHeelStrike) {
  KneeStateMachine knee;
  knee.reset(KneeState::Straight, 0.0);
  knee.other_touchdown(0.1);  // not collapsed yet: nothing happens
  EXPECT_EQ(knee.state(), KneeState::Straight);
  knee.update(0.2, kSwing, -1.0, 0.6);
  EXPECT_EQ(knee.state(), KneeState::Collapse);
  knee.update(0.3, kSwing, -1.0, 0.9);
  EXPECT_EQ(knee.state(), KneeState::Collapse);
  knee.other_touchdown(0.4);
  EXPECT_EQ(knee.state(), KneeState::Bent);
}

WalkingCommand swing_command(int side, double phase) {
  WalkingCommand c;
  c.support = side == 0 ? PlanSupport::Right : PlanSupport::Left;
  c.swing_side = side;
  c.swing_phase = phase;
  c.swing_time = kSwing;
  return c;
}

TEST(FootModes, SwingEndsOnMeasuredContactLateInTheSwingOnly) {
  FootModeTracker foot;
  EXPECT_TRUE(foot.update(0, swing_command(0, 0.0), true, false, 0.0).liftoff);
  EXPECT_EQ(foot.mode(), FootMode::Swing);
  // Contact early in the swing (scuffing at lift-off) does not end it.
  EXPECT_FALSE(foot.update(0, swing_command(0, 0.3), true, false, 0.2).touchdown);
  EXPECT_EQ(foot.mode(), FootMode::Swing);
  // Late contact is a touchdown; the rest of the planned swing stays support.
  EXPECT_TRUE(foot.update(0, swing_command(0, 0.85), true, false, 0.6).touchdown);
  EXPECT_EQ(foot.mode(), FootMode::Support);
  EXPECT_FALSE(foot.update(0, swing_command(0, 0.9), true, false, 0.63).liftoff);
  EXPECT_EQ(foot.mode(), FootMode::Support);
}

TEST(FootModes, PlanSwingOverWithoutContactKeepsLandingUntilContact) {
  FootModeTracker foot;
  foot.update(1, swing_command(1, 0.0), true, false, 0.0);
  foot.update(1, swing_command(1, 0.99), false, false, 0.69);
  WalkingCommand transfer;
  transfer.support = PlanSupport::Double;
  EXPECT_FALSE(foot.update(1, transfer, false, false, 0.70).touchdown);
  EXPECT_EQ(foot.mode(), FootMode::Landing);
  EXPECT_TRUE(foot.update(1, transfer, true, false, 0.72).touchdown);
  EXPECT_EQ(foot.mode(), FootMode::Support);
}

TEST(FootModes, ToeOffNeedsTheHintAndTheCmpAtThePivotAndHoldsUntilLiftOff) {
  FootModeTracker foot;
  WalkingCommand transfer;
  transfer.support = PlanSupport::Double;
  transfer.toe_off[0] = true;
  foot.update(0, transfer, true, false, 0.0);
  EXPECT_EQ(foot.mode(), FootMode::Support);  // hint, but the CMP is still behind the pivot
  foot.update(0, transfer, true, true, 0.01);
  EXPECT_EQ(foot.mode(), FootMode::ToeOff);
  foot.update(0, transfer, true, false, 0.02);  // the CMP moving back does not drop the heel again
  EXPECT_EQ(foot.mode(), FootMode::ToeOff);
  EXPECT_TRUE(foot.update(0, swing_command(0, 0.0), true, false, 0.03).liftoff);
  WalkingCommand standing;  // standing: no toe-off whatever the CMP
  FootModeTracker other;
  other.update(1, standing, true, true, 0.0);
  EXPECT_EQ(other.mode(), FootMode::Support);
}

}  // namespace
}  // namespace hallux::controller
