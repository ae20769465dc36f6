// plant::SlideWatch: a foot in planned support that moves as a whole is a
// fall; one that rolls about a point it keeps still, or a foot out of
// support, is not.
#include <gtest/gtest.h>

#include "hallux/model/model_files.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/plant/slide_watch.hpp"

namespace hallux {
namespace {

constexpr int kDouble = 0, kLeftSingle = 1, kRightSingle = 2, kStanding = 3;

struct Standing {
  model::RobotModel robot = model::load_urdf(model::resolve_model("flat"));
  model::RobotPose pose = model::solve_standing_pose(robot, {}).pose;
  plant::Plant plant{robot, [this] {
                       plant::PlantOptions o;
                       o.model_path = robot.source;
                       return o;
                     }()};
  model::RobotPose shifted(double dx, double dy) const {
    model::RobotPose p = pose;
    // 1 mm into the ground, so the feet carry load: a foot is anchored only in contact.
    p.base.translation() += Eigen::Vector3d(dx, dy, -0.001);
    return p;
  }
};

TEST(SlideWatch, ReportsAWholeFootMovingInSupport) {
  Standing s;
  plant::SlideWatch watch(s.robot, 0.05);
  s.plant.reset(s.shifted(0.0, 0.0));
  EXPECT_EQ(watch.update(s.plant, kStanding), "");  // anchors both feet
  s.plant.reset(s.shifted(0.03, 0.0));
  EXPECT_EQ(watch.update(s.plant, kDouble), "") << "3 cm is within the 5 cm limit";
  EXPECT_NEAR(watch.max_slide(), 0.03, 1e-9);
  s.plant.reset(s.shifted(0.0, -0.06));
  const std::string why = watch.update(s.plant, kDouble);
  EXPECT_EQ(why.rfind("foot slid 0.060 m at t=0.000 s (left foot", 0), 0u) << why;
}

TEST(SlideWatch, AFootOutOfSupportMayMoveAndIsAnchoredAgain) {
  Standing s;
  plant::SlideWatch watch(s.robot, 0.05);
  s.plant.reset(s.shifted(0.0, 0.0));
  EXPECT_EQ(watch.update(s.plant, kStanding), "");     // anchors both feet
  EXPECT_EQ(watch.update(s.plant, kRightSingle), "");  // the left foot swings: its anchor goes
  // Everything 10 cm on, now in left single support: the left foot takes a
  // new anchor where it is, the right one is out of support.
  s.plant.reset(s.shifted(0.10, 0.0));
  EXPECT_EQ(watch.update(s.plant, kLeftSingle), "");
  EXPECT_EQ(watch.update(s.plant, kLeftSingle), "");
  EXPECT_LT(watch.max_slide(), 1e-9);
  // The right foot had stayed anchored while in support: moving it is a slide.
  plant::SlideWatch right(s.robot, 0.05);
  s.plant.reset(s.shifted(0.0, 0.0));
  right.update(s.plant, kRightSingle);
  s.plant.reset(s.shifted(0.10, 0.0));
  EXPECT_NE(right.update(s.plant, kRightSingle).find("right foot"), std::string::npos);
}

TEST(SlideWatch, AFootOffTheGroundIsNotSliding) {
  Standing s;
  plant::SlideWatch watch(s.robot, 0.05);
  s.plant.reset(s.shifted(0.0, 0.0));
  watch.update(s.plant, kStanding);
  // Lifted 5 cm (no load) and carried 10 cm on while the plan still says support.
  model::RobotPose up = s.shifted(0.10, 0.0);
  up.base.translation().z() += 0.05;
  s.plant.reset(up);
  EXPECT_EQ(watch.update(s.plant, kStanding), "");
}

TEST(SlideWatch, RollingAboutTheFrontEdgeIsNoSlide) {
  Standing s;
  plant::SlideWatch watch(s.robot, 0.01);
  const model::RobotPose down = s.shifted(0.0, 0.0);
  s.plant.reset(down);
  watch.update(s.plant, kStanding);
  // Pitch the whole robot 20 degrees about the line through the left sole's
  // front contact points: those points stay, so the left foot has not slid.
  const model::ContactPoint* front = nullptr;
  for (const model::ContactPoint& c : s.robot.contacts)
    if (c.foot == 0 && (!front || c.sole_point().x() > front->sole_point().x())) front = &c;
  ASSERT_NE(front, nullptr);
  const Eigen::Vector3d pivot = s.plant.link_pose(front->link) * front->sole_point();
  Eigen::Isometry3d roll = Eigen::Isometry3d::Identity();
  roll.translate(pivot).rotate(Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY())).translate(-pivot);
  model::RobotPose pitched = down;
  pitched.base = roll * down.base;
  s.plant.reset(pitched);
  EXPECT_EQ(watch.update(s.plant, kLeftSingle), "");
  EXPECT_LT(watch.max_slide(), 1e-3);
}

TEST(SlideWatch, OffWithoutALimitOrWithoutAPlan) {
  Standing s;
  plant::SlideWatch off(s.robot, 0.0), no_plan(s.robot, 0.05);
  s.plant.reset(s.shifted(0.0, 0.0));
  off.update(s.plant, kStanding);
  no_plan.update(s.plant, -1);
  s.plant.reset(s.shifted(0.5, 0.0));
  EXPECT_EQ(off.update(s.plant, kStanding), "");
  EXPECT_EQ(no_plan.update(s.plant, -1), "");
}

}  // namespace
}  // namespace hallux
