// The foot contact's friction laws: the stiction element's normal force is
// Simbody's, it holds a foot still under a tangential load below mu N, and
// lets it slide above.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_support.hpp"

namespace hallux {
namespace {

model::RobotPose sunk_standing_pose(const model::RobotModel& model, double sink) {
  model::RobotPose pose = model::solve_standing_pose(model, {}).pose;
  pose.base.translation().z() -= sink;
  return pose;
}

TEST(FootFriction, SlidingFrictionIsAtMostStatic) {
  // Both friction models: Simbody's Stribeck contact rejects mu_d > mu_s.
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  for (plant::FrictionModel law : {plant::FrictionModel::Stiction, plant::FrictionModel::Stribeck}) {
    plant::PlantOptions o;
    o.contact.friction = law;
    o.contact.static_friction = 0.5;
    o.contact.dynamic_friction = 0.9;
    const plant::Plant p(model, o);
    EXPECT_DOUBLE_EQ(p.options().contact.dynamic_friction, 0.5);
    EXPECT_DOUBLE_EQ(p.options().contact.static_friction, 0.5);
  }
}

TEST(FootFriction, StictionNormalForcesAreSimbodysHertzHuntCrossley) {
  for (const char* file : {"atlas_v3_flat.urdf", "atlas_v3_toe.urdf"}) {
    SCOPED_TRACE(file);
    const model::RobotModel model = model::load_urdf(test::model_path(file));
    plant::PlantOptions stiction, stribeck;
    stribeck.contact.friction = plant::FrictionModel::Stribeck;
    plant::Plant a(model, stiction), b(model, stribeck);
    const model::RobotPose pose = sunk_standing_pose(model, 0.4e-3);
    a.reset(pose);
    b.reset(pose);
    const plant::FootWrenches wa = a.foot_wrenches(), wb = b.foot_wrenches();
    double total = 0.0;
    for (int f = 0; f < 2; ++f) {
      total += wb.foot[f][2] + wb.toe[f][2];
      for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(wa.foot[f][k], wb.foot[f][k], 1e-6 * std::abs(wb.foot[f][2]) + 1e-9) << "foot " << f << " " << k;
        EXPECT_NEAR(wa.toe[f][k], wb.toe[f][k], 1e-6 * std::abs(wb.toe[f][2]) + 1e-9) << "toe " << f << " " << k;
      }
    }
    EXPECT_GT(total, 100.0) << "the sunk pose should load the soles";
  }
}

// Standing under the joint hold, pushed sideways at the pelvis for 2 s.
struct PushedStanding {
  model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_toe.urdf"));
  double slip_after(const plant::PlantOptions& options, double push_fraction_of_weight) {
    plant::Plant plant(model, options);
    const model::RobotPose pose = model::solve_standing_pose(model, {}).pose;
    const Eigen::VectorXd ff = model::static_standing_torques(model, pose, options.gravity);
    plant.reset(pose);
    for (int k = 0; k < 500; ++k) plant.step(test::hold_torques(plant, pose.q, ff));
    const Eigen::Vector3d start = plant.link_pose(model.foot_link[0]).translation();
    const double weight = model.total_mass() * options.gravity;
    plant.push(0, Eigen::Vector3d(0.0, push_fraction_of_weight * weight, 0.0), Eigen::Vector3d::Zero(), 2.0);
    for (int k = 0; k < 2000; ++k) plant.step(test::hold_torques(plant, pose.q, ff));
    return (plant.link_pose(model.foot_link[0]).translation() - start).head<2>().norm();
  }
};

TEST(FootFriction, StictionHoldsAFootUnderATangentialLoadBelowMuN) {
  PushedStanding s;
  plant::PlantOptions stiction, stribeck;
  stribeck.contact.friction = plant::FrictionModel::Stribeck;
  const double held = s.slip_after(stiction, 0.05), crept = s.slip_after(stribeck, 0.05);
  RecordProperty("stiction_slip_m", std::to_string(held));
  RecordProperty("stribeck_slip_m", std::to_string(crept));
  // 5 % of the weight sideways is 1/18 of the friction cone: a real foot stays.
  EXPECT_LT(held, 1e-3) << "stiction: foot moved under a push far inside the friction cone";
}

TEST(FootFriction, StictionLetsAFootSlideAboveMuN) {
  PushedStanding s;
  plant::PlantOptions slippery;
  slippery.contact.static_friction = 0.02;
  slippery.contact.dynamic_friction = 0.02;
  EXPECT_GT(s.slip_after(slippery, 0.05), 0.05) << "a push of 2.5 x mu N should drag the feet";
}

}  // namespace
}  // namespace hallux
