#pragma once
// Whether a fit pinned the toe stiffness: the cost at both ends of the
// scanned range must stand well above the fitted cost, else the data leave
// the stiffness free (or pin it only at a bound of the range).
#include <optional>

#include "fit/fit.hpp"

namespace hallux::fit_toe {

// People's MTP quasi-stiffness, 0.15-0.37 N m/rad/kg (Kim et al. 2012, peak
// MTP moment 0.13 N m/kg at pre-swing; Bojsen-Moller 1979, toe dorsiflexion
// at push-off), at Atlas' 147.7 kg.
constexpr double kHumanScaledStiffnessMin = 22.0, kHumanScaledStiffnessMax = 56.0;  // N m/rad

// The cost at a bound must be at least this multiple of the fitted cost.
constexpr double kIdentifiedCostRatio = 1.25;

// Each end of the scan: its stiffness and its cost over the fitted cost.
struct Identifiability {
  double lower_k = 0.0, lower_ratio = 0.0;  // the scan's softest walked row
  double upper_k = 0.0, upper_ratio = 0.0;  // ... and stiffest
  bool identified = false;                  // both ratios >= kIdentifiedCostRatio
};

// From the scan's rows (walks that fell do not count); empty without two
// walked rows or without a fitted cost above zero.
std::optional<Identifiability> identifiability(const FitResult& fit);

}  // namespace hallux::fit_toe
