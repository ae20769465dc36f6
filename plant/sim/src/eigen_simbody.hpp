#pragma once
// 3-vectors between Eigen (the plant's interface) and SimTK (its Simbody world).
#include <Simbody.h>

#include <Eigen/Core>

namespace hallux::plant {

inline SimTK::Vec3 to_vec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace hallux::plant
