// The controller's dynamics model against Simbody's own calls, finite
// differences and the plant.
#include <gtest/gtest.h>

#include "controller_test_support.hpp"
#include "hallux/controller/contacts.hpp"
#include "hallux/controller/robot_dynamics.hpp"
#include "hallux/model/simbody_frames.hpp"
#include "hallux/plant/plant.hpp"
#include "hallux/robot_state_t.hpp"

namespace hallux {
namespace {

using controller::Matrix6X;
using controller::RobotDynamics;
using controller::RobotStateInput;
using controller::Vector6;

void apply(RobotDynamics& d, const RobotStateInput& s) {
  d.set_state(s.base, s.base_omega, s.base_velocity, s.q, s.qd);
}

// The state after time e along (v, vdot): q advanced by e v, v by e vdot
// (enough for a central difference: the e^2 terms cancel).
RobotStateInput advance(const RobotDynamics& d, const RobotStateInput& s, const Eigen::VectorXd& vdot, double e) {
  RobotStateInput o = s;
  o.base.linear() =
      Eigen::AngleAxisd(e * s.base_omega.norm(), s.base_omega.normalized()).toRotationMatrix() * s.base.linear();
  o.base.translation() += e * s.base_velocity;
  o.base_omega += e * vdot.head<3>();
  o.base_velocity += e * vdot.segment<3>(3);
  for (int j = 0; j < d.model().num_joints(); ++j) {
    o.q[j] += e * s.qd[j];
    o.qd[j] += e * vdot[d.joint_v(j)];
  }
  return o;
}

class Dynamics : public ::testing::TestWithParam<std::string> {
 protected:
  model::RobotModel model_ = model::load_urdf(test::model_file(GetParam()));
  RobotDynamics dyn_{model_};
  std::mt19937 rng_{7};
};

TEST_P(Dynamics, SizesFollowTheModel) {
  EXPECT_EQ(dyn_.nv(), 6 + model_.num_joints());
  std::vector<char> used(dyn_.nv(), 0);
  for (int j = 0; j < model_.num_joints(); ++j) {
    ASSERT_GE(dyn_.joint_v(j), 6);
    ASSERT_LT(dyn_.joint_v(j), dyn_.nv());
    EXPECT_FALSE(used[dyn_.joint_v(j)]);
    used[dyn_.joint_v(j)] = 1;
  }
  EXPECT_NEAR(dyn_.mass(), model_.total_mass(), 1e-12);
}

TEST_P(Dynamics, AnalyticFrameJacobiansEqualSimbodys) {
  for (int trial = 0; trial < 5; ++trial) {
    apply(dyn_, test::random_state(model_, rng_));
    for (size_t l = 0; l < model_.links.size(); ++l) {
      const Eigen::Vector3d p(0.05, -0.02, 0.1 * trial);
      Matrix6X J, Js;
      dyn_.frame_jacobian(static_cast<int>(l), p, J);
      dyn_.simbody_frame_jacobian(static_cast<int>(l), p, Js);
      EXPECT_LT((J - Js).cwiseAbs().maxCoeff(), 1e-12) << model_.links[l].name;
      // and J v is the frame's velocity
      if (p.isZero()) {
        EXPECT_LT((J * dyn_.v() - dyn_.link_twist(static_cast<int>(l))).norm(), 1e-10);
      }
    }
  }
}

TEST_P(Dynamics, FrameBiasIsTheDerivativeOfJv) {
  std::uniform_real_distribution<double> u(-3, 3);
  const RobotStateInput s = test::random_state(model_, rng_);
  Eigen::VectorXd vdot(dyn_.nv());
  for (int i = 0; i < dyn_.nv(); ++i) vdot[i] = u(rng_);
  const double e = 1e-6;
  for (int link : {model_.foot_link[0], model_.foot_link[1], 0, model_.find_link("utorso")}) {
    const Eigen::Vector3d p(0.1, 0.03, -0.07);
    auto Jv = [&](double t) {
      apply(dyn_, advance(dyn_, s, vdot, t));
      Matrix6X J;
      dyn_.frame_jacobian(link, p, J);
      return Vector6(J * dyn_.v());
    };
    const Vector6 fd = (Jv(e) - Jv(-e)) / (2 * e);
    apply(dyn_, s);
    Matrix6X J;
    dyn_.frame_jacobian(link, p, J);
    const Vector6 analytic = J * vdot + dyn_.frame_bias(link, p);
    EXPECT_LT((fd - analytic).norm(), 1e-5 * (1 + analytic.norm())) << model_.links[link].name;
  }
}

using model::to_eigen;
using model::to_vec3;

Eigen::VectorXd to_eigen(const SimTK::Vector& v) {
  Eigen::VectorXd out(v.size());
  for (int i = 0; i < v.size(); ++i) out[i] = v[i];
  return out;
}

// Simbody's residual M udot + C u - f for gravity and `forces` on the bodies.
Eigen::VectorXd simbody_residual(const RobotDynamics& d, const Eigen::VectorXd& vdot,
                                 const std::vector<controller::PointForce>& forces) {
  const SimTK::State& s = d.state();
  SimTK::Vector_<SimTK::SpatialVec> body_forces(d.matter().getNumBodies(),
                                                SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  for (size_t l = 0; l < d.model().links.size(); ++l) {
    const SimTK::MobilizedBody& b = d.body(static_cast<int>(l));
    const model::Inertial& in = d.model().links[l].inertial;
    const SimTK::Vec3 weight(0, 0, -in.mass * d.gravity());
    body_forces[b.getMobilizedBodyIndex()] +=
        SimTK::SpatialVec(b.getBodyRotation(s) * to_vec3(in.com) % weight, weight);
  }
  for (const controller::PointForce& f : forces) {
    const SimTK::MobilizedBody& b = d.body(f.link);
    const SimTK::Vec3 r = to_vec3(f.point) - b.getBodyOriginLocation(s);
    body_forces[b.getMobilizedBodyIndex()] += SimTK::SpatialVec(r % to_vec3(f.force), to_vec3(f.force));
  }
  SimTK::Vector mobility(d.nv(), 0.0), udot(d.nv()), residual;
  for (int i = 0; i < d.nv(); ++i) udot[i] = vdot[i];
  d.matter().calcResidualForceIgnoringConstraints(s, mobility, body_forces, udot, residual);
  return to_eigen(residual);
}

// The tree recursions the tick uses against Simbody's own calls on the same
// state: poses, velocities, M, the bias forces, inverse dynamics with contact
// forces, frame biases and the mass centre.
TEST_P(Dynamics, RecursionsEqualSimbodys) {
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 4; ++trial) {
    apply(dyn_, test::random_state(model_, rng_));
    const SimTK::State& s = dyn_.state();
    for (size_t l = 0; l < model_.links.size(); ++l) {
      const int link = static_cast<int>(l);
      const SimTK::Transform& X = dyn_.body(link).getBodyTransform(s);
      const Eigen::Isometry3d T = dyn_.link_pose(link);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(T.linear()(r, c), X.R()[r][c], 1e-12) << model_.links[l].name;
      EXPECT_LT((T.translation() - to_eigen(X.p())).norm(), 1e-12) << model_.links[l].name;
      const SimTK::SpatialVec& V = dyn_.body(link).getBodyVelocity(s);
      const Vector6 twist = dyn_.link_twist(link);
      EXPECT_LT((twist.head<3>() - to_eigen(V[0])).norm(), 1e-10) << model_.links[l].name;
      EXPECT_LT((twist.tail<3>() - to_eigen(V[1])).norm(), 1e-10) << model_.links[l].name;
      const Eigen::Vector3d p(0.05, -0.02, 0.1 * trial);
      const SimTK::SpatialVec b =
          dyn_.matter().calcBiasForFrameJacobian(s, dyn_.body(link).getMobilizedBodyIndex(), to_vec3(p));
      const Vector6 bias = dyn_.frame_bias(link, p);
      EXPECT_LT((bias.head<3>() - to_eigen(b[0])).norm(), 1e-9 * (1 + bias.norm())) << model_.links[l].name;
      EXPECT_LT((bias.tail<3>() - to_eigen(b[1])).norm(), 1e-9 * (1 + bias.norm())) << model_.links[l].name;
    }
    SimTK::Matrix Ms;
    dyn_.matter().calcM(s, Ms);
    Eigen::MatrixXd M;
    dyn_.mass_matrix(M);
    double worst = 0.0;
    for (int r = 0; r < dyn_.nv(); ++r)
      for (int c = 0; c < dyn_.nv(); ++c) worst = std::max(worst, std::abs(M(r, c) - Ms(r, c)));
    EXPECT_LT(worst, 1e-10 * (1 + M.cwiseAbs().maxCoeff()));

    Eigen::VectorXd h, tau, vdot(dyn_.nv());
    dyn_.bias_forces(h);
    const Eigen::VectorXd h_simbody = simbody_residual(dyn_, Eigen::VectorXd::Zero(dyn_.nv()), {});
    EXPECT_LT((h - h_simbody).cwiseAbs().maxCoeff(), 1e-9 * (1 + h_simbody.cwiseAbs().maxCoeff()));
    for (int i = 0; i < dyn_.nv(); ++i) vdot[i] = u(rng_);
    const std::vector<controller::PointForce> forces = {
        {model_.foot_link[0], dyn_.link_pose(model_.foot_link[0]) * Eigen::Vector3d(0.1, 0, -0.08), {30, -20, 700}},
        {model_.foot_link[1], dyn_.link_pose(model_.foot_link[1]) * Eigen::Vector3d(-0.05, 0.02, -0.08), {-5, 8, 300}}};
    dyn_.inverse_dynamics(vdot, forces, tau);
    const Eigen::VectorXd tau_simbody = simbody_residual(dyn_, vdot, forces);
    EXPECT_LT((tau - tau_simbody).cwiseAbs().maxCoeff(), 1e-9 * (1 + tau_simbody.cwiseAbs().maxCoeff()));

    EXPECT_LT((dyn_.com() - to_eigen(dyn_.matter().calcSystemMassCenterLocationInGround(s))).norm(), 1e-12);
    EXPECT_LT((dyn_.com_velocity() - to_eigen(dyn_.matter().calcSystemMassCenterVelocityInGround(s))).norm(), 1e-10);
  }
}

TEST_P(Dynamics, MassMatrixRowsEqualTheFullMatrix) {
  apply(dyn_, test::random_state(model_, rng_));
  Eigen::MatrixXd M, rows;
  dyn_.mass_matrix(M);
  std::vector<int> which = {0, 3, 5, 7, dyn_.nv() - 1};
  dyn_.mass_matrix_rows(which, rows);
  for (size_t k = 0; k < which.size(); ++k)
    EXPECT_LT((rows.row(static_cast<int>(k)) - M.row(which[k])).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-10);
  // kinetic energy 1/2 v'Mv is Simbody's
  EXPECT_NEAR(0.5 * dyn_.v().dot(M * dyn_.v()), dyn_.matter().calcKineticEnergy(dyn_.state()), 1e-9);
}

TEST_P(Dynamics, CentroidalMomentumMatrixGivesSimbodysMomentumAndItsRate) {
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 3; ++trial) {
    const RobotStateInput s = test::random_state(model_, rng_);
    apply(dyn_, s);
    Matrix6X A;
    Vector6 Adot_v;
    dyn_.centroidal_momentum_matrix(A, Adot_v);
    const Vector6 h = A * dyn_.v();
    EXPECT_LT((h - dyn_.centroidal_momentum()).norm(), 1e-9 * (1 + h.norm()));
    // linear part is m * CoM velocity
    EXPECT_LT((h.tail<3>() - dyn_.mass() * dyn_.com_velocity()).norm(), 1e-9);
    Eigen::VectorXd vdot(dyn_.nv());
    for (int i = 0; i < dyn_.nv(); ++i) vdot[i] = u(rng_);
    const Vector6 rate = A * vdot + Adot_v;
    const double e = 1e-6;
    auto momentum = [&](double t) {
      apply(dyn_, advance(dyn_, s, vdot, t));
      return dyn_.centroidal_momentum();
    };
    const Vector6 fd = (momentum(e) - momentum(-e)) / (2 * e);
    EXPECT_LT((fd - rate).norm(), 1e-5 * (1 + rate.norm()))
        << "fd " << fd.transpose() << "\nA vdot + Adot v " << rate.transpose();
  }
}

TEST_P(Dynamics, InverseDynamicsInvertsTheEquationsOfMotion) {
  std::uniform_real_distribution<double> u(-3, 3);
  apply(dyn_, test::random_state(model_, rng_));
  Eigen::MatrixXd M;
  dyn_.mass_matrix(M);
  Eigen::VectorXd h, vdot(dyn_.nv()), tau;
  dyn_.bias_forces(h);
  for (int i = 0; i < dyn_.nv(); ++i) vdot[i] = u(rng_);
  const controller::PointForce f{model_.foot_link[0],
                                 dyn_.link_pose(model_.foot_link[0]) * Eigen::Vector3d(0.1, 0, -0.08),
                                 Eigen::Vector3d(30, -20, 700)};
  dyn_.inverse_dynamics(vdot, {f}, tau);
  Matrix6X J;
  dyn_.frame_jacobian(f.link, dyn_.link_pose(f.link).inverse() * f.point, J);
  const Eigen::VectorXd expected = M * vdot + h - J.bottomRows<3>().transpose() * f.force;
  EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-8 * (1 + expected.cwiseAbs().maxCoeff()));
  // gravity alone at rest: the base rows carry the weight
  RobotStateInput rest = test::random_state(model_, rng_);
  rest.qd.setZero();
  rest.base_omega.setZero();
  rest.base_velocity.setZero();
  apply(dyn_, rest);
  dyn_.bias_forces(h);
  EXPECT_NEAR(h[5], dyn_.mass() * 9.81, 1e-9);
  EXPECT_NEAR(h[3], 0.0, 1e-9);
}

// Accelerations of the plant in free flight (no contact) against M^-1 (tau - h)
// of the controller's model, averaged over the two ends of one tick.
TEST_P(Dynamics, PredictsThePlantsAccelerationInFlight) {
  plant::PlantOptions po;
  po.model_path = test::model_file(GetParam());
  po.joint_damping_from_urdf = false;
  po.toe_stiffness = 0.0;
  po.toe_damping = 0.0;
  po.limit_stiffness = 0.0;  // the standing arms rest against their limit stops
  po.limit_dissipation = 0.0;
  po.integrator_step = 1e-5;  // small steps: the finite difference is then the mid-tick acceleration
  plant::Plant p(model_, po);
  model::RobotPose pose = model::solve_standing_pose(model_, {}).pose;
  pose.base.translation().z() += 2.0;
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd qd(model_.num_joints()), tau(model_.num_joints());
  for (int j = 0; j < model_.num_joints(); ++j) {
    qd[j] = 0.2 * u(rng_);
    tau[j] = model_.joints[j].is_toe ? 0.0 : 2.0 * u(rng_);
  }
  p.reset(pose, qd);
  controller::StateDecoder decoder(model_);
  auto read = [&](RobotStateInput& s) {
    robot_state_t msg;
    p.fill_state(msg);
    std::string err;
    ASSERT_TRUE(decoder.decode(msg, s, err)) << err;
  };
  auto predicted = [&](const RobotStateInput& s) {
    apply(dyn_, s);
    Eigen::MatrixXd M;
    Eigen::VectorXd h;
    dyn_.mass_matrix(M);
    dyn_.bias_forces(h);
    Eigen::VectorXd f = -h;
    for (int j = 0; j < model_.num_joints(); ++j) f[dyn_.joint_v(j)] += tau[j];
    return Eigen::VectorXd(M.ldlt().solve(f));
  };
  RobotStateInput s0, s1;
  read(s0);
  p.step(tau);
  read(s1);
  apply(dyn_, s0);
  const Eigen::VectorXd v0 = dyn_.v();
  apply(dyn_, s1);
  const Eigen::VectorXd v1 = dyn_.v();
  const Eigen::VectorXd measured = (v1 - v0) / 1e-3;
  const Eigen::VectorXd model_mid = 0.5 * (predicted(s0) + predicted(s1));
  EXPECT_LT((measured - model_mid).cwiseAbs().maxCoeff(), 1e-3 * (1 + model_mid.cwiseAbs().maxCoeff()))
      << "measured " << measured.transpose() << "\nmodel    " << model_mid.transpose();
}

TEST(FrictionBasis, UnitVectorsOnTheConeEdge) {
  const auto Q = controller::friction_basis(0.7);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(Q.col(k).norm(), 1.0, 1e-12);
    const double tangential = std::hypot(Q(0, k), Q(1, k));
    EXPECT_NEAR(tangential / Q(2, k), 0.7, 1e-12);
  }
  EXPECT_LT((Q.rowwise().sum().head<2>()).norm(), 1e-12);  // symmetric
}

TEST_P(Dynamics, ContactPointJacobiansMatchStationJacobians) {
  apply(dyn_, test::random_state(model_, rng_));
  controller::ContactSet contacts(model_, 0.7);
  contacts.update(dyn_);
  EXPECT_EQ(contacts.size(), static_cast<int>(model_.contacts.size()));
  for (const auto& c : contacts.points()) {
    Matrix6X J;
    dyn_.simbody_frame_jacobian(c.link, c.local, J);
    EXPECT_LT((c.J - J.bottomRows<3>()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((c.bias - dyn_.frame_bias(c.link, c.local).tail<3>()).norm(), 1e-9);
    EXPECT_LT((c.position - dyn_.link_pose(c.link) * c.local).norm(), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Dynamics, ::testing::Values("flat", "toe"));

}  // namespace
}  // namespace hallux
