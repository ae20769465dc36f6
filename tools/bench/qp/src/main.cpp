// hallux-bench-qp: solve times of hallux_qp on a sequence of slowly varying,
// controller-like QPs (one problem per 1 ms tick), cold and warm started,
// and of ALGLIB's dense QP solvers on the same problems.
#include "hallux/qp/qp_solver.hpp"
#include "hallux/qp/synthetic.hpp"

#ifdef HALLUX_HAVE_ALGLIB
#include <optimization.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

using hallux::qp::QpOptions;
using hallux::qp::QpProblem;
using hallux::qp::QpResult;
using hallux::qp::QpSolver;
using hallux::qp::QpStatus;
namespace synthetic = hallux::qp::synthetic;

struct Args {
  int ticks = 2000;
  int alglib_ticks = 200;
  int repeats = 3;
  bool alglib = true;
  bool verbose = false;
  synthetic::ControllerSpec spec;
};

void usage(const char* argv0) {
  std::printf(
      "Usage: %s [options]\n"
      "Times the whole-body controller's QP solver (hallux_qp) on a sequence of\n"
      "slowly varying controller-like problems, one per 1 ms tick, cold and warm\n"
      "started, and ALGLIB's dense QP solvers on the same problems.\n\n"
      "  --ticks N         problems in the sequence (default 2000)\n"
      "  --repeats N       timing passes over the sequence for hallux_qp (default 3)\n"
      "  --alglib-ticks N  problems given to each ALGLIB solver (default 200)\n"
      "  --no-alglib       skip ALGLIB\n"
      "  --joints N        actuated joints (default 30; 6 base dofs are added)\n"
      "  --contacts N      contact points (default 8)\n"
      "  --basis N         friction-cone edges per contact point (default 4)\n"
      "  --limits N        joints with torque limits, 2 rows each (default 2)\n"
      "  --torque-limit T  torque limit [Nm] (default 60)\n"
      "  --seed N          generator seed (default 1)\n"
      "  --verbose         per-tick line for the first 20 ticks\n"
      "  --help            this text\n",
      argv0);
}

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    // A finite number within +-1e9 (the int casts below need it).
    auto next = [&](double& out) {
      if (i + 1 >= argc) return false;
      char* end = nullptr;
      out = std::strtod(argv[++i], &end);
      return end && *end == '\0' && std::isfinite(out) && std::abs(out) <= 1e9;
    };
    double v = 0;
    if (s == "--help" || s == "-h") {
      usage(argv[0]);
      std::exit(0);
    } else if (s == "--no-alglib") {
      a.alglib = false;
    } else if (s == "--verbose") {
      a.verbose = true;
    } else if (s == "--ticks" && next(v)) {
      a.ticks = static_cast<int>(v);
    } else if (s == "--repeats" && next(v)) {
      a.repeats = std::max(1, static_cast<int>(v));
    } else if (s == "--alglib-ticks" && next(v)) {
      a.alglib_ticks = static_cast<int>(v);
    } else if (s == "--joints" && next(v)) {
      a.spec.n_joints = static_cast<int>(v);
    } else if (s == "--contacts" && next(v)) {
      a.spec.n_contacts = static_cast<int>(v);
    } else if (s == "--basis" && next(v)) {
      a.spec.basis_per_contact = static_cast<int>(v);
    } else if (s == "--limits" && next(v)) {
      a.spec.n_torque_limits = static_cast<int>(v);
    } else if (s == "--torque-limit" && next(v)) {
      a.spec.torque_limit = v;
    } else if (s == "--seed" && next(v)) {
      a.spec.seed = static_cast<unsigned>(v);
    } else {
      std::fprintf(stderr, "unknown or incomplete option '%s' (see --help)\n", s.c_str());
      return false;
    }
  }
  if (a.ticks < 2 || a.spec.n_joints < 12 || a.spec.n_contacts < 2 || a.spec.basis_per_contact < 3) {
    std::fprintf(stderr, "need --ticks >= 2, --joints >= 12, --contacts >= 2, --basis >= 3\n");
    return false;
  }
  return true;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[k];
}

struct Row {
  std::string name;
  std::vector<double> us;
  std::vector<double> iters;
  double max_dx = 0.0;       // vs hallux_qp cold, infinity norm
  double max_rel_obj = 0.0;  // |f - f_ref| / (1 + |f_ref|)
  int failures = 0;
};

void print_row(const Row& r) {
  std::printf("%-28s %9.1f %9.1f %9.1f %8.0f %8.0f %11.2e %10.2e %5d\n", r.name.c_str(), percentile(r.us, 0.5),
              percentile(r.us, 0.99), *std::max_element(r.us.begin(), r.us.end()), percentile(r.iters, 0.5),
              percentile(r.iters, 0.99), r.max_dx, r.max_rel_obj, r.failures);
}

double objective(const QpProblem& p, const Eigen::VectorXd& x) { return 0.5 * x.dot(p.H * x) + p.g.dot(x); }

using Clock = std::chrono::steady_clock;

Row run_ours(const char* name, bool warm, const std::vector<QpProblem>& problems, int repeats,
             std::vector<Eigen::VectorXd>* solutions, const std::vector<Eigen::VectorXd>* ref, bool verbose) {
  Row row;
  row.name = name;
  std::vector<double> best(problems.size(), 1e300);
  QpResult r;
  for (int rep = 0; rep < repeats; ++rep) {
    QpOptions options;
    options.warm_start = warm;
    QpSolver solver(options);
    for (std::size_t k = 0; k < problems.size(); ++k) {
      const auto t0 = Clock::now();
      const QpStatus status = solver.solve(problems[k], r);
      const auto t1 = Clock::now();
      best[k] = std::min(best[k], std::chrono::duration<double, std::micro>(t1 - t0).count());
      if (rep > 0) continue;
      if (status != QpStatus::Optimal) ++row.failures;
      row.iters.push_back(r.iterations);
      if (solutions) solutions->push_back(r.x);
      if (ref) {
        row.max_dx = std::max(row.max_dx, ((*ref)[k] - r.x).lpNorm<Eigen::Infinity>());
        const double f_ref = objective(problems[k], (*ref)[k]);
        row.max_rel_obj = std::max(row.max_rel_obj, std::abs(r.objective - f_ref) / (1.0 + std::abs(f_ref)));
      }
      if (verbose && k < 20)
        std::printf("  %s tick %3zu: %-9s iters %3d active %3zu obj %.9g\n", name, k, to_string(status), r.iterations,
                    r.active_set.size(), r.objective);
    }
  }
  // Each tick's best of `repeats` passes: the sequence is what the
  // controller would see, the minimum filters out scheduler noise.
  row.us = best;
  return row;
}

#ifdef HALLUX_HAVE_ALGLIB
enum class AlglibAlgo { Bleic, DenseAul, DenseIpm };

Row run_alglib(const char* name, AlglibAlgo algo, const std::vector<QpProblem>& problems, int count,
               const std::vector<Eigen::VectorXd>& ref) {
  Row row;
  row.name = name;
  const int n = static_cast<int>(problems[0].H.rows());
  const int me = static_cast<int>(problems[0].A_eq.rows());
  const int mi = static_cast<int>(problems[0].C_ineq.rows());
  alglib::real_2d_array a, c;
  alglib::real_1d_array b, bndl, bndu, x, x_prev;
  alglib::integer_1d_array ct;
  a.setlength(n, n);
  c.setlength(me + mi, n + 1);
  b.setlength(n);
  bndl.setlength(n);
  bndu.setlength(n);
  ct.setlength(me + mi);
  for (int i = 0; i < me + mi; ++i) ct[i] = i < me ? 0 : 1;
  bool have_prev = false;
  for (int k = 0; k < count && k < static_cast<int>(problems.size()); ++k) {
    const QpProblem& p = problems[k];
    const auto t0 = Clock::now();
    // Conversion included: it is part of what a controller would pay.
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a[i][j] = p.H(i, j);
    for (int i = 0; i < n; ++i) {
      b[i] = p.g[i];
      bndl[i] = p.lower.size() && std::isfinite(p.lower[i]) ? p.lower[i] : alglib::fp_neginf;
      bndu[i] = p.upper.size() && std::isfinite(p.upper[i]) ? p.upper[i] : alglib::fp_posinf;
    }
    for (int i = 0; i < me; ++i) {
      for (int j = 0; j < n; ++j) c[i][j] = p.A_eq(i, j);
      c[i][n] = p.b_eq[i];
    }
    for (int i = 0; i < mi; ++i) {
      for (int j = 0; j < n; ++j) c[me + i][j] = p.C_ineq(i, j);
      c[me + i][n] = p.d_ineq[i];
    }
    alglib::minqpstate state;
    alglib::minqpreport rep;
    alglib::minqpcreate(n, state);
    alglib::minqpsetquadraticterm(state, a, false);
    alglib::minqpsetlinearterm(state, b);
    alglib::minqpsetbc(state, bndl, bndu);
    alglib::minqpsetlc(state, c, ct);
    alglib::minqpsetscaleautodiag(state);
    switch (algo) {
      case AlglibAlgo::Bleic:
        // The only ALGLIB dense solver that takes a starting point.
        if (have_prev) alglib::minqpsetstartingpoint(state, x_prev);
        alglib::minqpsetalgobleic(state, 0.0, 0.0, 0.0, 0);
        break;
      case AlglibAlgo::DenseAul: alglib::minqpsetalgodenseaul(state, 1e-9, 1e4, 10); break;
      case AlglibAlgo::DenseIpm: alglib::minqpsetalgodenseipm(state, 1e-10); break;
    }
    alglib::minqpoptimize(state);
    alglib::minqpresults(state, x, rep);
    const auto t1 = Clock::now();
    row.us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    row.iters.push_back(static_cast<double>(rep.inneriterationscount + rep.outeriterationscount));
    if (rep.terminationtype <= 0) {
      ++row.failures;
      continue;
    }
    x_prev = x;
    have_prev = true;
    Eigen::VectorXd xe(n);
    for (int i = 0; i < n; ++i) xe[i] = x[i];
    row.max_dx = std::max(row.max_dx, (xe - ref[k]).lpNorm<Eigen::Infinity>());
    const double f_ref = objective(p, ref[k]);
    row.max_rel_obj = std::max(row.max_rel_obj, std::abs(objective(p, xe) - f_ref) / (1.0 + std::abs(f_ref)));
  }
  return row;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parse(argc, argv, args)) return 1;

  synthetic::ControllerProblems gen(args.spec);
  std::vector<QpProblem> problems(args.ticks);
  for (int k = 0; k < args.ticks; ++k) gen.problem_at(k * 1e-3, problems[k]);
  const QpProblem& p0 = problems[0];
  std::printf(
      "hallux-bench-qp: %d ticks, n = %ld (%d accelerations + %d contact multipliers), "
      "%ld equalities, %ld inequalities, %d lower bounds\n",
      args.ticks, static_cast<long>(p0.H.rows()), 6 + args.spec.n_joints,
      args.spec.n_contacts * args.spec.basis_per_contact, static_cast<long>(p0.A_eq.rows()),
      static_cast<long>(p0.C_ineq.rows()), args.spec.n_contacts * args.spec.basis_per_contact);

  std::vector<Eigen::VectorXd> ref;
  std::vector<Row> rows;
  rows.push_back(run_ours("hallux_qp cold", false, problems, args.repeats, &ref, nullptr, args.verbose));
  rows.push_back(run_ours("hallux_qp warm", true, problems, args.repeats, nullptr, &ref, args.verbose));

  {
    // Activity of the solutions, to show what the warm start has to track.
    QpSolver solver;
    QpResult r;
    double active_bounds = 0, active_ineq = 0;
    for (const QpProblem& p : problems) {
      solver.solve(p, r);
      for (int id : r.active_set) {
        if (id >= p.A_eq.rows() + p.C_ineq.rows())
          ++active_bounds;
        else if (id >= p.A_eq.rows())
          ++active_ineq;
      }
    }
    std::printf("mean active at the solution: %.1f bounds, %.2f inequality rows\n", active_bounds / problems.size(),
                active_ineq / problems.size());
  }

#ifdef HALLUX_HAVE_ALGLIB
  if (args.alglib) {
    rows.push_back(run_alglib("ALGLIB QP-BLEIC (warm x0)", AlglibAlgo::Bleic, problems, args.alglib_ticks, ref));
    rows.push_back(run_alglib("ALGLIB DENSE-AUL", AlglibAlgo::DenseAul, problems, args.alglib_ticks, ref));
    rows.push_back(run_alglib("ALGLIB DENSE-IPM", AlglibAlgo::DenseIpm, problems, args.alglib_ticks, ref));
  }
#else
  if (args.alglib) std::printf("(built without ALGLIB: install libalglib-dev and reconfigure)\n");
#endif

  std::printf("\n%-28s %9s %9s %9s %8s %8s %11s %10s %5s\n", "solver", "p50[us]", "p99[us]", "max[us]", "it p50",
              "it p99", "max|dx|", "rel dobj", "fail");
  for (const Row& r : rows) print_row(r);
  std::printf(
      "\nhallux_qp times: best of %d passes per tick.  ALGLIB: one pass over the first "
      "%d ticks, conversion from Eigen included.\nmax|dx| and rel dobj are against "
      "hallux_qp cold.  ALGLIB iterations = inner + outer.\n",
      args.repeats, std::min(args.alglib_ticks, args.ticks));
  return 0;
}
