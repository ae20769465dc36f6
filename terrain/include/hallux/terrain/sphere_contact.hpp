#pragma once
// Where a sphere touches the terrain: the deepest of its overlaps with the
// top face of the ground under its centre, the sides and top edges of boxes
// rising beside it, and the walls of a pit it is in.  One contact per sphere
// (a foot's 1 cm corner spheres touch one face at a time; in an inside corner
// the deeper face wins).
//
// On the top face the contact is the one of a sphere on a plane z = h, with
// the same arithmetic as the plane z = 0 (so flat ground gives the same
// numbers as a ground plane did).

#include <Eigen/Core>

#include "hallux/terrain/terrain.hpp"

namespace hallux::terrain {

struct SphereContact {
  bool touching = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // middle of the overlap
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // out of the terrain, unit
  double depth = 0.0;                                 // m, > 0 when touching
  // Which face: 0 the ground's top, 1 + i box i's top, 1 + n + i box i's
  // sides or top edges, 1 + 2n + i the ground's wall around pit box i
  // (n boxes).  A contact that moves to another face starts afresh.
  int feature = -1;
};

SphereContact sphere_contact(const Terrain& terrain, const Eigen::Vector3d& centre, double radius);

}  // namespace hallux::terrain
