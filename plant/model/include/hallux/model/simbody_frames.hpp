#pragma once
// The RobotModel in Simbody's terms, for the plant's system and the
// controller's reference one, so both build the same mobilizers (the same q
// and u).  Header-only; needs Simbody (link hallux_simbody).
#include <Simbody.h>

#include <Eigen/Geometry>

#include "hallux/model/robot_model.hpp"

namespace hallux::model {

inline SimTK::Vec3 to_vec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

inline SimTK::Transform to_transform(const Eigen::Isometry3d& T) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = T.linear()(r, c);
  return SimTK::Transform(SimTK::Rotation(m, true), to_vec3(T.translation()));
}

// Simbody wants the inertia about the body origin; the URDF gives it about
// the mass centre.
inline SimTK::MassProperties to_mass_properties(const Inertial& in) {
  SimTK::Mat33 I;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) I(r, c) = in.inertia(r, c);
  const SimTK::Vec3 com = to_vec3(in.com);
  return SimTK::MassProperties(in.mass, com, SimTK::Inertia(I).shiftFromMassCenter(-com, in.mass));
}

// A Pin turns about the z axes of its frames; R carries z onto the URDF
// axis, so the pin's angle is the URDF joint's.
struct PinFrames {
  SimTK::Transform inboard;   // in the parent body
  SimTK::Transform outboard;  // in the child body
};

inline PinFrames pin_frames(const Joint& j) {
  const SimTK::Rotation R(SimTK::UnitVec3(to_vec3(j.axis)), SimTK::ZAxis);
  return {to_transform(j.origin) * SimTK::Transform(R), SimTK::Transform(R)};
}

}  // namespace hallux::model
