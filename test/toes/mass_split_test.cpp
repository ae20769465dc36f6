// The mass-split rule on bodies whose answer is known in closed form.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "hallux/toes/mass_split.hpp"

namespace ht = hallux::toes;

namespace {

constexpr double kTol = 1e-12;

ht::AlignedBox box(Eigen::Vector3d min, Eigen::Vector3d max) { return {min, max}; }

void expect_same_body(const ht::RigidInertia& a, const ht::RigidInertia& b, double tol) {
  EXPECT_NEAR(a.mass, b.mass, tol);
  EXPECT_LT((a.com - b.com).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((a.inertia - b.inertia).cwiseAbs().maxCoeff(), tol);
}

}  // namespace

// A uniform solid box: the uniform split is exact, so the heel must come out
// as the solid box of its own part, with no mass reduction.
TEST(ToesMassSplit, UniformBoxSplitsIntoTwoSolidBoxes) {
  const ht::AlignedBox sole = box({-0.1, -0.06, -0.08}, {0.2, 0.07, -0.03});
  ht::RigidInertia foot;
  foot.mass = 2.0;
  foot.com = sole.centre();
  foot.inertia = ht::solid_box_inertia(foot.mass, sole.size());
  const double split = sole.min.x() + 0.75 * sole.size().x();

  const ht::MassSplit s = ht::split_mass(foot, sole, split);
  EXPECT_DOUBLE_EQ(s.toe_mass_scale, 1.0);
  EXPECT_NEAR(s.toe.mass, 0.5, kTol);
  EXPECT_NEAR(s.heel.mass, 1.5, kTol);

  ht::AlignedBox heel_box = sole;
  heel_box.max.x() = split;
  EXPECT_LT((s.heel.com - heel_box.centre()).norm(), kTol);
  EXPECT_LT((s.heel.inertia - ht::solid_box_inertia(1.5, heel_box.size())).cwiseAbs().maxCoeff(), kTol);
  expect_same_body(ht::combine(s.heel, s.toe), foot, kTol);
}

// Atlas v3's foot figures: a 25 % uniform toe is not physical (its
// parallel-axis term alone exceeds iyy), so the toe mass is reduced, and the
// pair still equals the foot exactly.
TEST(ToesMassSplit, CompactFootReducesToeMassAndStillPreservesEverything) {
  const ht::AlignedBox sole = box({-0.0839280, -0.0653720, -0.080970}, {0.1793990, 0.0647250, -0.027496});
  ht::RigidInertia foot;
  foot.mass = 2.05;
  foot.com = {0.027, 0.0, -0.067};
  foot.inertia = Eigen::Vector3d(0.002, 0.007, 0.008).asDiagonal();
  const double split = sole.min.x() + 0.75 * sole.size().x();

  const ht::MassSplit s = ht::split_mass(foot, sole, split);
  EXPECT_LT(s.toe_mass_scale, 1.0);
  EXPECT_GT(s.toe.mass, 0.0);
  EXPECT_LT(s.toe.mass, 0.25 * foot.mass);
  expect_same_body(ht::combine(s.heel, s.toe), foot, kTol);
  EXPECT_TRUE(ht::is_physical_inertia(s.heel.inertia));
  EXPECT_TRUE(ht::is_physical_inertia(s.toe.inertia));
  // Toe CoM at its box part's centre along x, foot's CoM across.
  EXPECT_NEAR(s.toe.com.x(), 0.5 * (split + sole.max.x()), kTol);
  EXPECT_NEAR(s.toe.com.z(), foot.com.z(), kTol);
  // Heel keeps half the foot's RMS spread in every direction (the rule's floor).
  const Eigen::Matrix3d margin =
      ht::second_moment(s.heel.inertia) - 0.25 * (s.heel.mass / foot.mass) * ht::second_moment(foot.inertia);
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(margin).eigenvalues().minCoeff(), -1e-15);
  // Whole grams.
  EXPECT_NEAR(s.toe.mass * 1000.0, std::round(s.toe.mass * 1000.0), 1e-9);
}

TEST(ToesMassSplit, PhysicalInertiaCheck) {
  EXPECT_TRUE(ht::is_physical_inertia(Eigen::Vector3d(1, 1, 1).asDiagonal()));
  EXPECT_TRUE(ht::is_physical_inertia(Eigen::Vector3d(1, 1, 2).asDiagonal()));     // flat plate
  EXPECT_FALSE(ht::is_physical_inertia(Eigen::Vector3d(1, 1, 2.1).asDiagonal()));  // triangle
  EXPECT_FALSE(ht::is_physical_inertia(Eigen::Vector3d(1, -1, 1).asDiagonal()));
  Eigen::Matrix3d skew = Eigen::Matrix3d::Identity();
  skew(0, 1) = 0.1;
  EXPECT_FALSE(ht::is_physical_inertia(skew));  // not symmetric
}

TEST(ToesMassSplit, SplitOutsideTheBoxIsRejected) {
  const ht::AlignedBox sole = box({0, 0, 0}, {1, 1, 1});
  ht::RigidInertia foot;
  foot.mass = 1.0;
  foot.com = sole.centre();
  foot.inertia = ht::solid_box_inertia(1.0, sole.size());
  EXPECT_THROW(ht::split_mass(foot, sole, 1.0), std::invalid_argument);
  EXPECT_THROW(ht::split_mass(foot, sole, -0.5), std::invalid_argument);
}
