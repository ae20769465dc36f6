#pragma once
// Stance phases = contiguous runs of vertical force above a threshold.
#include <cstddef>
#include <vector>

namespace hallux::grf {

struct StanceOptions {
  double threshold_n = 20.0;     // contact when vertical force > this (docs/human-grf.md)
  double min_duration_s = 0.25;  // shorter runs are taps or noise
  double max_duration_s = 2.0;   // longer ones are standing, not walking
};

struct StanceWindow {
  std::size_t first = 0, last = 0;  // first and last sample above the threshold
  double t_on = 0, t_off = 0;       // threshold crossings, linearly interpolated
  double duration() const { return t_off - t_on; }
};

struct StanceSearch {
  std::vector<StanceWindow> stances;  // complete, within the duration limits
  double max_force_n = 0;             // largest vertical force seen (for error messages)
  std::size_t partial = 0;            // runs cut by the file's start or end
  std::size_t out_of_range = 0;       // complete runs rejected by duration
};

// Only complete stances count: a run touching the first or last sample is cut
// off by the recording and would be mis-normalised.
StanceSearch find_stances(const std::vector<double>& time, const std::vector<double>& vertical,
                          const StanceOptions& opt);

}  // namespace hallux::grf
