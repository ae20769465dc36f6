#pragma once
// Synthetic GRF recordings with known answers: half-sine vertical stances
// (peak `peak_bw` BW) and a full-sine fore-aft force (braking then propulsion).
#include <string>
#include <vector>

namespace hallux::grf::test {

struct SyntheticStance {
  double t0, duration;  // s; the force is > 0 on (t0, t0 + duration)
  double peak_bw = 1.2;
  double fore_aft_bw = 0.2;  // amplitude of -sin(2 pi s): braking first
};

struct Synthetic {
  double mass_kg = 70.0;
  double rate_hz = 1000.0;
  double length_s = 3.0;
  std::vector<SyntheticStance> stances;
};

// Vertical and fore-aft force in N at time t.
double synthetic_vertical(const Synthetic& s, double t);
double synthetic_fore_aft(const Synthetic& s, double t);
// Duration above `threshold_n` of a half sine of the given peak (N).
double above_threshold(double duration, double peak_n, double threshold_n);

// CSV in the hallux frame (time,fx,fy,fz, z up); `header` lines are written
// first as "# ..." comments.
std::string write_csv(const std::string& name, const Synthetic& s, const std::vector<std::string>& header = {});
// OpenSim .mot, y up, per-foot columns ground_force_r_* (l_* stays zero).
std::string write_mot(const std::string& name, const Synthetic& s, const std::vector<std::string>& header = {});
// Any text, for the malformed-file cases.
std::string write_text(const std::string& name, const std::string& text);

}  // namespace hallux::grf::test
