#pragma once
// The controller's own rigid-body model, built from the same RobotModel as the
// plant: poses, velocities, Jacobians, rows of M, the bias forces and inverse
// dynamics come from recursions over the tree (robot_dynamics.cpp,
// Featherstone's spatial algebra in world axes at the world origin).  A
// Simbody matter subsystem with the plant's mobilizers (so the same q and u)
// stays beside it as the reference the tests compare against; the tick never
// realises it.  Gravity is a uniform acceleration, so every quantity is a
// plain function of (q, v).
//
// Why not Simbody in the tick: realising a state to velocity (14 us), eight
// rows of M from multiplyByM (13 us) and the mass centre's position and
// velocity (4 us) were a quarter of the walking tick; the recursions below
// give all of them in a few microseconds.
//
// Generalised velocity v = Simbody's u: v[0..2] = pelvis angular velocity,
// v[3..5] = pelvis origin velocity, both in world axes (the Free mobilizer);
// then one entry per model joint at joint_v(j).  Spatial quantities are
// (angular; linear), world axes.

#include <Simbody.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "hallux/model/robot_model.hpp"

namespace hallux::controller {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Centroidal momentum matrix A (h_G = A v: angular about the CoM; linear) and
// the momentum rate's velocity part Adot v (dh_G/dt = A vdot + Adot v).
struct Centroidal {
  Matrix6X A;
  Vector6 Adot_v = Vector6::Zero();
};

// A force on a link at a point, for inverse dynamics.
struct PointForce {
  int link = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // world
};

// The immutable part (Pinocchio's Model): the tree (links parent before
// child, mass properties, joint frames), the mobility indices, kinematic
// chains and the Simbody reference system.  Built once; any number of
// RobotDynamics workspaces may share it.
class DynamicsModel {
 public:
  DynamicsModel(const model::RobotModel& model, double gravity = 9.81);
  DynamicsModel(const DynamicsModel&) = delete;
  DynamicsModel& operator=(const DynamicsModel&) = delete;

  const model::RobotModel& model() const { return model_; }
  int nv() const { return nv_; }
  int joint_v(int joint) const { return joint_v_[joint]; }  // index in v of model joint j
  double mass() const { return mass_; }
  double gravity() const { return gravity_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const SimTK::MobilizedBody& body(int link) const { return bodies_[link]; }
  const std::vector<int>& chain(int link) const { return chain_[link]; }  // joints from the root to the link
  const SimTK::State& default_state() const { return default_state_; }
  // Links other than the root, each after its parent.
  const std::vector<int>& link_order() const { return link_order_; }
  // ancestor(i, j): mobility j moves the body of mobility i (j on the chain
  // from the root to i's body, i itself included; the base's six move all).
  bool ancestor(int i, int j) const { return ancestor_[static_cast<size_t>(i) * nv_ + j] != 0; }
  // The body mobility i moves (0 for the base's six).
  int mobility_link(int i) const { return mobility_link_[i]; }

 private:
  model::RobotModel model_;
  double gravity_;
  double mass_ = 0.0;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  std::vector<SimTK::MobilizedBody> bodies_;
  SimTK::State default_state_;
  int nv_ = 0;
  std::vector<int> joint_v_;
  std::vector<std::vector<int>> chain_;
  std::vector<int> link_order_, mobility_link_;
  std::vector<char> ancestor_;
};

// A workspace on a DynamicsModel (Pinocchio's Data): one state and
// everything computed from it, cached until the next set_state.
class RobotDynamics {
 public:
  explicit RobotDynamics(std::shared_ptr<const DynamicsModel> model);
  // With a model of its own.
  RobotDynamics(const model::RobotModel& model, double gravity = 9.81);
  RobotDynamics(const RobotDynamics&) = delete;
  RobotDynamics& operator=(const RobotDynamics&) = delete;

  const DynamicsModel& dynamics_model() const { return *dm_; }
  const model::RobotModel& model() const { return dm_->model(); }
  int nv() const { return nv_; }
  int joint_v(int joint) const { return dm_->joint_v(joint); }
  double mass() const { return dm_->mass(); }
  double gravity() const { return dm_->gravity(); }

  // Base pose in world, base twist (angular, origin linear; world axes),
  // joint angles and rates in model order.  Computes the link poses and
  // velocities; everything else on demand, once per state.
  void set_state(const Eigen::Isometry3d& base, const Eigen::Vector3d& base_omega, const Eigen::Vector3d& base_velocity,
                 const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  // Generalised velocity of the current state (model order mapped to v).
  const Eigen::VectorXd& v() const { return v_; }
  // Joint angles and rates of the current state, model order.
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }

  // --- valid after set_state ---
  Eigen::Isometry3d link_pose(int link) const;
  Vector6 link_twist(int link) const;  // angular, origin linear

  // Full mass matrix, from the composite-rigid-body inertias.
  void mass_matrix(Eigen::MatrixXd& M) const;
  // Rows `rows` of M (each row is computed once per set_state).
  void mass_matrix_rows(const std::vector<int>& rows, Eigen::MatrixXd& out) const;
  Eigen::MatrixXd::ConstRowXpr mass_matrix_row(int i) const;
  // h = C(q,v) v + g(q): M vdot + h = tau + J' f (once per set_state).
  void bias_forces(Eigen::VectorXd& h) const;
  // C(q,v) v alone (no gravity).
  void coriolis_forces(Eigen::VectorXd& c) const;

  // 6 x nv Jacobian of a frame on `link` with origin `point` (link frame),
  // built from the joint axes (no Simbody call); rows angular, linear.  At
  // the link origin it and frame_bias are kept until the next set_state.
  void frame_jacobian(int link, const Eigen::Vector3d& point, Matrix6X& J) const;
  // The same at the link origin, as kept until the next set_state.
  const Matrix6X& origin_jacobian(int link) const;
  // Jdot v of that frame: its angular acceleration and its point's
  // acceleration at vdot = 0 (Simbody's calcBiasForFrameJacobian).
  Vector6 frame_bias(int link, const Eigen::Vector3d& point) const;
  // Simbody's own frame Jacobian, for tests.
  void simbody_frame_jacobian(int link, const Eigen::Vector3d& point, Matrix6X& J) const;

  Eigen::Vector3d com() const;
  Eigen::Vector3d com_velocity() const;
  // Centroidal momentum h_G = A v (angular about the CoM; linear) and
  // dh_G/dt = A vdot + Adot v.  A = X * M[0:6,:] with X shifting the Free
  // base's generalised momentum from the pelvis origin to the CoM.
  void centroidal_momentum_matrix(Matrix6X& A, Vector6& Adot_v) const;
  // The same, computed once per set_state.
  const Centroidal& centroidal() const;
  // Simbody's calcSystemCentralMomentum, for tests.
  Vector6 centroidal_momentum() const;

  // Generalised forces that produce `vdot` with `forces` and gravity acting:
  // tau = M vdot + h - sum J' f (base entries ~0 when vdot is consistent).
  void inverse_dynamics(const Eigen::VectorXd& vdot, const std::vector<PointForce>& forces, Eigen::VectorXd& tau) const;

  // The Simbody reference: its matter subsystem and this state in it,
  // realised to velocity on first use after each set_state (tests only).
  const SimTK::SimbodyMatterSubsystem& matter() const { return dm_->matter(); }
  const SimTK::State& state() const;
  const SimTK::MobilizedBody& body(int link) const { return dm_->body(link); }

 private:
  void forward_kinematics(const Eigen::Quaterniond& base_rotation, const Eigen::Vector3d& base_origin,
                          const Eigen::Vector3d& base_omega, const Eigen::Vector3d& base_velocity);
  void build_frame_jacobian(int link, const Eigen::Vector3d& point, Matrix6X& J) const;
  void ensure_composites() const;
  void ensure_velocity_accelerations() const;
  // tau = S' f over the tree: each body's f from its acceleration (velocity
  // products, the uniform linear acceleration `uniform`, S vdot if given),
  // less the external forces.
  void newton_euler(const Eigen::VectorXd* vdot, const Eigen::Vector3d& uniform, const std::vector<PointForce>& forces,
                    Eigen::VectorXd& tau) const;

  std::shared_ptr<const DynamicsModel> dm_;
  int nv_ = 0;
  Eigen::VectorXd v_, q_, qd_;
  Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
  // Per link (world axes): rotation, origin, mass centre, central inertia,
  // spatial velocity (angular; velocity of the body point at the world origin).
  std::vector<Eigen::Matrix3d> rotation_, inertia_;
  std::vector<Eigen::Vector3d> origin_, mass_centre_;
  std::vector<Vector6> velocity_;
  Matrix6X axes_;  // per mobility: its spatial axis, same convention
  // per-state caches, invalidated by set_state
  mutable std::vector<Eigen::Matrix<double, 6, 6>> composite_;  // subtree's spatial inertia per link
  mutable Matrix6X composite_axes_;                             // composite of the mobility's body times its axis
  mutable bool have_composites_ = false;
  mutable std::vector<Vector6> velocity_acceleration_;  // per link, at vdot = 0 without gravity
  mutable bool have_velocity_accelerations_ = false;
  mutable std::vector<Vector6> body_force_;  // Newton-Euler scratch
  // the Simbody reference state
  mutable SimTK::State state_;
  mutable bool state_current_ = false;
  mutable Eigen::MatrixXd m_rows_;  // rows of M computed so far
  mutable std::vector<char> m_row_valid_;
  mutable std::vector<Matrix6X> link_jacobian_;  // origin frame Jacobian per link
  mutable std::vector<Vector6> link_bias_;       // origin Jdot v per link
  mutable std::vector<char> link_valid_;         // bit 0: Jacobian, bit 1: bias
  mutable Eigen::VectorXd bias_, column_h_;
  mutable Matrix3X shift_;  // centroidal_momentum_matrix's scratch
  mutable bool have_bias_ = false;
  mutable Centroidal centroidal_;
  mutable bool have_centroidal_ = false;
};

}  // namespace hallux::controller
