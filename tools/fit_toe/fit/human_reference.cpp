#include "fit/human_reference.hpp"

#include <cmath>
#include <stdexcept>

#include "grf/reference.hpp"

namespace hallux::fit_toe {

HumanReference load_human_reference(const std::vector<std::string>& files, const grf::GrfOptions& options) {
  HumanReference h;
  if (files.empty()) {
    h.profile = grf::reference_normal_walking(options.samples);
    h.description =
        "built-in normal walking (docs/human-grf.md, 1.0-1.5 m/s: F1 1.10 BW @ 25 %, valley 0.75 @ 48 %, "
        "F2 1.17 @ 78 %, braking -0.18 @ 18 %, propulsive 0.20 @ 87 %)";
    return h;
  }
  std::vector<grf::Stance> all;
  for (const std::string& f : files) {
    const grf::GrfTrial t = grf::load_grf(f, options);
    all.insert(all.end(), t.stances.begin(), t.stances.end());
  }
  h.profile = grf::average(all);
  h.description = std::to_string(all.size()) + " stances from " + std::to_string(files.size()) + " file(s)";
  return h;
}

HumanReference synthetic_reference(const SimulationSetup& setup, const ToeSpring& spring) {
  // Through exp(ln k), as the fit's parameters are, so the exact spring is reachable.
  ToeSpring s{std::exp(std::log(spring.stiffness)), spring.damping};
  const Simulation sim = simulate(setup, s);
  if (!sim.walked)
    throw std::runtime_error("the synthetic reference walk (k " + std::to_string(spring.stiffness) +
                             " N m/rad) did not give a stance: " + sim.message);
  HumanReference h;
  h.profile = sim.profile;
  h.description = "synthetic: the robot itself at k " + std::to_string(spring.stiffness) + " N m/rad, b " +
                  std::to_string(spring.damping) + " N m s/rad";
  return h;
}

}  // namespace hallux::fit_toe
