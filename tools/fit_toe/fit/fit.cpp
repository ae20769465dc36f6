#include "fit/fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hallux::fit_toe {
namespace {

using Clock = std::chrono::steady_clock;

// x = (ln k[, ln b]) -> spring.  Log parameters: the stiffness range spans two
// decades and a relative step means the same thing anywhere in it.
ToeSpring spring_of(const double* x, const FitOptions& o) {
  ToeSpring s = o.start;
  s.stiffness = std::exp(x[0]);
  if (o.fit_damping) s.damping = std::exp(x[1]);
  return s;
}

class SpringCost : public ceres::CostFunction {
 public:
  SpringCost(Evaluator& e, const FitOptions& o) : e_(e), o_(o), np_(o.fit_damping ? 2 : 1) {
    set_num_residuals(static_cast<int>(2 * e.human().percent.size()));
    mutable_parameter_block_sizes()->push_back(np_);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* x = parameters[0];
    // Point 0 is x; then x + h e_j (and x - h e_j) for each parameter, all at once.
    std::vector<ToeSpring> points{spring_of(x, o_)};
    if (jacobians && jacobians[0]) {
      for (int j = 0; j < np_; ++j)
        for (double sign : o_.central ? std::vector<double>{1, -1} : std::vector<double>{1}) {
          double xp[2] = {x[0], np_ > 1 ? x[1] : 0.0};
          xp[j] += sign * o_.log_step;
          points.push_back(spring_of(xp, o_));
        }
    }
    const std::vector<Evaluated> ev = e_.evaluate(points);
    const Eigen::Index m = num_residuals();
    Eigen::Map<Eigen::VectorXd>(residuals, m) = ev[0].r;
    if (jacobians && jacobians[0]) {
      // Row-major m x np.
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(jacobians[0], m, np_);
      for (int j = 0; j < np_; ++j) {
        if (o_.central)
          J.col(j) = (ev[1 + 2 * j].r - ev[2 + 2 * j].r) / (2 * o_.log_step);
        else
          J.col(j) = (ev[1 + j].r - ev[0].r) / o_.log_step;
      }
    }
    return true;
  }

 private:
  Evaluator& e_;
  const FitOptions& o_;
  int np_;
};

class Progress : public ceres::IterationCallback {
 public:
  Progress(Evaluator& e, const FitOptions& o, const double* x, FitResult& r, std::ostream* out, Clock::time_point t0)
      : e_(e), o_(o), x_(x), r_(r), out_(out), t0_(t0) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    const Evaluator::Stats st = e_.take_stats();
    FitIteration it;
    it.iteration = s.iteration;
    it.spring = spring_of(x_, o_);
    it.cost = s.cost;
    it.simulations = st.simulations;
    it.falls = st.falls;
    it.seconds_per_simulation = st.simulations ? st.wall_s / st.simulations : 0.0;
    it.wall_s = std::chrono::duration<double>(Clock::now() - t0_).count();
    r_.iterations.push_back(it);
    if (out_) {
      char line[300];
      std::snprintf(line, sizeof line,
                    "iter %2d  k %8.2f N m/rad  b %6.3f N m s/rad  cost %.6g  %s  %d sims (%d fell), "
                    "%.1f s/sim, %.0f s so far\n",
                    it.iteration, it.spring.stiffness, it.spring.damping, it.cost,
                    s.step_is_successful ? "step ok  " : "step back", it.simulations, it.falls,
                    it.seconds_per_simulation, it.wall_s);
      *out_ << line << std::flush;
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  Evaluator& e_;
  const FitOptions& o_;
  const double* x_;
  FitResult& r_;
  std::ostream* out_;
  Clock::time_point t0_;
};

}  // namespace

// The best interior grid point and its neighbours bracket the minimum; the
// vertex of the parabola through the three, in ln k, starts Ceres nearer it
// than the grid spacing (a factor 1.67 at 10 points).  Why: Ceres' central
// differences (+-20 %) must stay inside the bowl; seen (synthetic k = 60,
// 0.5 ms plant step): from the grid's 83 the +20 % walk landed past a jump
// of the cost (4e-4 at 83, 4e-3 at 92), the Jacobian came out huge and
// Gauss-Newton's step vanished ("parameter tolerance").  One walk more.
namespace {

void refine_scan(Evaluator& evaluator, const FitOptions& o, FitResult& result, ToeSpring& first,
                 std::ostream* progress) {
  const std::vector<Evaluated>& g = result.scan;
  int best = 0;
  for (int i = 1; i < static_cast<int>(g.size()); ++i)
    if (g[i].cost < g[best].cost) best = i;
  if (best == 0 || best + 1 >= static_cast<int>(g.size())) return;  // at a bound: nothing to bracket
  const double x1 = std::log(g[best - 1].sim.spring.stiffness), f1 = g[best - 1].cost;
  const double x2 = std::log(g[best].sim.spring.stiffness), f2 = g[best].cost;
  const double x3 = std::log(g[best + 1].sim.spring.stiffness), f3 = g[best + 1].cost;
  const double num = (x2 - x1) * (x2 - x1) * (f2 - f3) - (x2 - x3) * (x2 - x3) * (f2 - f1);
  const double den = (x2 - x1) * (f2 - f3) - (x2 - x3) * (f2 - f1);
  if (!(std::abs(den) > 0.0)) return;
  const double vertex = std::clamp(x2 - 0.5 * num / den, x1, x3);
  const double xv[2] = {vertex, std::log(o.start.damping)};
  const Evaluated& refined = result.refined.emplace(evaluator.evaluate(spring_of(xv, o)));
  if (progress)
    *progress << "refine k " << refined.sim.spring.stiffness << "  cost " << refined.cost
              << (refined.sim.walked ? "" : "  (fell)") << " (parabola through the best three)\n";
  if (refined.cost < evaluator.evaluate(first).cost) first = refined.sim.spring;
}

}  // namespace

void validate(const FitOptions& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(o.stiffness_min) || !positive(o.stiffness_max) || !(o.stiffness_min < o.stiffness_max))
    throw std::invalid_argument("--stiffness-min must be below --stiffness-max, both > 0 (N m/rad)");
  if (!positive(o.damping_min) || !positive(o.damping_max) || !(o.damping_min < o.damping_max))
    throw std::invalid_argument("--damping-min must be below --damping-max, both > 0 (N m s/rad)");
  if (!(o.start.stiffness >= o.stiffness_min && o.start.stiffness <= o.stiffness_max))
    throw std::invalid_argument("--start-stiffness " + std::to_string(o.start.stiffness) + " lies outside [" +
                                std::to_string(o.stiffness_min) + ", " + std::to_string(o.stiffness_max) + "]");
  if (o.fit_damping && !(o.start.damping >= o.damping_min && o.start.damping <= o.damping_max))
    throw std::invalid_argument("--start-damping " + std::to_string(o.start.damping) + " lies outside [" +
                                std::to_string(o.damping_min) + ", " + std::to_string(o.damping_max) + "]");
  if (!positive(o.start.damping)) throw std::invalid_argument("--start-damping must be > 0");
  if (!positive(o.log_step)) throw std::invalid_argument("--log-step must be > 0");
}

FitResult fit_toe_spring(Evaluator& evaluator, const FitOptions& o, std::ostream* progress) {
  validate(o);
  const auto t0 = Clock::now();
  FitResult result;
  // The start as Ceres will see it (exp(ln k) may differ from k in the last
  // bit, and a walk is sensitive enough for that to show in the cost).
  {
    const double x0[2] = {std::log(o.start.stiffness), std::log(o.start.damping)};
    result.start = spring_of(x0, o);
  }
  result.at_start = evaluator.evaluate(result.start);
  if (progress)
    *progress << "start  k " << result.start.stiffness << " N m/rad  b " << result.start.damping << " N m s/rad  cost "
              << result.at_start.cost << " (" << result.at_start.sim.message << ")\n";

  ToeSpring first = result.start;
  if (o.scan > 0) {
    // Bracket: log-spaced stiffnesses over the bounds, all in parallel; the
    // best (or the start, if better) seeds Ceres.
    std::vector<ToeSpring> grid;
    for (int i = 0; i < o.scan; ++i) {
      const double f = o.scan > 1 ? static_cast<double>(i) / (o.scan - 1) : 0.5;
      const double xg[2] = {std::log(o.stiffness_min) + f * std::log(o.stiffness_max / o.stiffness_min),
                            std::log(o.start.damping)};
      grid.push_back(spring_of(xg, o));
    }
    result.scan = evaluator.evaluate(grid);
    for (const Evaluated& e : result.scan) {
      if (progress)
        *progress << "scan   k " << e.sim.spring.stiffness << "  cost " << e.cost << (e.sim.walked ? "" : "  (fell)")
                  << "\n";
      if (e.cost < evaluator.evaluate(first).cost) first = e.sim.spring;
    }
    refine_scan(evaluator, o, result, first, progress);
  }
  evaluator.take_stats();

  double x[2] = {std::log(first.stiffness), std::log(first.damping)};
  ceres::Problem problem;
  problem.AddResidualBlock(new SpringCost(evaluator, o), nullptr, x);
  problem.SetParameterLowerBound(x, 0, std::log(o.stiffness_min));
  problem.SetParameterUpperBound(x, 0, std::log(o.stiffness_max));
  if (o.fit_damping) {
    problem.SetParameterLowerBound(x, 1, std::log(o.damping_min));
    problem.SetParameterUpperBound(x, 1, std::log(o.damping_max));
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = o.function_tolerance;
  so.parameter_tolerance = o.parameter_tolerance;
  so.gradient_tolerance = 1e-10;
  // A first step of at most ~1 in ln k (a factor e): the residual is far from
  // linear over two decades of stiffness.
  so.initial_trust_region_radius = 1.0;
  // With bounds, Ceres would follow a rejected step with a projected line
  // search that evaluates gradients (2 walks each, ~9 walks per rejected
  // step); a plain projection of the step onto the bounds is enough here.
  so.max_num_line_search_step_size_iterations = 0;
  so.logging_type = ceres::SILENT;
  so.update_state_every_iteration = true;  // the callback reads x
  Progress cb(evaluator, o, x, result, progress, t0);
  so.callbacks.push_back(&cb);
  ceres::Solver::Summary summary;
  if (o.max_iterations > 0) ceres::Solve(so, &problem, &summary);  // 0: the scan alone

  result.fitted = spring_of(x, o);
  result.at_fitted = evaluator.evaluate(result.fitted);
  result.simulations = evaluator.total_simulations();
  result.ceres_summary = summary.BriefReport();
  result.termination = summary.message;
  result.solver_failed = o.max_iterations > 0 && (summary.termination_type == ceres::FAILURE ||
                                                  summary.termination_type == ceres::USER_FAILURE);
  result.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace hallux::fit_toe
