#pragma once
// Stacks tasks (weighted least-squares rows), equality constraints and
// variable bounds into one QpProblem for hallux_qp.  Knows nothing about
// robots: the whole-body controller decides what goes in.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hallux/controller/tasks.hpp"
#include "hallux/qp/qp_solver.hpp"

namespace hallux::controller {

struct EqualityRows {
  std::string name;
  Eigen::MatrixXd A;  // m x n (full width)
  Eigen::VectorXd b;
};

class Formulation {
 public:
  explicit Formulation(int n = 0) { reset(n); }
  void reset(int n);  // n decision variables; drops all rows
  int size() const { return n_; }
  void add_task(TaskRows task) { tasks_.push_back(std::move(task)); }
  void add_equality(EqualityRows rows) { equalities_.push_back(std::move(rows)); }
  void set_bounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

  // H = sum J'WJ, g = -sum J'Wb (plus a tiny diagonal floor so H is definite
  // even if a variable appears in no task).
  void build(qp::QpProblem& problem, double diagonal_floor = 1e-9) const;

  const std::vector<TaskRows>& tasks() const { return tasks_; }
  const std::vector<EqualityRows>& equalities() const { return equalities_; }
  double task_cost(const TaskRows& t, const Eigen::VectorXd& x) const;
  double equality_residual(const Eigen::VectorXd& x) const;  // max |A x - b|

 private:
  int n_ = 0;
  std::vector<TaskRows> tasks_;
  std::vector<EqualityRows> equalities_;
  Eigen::VectorXd lower_, upper_;
  void add_task_product(const TaskRows& t, qp::QpProblem& p) const;
  // build() scratch: no allocation once sized
  mutable std::vector<int> cols_;
  mutable Eigen::MatrixXd SJ_, G_;
  mutable Eigen::VectorXd Wb_, gk_;
};

}  // namespace hallux::controller
