#pragma once
// The one place where file axes become hallux axes.
//   OpenSim ground: x forward, y up, z to the right (right-handed).
//   hallux world:   x forward, y to the left, z up (right-handed).
// So ours = (x, -z, y) of OpenSim: a +90 deg rotation about x, not a mirror.
#include "grf/layout.hpp"

namespace hallux::grf {

struct Force {
  double x = 0, y = 0, z = 0;  // N, hallux frame
};

// (fore_aft, vertical, lateral) as read from the file's columns -> hallux frame.
// For UpAxis::y `lateral` is OpenSim z (right), for UpAxis::z it is our y (left).
Force to_hallux_frame(double fore_aft, double vertical, double lateral, UpAxis up);

}  // namespace hallux::grf
