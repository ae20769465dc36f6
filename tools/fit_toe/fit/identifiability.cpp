#include "fit/identifiability.hpp"

namespace hallux::fit_toe {

std::optional<Identifiability> identifiability(const FitResult& fit) {
  const Evaluated* lower = nullptr;
  const Evaluated* upper = nullptr;
  for (const Evaluated& e : fit.scan) {
    if (!e.sim.walked) continue;
    if (!lower || e.sim.spring.stiffness < lower->sim.spring.stiffness) lower = &e;
    if (!upper || e.sim.spring.stiffness > upper->sim.spring.stiffness) upper = &e;
  }
  const double fitted = fit.at_fitted.cost;
  if (!lower || lower == upper || !(fitted > 0.0) || !fit.at_fitted.sim.walked) return std::nullopt;
  Identifiability id;
  id.lower_k = lower->sim.spring.stiffness;
  id.lower_ratio = lower->cost / fitted;
  id.upper_k = upper->sim.spring.stiffness;
  id.upper_ratio = upper->cost / fitted;
  id.identified = id.lower_ratio >= kIdentifiedCostRatio && id.upper_ratio >= kIdentifiedCostRatio;
  return id;
}

}  // namespace hallux::fit_toe
