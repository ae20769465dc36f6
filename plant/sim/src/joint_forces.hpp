#pragma once
// The plant's own joint elements (limit stops, URDF viscous damping, toe
// spring-damper) as ONE Simbody force element looping over the joints.
// Simbody's per-joint MobilityLinearStop / MobilityLinearDamper /
// MobilityLinearSpring elements gave the same forces at ~56 elements' worth of
// per-element dispatch (virtual calls, dynamic_casts, body look-ups) in every
// force evaluation; here one loop reads q and u straight from the State.

#include <Simbody.h>

#include <vector>

namespace hallux::plant {

struct JointElement {
  SimTK::MobilizedBody body;  // a Pin: one q, one u, qdot == u
  bool has_stop = false;
  double lower = 0.0, upper = 0.0;  // rad, limit stop
  double stop_stiffness = 0.0;      // N m/rad
  double stop_dissipation = 0.0;    // s/rad (Hunt-Crossley, as MobilityLinearStop)
  double spring_stiffness = 0.0;    // N m/rad about q = 0 (toe spring)
  double damping = 0.0;             // N m s/rad
};

class JointForces : public SimTK::Force::Custom::Implementation {
 public:
  explicit JointForces(std::vector<JointElement> joints) : joints_(std::move(joints)) {}

  // Resolve each joint's q and u slots; call once the State is at Stage::Model
  // (the slots are fixed from then on: the plant changes no Model variable).
  void bind(const SimTK::State& s);

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

  // Index of the element on `body`, -1 if none.
  int find(SimTK::MobilizedBodyIndex body) const;
  // -d(torque)/d(u) of element `i` now: its damper plus the limit stop's
  // Hunt-Crossley term when the stop is engaged and pushing (for the plant's
  // semi-implicit toe step).
  double rate_slope(const SimTK::State& s, int i) const;
  // -d(torque)/d(q) of element `i` now: its spring plus the limit stop's
  // stiffness (with its Hunt-Crossley factor) while engaged and pushing.
  double angle_slope(const SimTK::State& s, int i) const;

 private:
  std::vector<JointElement> joints_;
  const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
  std::vector<int> q_index_, u_index_;  // into State::getQ() / getU()
};

}  // namespace hallux::plant
