// The feet on the terrain: a block's top carries the robot as the ground
// does, a block's side pushes a foot back, and the Stribeck contact refuses
// a terrain it cannot model.
#include <gtest/gtest.h>

#include <sstream>

#include "hallux/model/kinematics.hpp"
#include "hallux/terrain/terrain_spec.hpp"
#include "plant_test_support.hpp"

namespace hallux {
namespace {

terrain::Terrain boxes(const std::string& text) {
  std::istringstream in(text);
  return terrain::read_terrain(in, "test.terrain");
}

// Pelvis height and the soles' vertical force after 1 s under the joint hold.
struct Settled {
  double pelvis_z = 0.0, fz = 0.0;
};
Settled stand(const model::RobotModel& model, const terrain::Terrain& ground, double lift) {
  plant::PlantOptions o;
  o.terrain = ground;
  plant::Plant plant(model, o);
  model::RobotPose pose = model::solve_standing_pose(model, {}).pose;
  const Eigen::VectorXd ff = model::static_standing_torques(model, pose, o.gravity);
  pose.base.translation().z() += lift;
  plant.reset(pose);
  for (int k = 0; k < 1000; ++k) plant.step(test::hold_torques(plant, pose.q, ff));
  Settled s;
  s.pelvis_z = plant.link_pose(0).translation().z();
  const plant::FootWrenches w = plant.foot_wrenches();
  for (int f = 0; f < 2; ++f) s.fz += w.foot[f][2] + w.toe[f][2];
  return s;
}

TEST(TerrainContact, StandsOnABlockTopAsOnTheGround) {
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_toe.urdf"));
  const Settled ground = stand(model, {}, 0.0);
  const Settled block = stand(model, boxes("-1 1 -1 1 0.12\n"), 0.12);
  const double weight = model.total_mass() * 9.81;
  EXPECT_NEAR(block.pelvis_z, ground.pelvis_z + 0.12, 1e-3);
  EXPECT_NEAR(block.fz, weight, 0.05 * weight);
  // A pit lowers it just the same.
  const Settled pit = stand(model, boxes("-1 1 -1 1 -0.07\n"), -0.07);
  EXPECT_NEAR(pit.pelvis_z, ground.pelvis_z - 0.07, 1e-3);
}

TEST(TerrainContact, ABlockSidePushesTheToesBack) {
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  const model::RobotPose pose = model::solve_standing_pose(model, {}).pose;
  const auto X = model::forward_kinematics(model, pose.base, pose.q);
  double front = -1e9;
  for (const model::ContactPoint& c : model.contacts) front = std::max(front, (X[c.link] * c.centre).x() + c.radius);
  // A 5 cm block whose side is 3 mm into the front spheres of both feet.
  std::ostringstream text;
  text << front - 0.003 << " 3 -1 1 0.05\n";
  plant::PlantOptions o;
  o.terrain = boxes(text.str());
  plant::Plant plant(model, o);
  plant.reset(pose);
  const plant::FootWrenches w = plant.foot_wrenches();
  for (int f = 0; f < 2; ++f) {
    SCOPED_TRACE(f);
    EXPECT_LT(w.foot[f][0], -200.0) << "the side pushes the foot back along -x";
    EXPECT_NEAR(w.foot[f][1], 0.0, 1e-6 * std::abs(w.foot[f][0]));
  }
}

TEST(TerrainContact, StribeckContactRefusesTerrain) {
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  plant::PlantOptions o;
  o.contact.friction = plant::FrictionModel::Stribeck;
  o.terrain = terrain::parse_terrain("step:1:0.1");
  try {
    plant::Plant p(model, o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--friction-model stiction"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hallux
