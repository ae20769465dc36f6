#include "hallux/qp/qp_solver.hpp"
#include "hallux/qp/synthetic.hpp"
#include "hallux/test/alloc_counter.hpp"

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

using hallux::qp::ConstraintIds;
using hallux::qp::QpOptions;
using hallux::qp::QpProblem;
using hallux::qp::QpResult;
using hallux::qp::QpSolver;
using hallux::qp::QpStatus;
namespace synthetic = hallux::qp::synthetic;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kKktTol = 1e-8;

double inf_norm(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// Relative violations of the four KKT conditions of a convex QP.
struct Kkt {
  double stationarity = 0, primal = 0, dual = 0, complementarity = 0;
};

Kkt kkt_errors(const QpProblem& p, const QpResult& r) {
  const Eigen::Index n = p.H.rows();
  const Eigen::Index me = p.A_eq.rows();
  const Eigen::Index mi = p.C_ineq.rows();
  Kkt e;
  const Eigen::VectorXd Hx = p.H * r.x;
  Eigen::VectorXd Aty = Eigen::VectorXd::Zero(n), Ctz = Eigen::VectorXd::Zero(n);
  if (me) Aty = p.A_eq.transpose() * r.y_eq;
  if (mi) Ctz = p.C_ineq.transpose() * r.z_ineq;
  const Eigen::VectorXd res = Hx + p.g - Aty - Ctz - r.z_lower + r.z_upper;
  const double sscale = std::max(
      {1.0, inf_norm(Hx), inf_norm(p.g), inf_norm(Aty), inf_norm(Ctz), inf_norm(r.z_lower), inf_norm(r.z_upper)});
  e.stationarity = inf_norm(res) / sscale;

  const double xn = inf_norm(r.x);
  const double zscale = std::max({1.0, inf_norm(r.z_ineq), inf_norm(r.z_lower), inf_norm(r.z_upper)});
  for (Eigen::Index i = 0; i < me; ++i) {
    const double scale = 1.0 + p.A_eq.row(i).cwiseAbs().sum() * xn + std::abs(p.b_eq[i]);
    e.primal = std::max(e.primal, std::abs(p.A_eq.row(i).dot(r.x) - p.b_eq[i]) / scale);
  }
  for (Eigen::Index i = 0; i < mi; ++i) {
    const double scale = 1.0 + p.C_ineq.row(i).cwiseAbs().sum() * xn + std::abs(p.d_ineq[i]);
    const double slack = p.C_ineq.row(i).dot(r.x) - p.d_ineq[i];
    e.primal = std::max(e.primal, -slack / scale);
    e.dual = std::max(e.dual, -r.z_ineq[i] / zscale);
    e.complementarity = std::max(e.complementarity, std::abs(r.z_ineq[i] * slack) / (zscale * scale));
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const double lo = p.lower.size() ? p.lower[j] : -kInf;
    const double up = p.upper.size() ? p.upper[j] : kInf;
    const double scale = 1.0 + xn;
    if (std::isfinite(lo)) {
      e.primal = std::max(e.primal, (lo - r.x[j]) / scale);
      e.complementarity = std::max(e.complementarity, std::abs(r.z_lower[j] * (r.x[j] - lo)) / (zscale * scale));
    } else {
      e.dual = std::max(e.dual, std::abs(r.z_lower[j]) / zscale);  // no bound, no multiplier
    }
    if (std::isfinite(up)) {
      e.primal = std::max(e.primal, (r.x[j] - up) / scale);
      e.complementarity = std::max(e.complementarity, std::abs(r.z_upper[j] * (up - r.x[j])) / (zscale * scale));
    } else {
      e.dual = std::max(e.dual, std::abs(r.z_upper[j]) / zscale);
    }
    e.dual = std::max({e.dual, -r.z_lower[j] / zscale, -r.z_upper[j] / zscale});
  }
  return e;
}

void expect_kkt(const QpProblem& p, const QpResult& r, const char* what) {
  ASSERT_EQ(r.status, QpStatus::Optimal) << what << ": " << r.message;
  const Kkt e = kkt_errors(p, r);
  EXPECT_LT(e.stationarity, kKktTol) << what;
  EXPECT_LT(e.primal, kKktTol) << what;
  EXPECT_LT(e.dual, kKktTol) << what;
  EXPECT_LT(e.complementarity, kKktTol) << what;
}

double objective(const QpProblem& p, const Eigen::VectorXd& x) { return 0.5 * x.dot(p.H * x) + p.g.dot(x); }

void expect_all_finite(const QpResult& r) {
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_TRUE(r.y_eq.allFinite());
  EXPECT_TRUE(r.z_ineq.allFinite());
  EXPECT_TRUE(r.z_lower.allFinite());
  EXPECT_TRUE(r.z_upper.allFinite());
  EXPECT_TRUE(std::isfinite(r.objective));
}

// min (x0-1)^2 + (x1-2)^2  s.t.  x0 + x1 = 1,  x0 >= 0,  x1 <= 0.5.
// On the line the unconstrained optimum is (0, 1), which breaks x1 <= 0.5, so
// x = (0.5, 0.5); H x + g = (-1, -3) = y (1, 1) - z_u (0, 1) gives y = -1,
// z_u = 2; cost 1/2 x'Hx + g'x = 0.5 - 3 = -2.5.
QpProblem tiny_problem() {
  QpProblem p;
  p.H = 2.0 * Eigen::Matrix2d::Identity();
  p.g = Eigen::Vector2d(-2.0, -4.0);
  p.A_eq = Eigen::RowVector2d(1.0, 1.0);
  p.b_eq = Eigen::VectorXd::Constant(1, 1.0);
  p.lower = Eigen::Vector2d(0.0, -kInf);
  p.upper = Eigen::Vector2d(kInf, 0.5);
  return p;
}

TEST(QpSolver, TinyProblemHasHandComputedSolution) {
  const QpProblem p = tiny_problem();
  QpSolver solver;
  QpResult r;
  ASSERT_EQ(solver.solve(p, r), QpStatus::Optimal) << r.message;
  EXPECT_NEAR(r.x[0], 0.5, 1e-12);
  EXPECT_NEAR(r.x[1], 0.5, 1e-12);
  EXPECT_NEAR(r.y_eq[0], -1.0, 1e-12);
  EXPECT_NEAR(r.z_upper[1], 2.0, 1e-12);
  EXPECT_EQ(r.z_lower[0], 0.0);
  EXPECT_NEAR(r.objective, -2.5, 1e-12);
  const ConstraintIds ids{2, 1, 0};
  std::vector<int> active = r.active_set;
  std::sort(active.begin(), active.end());
  EXPECT_EQ(active, (std::vector<int>{ids.equality(0), ids.upper(1)}));
}

// min 1/2 |x|^2  s.t.  x0 + x1 >= 2: the projection of 0, x = (1, 1), z = 1.
TEST(QpSolver, TinyGeneralInequality) {
  QpProblem p;
  p.H = Eigen::Matrix2d::Identity();
  p.g = Eigen::Vector2d::Zero();
  p.C_ineq = Eigen::RowVector2d(1.0, 1.0);
  p.d_ineq = Eigen::VectorXd::Constant(1, 2.0);
  QpSolver solver;
  QpResult r;
  ASSERT_EQ(solver.solve(p, r), QpStatus::Optimal) << r.message;
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  EXPECT_NEAR(r.z_ineq[0], 1.0, 1e-12);
  EXPECT_NEAR(r.objective, 1.0, 1e-12);
}

TEST(QpSolver, UnconstrainedIsNewtonStep) {
  const QpProblem p = synthetic::random_feasible_problem({40, 0, 0, 0, 0, 3});
  QpSolver solver;
  QpResult r;
  ASSERT_EQ(solver.solve(p, r), QpStatus::Optimal);
  const Eigen::VectorXd expected = p.H.llt().solve(-p.g);
  EXPECT_LT((r.x - expected).norm(), 1e-9 * expected.norm());
  EXPECT_EQ(r.iterations, 0);
}

TEST(QpSolver, RandomControllerSizedProblemsSatisfyKkt) {
  int total_active_bounds = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    synthetic::RandomSpec spec;
    spec.n = 70;
    spec.me = 6;
    spec.mi = static_cast<int>(seed % 3) * 4;             // 0, 4, 8 general rows
    spec.n_lower = 32 + static_cast<int>(seed % 3) * 16;  // 32, 48, 64 bounds
    spec.n_upper = seed % 2 ? 5 : 0;
    spec.seed = seed;
    Eigen::VectorXd x0;
    const QpProblem p = synthetic::random_feasible_problem(spec, &x0);
    QpSolver solver;
    QpResult r;
    solver.solve(p, r);
    expect_kkt(p, r, ("seed " + std::to_string(seed)).c_str());
    // Optimality against an independent witness: the known feasible point.
    EXPECT_LE(r.objective, objective(p, x0) + 1e-9 * std::abs(objective(p, x0)));
    EXPECT_NEAR(r.objective, objective(p, r.x), 1e-9 * (1.0 + std::abs(r.objective)));
    for (int id : r.active_set) total_active_bounds += id >= spec.me + spec.mi;
  }
  // The set must exercise the bounds, or the test proves little.
  EXPECT_GT(total_active_bounds, 60 * 5);
}

TEST(QpSolver, RandomProblemsOfManyShapesSatisfyKkt) {
  for (unsigned seed = 1; seed <= 400; ++seed) {
    synthetic::RandomSpec spec;
    spec.n = 10 + static_cast<int>(seed % 90);
    spec.me = std::min(static_cast<int>(seed % 7), spec.n / 2);
    spec.mi = static_cast<int>((seed / 7) % 25);
    spec.n_lower = static_cast<int>((seed * 13) % (spec.n + 1));
    spec.n_upper = static_cast<int>((seed * 7) % (spec.n + 1));
    spec.seed = seed;
    const QpProblem p = synthetic::random_feasible_problem(spec);
    QpSolver solver;
    QpResult r;
    solver.solve(p, r);
    expect_kkt(p, r, ("shape seed " + std::to_string(seed)).c_str());
  }
}

TEST(QpSolver, ControllerProblemsSatisfyKkt) {
  for (int basis : {4, 8, -8}) {
    synthetic::ControllerSpec spec;
    spec.basis_per_contact = std::abs(basis);
    if (basis < 0) spec.rho_min = 0.5;  // minimum normal load per edge
    synthetic::ControllerProblems gen(spec);
    QpProblem p;
    QpSolver solver;
    QpResult r;
    int active_bounds = 0;
    for (int tick = 0; tick < 300; tick += 3) {
      gen.problem_at(tick * 1e-3, p);
      solver.solve(p, r);
      expect_kkt(p, r, ("basis " + std::to_string(basis) + " tick " + std::to_string(tick)).c_str());
      for (int id : r.active_set) active_bounds += id >= 6 + 2 * spec.n_torque_limits;
    }
    EXPECT_GT(active_bounds, 100) << "contact bounds never active: generator too easy";
  }
}

TEST(QpSolver, WarmStartGivesSameSolutionInNoMoreIterations) {
  synthetic::ControllerSpec spec;
  spec.basis_per_contact = 8;
  synthetic::ControllerProblems gen(spec);
  QpProblem p;
  QpSolver warm;
  QpOptions cold_options;
  cold_options.warm_start = false;
  QpSolver cold(cold_options);
  QpResult rw, rc;
  long warm_total = 0, cold_total = 0;
  for (int tick = 0; tick < 200; ++tick) {
    gen.problem_at(tick * 1e-3, p);
    ASSERT_EQ(warm.solve(p, rw), QpStatus::Optimal) << rw.message;
    ASSERT_EQ(cold.solve(p, rc), QpStatus::Optimal) << rc.message;
    EXPECT_LT((rw.x - rc.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + inf_norm(rc.x))) << tick;
    if (tick > 0) {
      EXPECT_LE(rw.iterations, rc.iterations) << tick;
      warm_total += rw.iterations;
      cold_total += rc.iterations;
    }
  }
  EXPECT_LT(warm_total, cold_total / 2) << "warm start barely helps";
}

TEST(QpSolver, WarmStartOnPerturbedRandomProblem) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    synthetic::RandomSpec spec;
    spec.seed = seed;
    QpProblem p = synthetic::random_feasible_problem(spec);
    QpSolver solver;
    QpResult first, warm, cold;
    ASSERT_EQ(solver.solve(p, first), QpStatus::Optimal);
    // A slightly different problem: cost gradient and curvature move by 1e-3.
    const QpProblem q0 =
        synthetic::random_feasible_problem({spec.n, spec.me, spec.mi, spec.n_lower, spec.n_upper, seed + 1000});
    p.g += 1e-3 * q0.g;
    p.H += 1e-3 * q0.H;
    ASSERT_EQ(solver.solve(p, warm), QpStatus::Optimal);
    QpSolver fresh;
    ASSERT_EQ(fresh.solve(p, cold), QpStatus::Optimal);
    expect_kkt(p, warm, "warm");
    EXPECT_LT((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + inf_norm(cold.x)));
    EXPECT_LE(warm.iterations, cold.iterations) << "seed " << seed;
  }
}

// The random problems the structured-H tests (uncoupled variables, blocks)
// start from: 40-100 variables, some rows and bounds, by seed.
synthetic::RandomSpec structured_spec(unsigned seed) {
  synthetic::RandomSpec spec;
  spec.n = 40 + static_cast<int>(seed % 4) * 20;
  spec.mi = static_cast<int>(seed % 3) * 4;
  spec.n_lower = spec.n / 2 + static_cast<int>(seed % 5) * 4;
  spec.n_upper = seed % 2 ? 5 : 0;
  spec.seed = seed;
  return spec;
}

// Variables that H couples to nothing (the controller's contact multipliers,
// only regularised) are factorised apart; the solution must be the one of
// the same problem with a negligible coupling, which takes the dense path.
TEST(QpSolver, UncoupledVariablesGiveTheDenseSolution) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const synthetic::RandomSpec spec = structured_spec(seed);
    Eigen::VectorXd x0;
    QpProblem p = synthetic::random_feasible_problem(spec, &x0);
    // Every other variable from a seed-dependent offset loses its couplings
    // (a principal submatrix plus a positive diagonal: still definite).
    std::vector<int> loose;
    for (int j = static_cast<int>(seed % 3); j < spec.n; j += 2) loose.push_back(j);
    for (int j : loose) {
      const double d = p.H(j, j);
      p.H.row(j).setZero();
      p.H.col(j).setZero();
      p.H(j, j) = d;
    }
    QpProblem coupled = p;
    for (int j : loose) {
      const int k = (j + 1) % spec.n;
      coupled.H(j, k) = coupled.H(k, j) = 1e-14 * std::sqrt(p.H(j, j) * p.H(k, k));
    }
    QpSolver solver, dense;
    QpResult r, ref;
    solver.solve(p, r);
    expect_kkt(p, r, ("uncoupled seed " + std::to_string(seed)).c_str());
    EXPECT_LE(r.objective, objective(p, x0) + 1e-9 * std::abs(objective(p, x0)));
    ASSERT_EQ(dense.solve(coupled, ref), QpStatus::Optimal);
    EXPECT_LT((r.x - ref.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + inf_norm(ref.x))) << seed;
    // Warm start from that solve on a moved gradient (dropped guesses included).
    p.g += 1e-2 * p.g.norm() / std::sqrt(static_cast<double>(spec.n)) * Eigen::VectorXd::Ones(spec.n);
    QpResult warm, cold;
    solver.solve(p, warm);
    expect_kkt(p, warm, ("uncoupled warm seed " + std::to_string(seed)).c_str());
    QpSolver fresh;
    ASSERT_EQ(fresh.solve(p, cold), QpStatus::Optimal);
    EXPECT_LT((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + inf_norm(cold.x))) << seed;
  }
}

// Blocks of variables that H does not couple to each other (the
// accelerations, each foot's multipliers) are factorised apart; the solution
// must be the one of the same problem with the blocks joined by a negligible
// coupling, which factorises them as one.
TEST(QpSolver, IndependentBlocksGiveTheJoinedSolution) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const synthetic::RandomSpec spec = structured_spec(seed);
    Eigen::VectorXd x0;
    QpProblem p = synthetic::random_feasible_problem(spec, &x0);
    // Three interleaved blocks (variable j in block j % 3, so each block's
    // positions are spread over the order) and a few uncoupled variables.
    for (int j = 0; j < spec.n; ++j)
      for (int k = 0; k < spec.n; ++k)
        if (j != k && (j % 3 != k % 3 || (j % 7 == 0 || k % 7 == 0))) p.H(j, k) = 0.0;
    QpProblem joined = p;
    for (int j = 0; j + 1 < spec.n; ++j)
      if (j % 7 != 0 && (j + 1) % 7 != 0)
        joined.H(j, j + 1) = joined.H(j + 1, j) = 1e-14 * std::sqrt(p.H(j, j) * p.H(j + 1, j + 1));
    QpSolver solver, one_block;
    QpResult r, ref;
    ASSERT_EQ(solver.solve(p, r), QpStatus::Optimal) << seed;
    expect_kkt(p, r, ("blocks seed " + std::to_string(seed)).c_str());
    EXPECT_LE(r.objective, objective(p, x0) + 1e-9 * std::abs(objective(p, x0)));
    ASSERT_EQ(one_block.solve(joined, ref), QpStatus::Optimal);
    EXPECT_LT((r.x - ref.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + inf_norm(ref.x))) << seed;
    // The couplings in the upper triangle only (an asymmetry within the
    // tolerance, so H's zeros are not symmetric: the coupling scan reads both
    // triangles then).
    QpProblem one_sided = joined;
    for (int j = 0; j + 1 < spec.n; ++j)
      if (j % 7 != 0 && (j + 1) % 7 != 0) one_sided.H(j + 1, j) = 0.0;
    QpSolver one_sided_solver;
    QpResult os;
    ASSERT_EQ(one_sided_solver.solve(one_sided, os), QpStatus::Optimal) << seed;
    EXPECT_LT((os.x - ref.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + inf_norm(ref.x))) << seed;
    // Warm: the previous active set's bounds reorder the variables, so the
    // blocks' positions interleave differently.
    p.g += 1e-2 * p.g.norm() / std::sqrt(static_cast<double>(spec.n)) * Eigen::VectorXd::Ones(spec.n);
    joined.g = p.g;
    QpResult warm, joined_warm;
    ASSERT_EQ(solver.solve(p, warm), QpStatus::Optimal) << seed;
    expect_kkt(p, warm, ("blocks warm seed " + std::to_string(seed)).c_str());
    ASSERT_EQ(one_block.solve(joined, joined_warm), QpStatus::Optimal);
    EXPECT_LT((warm.x - joined_warm.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + inf_norm(joined_warm.x))) << seed;
  }
}

TEST(QpSolver, WrongWarmStartStillOptimal) {
  synthetic::RandomSpec spec;
  spec.mi = 8;
  spec.n_upper = 5;
  const QpProblem p = synthetic::random_feasible_problem(spec);
  QpSolver reference;
  QpResult ref;
  ASSERT_EQ(reference.solve(p, ref), QpStatus::Optimal);

  // Every bound and inequality claimed active, plus junk ids.
  const ConstraintIds ids{spec.n, spec.me, spec.mi};
  std::vector<int> guess = {-5, ids.count(), ids.count() + 7, ids.lower(0), ids.lower(0)};
  for (int i = 0; i < spec.mi; ++i) guess.push_back(ids.inequality(i));
  for (int j = 0; j < spec.n; ++j) {
    guess.push_back(ids.lower(j));
    guess.push_back(ids.upper(j));
  }
  QpSolver solver;
  solver.set_warm_start(guess, spec.n, spec.me, spec.mi);
  QpResult r;
  solver.solve(p, r);
  expect_kkt(p, r, "all-active guess");
  EXPECT_LT((r.x - ref.x).lpNorm<Eigen::Infinity>(), 1e-8 * (1.0 + inf_norm(ref.x)));

  // A warm start recorded for other dimensions must be ignored.
  QpSolver other;
  other.set_warm_start(guess, spec.n + 1, spec.me, spec.mi);
  other.solve(p, r);
  expect_kkt(p, r, "stale dimensions");
  EXPECT_EQ(r.iterations, ref.iterations);
}

TEST(QpSolver, DegenerateConstraintsAreHandled) {
  synthetic::RandomSpec spec;
  spec.n_upper = 0;
  QpProblem p = synthetic::random_feasible_problem(spec);
  // Fixed variables (lower == upper) and a duplicated, consistent equality.
  p.upper.setConstant(kInf);
  for (int j = 60; j < 64; ++j) p.upper[j] = p.lower[j];
  p.A_eq.conservativeResize(spec.me + 2, Eigen::NoChange);
  p.b_eq.conservativeResize(spec.me + 2);
  p.A_eq.row(spec.me) = p.A_eq.row(0);
  p.b_eq[spec.me] = p.b_eq[0];
  p.A_eq.row(spec.me + 1) = 2.0 * p.A_eq.row(1) - p.A_eq.row(2);
  p.b_eq[spec.me + 1] = 2.0 * p.b_eq[1] - p.b_eq[2];
  QpSolver solver;
  QpResult r;
  solver.solve(p, r);
  expect_kkt(p, r, "degenerate");
  for (int j = 60; j < 64; ++j) EXPECT_NEAR(r.x[j], p.lower[j], 1e-12);
}

TEST(QpSolver, InfeasibleProblemsAreReported) {
  std::vector<QpProblem> problems;
  {  // crossed bounds
    QpProblem p = tiny_problem();
    p.lower[1] = 1.0;
    problems.push_back(p);
  }
  {  // equality outside the box
    QpProblem p = tiny_problem();
    p.b_eq[0] = 5.0;
    p.upper = Eigen::Vector2d(1.0, 1.0);
    p.lower = Eigen::Vector2d(0.0, 0.0);
    problems.push_back(p);
  }
  {  // contradicting, linearly dependent equalities
    QpProblem p = tiny_problem();
    p.A_eq = Eigen::Matrix2d::Ones();
    p.b_eq = Eigen::Vector2d(1.0, 2.0);
    problems.push_back(p);
  }
  {  // x0 >= 1 and x0 <= 0 as general rows
    QpProblem p = tiny_problem();
    p.A_eq.resize(0, 2);
    p.b_eq.resize(0);
    p.C_ineq = (Eigen::Matrix2d() << 1.0, 0.0, -1.0, 0.0).finished();
    p.d_ineq = Eigen::Vector2d(1.0, 0.0);
    problems.push_back(p);
  }
  {  // controller size: the contact multipliers must sum to -1 but are >= 0
    synthetic::RandomSpec spec;
    QpProblem p = synthetic::random_feasible_problem(spec);
    p.A_eq.conservativeResize(spec.me + 1, Eigen::NoChange);
    p.b_eq.conservativeResize(spec.me + 1);
    p.A_eq.row(spec.me).setZero();
    p.A_eq.row(spec.me).tail(spec.n_lower).setOnes();
    p.b_eq[spec.me] = -1.0;
    problems.push_back(p);
  }
  {  // same, through a general inequality sum(rho) <= -1
    synthetic::RandomSpec spec;
    QpProblem p = synthetic::random_feasible_problem(spec);
    p.C_ineq.conservativeResize(spec.mi + 1, Eigen::NoChange);
    p.d_ineq.conservativeResize(spec.mi + 1);
    p.C_ineq.row(spec.mi).setZero();
    p.C_ineq.row(spec.mi).tail(spec.n_lower).setConstant(-1.0);
    p.d_ineq[spec.mi] = 1.0;
    problems.push_back(p);
  }
  for (std::size_t i = 0; i < problems.size(); ++i) {
    QpSolver solver;
    QpResult r;
    EXPECT_EQ(solver.solve(problems[i], r), QpStatus::Infeasible) << "problem " << i;
    EXPECT_EQ(r.status, QpStatus::Infeasible);
    EXPECT_GT(std::string(r.message).size(), 0u);
    EXPECT_EQ(r.x.size(), problems[i].H.rows());
    expect_all_finite(r);
  }
}

TEST(QpSolver, InvalidInputIsReported) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<QpProblem> problems;
  auto add = [&](auto&& edit) {
    QpProblem p = tiny_problem();
    edit(p);
    problems.push_back(p);
  };
  add([&](QpProblem& p) { p.H(0, 0) = nan; });
  add([&](QpProblem& p) { p.g[1] = kInf; });
  add([&](QpProblem& p) { p.A_eq(0, 1) = nan; });
  add([&](QpProblem& p) { p.b_eq[0] = -kInf; });
  add([&](QpProblem& p) { p.lower[0] = nan; });
  add([&](QpProblem& p) { p.lower[0] = kInf; });
  add([&](QpProblem& p) { p.upper[0] = -kInf; });
  add([&](QpProblem& p) {
    p.C_ineq = Eigen::RowVector2d(1.0, nan);
    p.d_ineq = Eigen::VectorXd::Zero(1);
  });
  add([&](QpProblem& p) {
    p.g.resize(3);
    p.g.setZero();
  });
  add([&](QpProblem& p) {
    p.A_eq.resize(1, 3);
    p.A_eq.setOnes();
  });
  add([&](QpProblem& p) {
    p.b_eq.resize(2);
    p.b_eq.setZero();
  });
  add([&](QpProblem& p) {
    p.lower.resize(1);
    p.lower.setZero();
  });
  add([&](QpProblem& p) { p.H(0, 1) = 1.0; });  // not symmetric
  add([&](QpProblem& p) {
    p.H.resize(0, 0);
    p.g.resize(0);
  });
  for (std::size_t i = 0; i < problems.size(); ++i) {
    QpSolver solver;
    QpResult r;
    EXPECT_EQ(solver.solve(problems[i], r), QpStatus::InvalidInput) << "problem " << i;
    EXPECT_GT(std::string(r.message).size(), 0u) << "problem " << i;
    expect_all_finite(r);
  }
}

TEST(QpSolver, NonConvexIsReported) {
  for (const Eigen::Matrix2d& H :
       {Eigen::Matrix2d((Eigen::Matrix2d() << 1, 0, 0, -1).finished()), Eigen::Matrix2d(Eigen::Matrix2d::Zero()),
        Eigen::Matrix2d((Eigen::Matrix2d() << 1, 1, 1, 1).finished())}) {
    QpProblem p = tiny_problem();
    p.H = H;
    QpSolver solver;
    QpResult r;
    EXPECT_EQ(solver.solve(p, r), QpStatus::NotConvex) << H;
    expect_all_finite(r);
  }
}

TEST(QpSolver, IterationLimitIsReported) {
  const QpProblem p = synthetic::random_feasible_problem({});
  QpSolver unlimited;
  QpResult full;
  ASSERT_EQ(unlimited.solve(p, full), QpStatus::Optimal);
  ASSERT_GT(full.iterations, 10);
  QpOptions options;
  options.max_iterations = full.iterations / 2;
  QpSolver limited(options);
  QpResult r;
  EXPECT_EQ(limited.solve(p, r), QpStatus::MaxIterations);
  EXPECT_EQ(r.iterations, options.max_iterations);
  expect_all_finite(r);
}

TEST(QpSolver, AllocationCounterSeesAllocations) {
  hallux::test::AllocationCounter counter;
  std::vector<double> v(1000, 1.0);
  Eigen::VectorXd e = Eigen::VectorXd::Ones(1000);
  EXPECT_GE(counter.count(), 2);
  EXPECT_GT(v[10] + e[10], 0.0);
}

TEST(QpSolver, NoHeapAllocationAfterFirstSolveOfASize) {
  synthetic::ControllerSpec spec;
  spec.basis_per_contact = 8;
  synthetic::ControllerProblems gen(spec);
  QpProblem p0, p1;
  gen.problem_at(0.0, p0);
  gen.problem_at(0.05, p1);
  QpSolver solver;
  QpResult r;
  ASSERT_EQ(solver.solve(p0, r), QpStatus::Optimal);
  ASSERT_EQ(solver.solve(p1, r), QpStatus::Optimal);
  long allocations = 0;
  {
    hallux::test::AllocationCounter counter;
    solver.solve(p0, r);  // warm
    solver.options().warm_start = false;
    solver.solve(p1, r);  // cold
    allocations = counter.count();
  }
  EXPECT_EQ(r.status, QpStatus::Optimal);
  EXPECT_EQ(allocations, 0);
}

TEST(QpSolver, ToStringNamesEveryStatus) {
  EXPECT_STREQ(hallux::qp::to_string(QpStatus::Optimal), "Optimal");
  EXPECT_STREQ(hallux::qp::to_string(QpStatus::Infeasible), "Infeasible");
  EXPECT_STREQ(hallux::qp::to_string(QpStatus::MaxIterations), "MaxIterations");
  EXPECT_STREQ(hallux::qp::to_string(QpStatus::NotConvex), "NotConvex");
  EXPECT_STREQ(hallux::qp::to_string(QpStatus::InvalidInput), "InvalidInput");
  EXPECT_STREQ(hallux::qp::to_string(QpStatus::NumericalFailure), "NumericalFailure");
}

}  // namespace
