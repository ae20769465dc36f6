// The controller takes the toe spring from the state the plant publishes:
// the QP's toe rows and the toe torques it reports follow ROBOT_STATE's
// toe_stiffness and toe_damping, so plant and controller cannot disagree.
#include <gtest/gtest.h>

#include "controller_test_support.hpp"
#include "hallux/controller/walking_controller.hpp"
#include "hallux/plant/plant.hpp"
#include "hallux/robot_state_t.hpp"

#include <cmath>

namespace hallux {
namespace {

TEST(ToeSpring, ComesFromTheState) {
  const model::RobotModel model = model::load_urdf(test::model_file("toe"));
  plant::PlantOptions po;
  po.model_path = model.source;
  const model::RobotPose start = model::solve_standing_pose(model, {}).pose;
  controller::StateDecoder decoder(model);
  const int toe = model.toe_joint[0];
  for (double k : {30.0, 300.0, 1000.0}) {
    po.toe_stiffness = k;
    po.toe_damping = 0.25;
    plant::Plant plant(model, po);
    model::RobotPose bent = start;
    bent.q[toe] = -0.05;
    plant.reset(bent);
    robot_state_t msg;
    plant.fill_state(msg);
    EXPECT_EQ(msg.toe_stiffness, k);
    controller::RobotStateInput in;
    std::string error;
    ASSERT_TRUE(decoder.decode(msg, in, error)) << error;
    controller::WalkingController c(model, controller::ControllerParameters{}, &start);
    const controller::ControllerOutput& out = c.update(in);
    ASSERT_TRUE(out.qp_ok) << out.status;
    EXPECT_NEAR(out.tau[toe], -k * in.q[toe] - 0.25 * in.qd[toe], 1e-9) << "k " << k;
    EXPECT_LT(c.diagnostics().equality_residual, 1e-6);
  }
}

TEST(ToeSpring, StateWithoutAValidSpringOrTickIsRejected) {
  const model::RobotModel model = model::load_urdf(test::model_file("toe"));
  plant::PlantOptions po;
  po.model_path = model.source;
  plant::Plant plant(model, po);
  plant.reset(model::solve_standing_pose(model, {}).pose);
  controller::StateDecoder decoder(model);
  controller::RobotStateInput in;
  std::string error;
  for (auto mutate : {+[](robot_state_t& m) { m.tick_period = 0.0; }, +[](robot_state_t& m) { m.toe_stiffness = -1.0; },
                      +[](robot_state_t& m) { m.toe_damping = std::nan(""); }}) {
    robot_state_t msg;
    plant.fill_state(msg);
    mutate(msg);
    EXPECT_FALSE(decoder.decode(msg, in, error));
    EXPECT_NE(error.find("tick_period"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace hallux
