// hallux-fit-toe: fits the toe spring (stiffness, optionally damping) so the
// robot's simulated stance GRF matches a human profile; see README.md.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "fit/fit.hpp"
#include "fit/fit_plot.hpp"
#include "fit/human_reference.hpp"
#include "fit_report.hpp"
#include "grf/error.hpp"
#include "grf_plot.hpp"
#include "hallux/cli/number_checks.hpp"
#include "hallux/controller/controller_cli.hpp"

namespace ft = hallux::fit_toe;
namespace grf = hallux::grf;
namespace cli = hallux::cli;

int main(int argc, char** argv) {
  CLI::App app{
      "Fits the toe spring of the simulated Atlas so its stance-phase ground reaction force\n"
      "(one foot, normalised by body weight and stance duration) matches a human profile:\n"
      "Ceres least squares over ln(stiffness) [and ln(damping)], bounded, with finite-difference\n"
      "derivatives whose walks run in parallel.  Human profile: the average stance of the GRF\n"
      "files given (OpenSim .mot or CSV, read as hallux-grf-profile reads them), or the built-in\n"
      "normal-walking reference when none is given.  Writes fit.txt, profiles.csv, fit.png and cost.png\n"
      "(gnuplot) to --out.  Exit codes: 0 fitted, 1 bad input, 2 the solver failed (the outputs are\n"
      "still written, with Ceres' message).",
      "hallux-fit-toe"};
  std::vector<std::string> files;
  std::string foot = "both", out_dir = "fit-toe", model = "toe";
  std::optional<double> mass;
  grf::GrfOptions gopt;
  ft::FitOptions fo;
  ft::ResidualOptions ro;
  ft::RobotStanceOptions so;
  int steps = 3, jobs = 0;
  bool forward = false, flat = false;
  std::optional<double> synthetic;
  app.add_option("files", files, "human GRF files (.mot/.sto/.csv); none: the built-in reference");
  app.add_option("--foot", foot, "human foot to average: left, right or both")->capture_default_str();
  app.add_option("--body-mass", mass, "human body mass, kg, for every file (else header / documented value)")
      ->check(cli::Positive);
  app.add_option("--samples", gopt.samples, "grid points over 0-100 % stance")
      ->capture_default_str()
      ->check(cli::WholeInRange(3, 10000));
  app.add_option("--model", model, "robot: toe, or a URDF with toe joints")->capture_default_str();
  app.add_option("--steps", steps,
                 "forward steps of the fit's walk (>= 3; the left stances between its "
                 "left swings are used)")
      ->capture_default_str()
      ->check(cli::WholeInRange(3, 20));
  app.add_option("--start-stiffness", fo.start.stiffness, "first guess, N m/rad")
      ->capture_default_str()
      ->check(cli::Positive);
  app.add_option("--start-damping", fo.start.damping, "first guess (or fixed value), N m s/rad")
      ->capture_default_str()
      ->check(cli::Positive);
  app.add_flag("--fit-damping", fo.fit_damping, "fit the damping too");
  app.add_option("--stiffness-min", fo.stiffness_min, "N m/rad")->capture_default_str()->check(cli::Positive);
  app.add_option("--stiffness-max", fo.stiffness_max, "N m/rad")->capture_default_str()->check(cli::Positive);
  app.add_option("--damping-min", fo.damping_min, "N m s/rad")->capture_default_str()->check(cli::Positive);
  app.add_option("--damping-max", fo.damping_max, "N m s/rad")->capture_default_str()->check(cli::Positive);
  app.add_option("--log-step", fo.log_step, "finite-difference step in ln(parameter)")
      ->capture_default_str()
      ->check(cli::InRange(1e-4, 2.0));
  app.add_flag("--forward", forward, "forward instead of central differences (half the walks per Jacobian)");
  app.add_option("--scan", fo.scan, "log-spaced stiffness grid evaluated first (0 = none); Ceres starts at its best")
      ->capture_default_str()
      ->check(cli::WholeInRange(0, 1000));
  app.add_option("--max-iterations", fo.max_iterations, "Ceres iterations")
      ->capture_default_str()
      ->check(cli::WholeInRange(0, 1000));
  app.add_option("--jobs", jobs, "walks at once (0 = cores)")->capture_default_str()->check(cli::WholeInRange(0, 256));
  app.add_option("--w-vertical", ro.w_vertical, "weight of the vertical profile")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--w-fore-aft", ro.w_fore_aft, "weight of the fore-aft profile")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--fall-penalty", ro.fall_penalty, "residual of a fallen walk, BW")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_option("--threshold", so.threshold_n, "robot contact threshold on the low-passed force, N")
      ->capture_default_str()
      ->check(cli::Positive);
  app.add_option("--synthetic-stiffness", synthetic,
                 "reference = the robot's own profile at this stiffness "
                 "(and --start-damping) instead of human data: a fit that must find it again")
      ->check(cli::Positive);
  app.add_option("--lowpass", so.lowpass_hz,
                 "zero-lag low-pass of the robot's GRF before stance search and "
                 "resampling, Hz (the human data get 20 Hz)")
      ->capture_default_str()
      ->check(cli::NonNegative);
  app.add_flag("--flat", flat, "also walk the flat-foot model and report its cost on the same reference");
  app.add_option("--out", out_dir, "output folder")->capture_default_str();
  hallux::controller::ControllerCli controller;
  hallux::controller::add_controller_options(app, controller);
  HALLUX_CLI_PARSE(app, argc, argv);
  fo.central = !forward;
  so.samples = gopt.samples;

  try {
    gopt.foot = grf::parse_foot(foot, "--foot");
    gopt.body_mass_kg = mass;
    if (hallux::controller::finish_controller_options(controller)) return 0;
    hallux::walk::WalkOptions walk;
    walk.model = model;
    walk.controller = controller.parameters;
    walk.gait.steps = steps;
    ft::validate(fo);
    const ft::SimulationSetup setup = ft::make_simulation_setup(walk, 0, so);
    if (synthetic && !files.empty()) throw grf::GrfError("give GRF files or --synthetic-stiffness, not both");
    const ft::HumanReference human = synthetic ? ft::synthetic_reference(setup, {*synthetic, fo.start.damping})
                                               : ft::load_human_reference(files, gopt);
    std::printf("reference: %s\n", human.description.c_str());
    std::printf("walk: %s model, %d steps, left stances in %.2f-%.2f s (%d expected), simulated to %.2f s\n",
                model.c_str(), steps, setup.stance.t_from, setup.stance.t_to, setup.stances_expected, setup.stop_time);
    ft::Evaluator evaluator(setup, human.profile, ro, jobs);
    std::printf("fit: %s, step %.3f in ln, %d walks at once\n",
                fo.central ? "central differences" : "forward differences", fo.log_step, evaluator.jobs());
    const ft::FitResult fit = ft::fit_toe_spring(evaluator, fo, &std::cout);

    std::optional<ft::Evaluated> flat_eval;
    if (flat) {
      hallux::walk::WalkOptions fw = walk;
      fw.model = "flat";
      ft::Evaluator fe(ft::make_simulation_setup(fw, 0, so), human.profile, ro, 1);
      flat_eval = fe.evaluate(fo.start);
      std::printf("flat feet: cost %.6g (%s)\n", flat_eval->cost, flat_eval->sim.message.c_str());
    }

    const std::optional<ft::Identifiability> id = ft::identifiability(fit);
    std::filesystem::create_directories(out_dir);
    ft::write_fit_report(out_dir, human, fit, id, flat_eval);
    std::printf("\nfitted: k %.2f N m/rad, b %.3f N m s/rad; cost %.6g -> %.6g (%s)\n%s\n%d walks in %.0f s wall\n",
                fit.fitted.stiffness, fit.fitted.damping, fit.at_start.cost, fit.at_fitted.cost,
                fit.termination.c_str(), fit.ceres_summary.c_str(), fit.simulations, fit.wall_s);
    if (id)
      std::printf("bounds: cost at k %.0f is %.2fx the fitted, at k %.0f %.2fx: %s (each must be >= %.2fx)\n",
                  id->lower_k, id->lower_ratio, id->upper_k, id->upper_ratio,
                  id->identified ? "the data pin k" : "the data do not pin k", ft::kIdentifiedCostRatio);
    std::printf("people's MTP quasi-stiffness scaled to Atlas: %.0f-%.0f N m/rad\n", ft::kHumanScaledStiffnessMin,
                ft::kHumanScaledStiffnessMax);
    if (!ft::gnuplot_available()) {
      std::fprintf(stderr, "gnuplot not found on PATH, so no fit.png (apt-get install -y gnuplot-nox)\n");
    } else {
      auto label = [](const char* what, const ft::Evaluated& e) {
        char l[120];
        std::snprintf(l, sizeof l, "robot, %s k=%.0f, cost %.3g%s", what, e.sim.spring.stiffness, e.cost,
                      e.sim.walked ? "" : " (fell: no profile)");
        return std::string(l);
      };
      std::vector<ft::Curve> curves{{label("start", fit.at_start), fit.at_start.sim.profile, "#1f77b4", 2},
                                    {label("fitted", fit.at_fitted), fit.at_fitted.sim.profile, "#d62728", 1}};
      if (flat_eval)
        curves.push_back({"robot, flat feet, cost " + std::to_string(flat_eval->cost).substr(0, 6),
                          flat_eval->sim.profile, "#2ca02c", 4});
      const std::string err = ft::plot_fit_png(out_dir + "/fit.png", human.profile, curves,
                                               "toe spring fit: " + human.description.substr(0, 60));
      if (!err.empty()) throw grf::GrfError("plotting " + out_dir + "/fit.png failed: " + err);
      if (!fit.scan.empty()) {
        const std::string cost_err = ft::plot_cost_png(out_dir + "/cost.png", fit, id);
        if (!cost_err.empty()) throw grf::GrfError("plotting " + out_dir + "/cost.png failed: " + cost_err);
      }
    }
    std::printf("wrote %s/fit.txt, profiles.csv, fit.png%s\n", out_dir.c_str(), fit.scan.empty() ? "" : ", cost.png");
    if (fit.solver_failed) {
      std::fprintf(stderr, "hallux-fit-toe: the solver failed: %s (the fitted values are not a fit; see %s/fit.txt)\n",
                   fit.termination.c_str(), out_dir.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hallux-fit-toe: %s\n", e.what());
    return 1;
  }
  return 0;
}
