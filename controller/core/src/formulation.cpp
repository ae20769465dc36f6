#include "hallux/controller/formulation.hpp"

#include <stdexcept>

namespace hallux::controller {

void Formulation::reset(int n) {
  n_ = n;
  tasks_.clear();
  equalities_.clear();
  lower_.resize(0);
  upper_.resize(0);
}

void Formulation::set_bounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  lower_ = lower;
  upper_ = upper;
}

void Formulation::build(qp::QpProblem& p, double diagonal_floor) const {
  p.H.setZero(n_, n_);
  p.g.setZero(n_);
  for (const TaskRows& t : tasks_) {
    const int w = t.width();
    if (t.col + w > n_) throw std::logic_error("Formulation: task '" + t.name + "' exceeds the variables");
    if (t.identity) {
      p.H.diagonal().segment(t.col, w) += t.w;
      p.g.segment(t.col, w) -= t.w.cwiseProduct(t.b);
      continue;
    }
    WJ_.noalias() = t.w.asDiagonal() * t.J;  // scratch member: no allocation once sized
    p.H.block(t.col, t.col, w, w).noalias() += t.J.transpose() * WJ_;
    p.g.segment(t.col, w).noalias() -= WJ_.transpose() * t.b;
  }
  p.H.diagonal().array() += diagonal_floor;
  int me = 0;
  for (const EqualityRows& e : equalities_) me += static_cast<int>(e.A.rows());
  p.A_eq.resize(me, n_);
  p.b_eq.resize(me);
  int r = 0;
  for (const EqualityRows& e : equalities_) {
    const int m = static_cast<int>(e.A.rows());
    p.A_eq.middleRows(r, m) = e.A;
    p.b_eq.segment(r, m) = e.b;
    r += m;
  }
  p.C_ineq.resize(0, n_);
  p.d_ineq.resize(0);
  p.lower = lower_;
  p.upper = upper_;
}

double Formulation::task_cost(const TaskRows& t, const Eigen::VectorXd& x) const {
  const Eigen::VectorXd e =
      t.identity ? Eigen::VectorXd(x.segment(t.col, t.width()) - t.b) : Eigen::VectorXd(t.J * x.segment(t.col, t.width()) - t.b);
  return e.dot(t.w.asDiagonal() * e);
}

double Formulation::equality_residual(const Eigen::VectorXd& x) const {
  double worst = 0.0;
  for (const EqualityRows& e : equalities_) worst = std::max(worst, (e.A * x - e.b).cwiseAbs().maxCoeff());
  return worst;
}

}  // namespace hallux::controller
