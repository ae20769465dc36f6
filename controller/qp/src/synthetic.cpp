#include "hallux/qp/synthetic.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace hallux::qp::synthetic {
namespace {

constexpr double kGravity = 9.81;
constexpr double kMass = 50.0;
constexpr int kLegJoints = 6;

Eigen::MatrixXd randn(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> dist(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) m(r, c) = dist(rng);
  return m;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace

QpProblem random_feasible_problem(const RandomSpec& spec, Eigen::VectorXd* feasible_point) {
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> unif(0.0, 1.0);
  const int n = spec.n;
  QpProblem p;
  const Eigen::MatrixXd B = randn(rng, n, n);
  p.H = B.transpose() * B / n;
  p.H.diagonal().array() += 1e-3;
  p.g = 10.0 * randn(rng, n, 1);

  Eigen::VectorXd x0 = randn(rng, n, 1);
  p.lower = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
  p.upper = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  for (int j = n - spec.n_lower; j < n; ++j) {
    x0[j] = std::max(0.0, x0[j]);  // about half exactly on the bound
    p.lower[j] = 0.0;
  }
  for (int j = 0; j < spec.n_upper; ++j) p.upper[j] = x0[j] + (unif(rng) < 0.5 ? 0.0 : unif(rng));

  p.A_eq = randn(rng, spec.me, n);
  p.b_eq = p.A_eq * x0;
  p.C_ineq = randn(rng, spec.mi, n);
  p.d_ineq = p.C_ineq * x0;
  for (int i = 0; i < spec.mi; ++i) p.d_ineq[i] -= unif(rng) < 0.3 ? 0.0 : unif(rng);
  if (feasible_point) *feasible_point = x0;
  return p;
}

ControllerProblems::ControllerProblems(const ControllerSpec& spec) : spec_(spec) {
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> unif(0.0, 1.0);
  nv_ = 6 + spec.n_joints;
  nrho_ = spec.n_contacts * spec.basis_per_contact;

  mass_sqrt_.resize(nv_);
  mass_sqrt_ << kMass, kMass, kMass, 4.0, 4.0, 2.0, Eigen::VectorXd::Zero(spec.n_joints);
  for (int j = 6; j < nv_; ++j) mass_sqrt_[j] = 0.05 + 2.0 * unif(rng);
  mass_sqrt_ = mass_sqrt_.cwiseSqrt();
  mass_noise_ = 0.1 * randn(rng, nv_, nv_) / std::sqrt(double(nv_));
  mass_wobble_ = 0.01 * randn(rng, nv_, nv_) / std::sqrt(double(nv_));

  h0_ = Eigen::VectorXd::Zero(nv_);
  h0_[2] = kMass * kGravity;
  h0_.segment(3, 3) = 2.0 * randn(rng, 3, 1);
  h0_.tail(spec.n_joints) = 5.0 * randn(rng, spec.n_joints, 1);
  h_wobble_ = randn(rng, nv_, 1);

  const int rows = 3 * spec.n_contacts;
  leg_jac_ = 0.3 * randn(rng, rows, kLegJoints);
  leg_wobble_ = 0.02 * randn(rng, rows, kLegJoints);
  feet_jac_ = Eigen::MatrixXd::Zero(12, nv_);
  for (int f = 0; f < 2; ++f) {
    feet_jac_.block(6 * f, 0, 6, 6).setIdentity();
    feet_jac_.block(6 * f, 6 + kLegJoints * f, 6, kLegJoints) = 0.5 * randn(rng, 6, kLegJoints);
  }
  posture_amp_ = 2.0 * randn(rng, spec.n_joints, 1);
  posture_phase_ = 6.0 * randn(rng, spec.n_joints, 1);

  // Friction-cone edges: unit vectors at the cone's rim.
  const int K = spec.basis_per_contact;
  basis_.resize(3, K);
  for (int k = 0; k < K; ++k) {
    const double th = 2.0 * M_PI * k / K;
    Eigen::Vector3d b(spec.mu * std::cos(th), spec.mu * std::sin(th), 1.0);
    basis_.col(k) = b.normalized();
  }
  // Foot corners, half the points under each foot.
  contact_offsets_.resize(3, spec.n_contacts);
  const int per_foot = std::max(1, spec.n_contacts / 2);
  for (int c = 0; c < spec.n_contacts; ++c) {
    const int foot = c < per_foot ? 0 : 1;
    const int corner = c % per_foot;
    const double sx = (corner & 1) ? 0.1 : -0.08;
    const double sy = (corner & 2) ? 0.05 : -0.05;
    contact_offsets_.col(c) << sx, (foot == 0 ? 0.1 : -0.1) + sy, -0.9;
  }
}

void ControllerProblems::problem_at(double t, QpProblem& out) const {
  const int nj = spec_.n_joints;
  const int nc = spec_.n_contacts;
  const int K = spec_.basis_per_contact;
  const int n = nv_ + nrho_;
  const int per_foot = std::max(1, nc / 2);

  const Eigen::MatrixXd Lm =
      mass_sqrt_.asDiagonal() * (Eigen::MatrixXd::Identity(nv_, nv_) + mass_noise_ + std::sin(1.3 * t) * mass_wobble_);
  const Eigen::MatrixXd M = Lm * Lm.transpose();
  const Eigen::VectorXd h = h0_ + 0.5 * std::sin(2.0 * t) * h_wobble_;

  // Generalised force of each basis multiplier (Jc' Q) and its wrench about
  // the base (taken at the CoM).
  Eigen::MatrixXd Fc = Eigen::MatrixXd::Zero(nv_, nrho_);
  Eigen::MatrixXd wrench = Eigen::MatrixXd::Zero(6, nrho_);
  const Eigen::Vector3d sway(0.03 * std::sin(2.0 * t), 0.02 * std::sin(1.5 * t), 0.0);
  for (int c = 0; c < nc; ++c) {
    const Eigen::Vector3d pc = contact_offsets_.col(c) - sway;
    Eigen::MatrixXd Jc = Eigen::MatrixXd::Zero(3, nv_);
    Jc.leftCols(3).setIdentity();
    Jc.block(0, 3, 3, 3) = -skew(pc);
    const int foot = c < per_foot ? 0 : 1;
    if (6 + kLegJoints * (foot + 1) <= nv_) {
      Jc.block(0, 6 + kLegJoints * foot, 3, kLegJoints) =
          leg_jac_.middleRows(3 * c, 3) + std::sin(0.7 * t) * leg_wobble_.middleRows(3 * c, 3);
    }
    Fc.middleCols(c * K, K) = Jc.transpose() * basis_;
    wrench.block(0, c * K, 3, K) = basis_;
    wrench.block(3, c * K, 3, K) = skew(pc) * basis_;
  }

  out.A_eq.resize(6, n);
  out.A_eq << M.topRows(6), -Fc.topRows(6);
  out.b_eq = -h.head(6);

  out.H.setZero(n, n);
  out.g.setZero(n);
  auto add_task = [&](const Eigen::MatrixXd& rows, const Eigen::VectorXd& target, double w) {
    out.H.noalias() += w * rows.transpose() * rows;
    out.g.noalias() -= w * rows.transpose() * target;
  };
  Eigen::VectorXd wrench_des(6);
  // Lateral pushes and CoP excursions towards the foot edges: they are what
  // unloads some friction-cone edges (rho = 0) in a real gait.
  wrench_des << kMass * 2.0 * std::sin(3.0 * t), kMass * 1.5 * std::sin(2.0 * t + 1.0),
      kMass * (kGravity + 1.0 * std::sin(4.0 * t)), 40.0 * std::sin(t + 0.3), 30.0 * std::sin(1.7 * t),
      10.0 * std::sin(0.9 * t);
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(6, n);
  rows.rightCols(nrho_) = wrench;
  add_task(rows, wrench_des, 1e-2);

  rows = Eigen::MatrixXd::Zero(12, n);
  rows.leftCols(nv_) = feet_jac_;
  add_task(rows, Eigen::VectorXd::Zero(12), 10.0);

  rows = Eigen::MatrixXd::Zero(nj, n);
  rows.block(0, 6, nj, nj).setIdentity();
  Eigen::VectorXd posture(nj);
  for (int j = 0; j < nj; ++j) posture[j] = posture_amp_[j] * std::sin(2.0 * t + posture_phase_[j]);
  add_task(rows, posture, 0.1);

  rows = Eigen::MatrixXd::Zero(3, n);
  rows.block(0, 3, 3, 3).setIdentity();
  add_task(rows, Eigen::Vector3d(0.5 * std::sin(t), 0.0, 0.0), 1.0);

  out.H.diagonal().head(nv_).array() += 5e-3;
  out.H.diagonal().tail(nrho_).array() += 1e-5;
  // Exact symmetry: the products above differ in rounding between triangles.
  out.H = (0.5 * (out.H + out.H.transpose())).eval();

  // |tau_j| <= limit on knee-like joints, tau = M qdd + h - Fc rho.
  const int nl = std::min(spec_.n_torque_limits, nj);
  out.C_ineq.setZero(2 * nl, n);
  out.d_ineq.setZero(2 * nl);
  static constexpr int kJoints[] = {3, 9, 2, 8, 4, 10, 1, 7};
  for (int i = 0; i < nl; ++i) {
    const int j = 6 + (i < 8 ? kJoints[i] % nj : i);
    Eigen::RowVectorXd tau_row(n);
    tau_row << M.row(j), -Fc.row(j);
    out.C_ineq.row(2 * i) = -tau_row;
    out.d_ineq[2 * i] = h[j] - spec_.torque_limit;
    out.C_ineq.row(2 * i + 1) = tau_row;
    out.d_ineq[2 * i + 1] = -spec_.torque_limit - h[j];
  }

  out.lower.resize(n);
  out.lower.head(nv_).setConstant(-std::numeric_limits<double>::infinity());
  out.lower.tail(nrho_).setConstant(spec_.rho_min);
  out.upper.resize(0);
}

}  // namespace hallux::qp::synthetic
