#pragma once
// Mesh operations done once, when the page is written, so the page itself
// needs no clipping: baking a part's placement into its vertices and cutting
// a mesh along a plane (the foot mesh at the toe joint).

#include <Eigen/Geometry>

#include "hallux/render/mesh_library.hpp"

namespace hallux::view {

using render::TriangleMesh;

// `m` scaled per axis by `scale`, then moved by `pose`; normals follow
// (inverse-transpose of the scale) and stay unit length.
TriangleMesh transformed(const TriangleMesh& m, const Eigen::Isometry3d& pose,
                         const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// The part of `m` where plane.head<3>() . p + plane[3] >= 0.  Triangles that
// cross the plane are cut along it (new vertices on the cut edges, shared by
// the triangles on both sides of an edge), so the two halves of a cut mesh
// meet without gaps or overlap.
TriangleMesh keep_side(const TriangleMesh& m, const Eigen::Vector4d& plane);

// Area of all triangles (for tests: the halves of a cut add up to the whole).
double surface_area(const TriangleMesh& m);

}  // namespace hallux::view
