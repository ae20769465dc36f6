#pragma once
// A RobotModel turned into a Simbody MultibodySystem: free-floating root,
// pin joints about the URDF axes, joint-limit stops, toe springs, sphere
// contacts at the sole points against the terrain (a z-up ground half-space
// when flat).
// Holds only the (immutable after build) system; the State lives in Plant.

#include <Simbody.h>

#include <memory>
#include <vector>

#include "hallux/model/robot_model.hpp"
#include "hallux/plant/plant_options.hpp"
#include "hallux/plant/sphere_ground_contact.hpp"

namespace hallux::plant {

class JointForces;

// Which foot part a contact surface belongs to.
struct SurfaceOwner {
  int foot = -1;  // 0 left, 1 right, -1 ground
  bool on_toe = false;
};

class SimbodyRobot {
 public:
  SimbodyRobot(const model::RobotModel& model, const PlantOptions& options);
  SimbodyRobot(const SimbodyRobot&) = delete;
  SimbodyRobot& operator=(const SimbodyRobot&) = delete;

  const model::RobotModel& model() const { return model_; }
  const PlantOptions& options() const { return options_; }

  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const SimTK::Force::DiscreteForces& discrete_forces() const { return discrete_; }
  const SimTK::CompliantContactSubsystem& contact() const { return contact_; }
  const SimTK::ContactTrackerSubsystem& tracker() const { return tracker_; }

  // Mobilized body of model link i (links[0] is the free root).
  const SimTK::MobilizedBody& body(int link) const { return bodies_[link]; }
  // Mobilized body whose pin is model joint j.
  const SimTK::MobilizedBody& joint_body(int joint) const { return bodies_[model_.joints[joint].child_link]; }
  SurfaceOwner surface_owner(SimTK::ContactSurfaceIndex index) const;
  // The stiction contact element (FrictionModel::Stiction), else null.
  SphereGroundContact* sphere_contact() const { return sphere_contact_; }
  // -d(torque)/d(qdot) of model joint j's own elements (damper, engaged limit
  // stop) in state s; 0 for a joint without any.
  double joint_rate_slope(const SimTK::State& s, int joint) const;
  // -d(torque)/d(q) of the same elements (toe spring, engaged limit stop).
  double joint_angle_slope(const SimTK::State& s, int joint) const;

  // Call once after construction (builds the topology).
  SimTK::State initial_state();

 private:
  void add_bodies();
  void add_forces();

  model::RobotModel model_;
  PlantOptions options_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::ContactTrackerSubsystem tracker_;
  SimTK::CompliantContactSubsystem contact_;
  SimTK::Force::DiscreteForces discrete_;
  JointForces* joint_forces_ = nullptr;            // owned by its Force::Custom in forces_
  SphereGroundContact* sphere_contact_ = nullptr;  // likewise; null under Stribeck friction
  std::vector<SimTK::MobilizedBody> bodies_;
  // (mobilized body, ordinal on that body) of each foot contact sphere
  std::vector<std::pair<SimTK::MobilizedBodyIndex, int>> contact_surfaces_;
  std::vector<ContactSphere> spheres_;                // the same spheres: geometry, body and owning foot part
  mutable std::vector<SurfaceOwner> owner_by_index_;  // filled lazily after topology
};

}  // namespace hallux::plant
