#include "grf/frame.hpp"

namespace hallux::grf {

Force to_hallux_frame(double fore_aft, double vertical, double lateral, UpAxis up) {
  if (up == UpAxis::y) return {fore_aft, -lateral, vertical};
  return {fore_aft, lateral, vertical};
}

}  // namespace hallux::grf
