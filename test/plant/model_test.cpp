// The committed models: totals as the URDF states them, the toe split.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "hallux/model/kinematics.hpp"
#include "plant_test_support.hpp"

namespace hallux {
namespace {

// Sum of <mass value> in the file, read without the model library.
double urdf_mass_sum(const std::string& path) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS);
  double sum = 0.0;
  for (auto* link = doc.RootElement()->FirstChildElement("link"); link; link = link->NextSiblingElement("link"))
    if (auto* inertial = link->FirstChildElement("inertial"))
      sum += inertial->FirstChildElement("mass")->DoubleAttribute("value");
  return sum;
}

TEST(Models, TotalMassIsTheUrdfSum) {
  for (const char* file : {"atlas_v3_flat.urdf", "atlas_v3_toe.urdf"}) {
    const model::RobotModel m = model::load_urdf(test::model_path(file));
    EXPECT_NEAR(m.total_mass(), urdf_mass_sum(test::model_path(file)), 1e-9) << file;
    EXPECT_NEAR(m.total_mass(), 147.674, 0.01) << file;
  }
}

TEST(Models, JointCountsMatchThePaper) {
  const model::RobotModel flat = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  const model::RobotModel toe = model::load_urdf(test::model_path("atlas_v3_toe.urdf"));
  // Atlas: 28 actuated joints (6 per arm and leg, 3 back, 1 neck)
  EXPECT_EQ(flat.num_joints(), 28);
  EXPECT_EQ(flat.actuated_joints().size(), 28u);
  EXPECT_FALSE(flat.has_toes());
  EXPECT_EQ(toe.num_joints(), 30);
  EXPECT_EQ(toe.actuated_joints().size(), 28u);
  ASSERT_TRUE(toe.has_toes());
  EXPECT_EQ(toe.joints[toe.toe_joint[0]].name, "l_leg_toe");
  EXPECT_EQ(toe.joints[toe.toe_joint[1]].name, "r_leg_toe");
  EXPECT_EQ(flat.contacts.size(), 8u);
  EXPECT_EQ(toe.contacts.size(), 16u);
}

TEST(Models, ToeSplitPreservesEachFootsMassAndCentreOfMass) {
  const model::RobotModel flat = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  const model::RobotModel toe = model::load_urdf(test::model_path("atlas_v3_toe.urdf"));
  const auto Xf =
      model::forward_kinematics(flat, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(flat.num_joints()));
  const auto Xt =
      model::forward_kinematics(toe, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(toe.num_joints()));
  for (int side = 0; side < 2; ++side) {
    const model::Inertial& foot = flat.links[flat.foot_link[side]].inertial;
    const model::Inertial& heel = toe.links[toe.foot_link[side]].inertial;
    const model::Inertial& tip = toe.links[toe.toe_link[side]].inertial;
    EXPECT_NEAR(heel.mass + tip.mass, foot.mass, 1e-9);
    const Eigen::Vector3d c_flat = Xf[flat.foot_link[side]] * foot.com;
    const Eigen::Vector3d c_toe =
        (heel.mass * (Xt[toe.foot_link[side]] * heel.com) + tip.mass * (Xt[toe.toe_link[side]] * tip.com)) /
        (heel.mass + tip.mass);
    EXPECT_LT((c_flat - c_toe).norm(), 1e-9);
  }
}

TEST(Models, MalformedUrdfGivesAClearError) {
  try {
    model::parse_urdf("<robot name='x'><link name='a'></robot>", "broken.urdf");
    FAIL() << "no error for malformed XML";
  } catch (const model::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.urdf: not a valid URDF"), std::string::npos) << e.what();
  }
  try {
    model::load_urdf("/nonexistent/robot.urdf");
    FAIL() << "no error for a missing file";
  } catch (const model::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read URDF '/nonexistent/robot.urdf'"), std::string::npos);
  }
  // valid XML, but no feet: the model cannot be simulated standing
  try {
    model::parse_urdf(
        "<robot name='x'><link name='a'><inertial><mass value='1'/>"
        "<inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link></robot>",
        "nofeet.urdf");
    FAIL() << "no error for a robot without feet";
  } catch (const model::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no left foot found"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hallux
