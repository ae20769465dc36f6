// RobotDynamics: the tree's recursions in spatial algebra, world axes, every
// spatial vector taken at the world origin O.  A velocity is (w, velocity of
// the body point at O), a force (moment about O, force); a pin's axis is
// (a, c x a) for a point c on it, the Free base's six are (e_k, p0 x e_k)
// for its angular and (0, e_k) for its linear speeds, p0 its origin.  Then
// a body's velocity is its parent's plus its joint's axis times the rate,
// and M(i, j) = S_j' C_b S_i with C_b the spatial inertia of the subtree of
// i's body b when j moves b (Featherstone, Rigid Body Dynamics Algorithms,
// ch. 6: the composite-rigid-body method; ch. 5: recursive Newton-Euler).
#include <algorithm>
#include <stdexcept>
#include <string>

#include "hallux/controller/robot_dynamics.hpp"

namespace hallux::controller {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// The rate of change of a motion vector s fixed in a body moving at V.
Vector6 motion_cross(const Vector6& V, const Vector6& s) {
  Vector6 out;
  out.head<3>() = V.head<3>().cross(s.head<3>());
  out.tail<3>() = V.tail<3>().cross(s.head<3>()) + V.head<3>().cross(s.tail<3>());
  return out;
}

// The same for a force vector f.
Vector6 force_cross(const Vector6& V, const Vector6& f) {
  Vector6 out;
  out.head<3>() = V.head<3>().cross(f.head<3>()) + V.tail<3>().cross(f.tail<3>());
  out.tail<3>() = V.head<3>().cross(f.tail<3>());
  return out;
}

}  // namespace

RobotDynamics::RobotDynamics(const model::RobotModel& model, double gravity)
    : RobotDynamics(std::make_shared<const DynamicsModel>(model, gravity)) {}

RobotDynamics::RobotDynamics(std::shared_ptr<const DynamicsModel> model)
    : dm_(std::move(model)), nv_(dm_->nv()), state_(dm_->default_state()) {
  const model::RobotModel& m = dm_->model();
  const size_t links = m.links.size();
  v_ = Eigen::VectorXd::Zero(nv_);
  q_ = Eigen::VectorXd::Zero(m.num_joints());
  qd_ = q_;
  rotation_.assign(links, Eigen::Matrix3d::Identity());
  inertia_.assign(links, Eigen::Matrix3d::Zero());
  origin_.assign(links, Eigen::Vector3d::Zero());
  mass_centre_.assign(links, Eigen::Vector3d::Zero());
  velocity_.assign(links, Vector6::Zero());
  axes_.setZero(6, nv_);
  composite_.assign(links, Matrix6::Zero());
  composite_axes_.setZero(6, nv_);
  velocity_acceleration_.assign(links, Vector6::Zero());
  body_force_.assign(links, Vector6::Zero());
  m_rows_.setZero(nv_, nv_);
  m_row_valid_.assign(nv_, 0);
  link_jacobian_.assign(links, Matrix6X::Zero(6, nv_));
  link_bias_.assign(links, Vector6::Zero());
  link_valid_.assign(links, 0);
  bias_.setZero(nv_);
  set_state(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
            Eigen::VectorXd::Zero(m.num_joints()), Eigen::VectorXd::Zero(m.num_joints()));
}

void RobotDynamics::set_state(const Eigen::Isometry3d& base, const Eigen::Vector3d& base_omega,
                              const Eigen::Vector3d& base_velocity, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd) {
  if (q.size() != model().num_joints() || qd.size() != model().num_joints())
    throw std::invalid_argument("RobotDynamics::set_state: " + std::to_string(q.size()) + " angles, " +
                                std::to_string(qd.size()) + " rates for " + std::to_string(model().num_joints()) +
                                " joints");
  base_ = base;
  q_ = q;
  qd_ = qd;
  v_.head<3>() = base_omega;
  v_.segment<3>(3) = base_velocity;
  for (int j = 0; j < model().num_joints(); ++j) v_[dm_->joint_v(j)] = qd[j];
  // The rotation as Simbody's Free mobilizer holds it: a unit quaternion.
  forward_kinematics(Eigen::Quaterniond(base.linear()).normalized(), base.translation(), base_omega, base_velocity);
  std::fill(m_row_valid_.begin(), m_row_valid_.end(), 0);
  std::fill(link_valid_.begin(), link_valid_.end(), 0);
  have_bias_ = false;
  have_centroidal_ = false;
  have_composites_ = false;
  have_velocity_accelerations_ = false;
  state_current_ = false;
}

void RobotDynamics::forward_kinematics(const Eigen::Quaterniond& base_rotation, const Eigen::Vector3d& base_origin,
                                       const Eigen::Vector3d& base_omega, const Eigen::Vector3d& base_velocity) {
  const model::RobotModel& m = model();
  auto place_mass = [&](int l) {
    const model::Inertial& in = m.links[l].inertial;
    mass_centre_[l] = origin_[l] + rotation_[l] * in.com;
    inertia_[l] = rotation_[l] * in.inertia * rotation_[l].transpose();
  };
  rotation_[0] = base_rotation.toRotationMatrix();
  origin_[0] = base_origin;
  velocity_[0] << base_omega, base_velocity + base_origin.cross(base_omega);
  for (int k = 0; k < 3; ++k) {
    axes_.col(k) << Eigen::Vector3d::Unit(k), base_origin.cross(Eigen::Vector3d::Unit(k));
    axes_.col(3 + k) << Eigen::Vector3d::Zero(), Eigen::Vector3d::Unit(k);
  }
  place_mass(0);
  for (int l : dm_->link_order()) {
    const int j = m.links[l].parent_joint;
    const model::Joint& joint = m.joints[j];
    const int parent = joint.parent_link;
    rotation_[l] = rotation_[parent] * joint.origin.linear() * Eigen::AngleAxisd(q_[j], joint.axis).toRotationMatrix();
    origin_[l] = origin_[parent] + rotation_[parent] * joint.origin.translation();
    const Eigen::Vector3d axis = rotation_[l] * joint.axis;  // the pin's axis passes through the child origin
    const int col = dm_->joint_v(j);
    axes_.col(col) << axis, origin_[l].cross(axis);
    velocity_[l] = velocity_[parent] + axes_.col(col) * qd_[j];
    place_mass(l);
  }
}

Eigen::Isometry3d RobotDynamics::link_pose(int link) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation_[link];
  T.translation() = origin_[link];
  return T;
}

Vector6 RobotDynamics::link_twist(int link) const {
  const Vector6& V = velocity_[link];
  Vector6 t;
  t << V.head<3>(), V.tail<3>() + V.head<3>().cross(origin_[link]);
  return t;
}

// Each body's spatial inertia at O, [I_c - m [c]x [c]x, m [c]x; -m [c]x, m],
// summed over its subtree (children before parents).
void RobotDynamics::ensure_composites() const {
  if (have_composites_) return;
  const model::RobotModel& m = model();
  for (size_t l = 0; l < m.links.size(); ++l) {
    const double mass = m.links[l].inertial.mass;
    const Eigen::Matrix3d C = skew(mass_centre_[l]);
    Matrix6& I = composite_[l];
    I.topLeftCorner<3, 3>() = inertia_[l] - mass * C * C;
    I.topRightCorner<3, 3>() = mass * C;
    I.bottomLeftCorner<3, 3>() = -mass * C;
    I.bottomRightCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  }
  const std::vector<int>& order = dm_->link_order();
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    composite_[m.joints[m.links[*it].parent_joint].parent_link] += composite_[*it];
  for (int i = 0; i < nv_; ++i) composite_axes_.col(i) = composite_[dm_->mobility_link(i)] * axes_.col(i);
  have_composites_ = true;
}

void RobotDynamics::mass_matrix(Eigen::MatrixXd& M) const {
  M.resize(nv_, nv_);
  for (int i = 0; i < nv_; ++i) M.row(i) = mass_matrix_row(i);
}

void RobotDynamics::mass_matrix_rows(const std::vector<int>& rows, Eigen::MatrixXd& out) const {
  out.resize(static_cast<int>(rows.size()), nv_);
  for (size_t k = 0; k < rows.size(); ++k) out.row(static_cast<int>(k)) = mass_matrix_row(rows[k]);
}

// Row i: S_j' C_b S_i where j moves i's body b, S_i' C_b' S_j where i moves
// j's body b', zero where neither moves the other.
Eigen::MatrixXd::ConstRowXpr RobotDynamics::mass_matrix_row(int i) const {
  if (!m_row_valid_[i]) {
    ensure_composites();
    for (int j = 0; j < nv_; ++j) {
      if (dm_->ancestor(i, j))
        m_rows_(i, j) = axes_.col(j).dot(composite_axes_.col(i));
      else if (dm_->ancestor(j, i))
        m_rows_(i, j) = axes_.col(i).dot(composite_axes_.col(j));
      else
        m_rows_(i, j) = 0.0;
    }
    m_row_valid_[i] = 1;
  }
  return static_cast<const Eigen::MatrixXd&>(m_rows_).row(i);
}

// Each body's spatial acceleration at vdot = 0, no gravity: the base's axes
// move with its origin, a pin's axis with its body.
void RobotDynamics::ensure_velocity_accelerations() const {
  if (have_velocity_accelerations_) return;
  const model::RobotModel& m = model();
  velocity_acceleration_[0] << Eigen::Vector3d::Zero(), v_.segment<3>(3).cross(v_.head<3>());
  for (int l : dm_->link_order()) {
    const int j = m.links[l].parent_joint;
    velocity_acceleration_[l] = velocity_acceleration_[m.joints[j].parent_link] +
                                motion_cross(velocity_[l], axes_.col(dm_->joint_v(j))) * qd_[j];
  }
  have_velocity_accelerations_ = true;
}

void RobotDynamics::newton_euler(const Eigen::VectorXd* vdot, const Eigen::Vector3d& uniform,
                                 const std::vector<PointForce>& forces, Eigen::VectorXd& tau) const {
  ensure_velocity_accelerations();
  const model::RobotModel& m = model();
  // Forward: accelerations, parked in body_force_ until the force replaces them.
  std::vector<Vector6>& a = body_force_;
  a[0] = velocity_acceleration_[0];
  a[0].tail<3>() += uniform;
  if (vdot) a[0] += axes_.leftCols<6>() * vdot->head<6>();
  for (int l : dm_->link_order()) {
    const int j = m.links[l].parent_joint, parent = m.joints[j].parent_link;
    a[l] = a[parent] + (velocity_acceleration_[l] - velocity_acceleration_[parent]);
    if (vdot) a[l] += axes_.col(dm_->joint_v(j)) * (*vdot)[dm_->joint_v(j)];
  }
  // Each body's f = I a + V x* I V (I X: force m (x_lin + x_ang x c) at the
  // mass centre c, moment I_c x_ang about it).
  auto inertia_times = [&](size_t l, const Vector6& x) {
    const double mass = m.links[l].inertial.mass;
    Vector6 f;
    f.tail<3>() = mass * (x.tail<3>() + x.head<3>().cross(mass_centre_[l]));
    f.head<3>() = inertia_[l] * x.head<3>() + mass_centre_[l].cross(f.tail<3>());
    return f;
  };
  for (size_t l = 0; l < m.links.size(); ++l)
    a[l] = inertia_times(l, a[l]) + force_cross(velocity_[l], inertia_times(l, velocity_[l]));
  std::vector<Vector6>& f = body_force_;
  for (const PointForce& p : forces) {
    f[p.link].head<3>() -= p.point.cross(p.force);
    f[p.link].tail<3>() -= p.force;
  }
  // Backward: each subtree's force onto its parent, its joint's share.
  tau.resize(nv_);
  const std::vector<int>& order = dm_->link_order();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int j = m.links[*it].parent_joint;
    tau[dm_->joint_v(j)] = axes_.col(dm_->joint_v(j)).dot(f[*it]);
    f[m.joints[j].parent_link] += f[*it];
  }
  tau.head<6>() = axes_.leftCols<6>().transpose() * f[0];
}

void RobotDynamics::coriolis_forces(Eigen::VectorXd& c) const { newton_euler(nullptr, Eigen::Vector3d::Zero(), {}, c); }

// Gravity as the world accelerating upwards at g.
void RobotDynamics::bias_forces(Eigen::VectorXd& h) const {
  if (!have_bias_) {
    newton_euler(nullptr, Eigen::Vector3d(0.0, 0.0, gravity()), {}, bias_);
    have_bias_ = true;
  }
  h = bias_;
}

void RobotDynamics::inverse_dynamics(const Eigen::VectorXd& vdot, const std::vector<PointForce>& forces,
                                     Eigen::VectorXd& tau) const {
  newton_euler(&vdot, Eigen::Vector3d(0.0, 0.0, gravity()), forces, tau);
}

void RobotDynamics::frame_jacobian(int link, const Eigen::Vector3d& point, Matrix6X& J) const {
  if (point.isZero(0.0)) {
    J = origin_jacobian(link);
    return;
  }
  build_frame_jacobian(link, point, J);
}

const Matrix6X& RobotDynamics::origin_jacobian(int link) const {
  if (!(link_valid_[link] & 1)) {  // built once per state
    build_frame_jacobian(link, Eigen::Vector3d::Zero(), link_jacobian_[link]);
    link_valid_[link] |= 1;
  }
  return link_jacobian_[link];
}

// Column i: the axis, and the velocity it gives the point p, a_lin + a x p.
void RobotDynamics::build_frame_jacobian(int link, const Eigen::Vector3d& point, Matrix6X& J) const {
  J.setZero(6, nv_);
  const Eigen::Vector3d p = origin_[link] + rotation_[link] * point;
  auto place = [&](int col) {
    J.col(col).head<3>() = axes_.col(col).head<3>();
    J.col(col).tail<3>() = axes_.col(col).tail<3>() + axes_.col(col).head<3>().cross(p);
  };
  for (int k = 0; k < 6; ++k) place(k);
  for (int j : dm_->chain(link)) place(dm_->joint_v(j));
}

// The point's classical acceleration from the body's spatial one: a_O + alpha
// x p + w x v_p.
Vector6 RobotDynamics::frame_bias(int link, const Eigen::Vector3d& point) const {
  const bool origin = point.isZero(0.0);
  if (origin && (link_valid_[link] & 2)) return link_bias_[link];
  ensure_velocity_accelerations();
  const Vector6& A = velocity_acceleration_[link];
  const Vector6& V = velocity_[link];
  const Eigen::Vector3d p = origin_[link] + rotation_[link] * point;
  const Eigen::Vector3d w = V.head<3>(), v_p = V.tail<3>() + w.cross(p);
  Vector6 out;
  out << A.head<3>(), A.tail<3>() + A.head<3>().cross(p) + w.cross(v_p);
  if (origin) {
    link_bias_[link] = out;
    link_valid_[link] |= 2;
  }
  return out;
}

Eigen::Vector3d RobotDynamics::com() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t l = 0; l < model().links.size(); ++l) sum += model().links[l].inertial.mass * mass_centre_[l];
  return sum / mass();
}

Eigen::Vector3d RobotDynamics::com_velocity() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t l = 0; l < model().links.size(); ++l) {
    const Vector6& V = velocity_[l];
    sum += model().links[l].inertial.mass * (V.tail<3>() + V.head<3>().cross(mass_centre_[l]));
  }
  return sum / mass();
}

void RobotDynamics::centroidal_momentum_matrix(Matrix6X& A, Vector6& Adot_v) const {
  // Rows 0-5 of M are the generalised momentum conjugate to (omega, v) of the
  // Free base: angular momentum about the pelvis origin o and linear
  // momentum.  About the CoM c: L_c = L_o - (c - o) x P.  The same shift takes
  // the base rows of C v (the momentum rate at vdot = 0) to Adot v.  C v's
  // base rows are those of the bias h = C v - (generalised gravity) plus
  // gravity's base force, (c - o) x m g and m g: no second dynamics pass.
  const Eigen::Vector3d r = com() - origin_[0];
  const Eigen::Matrix3d S = skew(r);
  A.resize(6, nv_);
  for (int i = 0; i < 6; ++i) A.row(i) = mass_matrix_row(i);
  shift_.noalias() = S * A.bottomRows<3>();  // the product's own temporary, kept
  A.topRows<3>() -= shift_;
  if (!have_bias_) bias_forces(column_h_);
  const Eigen::Vector3d weight(0.0, 0.0, -mass() * gravity());
  const Eigen::Vector3d c_ang = bias_.head<3>() + r.cross(weight);
  const Eigen::Vector3d c_lin = bias_.segment<3>(3) + weight;
  Adot_v.head<3>() = c_ang - S * c_lin;
  Adot_v.tail<3>() = c_lin;
}

const Centroidal& RobotDynamics::centroidal() const {
  if (!have_centroidal_) {
    centroidal_momentum_matrix(centroidal_.A, centroidal_.Adot_v);
    have_centroidal_ = true;
  }
  return centroidal_;
}

}  // namespace hallux::controller
