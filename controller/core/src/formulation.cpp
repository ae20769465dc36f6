#include "hallux/controller/formulation.hpp"

#include <stdexcept>

namespace hallux::controller {
namespace {

using Packed = Eigen::Map<Eigen::MatrixXd, Eigen::Aligned16>;
using PackedVector = Eigen::Map<Eigen::VectorXd, Eigen::Aligned16>;

// `rows` x `cols` packed as a MatrixXd of that size would be, in `storage`.
Packed packed(Eigen::VectorXd& storage, Eigen::Index rows, Eigen::Index cols) {
  if (storage.size() < rows * cols) storage.resize(rows * cols);
  return Packed(storage.data(), rows, cols);
}

PackedVector packed(Eigen::VectorXd& storage, Eigen::Index size) {
  if (storage.size() < size) storage.resize(size);
  return PackedVector(storage.data(), size);
}

void size_task(TaskRows& t, int rows, int width, bool identity) {
  t.identity = identity;
  if (identity) {
    t.J.resize(0, 0);
    t.b.resize(width);
    t.w.resize(width);
  } else {
    t.J.resize(rows, width);
    t.b.resize(rows);
    t.w.resize(rows);
  }
}

}  // namespace

void Formulation::reset(int n) {
  n_ = n;
  for (Shape& s : shapes_) s.used = 0;
  tasks_.clear();
  equalities_.clear();
  have_bounds_ = false;
  cols_.reserve(static_cast<size_t>(n));
  // A task's weighted rows and their product are at most n x n.
  const Eigen::Index square = static_cast<Eigen::Index>(n) * n;
  if (SJ_.size() < square) SJ_.resize(square);
  if (G_.size() < square) G_.resize(square);
  for (Eigen::VectorXd* v : {&Wb_, &gk_, &e_})
    if (v->size() < n) v->resize(n);
}

Formulation::Shape& Formulation::shape(int rows, int width, bool identity) {
  if (identity) rows = 0;
  for (Shape& s : shapes_)
    if (s.rows == rows && s.width == width && s.identity == identity) return s;
  Shape s;
  s.rows = rows;
  s.width = width;
  s.identity = identity;
  shapes_.push_back(std::move(s));
  return shapes_.back();
}

void Formulation::reserve_tasks(int rows, int width, bool identity, int count) {
  Shape& s = shape(rows, width, identity);
  while (static_cast<int>(s.slots.size()) < count) {
    s.slots.push_back(std::make_unique<TaskRows>());
    size_task(*s.slots.back(), rows, width, identity);
  }
  if (tasks_.capacity() < tasks_.size() + static_cast<size_t>(count)) tasks_.reserve(tasks_.size() + count + 16);
}

TaskRows& Formulation::add_task(int rows, int width, bool identity) {
  Shape& s = shape(rows, width, identity);
  if (s.used == s.slots.size()) s.slots.push_back(std::make_unique<TaskRows>());
  TaskRows& t = *s.slots[s.used++];
  size_task(t, rows, width, identity);
  tasks_.push_back(&t);
  return t;
}

void Formulation::add_task(const TaskRows& task) {
  TaskRows& t = add_task(static_cast<int>(task.J.rows()), task.width(), task.identity);
  t = task;
}

EqualityRows& Formulation::add_equality(int rows) {
  const size_t k = equalities_.size();
  if (k == equality_slots_.size()) equality_slots_.push_back(std::make_unique<EqualityRows>());
  EqualityRows& e = *equality_slots_[k];
  e.A.resize(rows, n_);
  e.b.resize(rows);
  equalities_.push_back(&e);
  return e;
}

void Formulation::add_equality(const EqualityRows& rows) { add_equality(static_cast<int>(rows.A.rows())) = rows; }

void Formulation::set_bounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  lower_ = lower;
  upper_ = upper;
  have_bounds_ = true;
}

void Formulation::build(qp::QpProblem& p, double diagonal_floor) const {
  p.H.setZero(n_, n_);
  p.g.setZero(n_);
  for (const TaskRows* task : tasks_) {
    const TaskRows& t = *task;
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
  for (const EqualityRows* e : equalities_) me += static_cast<int>(e->A.rows());
  p.A_eq.resize(me, n_);
  p.b_eq.resize(me);
  int r = 0;
  for (const EqualityRows* e : equalities_) {
    const int m = static_cast<int>(e->A.rows());
    p.A_eq.middleRows(r, m) = e->A;
    p.b_eq.segment(r, m) = e->b;
    r += m;
  }
  p.C_ineq.resize(0, n_);
  p.d_ineq.resize(0);
  if (have_bounds_) {
    p.lower = lower_;
    p.upper = upper_;
  } else {
    p.lower.resize(0);
    p.upper.resize(0);
  }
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
  Packed SJ = packed(SJ_, m, k);
  for (int a = 0; a < k; ++a) SJ.col(a) = t.w.cwiseSqrt().cwiseProduct(t.J.col(cols_[a]));
  PackedVector Wb = packed(Wb_, m);
  Wb = t.w.cwiseSqrt().cwiseProduct(t.b);
  if (k == w) {  // dense: straight into H
    p.H.block(t.col, t.col, w, w).selfadjointView<Eigen::Lower>().rankUpdate(SJ.transpose());
    p.g.segment(t.col, w).noalias() -= SJ.transpose() * Wb;
    return;
  }
  Packed G = packed(G_, k, k);
  G.setZero();
  G.selfadjointView<Eigen::Lower>().rankUpdate(SJ.transpose());
  PackedVector gk = packed(gk_, k);
  gk.noalias() = SJ.transpose() * Wb;
  for (int b = 0; b < k; ++b) {
    const int cb = t.col + cols_[b];
    p.g[cb] -= gk[b];
    for (int a = b; a < k; ++a) p.H(t.col + cols_[a], cb) += G(a, b);
  }
}

double Formulation::task_cost(const TaskRows& t, const Eigen::VectorXd& x) const {
  PackedVector e = packed(e_, t.identity ? t.width() : t.J.rows());
  if (t.identity) {
    e = x.segment(t.col, t.width()) - t.b;
  } else {
    e.noalias() = t.J * x.segment(t.col, t.width());
    e -= t.b;
  }
  return e.dot(t.w.asDiagonal() * e);
}

double Formulation::equality_residual(const Eigen::VectorXd& x) const {
  double worst = 0.0;
  for (const EqualityRows* eq : equalities_) {
    PackedVector r = packed(e_, eq->A.rows());
    r.noalias() = eq->A * x;
    r -= eq->b;
    worst = std::max(worst, r.cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace hallux::controller
