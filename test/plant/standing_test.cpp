// The robot under joint-space PD stands still on the compliant ground.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_support.hpp"

namespace hallux {
namespace {

// The plant at the standing posture, with the hold's feed-forward torques.
struct Standing : ::testing::TestWithParam<std::string> {
  model::RobotModel model = model::load_urdf(test::model_path(GetParam()));
  plant::PlantOptions options;
  plant::Plant plant{model, options};
  model::StandingPoseResult standing = model::solve_standing_pose(model, {});
  Eigen::VectorXd ff = model::static_standing_torques(model, standing.pose, options.gravity);
  void SetUp() override { plant.reset(standing.pose); }

  // Under the joint hold: 0.5 s for the contact to settle (sub-millimetre
  // penetration), then the largest pelvis height drift and foot slip over `ticks`.
  struct HoldMotion {
    double drift = 0.0, slip = 0.0;  // m
  };
  HoldMotion hold_and_measure(plant::Plant& p, int ticks) const {
    for (int k = 0; k < 500; ++k) p.step(test::hold_torques(p, standing.pose.q, ff));
    const double z0 = p.link_pose(0).translation().z();
    const Eigen::Vector3d foot0[2] = {p.link_pose(model.foot_link[0]).translation(),
                                      p.link_pose(model.foot_link[1]).translation()};
    HoldMotion m;
    for (int k = 0; k < ticks; ++k) {
      p.step(test::hold_torques(p, standing.pose.q, ff));
      m.drift = std::max(m.drift, std::abs(p.link_pose(0).translation().z() - z0));
      for (int s = 0; s < 2; ++s)
        m.slip = std::max(m.slip, (p.link_pose(model.foot_link[s]).translation() - foot0[s]).head<2>().norm());
    }
    return m;
  }
};

TEST_P(Standing, HoldsFiveSecondsWithoutDriftOrSlip) {
  const HoldMotion m = hold_and_measure(plant, 5000);
  RecordProperty("pelvis_drift_m", std::to_string(m.drift));
  RecordProperty("foot_slip_m", std::to_string(m.slip));
  EXPECT_LT(m.drift, 0.01) << "pelvis height drift over 5 s";
  EXPECT_LT(m.slip, 0.005) << "foot slip over 5 s";
  EXPECT_GT(plant.link_pose(0).translation().z(), 0.8);
}

TEST_P(Standing, VerticalContactForcesCarryTheWeight) {
  for (int k = 0; k < 2000; ++k) plant.step(test::hold_torques(plant, standing.pose.q, ff));
  // average over 0.5 s so the residual contact ringing does not decide the test
  double fz = 0.0;
  const int n = 500;
  for (int k = 0; k < n; ++k) {
    plant.step(test::hold_torques(plant, standing.pose.q, ff));
    const plant::FootWrenches w = plant.foot_wrenches();
    fz += w.foot[0][2] + w.foot[1][2] + w.toe[0][2] + w.toe[1][2];
  }
  fz /= n;
  const double weight = model.total_mass() * options.gravity;
  EXPECT_NEAR(fz, weight, 0.02 * weight);
}

// With implicit_toe the toe model runs at the flat model's 0.5 ms substep (the
// toe damper and toe-contact friction are stepped semi-implicitly), and its toes rest: at
// 0.5 ms stepped explicitly the toe link chattered at the substep frequency
// on the friction regularisation (toe rate RMS 22 rad/s, peak 44; here
// 0.002 and 0.012) and the feet walked.
TEST(StandingToes, RunAtHalfMillisecondWithoutToeChatter) {
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_toe.urdf"));
  plant::PlantOptions options;
  options.implicit_toe = true;
  options.integrator_step = 0.5e-3;
  options.contact.friction = plant::FrictionModel::Stribeck;
  plant::Plant plant(model, options);
  EXPECT_DOUBLE_EQ(plant.integrator_step(), 0.5e-3);
  const model::RobotPose pose = model::solve_standing_pose(model, {}).pose;
  const Eigen::VectorXd ff = model::static_standing_torques(model, pose, options.gravity);
  plant.reset(pose);
  for (int k = 0; k < 500; ++k) plant.step(test::hold_torques(plant, pose.q, ff));
  double sum_sq = 0.0, worst = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    plant.step(test::hold_torques(plant, pose.q, ff));
    for (int side = 0; side < 2; ++side) {
      const double rate = plant.joint_velocities()[model.toe_joint[side]];
      sum_sq += rate * rate;
      worst = std::max(worst, std::abs(rate));
    }
  }
  const double rms = std::sqrt(sum_sq / (2.0 * n));
  RecordProperty("toe_rate_rms", std::to_string(rms));
  RecordProperty("toe_rate_max", std::to_string(worst));
  EXPECT_LT(rms, 0.05) << "toe rate RMS, rad/s";
  EXPECT_LT(worst, 0.5) << "toe rate peak, rad/s";
}

// Largest joint rate, sampled once a tick as a controller sees it, over 1 s
// of standing under the joint hold after 0.5 s of settling.
double largest_standing_joint_rate(const model::RobotModel& model, const plant::PlantOptions& options) {
  plant::Plant plant(model, options);
  const model::RobotPose pose = model::solve_standing_pose(model, {}).pose;
  const Eigen::VectorXd ff = model::static_standing_torques(model, pose, options.gravity);
  plant.reset(pose);
  for (int k = 0; k < 500; ++k) plant.step(test::hold_torques(plant, pose.q, ff));
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    plant.step(test::hold_torques(plant, pose.q, ff));
    worst = std::max(worst, plant.joint_velocities().cwiseAbs().maxCoeff());
  }
  return worst;
}

// PlantOptions::implicit_contact.  Stepped explicitly at 0.5 ms the stiction
// dampers (~40 N m s/rad on a foot's yaw against ~0.01 kg m^2) make the toe
// model's feet chatter with a period of two steps, which a 1 kHz sample sees
// as a steady joint rate (and the controller then fought a roll the feet
// never made).
TEST_P(Standing, ImplicitContactDampingStopsFootChatterAtHalfAMillisecond) {
  plant::PlantOptions implicit_contact = options, explicit_contact = options;
  implicit_contact.integrator_step = explicit_contact.integrator_step = 0.5e-3;
  implicit_contact.implicit_stiffness = explicit_contact.implicit_stiffness = false;  // the damping alone
  implicit_contact.implicit_contact = true;
  explicit_contact.implicit_contact = false;
  const double implicit_rate = largest_standing_joint_rate(model, implicit_contact);
  const double explicit_rate = largest_standing_joint_rate(model, explicit_contact);
  const double default_rate = largest_standing_joint_rate(model, options);
  std::printf(
      "[ measured ] largest joint rate standing at 0.5 ms: %.4f rad/s implicit, %.4f rad/s explicit contact; "
      "at the default step (%.3f ms): %.4f rad/s\n",
      implicit_rate, explicit_rate, plant.integrator_step() * 1e3, default_rate);
  // What is left is the slow settling sway under the joint hold (~0.1 rad/s).
  EXPECT_LT(implicit_rate, 0.3) << "rad/s";
  EXPECT_LT(default_rate, 0.3) << "rad/s";
  // The toe model's lighter foot (the toe link is apart) is the one that
  // chatters explicitly (1.5 rad/s); the flat foot does not.
  if (model.toe_joint[0] >= 0) {
    EXPECT_GT(explicit_rate, 1.0) << "the explicit step no longer chatters: retest the default step";
  }
}

// The default step: one tick (the springs implicit); a third of the tick
// with the springs explicit, 0.25 ms with the toe stepped explicitly.
TEST_P(Standing, DefaultStepIsOneTick) {
  EXPECT_DOUBLE_EQ(plant.integrator_step(), 1e-3);
  plant::PlantOptions explicit_stiffness = options;
  explicit_stiffness.implicit_stiffness = false;
  EXPECT_NEAR(plant::Plant(model, explicit_stiffness).integrator_step(), 1e-3 / 3.0, 1e-12);
  plant::PlantOptions explicit_toe = options;
  explicit_toe.implicit_toe = false;
  EXPECT_DOUBLE_EQ(plant::Plant(model, explicit_toe).integrator_step(), 0.25e-3);
}

// Why the one-tick step needs the implicit contact: stepped explicitly at
// 1 ms the flat model's standing contact diverges (its springs and dampers
// pass explicit Euler's limit on the light feet).
TEST(StandingFlat, ExplicitContactAtOneTickDiverges) {
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  plant::PlantOptions options;
  options.implicit_stiffness = false;
  options.integrator_step = 1e-3;
  plant::Plant plant(model, options);
  const model::RobotPose pose = model::solve_standing_pose(model, {}).pose;
  const Eigen::VectorXd ff = model::static_standing_torques(model, pose, options.gravity);
  plant.reset(pose);
  EXPECT_ANY_THROW({
    for (int k = 0; k < 2000; ++k) plant.step(test::hold_torques(plant, pose.q, ff));
  }) << "the explicit contact held at 1 ms: retest whether the implicit step is needed";
}

// The reference step (springs explicit, a third of a tick) holds standing
// within the same bounds as the default one-tick step
// (HoldsFiveSecondsWithoutDriftOrSlip).
TEST_P(Standing, ReferenceStepHoldsWithoutDriftOrSlip) {
  plant::PlantOptions reference = options;
  reference.implicit_stiffness = false;
  plant::Plant p(model, reference);
  p.reset(standing.pose);
  const HoldMotion m = hold_and_measure(p, 2000);
  EXPECT_LT(m.drift, 0.01) << "pelvis height drift over 2 s";
  EXPECT_LT(m.slip, 0.005) << "foot slip over 2 s";
}

INSTANTIATE_TEST_SUITE_P(Models, Standing, ::testing::Values("atlas_v3_flat.urdf", "atlas_v3_toe.urdf"),
                         [](const auto& param_info) { return param_info.param.substr(0, param_info.param.find('.')); });

}  // namespace
}  // namespace hallux
