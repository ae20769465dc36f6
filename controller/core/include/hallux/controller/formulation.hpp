#pragma once
// Stacks tasks (weighted least-squares rows), equality constraints and
// variable bounds into one QpProblem for hallux_qp.  Knows nothing about
// robots: the whole-body controller decides what goes in.
//
// The rows live in slots kept from one reset() to the next, grouped by
// shape, so a tick whose tasks have shapes seen before allocates nothing.

#include <Eigen/Core>
#include <memory>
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
  void reset(int n);  // n decision variables; drops all rows (keeps their storage)
  int size() const { return n_; }
  // The next task in the cost, `rows` x `width` (identity: b and w of
  // `width`, J empty), for the caller to fill in place.
  TaskRows& add_task(int rows, int width, bool identity = false);
  void add_task(const TaskRows& task);  // a copy
  // Slots of that shape made now, so the first ticks allocate nothing either.
  void reserve_tasks(int rows, int width, bool identity, int count);
  // The next block of equality rows, `rows` x size(), to fill in place.
  EqualityRows& add_equality(int rows);
  void add_equality(const EqualityRows& rows);  // a copy
  void set_bounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

  // H = sum J'WJ, g = -sum J'Wb (plus a tiny diagonal floor so H is definite
  // even if a variable appears in no task).
  void build(qp::QpProblem& problem, double diagonal_floor = 1e-9) const;

  // The tasks and equalities since reset(), in the order they were added.
  const std::vector<const TaskRows*>& tasks() const { return tasks_; }
  const std::vector<const EqualityRows*>& equalities() const { return equalities_; }
  double task_cost(const TaskRows& t, const Eigen::VectorXd& x) const;
  double equality_residual(const Eigen::VectorXd& x) const;  // max |A x - b|

 private:
  struct Shape {
    int rows = 0, width = 0;
    bool identity = false;
    std::vector<std::unique_ptr<TaskRows>> slots;
    size_t used = 0;
  };
  Shape& shape(int rows, int width, bool identity);
  void add_task_product(const TaskRows& t, qp::QpProblem& p) const;

  int n_ = 0;
  std::vector<Shape> shapes_;
  std::vector<const TaskRows*> tasks_;
  std::vector<std::unique_ptr<EqualityRows>> equality_slots_;
  std::vector<const EqualityRows*> equalities_;
  Eigen::VectorXd lower_, upper_;
  bool have_bounds_ = false;
  // build() scratch, packed like MatrixXd/VectorXd of each task's size in
  // storage that only grows
  mutable std::vector<int> cols_;
  mutable Eigen::VectorXd SJ_, G_, Wb_, gk_, e_;
};

}  // namespace hallux::controller
