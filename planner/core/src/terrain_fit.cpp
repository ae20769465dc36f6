#include "hallux/planner/terrain_fit.hpp"

#include <algorithm>
#include <cmath>

namespace hallux::planner {
namespace {
// Grown outline of a swinging sole: its spheres, and centimetres of tracking error.
constexpr double kMarginX = 0.02, kMarginY = 0.01;
constexpr int kSamples = 60;  // along the swing
}  // namespace

terrain::HeightRange ground_under(const terrain::Terrain& terrain, const Foothold& f, const FootCmpOffsets& sole) {
  return terrain.heights_under(f.xy(), f.yaw, sole.sole_back, sole.sole_front, sole.sole_half_width);
}

double clearing_swing_height(const terrain::Terrain& terrain, const Foothold& from, const Foothold& to, double height,
                             const FootCmpOffsets& sole, double sole_offset, double clearance, double max_height) {
  const double dyaw = std::remainder(to.yaw - from.yaw, 2.0 * M_PI);
  double h = height;
  for (int k = 1; k < kSamples; ++k) {
    const double u = static_cast<double>(k) / kSamples;
    const double u3 = u * u * u, w = 1.0 - u;
    const double s = u3 * (10.0 - 15.0 * u + 6.0 * u * u);  // as SwingTrajectory
    const double b = 64.0 * u3 * w * w * w;
    const Eigen::Vector3d p = from.position + s * (to.position - from.position);
    const terrain::HeightRange g =
        terrain.heights_under(p.head<2>(), from.yaw + s * dyaw, sole.sole_back - kMarginX, sole.sole_front + kMarginX,
                              sole.sole_half_width + kMarginY, 0.02);
    h = std::max(h, (g.high + sole_offset - p.z()) / b + clearance);
  }
  return std::min(h, max_height);
}

}  // namespace hallux::planner
