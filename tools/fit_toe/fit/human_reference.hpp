#pragma once
// The human profile to fit: the average of every stance in the given GRF
// files (hallux_grf), or the built-in normal-walking reference when no file
// is given (grf/reference.cpp: docs/human-grf.md, typical walking at 1.0-1.5 m/s).
#include <string>
#include <vector>

#include "fit/simulation.hpp"
#include "grf/load.hpp"

namespace hallux::fit_toe {

struct HumanReference {
  grf::Profile profile;
  std::string description;  // "N stances from M files" or the built-in's source
};

// Throws grf::GrfError for unreadable files, missing columns, no stance.
HumanReference load_human_reference(const std::vector<std::string>& files, const grf::GrfOptions& options);

// The robot's own profile at a known spring, as a reference the fit must
// recover (the synthetic test).  Throws std::runtime_error if that walk fails.
HumanReference synthetic_reference(const SimulationSetup& setup, const ToeSpring& spring);

}  // namespace hallux::fit_toe
