// TreeInertia's mass matrix and body Jacobians against Simbody's own
// operators, on both models at scattered poses and a spinning, drifting base.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "hallux/model/robot_model.hpp"
#include "hallux/plant/simbody_robot.hpp"
#include "hallux/plant/tree_inertia.hpp"
#include "plant_test_support.hpp"

namespace hallux {
namespace {

class TreeInertiaTest : public ::testing::TestWithParam<const char*> {};

TEST_P(TreeInertiaTest, MatchesSimbodysMassMatrixJacobianAndInverse) {
  const model::RobotModel model = model::load_urdf(test::model_path(GetParam()));
  plant::PlantOptions options;
  plant::SimbodyRobot robot(model, options);
  SimTK::State s = robot.initial_state();
  const SimTK::SimbodyMatterSubsystem& matter = robot.matter();
  plant::TreeInertia tree(matter, s);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-0.6, 0.6);
  const int n = s.getNU(), nb = matter.getNumBodies();
  for (int pose = 0; pose < 5; ++pose) {
    for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] += U(rng);  // the base too: position and quaternion
    robot.system().realize(s, SimTK::Stage::Position);
    tree.update(s);
    SimTK::Matrix M;
    matter.calcM(s, M);
    double scale = 0.0, error = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        scale = std::max(scale, std::abs(M(i, j)));
        error = std::max(error, std::abs(M(i, j) - tree.mass_matrix()(i, j)));
      }
    EXPECT_LT(error, 1e-12 * scale) << GetParam() << " pose " << pose;

    // J^T of a spatial force on each body, as Simbody maps it.
    SimTK::Vector_<SimTK::SpatialVec> forces(nb);
    SimTK::Vector simbody;
    Eigen::VectorXd mine(n);
    double j_error = 0.0;
    for (int b = 1; b < nb; ++b) {
      forces = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
      const SimTK::Vec3 moment(U(rng), U(rng), U(rng)), force(U(rng), U(rng), U(rng));
      forces[b] = SimTK::SpatialVec(moment, force);
      matter.multiplyBySystemJacobianTranspose(s, forces, simbody);
      plant::TreeInertia::Vector6 f;
      f << moment[0], moment[1], moment[2], force[0], force[1], force[2];
      tree.jacobian_transpose(SimTK::MobilizedBodyIndex(b), f, mine);
      for (int i = 0; i < n; ++i) j_error = std::max(j_error, std::abs(simbody[i] - mine[i]));
    }
    EXPECT_LT(j_error, 1e-12) << GetParam() << " pose " << pose;

    // The factor solves as Simbody's articulated-body M^-1 does.
    SimTK::Vector v(n), minv;
    for (int i = 0; i < n; ++i) v[i] = U(rng);
    matter.multiplyByMInv(s, v, minv);
    Eigen::MatrixXd x(n, 1);
    for (int i = 0; i < n; ++i) x(i, 0) = v[i];
    tree.solve_in_place(x);
    double s_error = 0.0, s_scale = 0.0;
    for (int i = 0; i < n; ++i) {
      s_error = std::max(s_error, std::abs(x(i, 0) - minv[i]));
      s_scale = std::max(s_scale, std::abs(minv[i]));
    }
    EXPECT_LT(s_error, 1e-9 * s_scale) << GetParam() << " pose " << pose;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, TreeInertiaTest, ::testing::Values("atlas_v3_toe.urdf", "atlas_v3_flat.urdf"));

}  // namespace
}  // namespace hallux
