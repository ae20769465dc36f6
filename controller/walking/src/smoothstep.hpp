#pragma once
// The walking layer's blend: 0 below 0, 1 above 1, 3x^2 - 2x^3 between
// (zero slope at both ends, so a weight or bound blended by it starts and
// ends without a kink).
#include <algorithm>

namespace hallux::controller {

inline double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace hallux::controller
