// The whole-body core on its own, driven by hand-made commands (no walking
// layer): contact activity and force bounds, the passive joints' rows, the
// workspaces that share one dynamics model.
#include <gtest/gtest.h>

#include "controller_test_support.hpp"
#include "hallux/controller/whole_body_core.hpp"
#include "hallux/model/standing_pose.hpp"

namespace hallux {
namespace {

using namespace controller;

class Core : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    pose_ = model::solve_standing_pose(model_, {}).pose;
    dyn_.set_state(pose_.base, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), pose_.q,
                   Eigen::VectorXd::Zero(model_.num_joints()));
  }
  // Standing still: zero momentum rate, the posture held where it is, every
  // contact point active, the toes' spring torque zero (q = 0 at rest).
  WholeBodyCommand standing_command() const {
    WholeBodyCommand c;
    c.momentum_weight = Vector6::Constant(1.0);
    c.posture.q = pose_.q;
    c.posture.kp = Eigen::VectorXd::Constant(model_.num_joints(), 10.0);
    c.posture.kd = Eigen::VectorXd::Constant(model_.num_joints(), 1.0);
    c.posture.weight = Eigen::VectorXd::Constant(dyn_.nv(), 1e-3);
    c.contacts.resize(model_.contacts.size());
    for (int j : core_.passive_joints()) c.passive.push_back({j, 0.0, false});
    c.vdot_weight = Eigen::VectorXd::Constant(dyn_.nv(), 1e-3);
    return c;
  }
  double weight() const { return dyn_.mass() * dyn_.gravity(); }

  model::RobotModel model_ = model::load_urdf(test::model_file(GetParam()));
  model::RobotPose pose_;
  RobotDynamics dyn_{model_};
  WholeBodyCore core_{model_, CoreParameters{}};
  WholeBodyOutput out_;
  WholeBodyDiagnostics diag_;
};

TEST_P(Core, CarriesTheWeightOnTheActiveContactsOnly) {
  WholeBodyCommand c = standing_command();
  for (size_t i = 0; i < model_.contacts.size(); ++i) c.contacts[i].active = model_.contacts[i].foot == 0;
  ASSERT_TRUE(core_.solve(dyn_, c, out_, diag_)) << out_.status;
  EXPECT_LT(out_.foot_force[1].norm(), 1e-6);  // the solver's round-off only
  EXPECT_NEAR(out_.foot_force[0].z(), weight(), 0.01 * weight());
  EXPECT_LT(diag_.equality_residual, 1e-6);
  EXPECT_LT(diag_.id_base_residual, 1e-6);
}

TEST_P(Core, KeepsEveryMultiplierWithinItsBounds) {
  WholeBodyCommand c = standing_command();
  // The left foot may carry at most ~10 % of the weight; the right needs at
  // least 5 N per basis vector.
  int left_points = 0;
  for (const model::ContactPoint& p : model_.contacts) left_points += p.foot == 0;
  const double cap = 0.1 * weight() / (left_points * kBasisPerContact);
  for (size_t i = 0; i < model_.contacts.size(); ++i) {
    if (model_.contacts[i].foot == 0)
      c.contacts[i].rho_max = cap;
    else
      c.contacts[i].rho_min = 5.0;
  }
  ASSERT_TRUE(core_.solve(dyn_, c, out_, diag_)) << out_.status;
  for (size_t i = 0; i < model_.contacts.size(); ++i)
    for (int k = 0; k < kBasisPerContact; ++k) {
      const double rho = out_.rho[kBasisPerContact * static_cast<int>(i) + k];
      if (model_.contacts[i].foot == 0)
        EXPECT_LE(rho, cap + 1e-9);
      else
        EXPECT_GE(rho, 5.0 - 1e-9);
    }
  EXPECT_LT(out_.foot_force[0].z(), 0.11 * weight());
  EXPECT_GT(out_.foot_force[1].z(), 0.85 * weight());
}

TEST_P(Core, PassiveJointsGetTheirGivenTorque) {
  if (core_.passive_joints().empty()) GTEST_SKIP() << "no passive joints in " << GetParam();
  WholeBodyCommand c = standing_command();
  for (PassiveJointCommand& p : c.passive) p.torque = -12.5;
  ASSERT_TRUE(core_.solve(dyn_, c, out_, diag_)) << out_.status;
  for (int j : core_.passive_joints()) EXPECT_EQ(out_.tau[j], -12.5);
  EXPECT_LT(diag_.equality_residual, 1e-6);  // the QP planned with that torque
  // Held still: zero planned acceleration whatever the torque.
  for (PassiveJointCommand& p : c.passive) p.hold_still = true;
  ASSERT_TRUE(core_.solve(dyn_, c, out_, diag_)) << out_.status;
  for (int j : core_.passive_joints()) EXPECT_NEAR(out_.vdot[dyn_.joint_v(j)], 0.0, 1e-9);
}

TEST_P(Core, WorkspacesOnOneModelAreIndependent) {
  auto shared = std::make_shared<const DynamicsModel>(model_, 9.81);
  RobotDynamics a(shared), b(shared);
  Eigen::VectorXd q = pose_.q, qd = Eigen::VectorXd::Zero(model_.num_joints());
  a.set_state(pose_.base, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q, qd);
  q[model_.find_joint("l_leg_kny")] += 0.5;
  b.set_state(pose_.base, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q, qd);
  const int foot = model_.foot_link[0];
  EXPECT_GT((a.link_pose(foot).translation() - b.link_pose(foot).translation()).norm(), 0.05);
  EXPECT_LT((a.link_pose(foot).translation() - dyn_.link_pose(foot).translation()).norm(), 1e-12);
}

TEST_P(Core, RejectsACommandOfTheWrongShape) {
  WholeBodyCommand c = standing_command();
  c.contacts.pop_back();
  EXPECT_THROW(core_.solve(dyn_, c, out_, diag_), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Models, Core, ::testing::Values("flat", "toe"));

}  // namespace
}  // namespace hallux
