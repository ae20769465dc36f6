#include "fit_report.hpp"

#include <fstream>
#include <stdexcept>

namespace hallux::fit_toe {
namespace {

std::ofstream open(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path + "; check the folder is writable");
  f.precision(8);
  return f;
}

}  // namespace

void write_fit_report(const std::string& dir, const HumanReference& human, const FitResult& fit,
                      const std::optional<Identifiability>& id, const std::optional<Evaluated>& flat) {
  std::ofstream t = open(dir + "/fit.txt");
  t << "reference: " << human.description << "\n"
    << "start_stiffness: " << fit.start.stiffness << "\nstart_damping: " << fit.start.damping << "\n"
    << "start_cost: " << fit.at_start.cost << "\nstart_walk: " << fit.at_start.sim.message << "\n"
    << "fitted_stiffness: " << fit.fitted.stiffness << "\nfitted_damping: " << fit.fitted.damping << "\n"
    << "fitted_cost: " << fit.at_fitted.cost << "\nfitted_walk: " << fit.at_fitted.sim.message << "\n";
  if (flat) t << "flat_cost: " << flat->cost << "\nflat_walk: " << flat->sim.message << "\n";
  t << "iterations: " << fit.iterations.size() << "\nsimulations: " << fit.simulations << "\nwall_s: " << fit.wall_s
    << "\nceres: " << fit.ceres_summary << "\ntermination: " << fit.termination << "\n";
  for (const Evaluated& e : fit.scan) t << "scan: k " << e.sim.spring.stiffness << " cost " << e.cost << "\n";
  if (fit.refined) t << "refined: k " << fit.refined->sim.spring.stiffness << " cost " << fit.refined->cost << "\n";
  if (id) {
    t << "bound_cost_ratio: k " << id->lower_k << " " << id->lower_ratio << " k " << id->upper_k << " "
      << id->upper_ratio << " (each must be >= " << kIdentifiedCostRatio << ")\n"
      << "identified: " << (id->identified ? "yes" : "no") << "\n";
  } else {
    t << "identified: unknown (the scan has fewer than two walks)\n";
  }
  t << "human_scaled_stiffness: " << kHumanScaledStiffnessMin << " " << kHumanScaledStiffnessMax << "\n";

  std::ofstream c = open(dir + "/profiles.csv");
  c << "percent,human_vertical,human_fore_aft,start_vertical,start_fore_aft,fitted_vertical,fitted_fore_aft,"
       "flat_vertical,flat_fore_aft\n";
  const grf::Profile& h = human.profile;
  auto cols = [&](const Evaluated* e, std::size_t i) {
    if (!e || e->sim.profile.percent.size() != h.percent.size()) return std::string(",,");
    return "," + std::to_string(e->sim.profile.vertical_mean[i]) + "," +
           std::to_string(e->sim.profile.fore_aft_mean[i]);
  };
  for (std::size_t i = 0; i < h.percent.size(); ++i)
    c << h.percent[i] << ',' << h.vertical_mean[i] << ',' << h.fore_aft_mean[i] << cols(&fit.at_start, i)
      << cols(&fit.at_fitted, i) << cols(flat ? &*flat : nullptr, i) << '\n';
}

}  // namespace hallux::fit_toe
