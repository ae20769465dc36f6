// A foot sphere against the terrain: the top face under it (exactly the
// plane's numbers on flat ground), box sides and edges beside it, pit walls.
#include <gtest/gtest.h>

#include <cmath>

#include "hallux/terrain/sphere_contact.hpp"
#include "hallux/terrain/terrain_spec.hpp"

namespace hallux::terrain {
namespace {

constexpr double kRadius = 0.01;

TEST(SphereContact, FlatGroundIsThePlaneZeroExactly) {
  const Terrain flat;
  const Eigen::Vector3d c(0.3, -0.1, 0.0093);
  const SphereContact s = sphere_contact(flat, c, kRadius);
  ASSERT_TRUE(s.touching);
  const double depth = kRadius - c.z();
  EXPECT_EQ(s.depth, depth);
  EXPECT_EQ(s.point, Eigen::Vector3d(c.x(), c.y(), -0.5 * depth));
  EXPECT_EQ(s.normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(s.feature, 0);
  EXPECT_FALSE(sphere_contact(flat, Eigen::Vector3d(0, 0, 0.0101), kRadius).touching);
}

TEST(SphereContact, OnABlockTop) {
  const Terrain t = parse_terrain("step:1.0:0.15");
  const SphereContact s = sphere_contact(t, Eigen::Vector3d(1.2, 0.0, 0.158), kRadius);
  ASSERT_TRUE(s.touching);
  EXPECT_NEAR(s.depth, 0.002, 1e-12);
  EXPECT_EQ(s.normal, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(s.point.z(), 0.149, 1e-12);
  EXPECT_EQ(s.feature, 1);
  // Above the block's height but off it: nothing (the ground is 15 cm lower).
  EXPECT_FALSE(sphere_contact(t, Eigen::Vector3d(0.5, 0.0, 0.158), kRadius).touching);
}

TEST(SphereContact, AgainstABlockSideAndOverItsEdge) {
  const Terrain t = parse_terrain("step:1.0:0.15");
  // Beside the block's face, 4 mm into it: pushed back along -x.
  const SphereContact side = sphere_contact(t, Eigen::Vector3d(0.994, 0.0, 0.08), kRadius);
  ASSERT_TRUE(side.touching);
  EXPECT_NEAR(side.depth, 0.004, 1e-12);
  EXPECT_NEAR(side.normal.x(), -1.0, 1e-12);
  EXPECT_NEAR(side.point.x(), 1.002, 1e-12);
  EXPECT_EQ(side.feature, 2);
  // Just off the block and above its top: the rounded edge pushes up and back.
  const SphereContact edge = sphere_contact(t, Eigen::Vector3d(0.996, 0.0, 0.154), kRadius);
  ASSERT_TRUE(edge.touching);
  EXPECT_NEAR(edge.normal.x(), -0.004 / std::hypot(0.004, 0.004), 1e-9);
  EXPECT_NEAR(edge.normal.z(), 0.004 / std::hypot(0.004, 0.004), 1e-9);
  // Resting on the ground in front of the block, clear of it: the ground's top.
  const SphereContact ground = sphere_contact(t, Eigen::Vector3d(0.95, 0.0, 0.009), kRadius);
  ASSERT_TRUE(ground.touching);
  EXPECT_EQ(ground.feature, 0);
}

TEST(SphereContact, DeepestFaceWinsInAnInsideCorner) {
  const Terrain t = parse_terrain("step:1.0:0.15");
  // On the ground against the block's foot: 1 mm into the ground, 3 mm into the side.
  const SphereContact s = sphere_contact(t, Eigen::Vector3d(0.993, 0.0, 0.009), kRadius);
  ASSERT_TRUE(s.touching);
  EXPECT_NEAR(s.depth, 0.003, 1e-12);
  EXPECT_NEAR(s.normal.x(), -1.0, 1e-12);
}

TEST(SphereContact, InAPitAgainstItsWall) {
  const Terrain t = parse_terrain("step:1.0:-0.15");
  const SphereContact floor = sphere_contact(t, Eigen::Vector3d(1.3, 0.0, -0.141), kRadius);
  ASSERT_TRUE(floor.touching);
  EXPECT_NEAR(floor.depth, 0.001, 1e-12);
  EXPECT_EQ(floor.normal, Eigen::Vector3d::UnitZ());
  // In the pit, 5 mm from the ground's wall at x = 1: pushed along +x.
  const SphereContact wall = sphere_contact(t, Eigen::Vector3d(1.005, 0.0, -0.08), kRadius);
  ASSERT_TRUE(wall.touching);
  EXPECT_NEAR(wall.depth, 0.005, 1e-12);
  EXPECT_NEAR(wall.normal.x(), 1.0, 1e-12);
  EXPECT_EQ(wall.feature, 3);
  // The wall reaches only up to the ground: above it, in the pit's opening, nothing.
  EXPECT_FALSE(sphere_contact(t, Eigen::Vector3d(1.005, 0.0, 0.05), kRadius).touching);
}

}  // namespace
}  // namespace hallux::terrain
