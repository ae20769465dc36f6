// A QP answer that asks a joint for more than max_effort_ratio times its URDF
// effort limit is not sent: the tick goes to the fallback hold and says why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "controller_test_support.hpp"
#include "hallux/controller/walking_controller.hpp"
#include "hallux/plant/plant.hpp"
#include "hallux/robot_state_t.hpp"

namespace hallux {
namespace {

// The largest |tau| / effort over the actuated joints.
double effort_ratio(const model::RobotModel& model, const Eigen::VectorXd& tau) {
  double ratio = 0.0;
  for (int j = 0; j < model.num_joints(); ++j)
    if (model.joints[j].effort > 0.0) ratio = std::max(ratio, std::abs(tau[j]) / model.joints[j].effort);
  return ratio;
}

TEST(EffortGuard, AnAnswerBeyondTheRatioGoesToTheFallbackHold) {
  const model::RobotModel model = model::load_urdf(test::model_file("toe"));
  plant::PlantOptions po;
  po.model_path = model.source;
  plant::Plant plant(model, po);
  const model::RobotPose start = model::solve_standing_pose(model, {}).pose;
  plant.reset(start);
  robot_state_t msg;
  plant.fill_state(msg);
  controller::StateDecoder decoder(model);
  controller::RobotStateInput in;
  std::string error;
  ASSERT_TRUE(decoder.decode(msg, in, error)) << error;

  controller::ControllerParameters p;
  double ratio = 0.0;
  {
    controller::WalkingController c(model, p, &start);
    const controller::ControllerOutput& out = c.update(in);
    ASSERT_TRUE(out.qp_ok) << out.status;
    ratio = effort_ratio(model, out.tau);
    ASSERT_GT(ratio, 0.0);
    EXPECT_LE(ratio, p.max_effort_ratio) << "standing stays within the default";
  }
  p.max_effort_ratio = 2.0 * ratio;
  {
    controller::WalkingController c(model, p, &start);
    EXPECT_TRUE(c.update(in).qp_ok) << "an answer within the ratio is sent";
  }
  p.max_effort_ratio = 0.5 * ratio;
  controller::WalkingController c(model, p, &start);
  const controller::ControllerOutput& out = c.update(in);
  EXPECT_FALSE(out.qp_ok);
  EXPECT_EQ(out.status, "over effort");
  EXPECT_GT(out.kp.maxCoeff(), 0.0) << "the fallback hold's joint PD runs instead";
}

}  // namespace
}  // namespace hallux
