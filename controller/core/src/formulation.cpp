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
    add_task_product(t, p);
  }
  // The products went into the lower triangle only.
  for (int c = 1; c < n_; ++c)
    for (int r = 0; r < c; ++r) p.H(r, c) = p.H(c, r);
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

// H += J'WJ (lower triangle), g -= J'Wb for one task, as (W^1/2 J)'(W^1/2 J)
// over the columns J touches: a limb's Jacobian has the base and its own
// chain only (6 + 6 of 36 columns for a foot), so the product is small.
void Formulation::add_task_product(const TaskRows& t, qp::QpProblem& p) const {
  const int m = static_cast<int>(t.J.rows()), w = static_cast<int>(t.J.cols());
  cols_.clear();
  for (int c = 0; c < w; ++c)
    if (!t.J.col(c).isZero(0.0)) cols_.push_back(c);
  const int k = static_cast<int>(cols_.size());
  SJ_.resize(m, k);
  for (int a = 0; a < k; ++a) SJ_.col(a) = t.w.cwiseSqrt().cwiseProduct(t.J.col(cols_[a]));
  Wb_ = t.w.cwiseSqrt().cwiseProduct(t.b);
  if (k == w) {  // dense: straight into H
    p.H.block(t.col, t.col, w, w).selfadjointView<Eigen::Lower>().rankUpdate(SJ_.transpose());
    p.g.segment(t.col, w).noalias() -= SJ_.transpose() * Wb_;
    return;
  }
  G_.setZero(k, k);
  G_.selfadjointView<Eigen::Lower>().rankUpdate(SJ_.transpose());
  gk_.noalias() = SJ_.transpose() * Wb_;
  for (int b = 0; b < k; ++b) {
    const int cb = t.col + cols_[b];
    p.g[cb] -= gk_[b];
    for (int a = b; a < k; ++a) p.H(t.col + cols_[a], cb) += G_(a, b);
  }
}

double Formulation::task_cost(const TaskRows& t, const Eigen::VectorXd& x) const {
  const Eigen::VectorXd e = t.identity ? Eigen::VectorXd(x.segment(t.col, t.width()) - t.b)
                                       : Eigen::VectorXd(t.J * x.segment(t.col, t.width()) - t.b);
  return e.dot(t.w.asDiagonal() * e);
}

double Formulation::equality_residual(const Eigen::VectorXd& x) const {
  double worst = 0.0;
  for (const EqualityRows& e : equalities_) worst = std::max(worst, (e.A * x - e.b).cwiseAbs().maxCoeff());
  return worst;
}

}  // namespace hallux::controller
