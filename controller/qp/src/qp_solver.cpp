// Goldfarb-Idnani dual active-set method, after D. Goldfarb and A. Idnani,
// "A numerically stable dual method for solving strictly convex quadratic
// programs", Mathematical Programming 27 (1983) 1-33.
//
// Invariant of the method: x minimises the cost subject to the active
// constraints held as equalities, with non-negative multipliers u on the
// active inequalities.  Each iteration picks a violated constraint p and
// moves (x, u) along the direction that keeps the invariant while reducing
// the violation of p, until either p becomes satisfied (it joins the active
// set) or an active inequality's multiplier reaches zero (it leaves).
// The dual objective strictly increases, so no active set repeats.
//
// Everything is expressed through J = U^-T Q, where H = U U' (any square
// factor works; the paper uses L L', an upper-triangular U is what makes the
// warm start cheap) and U^-1 N_A = Q [R; 0] (N_A: active normals as columns).
// Then J' H J = I, N_A' J = [R' 0], the primal step is z = J2 J2' n_p and the
// dual step is r = R^-1 J1' n_p.
#include "hallux/qp/qp_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hallux::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One vectorised pass; a sum of absolute values is finite iff every entry is
// (short of overflowing 1e308, which is no sane QP data either).
bool is_finite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return std::isfinite(m.cwiseAbs().sum()); }

}  // namespace

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::Optimal: return "Optimal";
    case QpStatus::Infeasible: return "Infeasible";
    case QpStatus::MaxIterations: return "MaxIterations";
    case QpStatus::NotConvex: return "NotConvex";
    case QpStatus::InvalidInput: return "InvalidInput";
    case QpStatus::NumericalFailure: return "NumericalFailure";
  }
  return "Unknown";
}

void QpSolver::set_warm_start(const std::vector<int>& active_set, int n, int me, int mi) {
  warm_ = active_set;
  warm_n_ = n;
  warm_me_ = me;
  warm_mi_ = mi;
}

void QpSolver::reset_warm_start() {
  warm_.clear();
  warm_n_ = warm_me_ = warm_mi_ = -1;
}

void QpSolver::fail(QpResult& result, QpStatus status, const char* message) {
  const Eigen::Index n = std::max<Eigen::Index>(n_, 0);
  result.status = status;
  result.message = message;
  result.x.setZero(n);
  result.y_eq.setZero(std::max(me_, 0));
  result.z_ineq.setZero(std::max(mi_, 0));
  result.z_lower.setZero(n);
  result.z_upper.setZero(n);
  result.active_set.clear();
  result.iterations = iterations_;
  result.objective = 0.0;
}

bool QpSolver::validate(const QpProblem& p, QpResult& result) {
  n_ = static_cast<int>(p.H.rows());
  me_ = 0;
  mi_ = 0;
  if (n_ == 0) {
    fail(result, QpStatus::InvalidInput, "H is empty");
    return false;
  }
  if (p.H.cols() != n_) {
    fail(result, QpStatus::InvalidInput, "H is not square");
    return false;
  }
  if (p.g.size() != n_) {
    fail(result, QpStatus::InvalidInput, "g size differs from H");
    return false;
  }
  // A 0 x anything matrix with an empty rhs means "no constraint".
  if (p.A_eq.rows() != p.b_eq.size() || (p.A_eq.rows() > 0 && p.A_eq.cols() != n_)) {
    fail(result, QpStatus::InvalidInput, "A_eq/b_eq sizes inconsistent");
    return false;
  }
  if (p.C_ineq.rows() != p.d_ineq.size() || (p.C_ineq.rows() > 0 && p.C_ineq.cols() != n_)) {
    fail(result, QpStatus::InvalidInput, "C_ineq/d_ineq sizes inconsistent");
    return false;
  }
  if ((p.lower.size() != 0 && p.lower.size() != n_) || (p.upper.size() != 0 && p.upper.size() != n_)) {
    fail(result, QpStatus::InvalidInput, "lower/upper must be empty or of size n");
    return false;
  }
  me_ = static_cast<int>(p.A_eq.rows());
  mi_ = static_cast<int>(p.C_ineq.rows());
  if (!is_finite(p.H) || !is_finite(p.g)) {
    fail(result, QpStatus::InvalidInput, "NaN or Inf in H or g");
    return false;
  }
  if ((me_ > 0 && (!is_finite(p.A_eq) || !is_finite(p.b_eq))) ||
      (mi_ > 0 && (!is_finite(p.C_ineq) || !is_finite(p.d_ineq)))) {
    fail(result, QpStatus::InvalidInput, "NaN or Inf in the constraint rows");
    return false;
  }
  for (Eigen::Index j = 0; j < p.lower.size(); ++j) {
    if (std::isnan(p.lower[j]) || p.lower[j] == kInf) {
      fail(result, QpStatus::InvalidInput, "lower bound is NaN or +inf");
      return false;
    }
  }
  for (Eigen::Index j = 0; j < p.upper.size(); ++j) {
    if (std::isnan(p.upper[j]) || p.upper[j] == -kInf) {
      fail(result, QpStatus::InvalidInput, "upper bound is NaN or -inf");
      return false;
    }
  }
  // Only the lower triangle goes into the factorisation; an asymmetric H
  // would silently be solved as a different problem.
  // |H_ij| <= max_k H_kk for any positive definite H: the diagonal scales.
  double scale = 1.0;
  for (int j = 0; j < n_; ++j) scale = std::max(scale, std::abs(p.H(j, j)));
  double asymmetry = 0.0;
  bool one_sided = false;  // a pair zero in one triangle only
  for (int c = 0; c < n_; ++c)
    for (int r = c + 1; r < n_; ++r) {
      const double lower = p.H(r, c), upper = p.H(c, r);
      if (lower == upper) continue;  // H is finite here: equal entries add nothing
      asymmetry = std::max(asymmetry, std::abs(lower - upper));
      one_sided |= (lower == 0.0) != (upper == 0.0);
    }
  zero_pattern_symmetric_ = !one_sided;
  if (!(asymmetry <= 1e-10 * scale)) {
    fail(result, QpStatus::InvalidInput, "H is not symmetric");
    return false;
  }
  if (p.lower.size() == n_ && p.upper.size() == n_) {
    for (int j = 0; j < n_; ++j) {
      if (p.lower[j] > p.upper[j]) {
        fail(result, QpStatus::Infeasible, "lower bound above upper bound");
        return false;
      }
    }
  }
  return true;
}

double QpSolver::rhs(const QpProblem& p, int id) const {
  if (id < me_) return p.b_eq[id];
  if (id < me_ + mi_) return p.d_ineq[id - me_];
  if (id < me_ + mi_ + n_) return p.lower[id - me_ - mi_];
  return -p.upper[id - me_ - mi_ - n_];
}

double QpSolver::row_norm(const QpProblem&, int id) const {
  if (id < me_) return eq_norm_[id];
  if (id < me_ + mi_) return ineq_norm_[id - me_];
  return 1.0;
}

// Residual of the constraint written as "row x - rhs >= 0" (or = 0).
double QpSolver::residual(const QpProblem& p, int id) const {
  if (id < me_) return At_.col(id).dot(x_) - p.b_eq[id];
  if (id < me_ + mi_) return Ct_.col(id - me_).dot(x_) - p.d_ineq[id - me_];
  if (id < me_ + mi_ + n_) {
    const int j = id - me_ - mi_;
    return x_[pos_[j]] - p.lower[j];
  }
  const int j = id - me_ - mi_ - n_;
  return p.upper[j] - x_[pos_[j]];
}

// d = J' (sign * normal).  Bounds cost O(n): their normal is a unit vector.
void QpSolver::project_normal(const QpProblem&, int id, double sign) {
  if (id < me_) {
    d_.noalias() = J_.transpose() * At_.col(id);
    d_ *= sign;
  } else if (id < me_ + mi_) {
    d_.noalias() = J_.transpose() * Ct_.col(id - me_);
    d_ *= sign;
  } else if (id < me_ + mi_ + n_) {
    d_ = sign * J_.row(pos_[id - me_ - mi_]).transpose();
  } else {
    d_ = -sign * J_.row(pos_[id - me_ - mi_ - n_]).transpose();
  }
}

// Rotates the null-space basis J2 so that J2' n_p = (alpha, 0, ..., 0).  Any
// orthonormal basis of the null space is as good as another, and in this one
// the primal step is simply alpha * J.col(q) and the new column of R is
// (d1, alpha): one reflection replaces the sequence of plane rotations of the
// paper and halves the flops of an addition.
double QpSolver::householder_on_null_space() {
  const int m = n_ - q_;
  if (m == 0) return 0.0;
  auto d2 = d_.segment(q_, m);
  if (m == 1) return d2[0];
  const double sigma = d2.norm();
  if (sigma == 0.0) return 0.0;
  const double d0 = d2[0];
  const double alpha = d0 >= 0.0 ? -sigma : sigma;
  auto v = v_.head(m);
  v = d2;
  v[0] -= alpha;
  const double beta = 1.0 / (sigma * (sigma + std::abs(d0)));
  // Rows above row0_ of the null-space basis are zero (see row0_).
  auto J2 = J_.bottomRightCorner(n_ - row0_, m);
  auto w = w_.head(n_ - row0_);
  w.noalias() = J2 * v;
  w *= beta;
  J2.noalias() -= w * v.transpose();
  d2.setZero();
  d2[0] = alpha;
  return alpha;
}

// Adds constraint `id` to the active set without moving x (used while
// building the initial active set; x and u are recomputed afterwards).
bool QpSolver::add_structural(const QpProblem& p, int id, double sign) {
  project_normal(p, id, sign);
  const double alpha = householder_on_null_space();
  const double dnorm = std::sqrt(d_.head(q_).squaredNorm() + alpha * alpha);
  if (!(std::abs(alpha) > options_.dependence_tol * dnorm)) return false;
  R_.col(q_).head(q_) = d_.head(q_);
  R_(q_, q_) = alpha;
  active_.push_back({id, sign});
  in_active_[id] = 1;
  ++q_;
  ++iterations_;
  return true;
}

// out(:, 0:k) = J X(:, 0:k) (or J' X) for J as factorize() left it: diagonal
// on the uncoupled variables, a compact block of Jc on each block of the others.
void QpSolver::initial_J_product(const Eigen::MatrixXd& X, int k, bool transpose, Eigen::MatrixXd& out) {
  for (int c = 0; c < n_; ++c) out.row(c).head(k) = J_(c, c) * X.row(c).head(k);
  for (const Block& block : blocks_) {
    const int m = block.size;
    const int* d = dense_.data() + block.start;
    auto Xs = Xs_.topLeftCorner(m, k);
    auto Ys = Ys_.topLeftCorner(m, k);
    for (int a = 0; a < m; ++a) Xs.row(a) = X.row(d[a]).head(k);
    const auto Jc = Jc_.block(block.start, block.start, m, m);
    if (transpose)
      Ys.noalias() = Jc.transpose().triangularView<Eigen::Upper>() * Xs;
    else
      Ys.noalias() = Jc.triangularView<Eigen::Lower>() * Xs;
    for (int a = 0; a < m; ++a) out.row(d[a]).head(k) = Ys.row(a);
  }
}

// All equalities at once, with the same reflections add_structural() would
// apply one by one, but on D = J' A_eq' (whose later columns each reflection
// updates, n x me) instead of J, and J updated once at the end in compact
// WY form: J <- J (I - V T V').  One pass of two matrix products over J
// instead of two matrix-vector passes per equality.
void QpSolver::add_equalities() {
  if (me_ == 0) return;
  const int n = n_, q0 = q_;
  initial_J_product(At_, me_, true, D_);
  int k = 0;  // reflections kept
  for (int i = 0; i < me_; ++i) {
    const int q = q_, m = n - q;
    auto d = D_.col(i);
    double alpha = 0.0, beta = 0.0;
    bool reflect = false;
    if (m == 1) {
      alpha = d[q];
    } else if (m > 1) {
      const double sigma = d.segment(q, m).norm();
      if (sigma > 0.0) {
        const double d0 = d[q];
        alpha = d0 >= 0.0 ? -sigma : sigma;
        beta = 1.0 / (sigma * (sigma + std::abs(d0)));
        reflect = true;
      }
    }
    const double dnorm = std::sqrt(d.head(q).squaredNorm() + alpha * alpha);
    if (!(std::abs(alpha) > options_.dependence_tol * dnorm)) continue;  // dependent: skipped
    if (reflect) {
      auto v = V_.col(k);
      v.head(q).setZero();
      v.segment(q, m) = d.segment(q, m);
      v[q] -= alpha;
      // T(0:k, k) = -beta T(0:k, 0:k) V(:, 0:k)' v, T(k, k) = beta.
      if (k > 0) {
        tmp_.head(k).noalias() = V_.leftCols(k).bottomRows(n - q0).transpose() * v.tail(n - q0);
        T_.col(k).head(k).noalias() = T_.topLeftCorner(k, k).triangularView<Eigen::Upper>() * tmp_.head(k);
        T_.col(k).head(k) *= -beta;
      }
      T_(k, k) = beta;
      T_.col(k).tail(me_ - k - 1).setZero();
      // The later equalities' D columns see the same reflection.
      const int rest = me_ - i - 1;
      if (rest > 0) {
        auto D2 = D_.block(q, i + 1, m, rest);
        tmp_.head(rest).noalias() = D2.transpose() * v.segment(q, m);
        D2.noalias() -= (beta * v.segment(q, m)) * tmp_.head(rest).transpose();
      }
      ++k;
    }
    R_.col(q).head(q) = d.head(q);
    R_(q, q) = alpha;
    active_.push_back({ids_.equality(i), 1.0});
    in_active_[ids_.equality(i)] = 1;
    ++q_;
    ++iterations_;
  }
  if (k == 0) return;
  // Columns q0.. of J, rows row0_.. (the rows above are zero there).
  const int rows = n - row0_, cols = n - q0;
  auto Jb = J_.block(row0_, q0, rows, cols);
  const auto Vb = V_.block(q0, 0, cols, k);
  initial_J_product(V_, k, false, W_);  // = J V: J is still the factorisation's, V is zero above q0
  Y_.topLeftCorner(rows, k).noalias() = W_.block(row0_, 0, rows, k) * T_.topLeftCorner(k, k);  // T upper, below zero
  Jb.noalias() -= Y_.topLeftCorner(rows, k) * Vb.transpose();
}

// x and u from scratch for the current active set: with x = J y the problem
// becomes min 1/2 y'y + (J'g)'y s.t. R' y1 = b_A, so y1 = R^-T b_A,
// y2 = -J2' g, and H x + g = N_A u gives u = R^-1 (y1 + J1' g).
void QpSolver::solve_on_active_set(const QpProblem& p) {
  const int q = q_;
  const int m = n_ - q;
  tmp_.noalias() = J_.transpose() * g_;
  for (int k = 0; k < q; ++k) r_[k] = active_[k].sign * rhs(p, active_[k].id);
  const auto Rq = R_.topLeftCorner(q, q);
  Rq.triangularView<Eigen::Upper>().transpose().solveInPlace(r_.head(q));
  x_.noalias() = J_.leftCols(q) * r_.head(q);
  x_.noalias() -= J_.rightCols(m) * tmp_.tail(m);
  u_.head(q) = r_.head(q) + tmp_.head(q);
  Rq.triangularView<Eigen::Upper>().solveInPlace(u_.head(q));
}

// Removes active constraint k.  Deleting column k of R leaves an upper
// Hessenberg tail, restored by plane rotations that act on the rows of R and
// on the matching columns of J, which keeps U^-1 N_A = Q [R; 0].  The last
// column of J1 becomes part of the null-space basis.
void QpSolver::drop_active(int k) {
  const int q = q_;
  for (int j = k; j < q - 1; ++j) R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
  for (int j = k; j < q - 1; ++j) {
    const double a = R_(j, j);
    const double b = R_(j + 1, j);
    const double h = std::hypot(a, b);
    if (h == 0.0) continue;
    const double c = a / h;
    const double s = b / h;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col < q - 1; ++col) {
      const double ra = R_(j, col);
      const double rb = R_(j + 1, col);
      R_(j, col) = c * ra + s * rb;
      R_(j + 1, col) = -s * ra + c * rb;
    }
    double* ja = J_.col(j).data();
    double* jb = J_.col(j + 1).data();
    for (int i = 0; i < n_; ++i) {
      const double va = ja[i];
      const double vb = jb[i];
      ja[i] = c * va + s * vb;
      jb[i] = -s * va + c * vb;
    }
  }
  row0_ = std::min(row0_, k);  // column q-1 of J, now in J2, may be non-zero from row k on
  in_active_[active_[k].id] = 0;
  active_.erase(active_.begin() + k);
  for (int j = k; j < q - 1; ++j) u_[j] = u_[j + 1];
  --q_;
  ++iterations_;
}

// One block of H (positions dense_[block.start ..]): H_b = U U' into the
// block's part of factor_, then J_b = U^-T into the same part of Jc_.
bool QpSolver::factorize_block(const QpProblem& p, const Block& block, double max_diag, QpResult& result) {
  const int m = block.size;
  const int* d = dense_.data() + block.start;
  auto F = factor_.block(block.start, block.start, m, m);
  for (int b = 0; b < m; ++b)
    for (int a = 0; a <= b; ++a) F(a, b) = p.H(perm_[d[a]], perm_[d[b]]);

  // H = U U' from the last column backwards: column j of U is column j of H
  // minus the already known columns to its right (one matrix-vector product
  // per column; Eigen's blocked LLT is twice as slow at this size).
  for (int j = m - 1; j >= 0; --j) {
    const int t = m - 1 - j;
    auto col = F.col(j).head(j + 1);
    if (t > 0) {
      tmp_.head(t) = F.row(j).tail(t).transpose();
      col.noalias() -= F.block(0, j + 1, j + 1, t) * tmp_.head(t);
    }
    const double pivot = col[j];
    if (!(pivot > 0.0)) {
      fail(result, QpStatus::NotConvex, "H is not positive definite");
      return false;
    }
    // A tiny pivot passes the factorisation but makes J explode.
    if (!(pivot > 1e-14 * max_diag)) {
      fail(result, QpStatus::NotConvex, "H is singular to working precision");
      return false;
    }
    const double ujj = std::sqrt(pivot);
    col.head(j) /= ujj;
    col[j] = ujj;
  }

  // J = U^-T row by row: U' J = I gives J(i, 0:i) = -U(0:i, i)' J(0:i, 0:i)
  // / U(i, i), a triangular matrix-vector product.
  auto Jc = Jc_.block(block.start, block.start, m, m);
  for (int i = 0; i < m; ++i) {
    const double inv = 1.0 / F(i, i);
    Jc(i, i) = inv;
    if (i > 0) {
      tmp_.head(i).noalias() = Jc.topLeftCorner(i, i).transpose().triangularView<Eigen::Upper>() * F.col(i).head(i);
      Jc.row(i).head(i) = -inv * tmp_.head(i).transpose();
    }
  }
  return true;
}

bool QpSolver::factorize(const QpProblem& p, QpResult& result) {
  const int n = n_;
  const bool have_lower = p.lower.size() == n;
  const bool have_upper = p.upper.size() == n;

  // Bounds of the warm start enter through the variable ordering of the
  // factorisation instead of one reflection each: see README.md.
  warm_bounds_.clear();
  bound_taken_.assign(n, 0);
  if (options_.warm_start && warm_n_ == n && warm_me_ == me_ && warm_mi_ == mi_) {
    for (int id : warm_) {
      int j = -1;
      if (id >= ids_.lower(0) && id < ids_.lower(n)) {
        j = id - ids_.lower(0);
        if (!have_lower || !std::isfinite(p.lower[j])) continue;
      } else if (id >= ids_.upper(0) && id < ids_.upper(n)) {
        j = id - ids_.upper(0);
        if (!have_upper || !std::isfinite(p.upper[j])) continue;
      } else {
        continue;
      }
      if (bound_taken_[j]) continue;
      bound_taken_[j] = 1;
      warm_bounds_.push_back(id);
    }
  }
  const int nb = static_cast<int>(warm_bounds_.size());

  // Warm-start bounds first, in active-set order, then the free variables.
  // With H = U U' in that order, J = U^-T is lower triangular, so row k of J
  // (bound k's normal seen through J) has non-zeros in columns 0..k only:
  // J' [e_0 ... e_nb-1] is already the triangular R, and the whole guessed
  // bound set costs nothing beyond the factorisation.
  perm_.clear();
  for (int k = 0; k < nb; ++k) {
    const int id = warm_bounds_[k];
    perm_.push_back(id < ids_.upper(0) ? id - ids_.lower(0) : id - ids_.upper(0));
  }
  for (int j = 0; j < n; ++j)
    if (!bound_taken_[j]) perm_.push_back(j);
  for (int c = 0; c < n; ++c) pos_[perm_[c]] = c;

  // H's coupling graph splits the variables into blocks: a variable whose
  // column of H has no off-diagonal entry (a contact multiplier that only its
  // regularisation touches) is a block of its own, with a diagonal column and
  // row in U and in J whatever the order; the others form blocks that H does
  // not couple to each other (the accelerations; each foot's multipliers under
  // its force task).  Each block is factorised apart, as one compact matrix
  // on the diagonal of factor_ and Jc_: U and J = U^-T are block diagonal, so
  // work on the zeros between blocks is skipped.  J stays lower triangular in
  // the permuted order, since each block keeps its positions ascending.
  for (int c = 0; c < n; ++c) {
    union_find_[c] = c;
    coupled_[c] = 0;
  }
  auto root = [this](int a) {
    while (union_find_[a] != a) a = union_find_[a] = union_find_[union_find_[a]];
    return a;
  };
  // Column j of H is contiguous; a pair coupled in either triangle is met in
  // one of its two columns, and in the strictly lower one when H's zeros are
  // symmetric (validate() checked).  A variable whose parent is already the
  // column's root needs no find.
  for (int j = 0; j < n; ++j) {
    const double* column = p.H.col(j).data();
    int rj = -1;  // the root of column j's block, once it has a coupling
    for (int i = zero_pattern_symmetric_ ? j + 1 : 0; i < n; ++i) {
      if (i == j || column[i] == 0.0) continue;
      if (rj < 0) {
        rj = root(pos_[j]);
        coupled_[pos_[j]] = 1;
      }
      const int pi = pos_[i];
      coupled_[pi] = 1;
      if (union_find_[pi] == rj) continue;
      const int a = root(pi);
      if (a == rj) continue;
      union_find_[std::max(a, rj)] = std::min(a, rj);
      rj = std::min(a, rj);
    }
  }
  // Blocks in the order of their first position; dense_ lists each block's
  // positions ascending, block after block.
  blocks_.clear();
  for (int c = 0; c < n; ++c) block_of_root_[c] = -1;
  for (int c = 0; c < n; ++c) {
    if (!coupled_[c]) continue;
    const int r = root(c);
    if (block_of_root_[r] < 0) {
      block_of_root_[r] = static_cast<int>(blocks_.size());
      blocks_.push_back({0, 0});
    }
    ++blocks_[block_of_root_[r]].size;
  }
  int start = 0;
  for (Block& b : blocks_) {
    b.start = start;
    start += b.size;
    b.size = 0;  // refilled below as the fill count
  }
  const int m = start;
  dense_.resize(m);
  for (int c = 0; c < n; ++c) {
    if (!coupled_[c]) continue;
    Block& b = blocks_[block_of_root_[root(c)]];
    dense_[b.start + b.size++] = c;
  }
  double max_diag = 0.0;
  for (int j = 0; j < n; ++j) max_diag = std::max(max_diag, p.H(j, j));
  for (int c = 0; c < n; ++c) {
    const double pivot = p.H(perm_[c], perm_[c]);
    if (!(pivot > 0.0)) {
      fail(result, QpStatus::NotConvex, "H is not positive definite");
      return false;
    }
  }
  for (const Block& block : blocks_) {
    if (!factorize_block(p, block, max_diag, result)) return false;
  }
  J_.setZero();
  for (int c = 0; c < n; ++c) {
    const double pivot = p.H(perm_[c], perm_[c]);
    if (!(pivot > 1e-14 * max_diag)) {
      fail(result, QpStatus::NotConvex, "H is singular to working precision");
      return false;
    }
    J_(c, c) = 1.0 / std::sqrt(pivot);
  }
  for (const Block& block : blocks_) {
    const auto Jc = Jc_.block(block.start, block.start, block.size, block.size);
    for (int b = 0; b < block.size; ++b)
      for (int a = b; a < block.size; ++a) J_(dense_[block.start + a], dense_[block.start + b]) = Jc(a, b);
  }

  active_.clear();
  std::fill(in_active_.begin(), in_active_.end(), 0);
  for (int k = 0; k < nb; ++k) {
    const int id = warm_bounds_[k];
    const double sign = id < ids_.upper(0) ? 1.0 : -1.0;
    for (int kk = 0; kk <= k; ++kk) R_(kk, k) = sign * J_(k, kk);
    active_.push_back({id, 1.0});
    in_active_[id] = 1;
  }
  q_ = nb;
  row0_ = nb;  // J lower triangular: its columns from nb on are zero above row nb
  return true;
}

void QpSolver::write_result(const QpProblem& p, QpResult& result, QpStatus status, const char* message) {
  result.x.resize(n_);
  for (int c = 0; c < n_; ++c) result.x[perm_[c]] = x_[c];
  result.y_eq.setZero(me_);
  result.z_ineq.setZero(mi_);
  result.z_lower.setZero(n_);
  result.z_upper.setZero(n_);
  result.active_set.clear();
  for (int k = 0; k < q_; ++k) {
    const int id = active_[k].id;
    const double uk = u_[k];
    if (id < me_) {
      result.y_eq[id] = active_[k].sign * uk;
    } else if (id < me_ + mi_) {
      result.z_ineq[id - me_] = uk;
    } else if (id < me_ + mi_ + n_) {
      result.z_lower[id - me_ - mi_] = uk;
    } else {
      result.z_upper[id - me_ - mi_ - n_] = uk;
    }
    result.active_set.push_back(id);
  }
  result.iterations = iterations_;
  tmp_.noalias() = p.H * result.x;
  result.objective = 0.5 * result.x.dot(tmp_) + p.g.dot(result.x);
  if (!result.x.allFinite() || !std::isfinite(result.objective) || !result.y_eq.allFinite() ||
      !result.z_ineq.allFinite() || !result.z_lower.allFinite() || !result.z_upper.allFinite()) {
    fail(result, QpStatus::NumericalFailure, "non-finite value in the iterates");
    return;
  }
  result.status = status;
  result.message = message;
  if (status == QpStatus::Optimal) {
    warm_.assign(result.active_set.begin(), result.active_set.end());
    warm_n_ = n_;
    warm_me_ = me_;
    warm_mi_ = mi_;
  }
}

QpStatus QpSolver::solve(const QpProblem& p, QpResult& result) {
  iterations_ = 0;
  if (!validate(p, result)) return result.status;
  const int n = n_;
  ids_ = ConstraintIds{n, me_, mi_};
  const bool have_lower = p.lower.size() == n;
  const bool have_upper = p.upper.size() == n;

  // Workspace: Eigen and std::vector keep their storage when the size is
  // unchanged, so only the first solve of a given size allocates.
  J_.resize(n, n);
  R_.resize(n, n);
  factor_.resize(n, n);
  Jc_.resize(n, n);
  x_.resize(n);
  g_.resize(n);
  u_.resize(n + 1);
  d_.resize(n);
  r_.resize(n);
  w_.resize(n);
  v_.resize(n);
  tmp_.resize(n);
  At_.resize(n, me_);
  D_.resize(n, me_);
  V_.resize(n, me_);
  T_.resize(me_, me_);
  W_.resize(n, me_);
  Y_.resize(n, me_);
  Xs_.resize(n, me_);
  Ys_.resize(n, me_);
  Ct_.resize(n, mi_);
  eq_norm_.resize(me_);
  ineq_norm_.resize(mi_);
  eq_res_.resize(me_);
  ineq_res_.resize(mi_);
  if (static_cast<int>(perm_.capacity()) < n) perm_.reserve(n);
  if (static_cast<int>(dense_.capacity()) < n) dense_.reserve(n);
  if (static_cast<int>(blocks_.capacity()) < n) blocks_.reserve(n);
  union_find_.resize(n);
  block_of_root_.resize(n);
  coupled_.resize(n);
  pos_.resize(n);
  if (static_cast<int>(active_.capacity()) < n) active_.reserve(n);
  if (static_cast<int>(warm_bounds_.capacity()) < n) warm_bounds_.reserve(n);
  in_active_.resize(ids_.count());
  if (result.active_set.capacity() < static_cast<std::size_t>(n)) result.active_set.reserve(n);
  if (warm_.capacity() < static_cast<std::size_t>(n)) warm_.reserve(n);

  if (!factorize(p, result)) return result.status;

  // Permuted, transposed copies make every row a contiguous column.
  for (int c = 0; c < n; ++c) g_[c] = p.g[perm_[c]];
  for (int i = 0; i < me_; ++i)
    for (int c = 0; c < n; ++c) At_(c, i) = p.A_eq(i, perm_[c]);
  for (int i = 0; i < mi_; ++i)
    for (int c = 0; c < n; ++c) Ct_(c, i) = p.C_ineq(i, perm_[c]);
  for (int i = 0; i < me_; ++i) eq_norm_[i] = At_.col(i).norm();
  for (int i = 0; i < mi_; ++i) ineq_norm_[i] = Ct_.col(i).norm();

  // Equalities are always active.  A dependent one is skipped here; if it is
  // inconsistent the main loop will find it violated and report Infeasible.
  add_equalities();
  if (options_.warm_start && warm_n_ == n && warm_me_ == me_ && warm_mi_ == mi_) {
    for (int id : warm_) {
      if (id >= ids_.inequality(0) && id < ids_.inequality(mi_) && !in_active_[id]) add_structural(p, id, 1.0);
    }
  }
  solve_on_active_set(p);
  // The guessed active set may hold inequalities that now pull instead of
  // push; drop them (most negative first) to restore dual feasibility.
  for (;;) {
    int worst = -1;
    double most_negative = 0.0;
    for (int k = 0; k < q_; ++k) {
      if (active_[k].id >= me_ && u_[k] < most_negative) {
        most_negative = u_[k];
        worst = k;
      }
    }
    if (worst < 0) break;
    drop_active(worst);
    solve_on_active_set(p);
  }

  const double tol = options_.feasibility_tol;
  for (;;) {
    // Most violated constraint, scaled by its row norm; equalities first so
    // that they are active before any inequality is traded.
    int p_id = -1;
    double worst = 0.0;
    if (me_ > 0) {
      eq_res_.noalias() = At_.transpose() * x_;
      eq_res_ -= p.b_eq;
    }
    for (int i = 0; i < me_; ++i) {
      if (in_active_[i]) continue;
      const double nrm = std::max(eq_norm_[i], 1e-300);
      const double viol = std::abs(eq_res_[i]) / nrm;
      if (viol > tol * (1.0 + std::abs(p.b_eq[i]) / nrm) && viol > worst) {
        worst = viol;
        p_id = i;
      }
    }
    if (p_id < 0) {
      if (mi_ > 0) {
        ineq_res_.noalias() = Ct_.transpose() * x_;
        ineq_res_ -= p.d_ineq;
      }
      for (int i = 0; i < mi_; ++i) {
        if (in_active_[me_ + i]) continue;
        const double nrm = std::max(ineq_norm_[i], 1e-300);
        const double viol = -ineq_res_[i] / nrm;
        if (viol > tol * (1.0 + std::abs(p.d_ineq[i]) / nrm) && viol > worst) {
          worst = viol;
          p_id = me_ + i;
        }
      }
      for (int j = 0; j < n; ++j) {
        if (have_lower && !in_active_[ids_.lower(j)]) {
          const double viol = p.lower[j] - x_[pos_[j]];
          if (viol > tol * (1.0 + std::abs(p.lower[j])) && viol > worst) {
            worst = viol;
            p_id = ids_.lower(j);
          }
        }
        if (have_upper && !in_active_[ids_.upper(j)]) {
          const double viol = x_[pos_[j]] - p.upper[j];
          if (viol > tol * (1.0 + std::abs(p.upper[j])) && viol > worst) {
            worst = viol;
            p_id = ids_.upper(j);
          }
        }
      }
    }
    if (p_id < 0) break;

    // An equality is added as the inequality it currently violates; once
    // active it is never dropped, so the sign of its multiplier is free.
    const double sign = (p_id < me_ && eq_res_[p_id] > 0.0) ? -1.0 : 1.0;
    double s = sign * residual(p, p_id);
    double u_p = 0.0;
    for (;;) {
      if (iterations_ >= options_.max_iterations) {
        write_result(p, result, QpStatus::MaxIterations, "iteration limit reached");
        return result.status;
      }
      const int q = q_;
      project_normal(p, p_id, sign);
      const double alpha = householder_on_null_space();
      const double dnorm = std::sqrt(d_.head(q).squaredNorm() + alpha * alpha);
      const bool dependent = !(std::abs(alpha) > options_.dependence_tol * dnorm);

      r_.head(q) = d_.head(q);
      R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
      double t1 = kInf;
      int k_drop = -1;
      if (q > 0) {
        const double r_tol = 1e-13 * r_.head(q).cwiseAbs().maxCoeff();
        for (int k = 0; k < q; ++k) {
          if (active_[k].id < me_ || !(r_[k] > r_tol)) continue;
          const double ratio = u_[k] / r_[k];
          if (ratio < t1) {
            t1 = ratio;
            k_drop = k;
          }
        }
      }
      const double t2 = dependent ? kInf : -s / (alpha * alpha);
      if (t1 == kInf && t2 == kInf) {
        write_result(p, result, QpStatus::Infeasible, "constraints are inconsistent");
        return result.status;
      }
      const double t = std::min(t1, t2);
      if (!dependent) x_.noalias() += (t * alpha) * J_.col(q);
      u_.head(q).noalias() -= t * r_.head(q);
      u_p += t;
      if (t2 <= t1) {
        R_.col(q).head(q) = d_.head(q);
        R_(q, q) = alpha;
        u_[q] = u_p;
        active_.push_back({p_id, sign});
        in_active_[p_id] = 1;
        ++q_;
        ++iterations_;
        break;
      }
      u_[k_drop] = 0.0;
      drop_active(k_drop);
      s = sign * residual(p, p_id);
    }
  }

  // The incremental updates accumulate rounding; one direct solve on the
  // final active set makes the KKT residuals those of a single factorisation.
  solve_on_active_set(p);
  for (int k = 0; k < q_; ++k)
    if (active_[k].id >= me_ && u_[k] < 0.0) u_[k] = 0.0;
  write_result(p, result, QpStatus::Optimal, "optimal");
  return result.status;
}

}  // namespace hallux::qp
