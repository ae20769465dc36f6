#pragma once
// Facts about the human trials of docs/human-grf.md that their .mot files do not carry:
// body mass (no header states one) and, for force-plate files, which foot
// hit which plate.  Values are those documented in
// docs/human-grf.md; the file itself stays the only input.
#include <optional>
#include <string>
#include <vector>

#include "grf/layout.hpp"

namespace hallux::grf {

struct KnownTrial {
  double body_mass_kg = 0;
  std::string mass_source;       // where the mass was stated
  std::vector<Foot> plate_feet;  // plates 1, 2, ...; empty for per-foot layouts
};

// Looks the trial up by file name (directory and extension ignored).  Both the
// shared copies' names and the names in their source repositories are known.
std::optional<KnownTrial> find_known_trial(const std::string& path);

}  // namespace hallux::grf
