#pragma once
// Reading one GRF file into BW- and stance-normalised stances: the library's
// front door.  Steps: table -> layout -> body mass -> checks -> low-pass ->
// stance search -> per-stance resampling onto the % stance grid.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "grf/layout.hpp"
#include "grf/profile.hpp"
#include "grf/stance.hpp"

namespace hallux::grf {

// Which way the file's +x points relative to walking.
enum class ForeAftSign {
  plus_x,         // +x is the direction of progression (true for every shared file)
  minus_x,        // walking towards -x
  braking_first,  // per stance: flip if the first 30 % of stance is not braking
};

struct GrfOptions {
  Foot foot = Foot::both;
  std::optional<double> body_mass_kg;  // overrides header and known-trial table
  StanceOptions stance;
  double lowpass_hz = 20.0;   // 0 = raw; 20 Hz = documented method
  std::size_t samples = 101;  // grid points over 0-100 % stance
  double force_scale = 1.0;   // file unit -> N (e.g. 1000 for kN)
  ForeAftSign fore_aft = ForeAftSign::plus_x;
  ColumnOptions columns;
  std::vector<Foot> plate_feet;  // feet on plates 1, 2, ...; overrides known trials
};

struct GrfTrial {
  std::string path;
  std::string layout;  // Layout::name
  double body_mass_kg = 0;
  std::string mass_source;  // "option", "file header", or the documented source
  double sample_hz = 0;
  std::vector<Stance> stances;  // in channel order, then time
};

// Throws GrfError (one sentence: file, column, fix) for a missing file,
// missing columns, an undeterminable body mass, implausible units or axes,
// and for a file with no complete stance on the selected foot.
GrfTrial load_grf(const std::string& path, const GrfOptions& opt = {});

// Body mass written in a header line such as "body_mass_kg=72.6" or
// "# mass: 72.6"; nullopt if none.
std::optional<double> header_body_mass(const std::vector<std::string>& header);

}  // namespace hallux::grf
