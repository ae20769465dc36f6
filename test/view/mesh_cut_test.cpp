// Cutting a mesh along a plane and baking a placement into it.
#include <gtest/gtest.h>

#include <cmath>

#include "hallux/view/mesh_cut.hpp"

using namespace hallux::view;

namespace {

// A closed unit cube, [0, 1]^3, 8 shared corners, outward winding.
TriangleMesh cube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    const float x = i & 1, y = (i >> 1) & 1, z = (i >> 2) & 1;
    m.positions.insert(m.positions.end(), {x, y, z});
    const Eigen::Vector3f n = Eigen::Vector3f(x - 0.5f, y - 0.5f, z - 0.5f).normalized();
    m.normals.insert(m.normals.end(), {n.x(), n.y(), n.z()});
  }
  const unsigned faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) m.indices.insert(m.indices.end(), {f[0], f[1], f[2]});
  return m;
}

Eigen::Vector3f vertex(const TriangleMesh& m, size_t i) {
  return Eigen::Vector3f(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
}

}  // namespace

TEST(MeshCut, HalvesKeepTheirSideAndAddUpToTheWhole) {
  const TriangleMesh m = cube();
  ASSERT_NEAR(surface_area(m), 6.0, 1e-6);
  // x <= 0.3 and x >= 0.3.
  const TriangleMesh back = keep_side(m, Eigen::Vector4d(-1, 0, 0, 0.3));
  const TriangleMesh front = keep_side(m, Eigen::Vector4d(1, 0, 0, -0.3));
  for (size_t i = 0; i < back.positions.size() / 3; ++i) EXPECT_LE(vertex(back, i).x(), 0.3f + 1e-6f);
  for (size_t i = 0; i < front.positions.size() / 3; ++i) EXPECT_GE(vertex(front, i).x(), 0.3f - 1e-6f);
  // Back: the x = 0 face and 0.3 of four side faces; front: the rest.
  EXPECT_NEAR(surface_area(back), 1.0 + 4 * 0.3, 1e-5);
  EXPECT_NEAR(surface_area(front), 1.0 + 4 * 0.7, 1e-5);
  // Cut points are shared by the triangles of an edge: the 4 corners at
  // x = 0 and one point on each of the 8 crossing edges (4 cube edges, 4 face
  // diagonals); unshared it would be 4 + 16.
  EXPECT_EQ(back.positions.size() / 3, 12u);
  for (float n : back.normals) EXPECT_TRUE(std::isfinite(n));
}

TEST(MeshCut, WholeOrNothing) {
  const TriangleMesh m = cube();
  EXPECT_EQ(keep_side(m, Eigen::Vector4d(1, 0, 0, 5)).indices.size(), m.indices.size());
  EXPECT_TRUE(keep_side(m, Eigen::Vector4d(1, 0, 0, -5)).indices.empty());
}

TEST(MeshCut, TransformedMovesScalesAndKeepsNormalsUnitAndOutward) {
  const TriangleMesh m = cube();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(1, 2, 3);
  const TriangleMesh t = transformed(m, pose, Eigen::Vector3d(2, 1, 1));
  // Corner (1, 0, 0) -> scaled (2, 0, 0) -> rotated (0, 2, 0) -> moved (1, 4, 3).
  EXPECT_NEAR((vertex(t, 1) - Eigen::Vector3f(1, 4, 3)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR(surface_area(t), 2 * (2 + 2 + 1), 1e-4);  // a 2 x 1 x 1 box
  for (size_t i = 0; i < t.normals.size(); i += 3)
    EXPECT_NEAR(Eigen::Vector3f(t.normals[i], t.normals[i + 1], t.normals[i + 2]).norm(), 1.0f, 1e-5f);
  // A mirror keeps faces outward: the winding is flipped back.
  const TriangleMesh mirrored = transformed(m, Eigen::Isometry3d::Identity(), Eigen::Vector3d(-1, 1, 1));
  const Eigen::Vector3f a = vertex(mirrored, mirrored.indices[0]), b = vertex(mirrored, mirrored.indices[1]),
                        c = vertex(mirrored, mirrored.indices[2]);
  const Eigen::Vector3f centroid(-0.5f, 0.5f, 0.5f);
  EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3 - centroid), 0.0f);
}
