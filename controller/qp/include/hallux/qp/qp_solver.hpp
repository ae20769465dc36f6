// Dense strictly convex QP solver for the whole-body controller.
//
//   minimise    1/2 x'Hx + g'x
//   subject to  A_eq x  = b_eq
//               C_ineq x >= d_ineq
//               lower <= x <= upper          (entries may be +-infinity)
//
// Exact dual active-set method of Goldfarb & Idnani (1983), with bounds
// handled as first-class constraints (O(n) to test, and free to warm start:
// see README.md).  H must be symmetric positive definite.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace hallux::qp {

// All members are read only by QpSolver::solve().  Empty matrices/vectors
// (size 0) mean "no such constraint": A_eq and C_ineq may have 0 rows (or be
// default-constructed), lower/upper may be empty (= unbounded).
struct QpProblem {
  Eigen::MatrixXd H;       // n x n, symmetric positive definite
  Eigen::VectorXd g;       // n
  Eigen::MatrixXd A_eq;    // me x n
  Eigen::VectorXd b_eq;    // me
  Eigen::MatrixXd C_ineq;  // mi x n, C x >= d
  Eigen::VectorXd d_ineq;  // mi
  Eigen::VectorXd lower;   // n or empty; -inf allowed
  Eigen::VectorXd upper;   // n or empty; +inf allowed
};

enum class QpStatus : std::uint8_t {
  Optimal,          // KKT point found (unique, H is positive definite)
  Infeasible,       // the constraints admit no point
  MaxIterations,    // QpOptions::max_iterations active-set changes reached
  NotConvex,        // H not (numerically) positive definite
  InvalidInput,     // wrong sizes, NaN/Inf in the data, lower = +inf, ...
  NumericalFailure  // should not happen: loss of accuracy detected
};

const char* to_string(QpStatus status);

// Identifiers of constraints in QpResult::active_set and in warm starts.
// With n variables, me equalities and mi general inequalities:
//   equality row i        -> i
//   inequality row i      -> me + i
//   lower bound on x_j    -> me + mi + j
//   upper bound on x_j    -> me + mi + n + j
struct ConstraintIds {
  int n = 0, me = 0, mi = 0;
  int equality(int i) const { return i; }
  int inequality(int i) const { return me + i; }
  int lower(int j) const { return me + mi + j; }
  int upper(int j) const { return me + mi + n + j; }
  int count() const { return me + mi + 2 * n; }
};

// Lagrange multipliers follow
//   H x + g = A_eq' y_eq + C_ineq' z_ineq + z_lower - z_upper,
// with z_ineq, z_lower, z_upper >= 0 and zero for inactive constraints.
struct QpResult {
  QpStatus status = QpStatus::InvalidInput;
  const char* message = "";  // static string: why it failed, or "optimal"
  // Always finite.  Meaningful only when Optimal; after Infeasible or
  // MaxIterations it is the last iterate (minimiser subject to a subset of
  // the constraints), after InvalidInput/NotConvex it is zero.
  Eigen::VectorXd x;
  Eigen::VectorXd y_eq;
  Eigen::VectorXd z_ineq;
  Eigen::VectorXd z_lower;
  Eigen::VectorXd z_upper;
  std::vector<int> active_set;  // ConstraintIds of the final active set
  int iterations = 0;           // active-set changes (additions + removals)
  double objective = 0.0;       // 1/2 x'Hx + g'x
};

struct QpOptions {
  // Each addition or removal of a constraint counts as one iteration.
  int max_iterations = 1000;
  // Start from the active set of the previous Optimal solve (or the one given
  // to set_warm_start()) if the problem dimensions are unchanged.
  bool warm_start = true;
  // A constraint counts as violated when its residual, divided by the norm of
  // its row, is below -feasibility_tol * (1 + |rhs| / |row|).
  double feasibility_tol = 1e-9;
  // A constraint whose normal lies within this relative distance of the span
  // of the active normals (in the H^-1 metric) is treated as dependent.
  double dependence_tol = 1e-10;
};

// Reusable solver: after the first solve of a given problem size, solve()
// allocates no heap memory.  Not thread-safe; use one instance per thread.
class QpSolver {
 public:
  QpSolver() = default;
  explicit QpSolver(const QpOptions& options) : options_(options) {}

  QpOptions& options() { return options_; }
  const QpOptions& options() const { return options_; }

  // Solves `problem` into `result` (whose buffers are reused) and returns
  // result.status.
  QpStatus solve(const QpProblem& problem, QpResult& result);

  // Warm start for the next solve: ConstraintIds valid for dimensions
  // (n, me, mi).  Unknown, duplicate or now-unbounded ids are ignored.
  void set_warm_start(const std::vector<int>& active_set, int n, int me, int mi);
  void reset_warm_start();

 private:
  struct Block {  // positions dense_[start .. start + size) of one block of H
    int start;
    int size;
  };
  struct Active {
    int id;
    double sign;  // the constraint is sign * (row x - rhs) >= 0 (or = 0)
  };

  bool validate(const QpProblem& p, QpResult& result);
  bool factorize(const QpProblem& p, QpResult& result);
  bool factorize_block(const QpProblem& p, const Block& block, double max_diag, QpResult& result);
  bool add_structural(const QpProblem& p, int id, double sign);
  void add_equalities();
  void initial_J_product(const Eigen::MatrixXd& X, int k, bool transpose, Eigen::MatrixXd& out);
  void solve_on_active_set(const QpProblem& p);
  void drop_active(int k);
  double residual(const QpProblem& p, int id) const;
  double row_norm(const QpProblem& p, int id) const;
  double rhs(const QpProblem& p, int id) const;
  void project_normal(const QpProblem& p, int id, double sign);
  double householder_on_null_space();
  void write_result(const QpProblem& p, QpResult& result, QpStatus status, const char* message);
  void fail(QpResult& result, QpStatus status, const char* message);

  QpOptions options_;

  // Dimensions of the current solve.
  int n_ = 0, me_ = 0, mi_ = 0;
  ConstraintIds ids_;

  // Internally the variables are permuted (perm_[c] is the variable at
  // position c, pos_ the inverse): x_, g_, J_, At_, Ct_ are in that order.
  // J = U^-T Q with H = U U' (U upper triangular) and U^-1 N_A = Q [R; 0]:
  // the first q_ columns span the active normals, the others the null space
  // of the active set, and J' H J = I.
  Eigen::MatrixXd J_;
  Eigen::MatrixXd R_;                  // upper-left q_ x q_ block is used
  Eigen::MatrixXd factor_;             // each block's permuted H on the diagonal, then its U in the upper triangle
  Eigen::MatrixXd Jc_;                 // each block's U^-T on the diagonal (compact)
  Eigen::MatrixXd At_, Ct_;            // A_eq', C_ineq': constraint rows as columns
  Eigen::MatrixXd D_, V_, T_, W_, Y_;  // add_equalities(): J'A_eq', reflectors, WY factor, J V, J V T
  Eigen::MatrixXd Xs_, Ys_;            // initial_J_product() scratch
  Eigen::VectorXd x_, g_, u_, d_, r_, w_, v_, tmp_;
  Eigen::VectorXd ineq_norm_, eq_norm_, ineq_res_, eq_res_;
  std::vector<int> perm_, pos_;
  std::vector<int> dense_;     // positions of the variables with off-diagonal H entries, block by block
  std::vector<Block> blocks_;  // H's blocks of coupled variables
  std::vector<int> union_find_, block_of_root_;
  std::vector<char> coupled_;
  // Rows 0..row0_-1 of every J column from row0_ on are zero (J starts lower
  // triangular; reflections keep it; a removal at k lowers it to k), so the
  // null-space updates skip them.
  int row0_ = 0;
  bool zero_pattern_symmetric_ = true;  // H(i, j) == 0 exactly when H(j, i) == 0 (validate())
  std::vector<Active> active_;
  std::vector<char> in_active_;
  std::vector<char> bound_taken_;
  int q_ = 0;
  int iterations_ = 0;

  // Warm start state.
  std::vector<int> warm_;
  std::vector<int> warm_bounds_;
  int warm_n_ = -1, warm_me_ = -1, warm_mi_ = -1;
};

}  // namespace hallux::qp
