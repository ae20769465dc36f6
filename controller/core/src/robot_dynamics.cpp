#include "hallux/controller/robot_dynamics.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hallux::controller {
namespace {

SimTK::Vec3 to_vec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

SimTK::Transform to_transform(const Eigen::Isometry3d& T) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = T.linear()(r, c);
  return SimTK::Transform(SimTK::Rotation(m, true), to_vec3(T.translation()));
}

Eigen::Matrix3d to_eigen(const SimTK::Rotation& R) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R[r][c];
  return m;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// Same mass properties as the plant: Simbody wants the inertia about the body
// origin, the URDF gives it about the CoM.
SimTK::MassProperties to_mass_properties(const model::Inertial& in) {
  SimTK::Mat33 I;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) I(r, c) = in.inertia(r, c);
  const SimTK::Vec3 com = to_vec3(in.com);
  return SimTK::MassProperties(in.mass, com, SimTK::Inertia(I).shiftFromMassCenter(-com, in.mass));
}

}  // namespace

DynamicsModel::DynamicsModel(const model::RobotModel& model, double gravity)
    : model_(model), gravity_(gravity), matter_(system_) {
  using namespace SimTK;
  bodies_.resize(model_.links.size());
  bodies_[0] = MobilizedBody::Free(matter_.Ground(), Transform(),
                                   Body::Rigid(to_mass_properties(model_.links[0].inertial)), Transform());
  // Exactly the plant's mobilizers (plant/sim/src/simbody_robot.cpp): a Pin
  // turns about z of its frames, R carries z onto the URDF axis, so q agrees.
  for (const model::Joint& j : model_.joints) {
    const Rotation R(UnitVec3(to_vec3(j.axis)), ZAxis);
    bodies_[j.child_link] =
        MobilizedBody::Pin(bodies_[j.parent_link], to_transform(j.origin) * Transform(R),
                           Body::Rigid(to_mass_properties(model_.links[j.child_link].inertial)), Transform(R));
  }
  default_state_ = system_.realizeTopology();
  system_.realizeModel(default_state_);
  nv_ = default_state_.getNU();
  joint_v_.resize(model_.joints.size());
  for (int j = 0; j < model_.num_joints(); ++j)
    joint_v_[j] = bodies_[model_.joints[j].child_link].getFirstUIndex(default_state_);
  chain_.assign(model_.links.size(), {});
  for (size_t l = 1; l < model_.links.size(); ++l) {
    std::vector<int> c;
    for (int link = static_cast<int>(l); model_.links[link].parent_joint >= 0;
         link = model_.joints[model_.links[link].parent_joint].parent_link)
      c.insert(c.begin(), model_.links[link].parent_joint);
    chain_[l] = c;
  }
  mass_ = model_.total_mass();
}

RobotDynamics::RobotDynamics(const model::RobotModel& model, double gravity)
    : RobotDynamics(std::make_shared<const DynamicsModel>(model, gravity)) {}

RobotDynamics::RobotDynamics(std::shared_ptr<const DynamicsModel> model)
    : dm_(std::move(model)), nv_(dm_->nv()), state_(dm_->default_state()) {
  const model::RobotModel& m = dm_->model();
  v_ = Eigen::VectorXd::Zero(nv_);
  q_ = Eigen::VectorXd::Zero(m.num_joints());
  qd_ = q_;
  zero_mobility_.resize(nv_);
  zero_mobility_ = 0;
  udot_.resize(nv_);
  residual_.resize(nv_);
  unit_.resize(nv_);
  column_.resize(nv_);
  body_forces_.resize(dm_->matter().getNumBodies());
  m_rows_.setZero(nv_, nv_);
  m_row_valid_.assign(nv_, 0);
  link_jacobian_.assign(m.links.size(), Matrix6X::Zero(6, nv_));
  link_bias_.assign(m.links.size(), Vector6::Zero());
  link_valid_.assign(m.links.size(), 0);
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
  const Eigen::Quaterniond qb(base.linear());
  dm_->body(0).setQToFitTransform(state_,
                                  SimTK::Transform(SimTK::Rotation(SimTK::Quaternion(qb.w(), qb.x(), qb.y(), qb.z())),
                                                   to_vec3(base.translation())));
  for (int j = 0; j < model().num_joints(); ++j) dm_->body(model().joints[j].child_link).setOneQ(state_, 0, q[j]);
  SimTK::Vector& u = state_.updU();
  for (int k = 0; k < 3; ++k) {
    u[k] = base_omega[k];
    u[3 + k] = base_velocity[k];
  }
  for (int j = 0; j < model().num_joints(); ++j) u[dm_->joint_v(j)] = qd[j];
  for (int i = 0; i < nv_; ++i) v_[i] = u[i];
  q_ = q;
  qd_ = qd;
  dm_->system().realize(state_, SimTK::Stage::Velocity);
  std::fill(m_row_valid_.begin(), m_row_valid_.end(), 0);
  std::fill(link_valid_.begin(), link_valid_.end(), 0);
  have_bias_ = false;
  have_centroidal_ = false;
}

Eigen::Isometry3d RobotDynamics::link_pose(int link) const {
  const SimTK::Transform& X = dm_->body(link).getBodyTransform(state_);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = to_eigen(X.R());
  T.translation() = to_eigen(X.p());
  return T;
}

Vector6 RobotDynamics::link_twist(int link) const {
  const SimTK::SpatialVec& V = dm_->body(link).getBodyVelocity(state_);
  Vector6 t;
  t << to_eigen(V[0]), to_eigen(V[1]);
  return t;
}

void RobotDynamics::mass_matrix(Eigen::MatrixXd& M) const {
  SimTK::Matrix m;
  dm_->matter().calcM(state_, m);
  M.resize(nv_, nv_);
  for (int r = 0; r < nv_; ++r)
    for (int c = 0; c < nv_; ++c) M(r, c) = m(r, c);
}

void RobotDynamics::mass_matrix_rows(const std::vector<int>& rows, Eigen::MatrixXd& out) const {
  out.resize(static_cast<int>(rows.size()), nv_);
  for (size_t k = 0; k < rows.size(); ++k) out.row(static_cast<int>(k)) = mass_matrix_row(rows[k]);
}

// Row i of M (= column i: M is symmetric), one O(n) multiplyByM; kept until
// the next set_state (the equations of motion and the centroidal momentum
// matrix both want the base rows).
Eigen::MatrixXd::ConstRowXpr RobotDynamics::mass_matrix_row(int i) const {
  if (!m_row_valid_[i]) {
    unit_ = 0;
    unit_[i] = 1.0;
    dm_->matter().multiplyByM(state_, unit_, column_);
    for (int c = 0; c < nv_; ++c) m_rows_(i, c) = column_[c];
    m_row_valid_[i] = 1;
  }
  return static_cast<const Eigen::MatrixXd&>(m_rows_).row(i);
}

void RobotDynamics::add_gravity(SimTK::Vector_<SimTK::SpatialVec>& forces) const {
  const SimTK::Vec3 g(0, 0, -gravity());
  for (size_t l = 0; l < model().links.size(); ++l) {
    const SimTK::MobilizedBody& b = dm_->body(l);
    const double m = model().links[l].inertial.mass;
    const SimTK::Vec3 r = b.getBodyRotation(state_) * to_vec3(model().links[l].inertial.com);
    forces[b.getMobilizedBodyIndex()] += SimTK::SpatialVec(r % (m * g), m * g);
  }
}

void RobotDynamics::coriolis_forces(Eigen::VectorXd& c) const {
  body_forces_ = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  udot_ = 0;
  dm_->matter().calcResidualForceIgnoringConstraints(state_, zero_mobility_, body_forces_, udot_, residual_);
  c.resize(nv_);
  for (int i = 0; i < nv_; ++i) c[i] = residual_[i];
}

void RobotDynamics::bias_forces(Eigen::VectorXd& h) const {
  if (!have_bias_) {
    body_forces_ = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
    add_gravity(body_forces_);
    udot_ = 0;
    dm_->matter().calcResidualForceIgnoringConstraints(state_, zero_mobility_, body_forces_, udot_, residual_);
    for (int i = 0; i < nv_; ++i) bias_[i] = residual_[i];
    have_bias_ = true;
  }
  h = bias_;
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

void RobotDynamics::build_frame_jacobian(int link, const Eigen::Vector3d& point, Matrix6X& J) const {
  J.setZero(6, nv_);
  const Eigen::Isometry3d X = link_pose(link);
  const Eigen::Vector3d p = X * point;
  // Free base: omega and origin velocity in world; v_p = v_o + omega x (p - o).
  J.block<3, 3>(0, 0).setIdentity();
  J.block<3, 3>(3, 0) = -skew(p - link_pose(0).translation());
  J.block<3, 3>(3, 3).setIdentity();
  for (int j : dm_->chain(link)) {
    const model::Joint& joint = model().joints[j];
    const Eigen::Isometry3d C = link_pose(joint.child_link);  // the pin's axis passes through the child origin
    const Eigen::Vector3d axis = C.linear() * joint.axis;
    const int col = dm_->joint_v(j);
    J.block<3, 1>(0, col) = axis;
    J.block<3, 1>(3, col) = axis.cross(p - C.translation());
  }
}

void RobotDynamics::simbody_frame_jacobian(int link, const Eigen::Vector3d& point, Matrix6X& J) const {
  SimTK::Matrix m;
  dm_->matter().calcFrameJacobian(state_, dm_->body(link).getMobilizedBodyIndex(), to_vec3(point), m);
  J.resize(6, nv_);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < nv_; ++c) J(r, c) = m(r, c);
}

Vector6 RobotDynamics::frame_bias(int link, const Eigen::Vector3d& point) const {
  const bool origin = point.isZero(0.0);
  if (origin && (link_valid_[link] & 2)) return link_bias_[link];
  const SimTK::SpatialVec b =
      dm_->matter().calcBiasForFrameJacobian(state_, dm_->body(link).getMobilizedBodyIndex(), to_vec3(point));
  Vector6 out;
  out << to_eigen(b[0]), to_eigen(b[1]);
  if (origin) {
    link_bias_[link] = out;
    link_valid_[link] |= 2;
  }
  return out;
}

Eigen::Vector3d RobotDynamics::com() const {
  return to_eigen(dm_->matter().calcSystemMassCenterLocationInGround(state_));
}

Eigen::Vector3d RobotDynamics::com_velocity() const {
  return to_eigen(dm_->matter().calcSystemMassCenterVelocityInGround(state_));
}

void RobotDynamics::centroidal_momentum_matrix(Matrix6X& A, Vector6& Adot_v) const {
  // Rows 0-5 of M are the generalised momentum conjugate to (omega, v) of the
  // Free base: angular momentum about the pelvis origin o and linear
  // momentum.  About the CoM c: L_c = L_o - (c - o) x P.  The same shift takes
  // the base rows of C v (the momentum rate at vdot = 0) to Adot v.  C v's
  // base rows are those of the bias h = C v - (generalised gravity) plus
  // gravity's base force, (c - o) x m g and m g: no second dynamics pass.
  const Eigen::Vector3d r = com() - link_pose(0).translation();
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

Vector6 RobotDynamics::centroidal_momentum() const {
  const SimTK::SpatialVec h = dm_->matter().calcSystemCentralMomentum(state_);
  Vector6 out;
  out << to_eigen(h[0]), to_eigen(h[1]);
  return out;
}

void RobotDynamics::inverse_dynamics(const Eigen::VectorXd& vdot, const std::vector<PointForce>& forces,
                                     Eigen::VectorXd& tau) const {
  body_forces_ = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  add_gravity(body_forces_);
  for (const PointForce& f : forces) {
    const SimTK::MobilizedBody& b = dm_->body(f.link);
    const SimTK::Vec3 r = to_vec3(f.point) - b.getBodyOriginLocation(state_);
    const SimTK::Vec3 F = to_vec3(f.force);
    body_forces_[b.getMobilizedBodyIndex()] += SimTK::SpatialVec(r % F, F);
  }
  for (int i = 0; i < nv_; ++i) udot_[i] = vdot[i];
  dm_->matter().calcResidualForceIgnoringConstraints(state_, zero_mobility_, body_forces_, udot_, residual_);
  tau.resize(nv_);
  for (int i = 0; i < nv_; ++i) tau[i] = residual_[i];
}

}  // namespace hallux::controller
