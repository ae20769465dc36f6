// Physics of the plant: energy in free fall, the toe spring law and range.
#include <gtest/gtest.h>

#include "plant_test_support.hpp"

namespace hallux {
namespace {

model::RobotModel toe_model() { return model::load_urdf(test::model_path("atlas_v3_toe.urdf")); }

TEST(FreeFall, ConservesEnergyWithoutContactOrDamping) {
  const model::RobotModel model = toe_model();
  plant::PlantOptions options;
  options.joint_damping_from_urdf = false;
  options.toe_damping = 0.0;
  options.limit_dissipation = 0.0;
  plant::Plant plant(model, options);
  // The standing posture keeps every joint off its limits.
  model::RobotPose pose = model::solve_standing_pose(model, {}).pose;
  pose.base.translation() = Eigen::Vector3d(0, 0, 20.0);  // 1 s of fall drops 4.9 m: no contact
  // Joints swinging, so the test sees internal motion, not only a falling brick.
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(model.num_joints());
  for (int j = 0; j < model.num_joints(); ++j) qd[j] = 0.3 * std::sin(1.0 + j);
  plant.reset(pose, qd);
  const double m = model.total_mass(), g = options.gravity;
  // Energy of the motion about the CoM (kinetic + toe spring): gravity cannot change it.
  auto internal_energy = [&] {
    const Eigen::Vector3d v = plant.centre_of_mass_velocity();
    return plant.total_energy() - m * g * plant.centre_of_mass().z() - 0.5 * m * v.squaredNorm();
  };
  const double e0 = plant.total_energy(), i0 = internal_energy();
  double worst_internal = 0.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.num_joints());
  for (int k = 0; k < 1000; ++k) {
    plant.step(zero);
    worst_internal = std::max(worst_internal, std::abs(internal_energy() - i0));
  }
  RecordProperty("internal_energy_drift_J", std::to_string(worst_internal));
  ASSERT_GT(i0, 0.5);
  EXPECT_LT(worst_internal, 0.01 * i0) << "internal energy " << i0 << " J";
  // Semi-explicit Euler under uniform gravity loses exactly m g^2 h t / 2; the
  // total must not lose more than that (plus 1 % of the internal energy).
  const double euler_loss = m * g * g * plant.integrator_step() * plant.time() / 2.0;
  EXPECT_LT(std::abs(plant.total_energy() - e0), euler_loss + 0.01 * i0);
  EXPECT_LT(plant.link_pose(0).translation().z(), 20.0 - 4.0);  // it did fall
  const plant::FootWrenches w = plant.foot_wrenches();
  EXPECT_EQ(w.foot[0].norm() + w.foot[1].norm(), 0.0);
}

TEST(ToeSpring, TorqueIsMinusKThetaMinusBThetaDot) {
  const model::RobotModel model = toe_model();
  plant::PlantOptions options;
  options.toe_stiffness = 250.0;
  options.toe_damping = 0.4;
  plant::Plant plant(model, options);
  model::RobotPose pose;
  pose.q = Eigen::VectorXd::Zero(model.num_joints());
  pose.base.translation() = Eigen::Vector3d(0, 0, 5.0);
  const int toe = model.toe_joint[0];
  for (double theta : {-0.5, -0.1, 0.0, 0.2, 0.6}) {
    for (double rate : {-2.0, 0.0, 1.5}) {
      pose.q[toe] = theta;
      Eigen::VectorXd qd = Eigen::VectorXd::Zero(model.num_joints());
      qd[toe] = rate;
      plant.reset(pose, qd);
      const double expected = -250.0 * theta - 0.4 * rate;
      EXPECT_NEAR(plant.passive_joint_torques()[toe], expected, 1e-9) << theta << " " << rate;
      EXPECT_NEAR(plant.joint_torques()[toe], expected, 1e-9);
    }
  }
}

TEST(ToeSpring, RespectsItsRange) {
  // Flung towards each limit in free flight with the spring off: the limit
  // stop catches it at the limit (flexion +45 deg, extension -70 deg).
  const model::RobotModel model = toe_model();
  plant::PlantOptions options;
  options.toe_stiffness = 0.0;
  options.toe_damping = 0.0;
  plant::Plant plant(model, options);
  const int toe = model.toe_joint[0];
  const model::Joint& joint = model.joints[toe];
  EXPECT_NEAR(joint.lower, -70.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(joint.upper, 45.0 * M_PI / 180.0, 1e-6);
  for (double direction : {+1.0, -1.0}) {
    model::RobotPose pose;
    pose.q = Eigen::VectorXd::Zero(model.num_joints());
    pose.base.translation() = Eigen::Vector3d(0, 0, 50.0);
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(model.num_joints());
    qd[toe] = direction * 20.0;  // rad/s
    plant.reset(pose, qd);
    double extreme = 0.0;
    for (int k = 0; k < 300; ++k) {
      plant.step(Eigen::VectorXd::Zero(model.num_joints()));
      const double q = plant.pose().q[toe];
      extreme = direction > 0 ? std::max(extreme, q) : std::min(extreme, q);
    }
    const double limit = direction > 0 ? joint.upper : joint.lower;
    EXPECT_GT(std::abs(extreme), std::abs(limit) - 0.01) << "did not reach the limit, direction " << direction;
    EXPECT_LT(std::abs(extreme), std::abs(limit) + 2.0 * M_PI / 180.0) << "passed the limit, direction " << direction;
    const double q_end = plant.pose().q[toe];
    EXPECT_TRUE(q_end >= joint.lower - 0.035 && q_end <= joint.upper + 0.035) << q_end;
  }
}

}  // namespace
}  // namespace hallux
