#pragma once
// The characteristic points of a walking stance, picked exactly as in
// docs/human-grf.md so our numbers compare with the documented ones:
// F1 = max vertical in 0-50 %, F2 = max in 50-100 %, valley = min between them,
// peak braking = min fore-aft in 0-60 %, peak propulsive = max in 40-100 %,
// crossover = last braking->propulsive sign change between those two peaks.
#include <vector>

namespace hallux::grf {

struct Point {
  double value = 0;    // BW
  double percent = 0;  // % stance
};

struct Characteristics {
  Point f1, valley, f2, braking, propulsive;
  double crossover_percent = 0;
};

// percent, vertical and fore_aft have the same size (>= 3), percent spans 0-100.
Characteristics characteristics(const std::vector<double>& percent, const std::vector<double>& vertical,
                                const std::vector<double>& fore_aft);

}  // namespace hallux::grf
