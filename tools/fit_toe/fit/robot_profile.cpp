#include "fit/robot_profile.hpp"

namespace hallux::fit_toe {

std::vector<grf::Stance> robot_stances(const std::vector<walk::TickRecord>& records, int side, double body_weight_n,
                                       const RobotStanceOptions& o) {
  std::vector<double> t, fz, fx;
  t.reserve(records.size());
  for (const walk::TickRecord& r : records) {
    const Eigen::Vector3d f = r.grf(side);
    t.push_back(r.t);
    fx.push_back(f.x());
    fz.push_back(f.z());
  }
  std::vector<grf::Stance> out;
  for (grf::ForceStance& s : grf::stances_from_forces(t, fz, fx, body_weight_n, o)) {
    s.profile.channel = side == 0 ? "left" : "right";
    s.profile.foot = side == 0 ? grf::Foot::left : grf::Foot::right;
    out.push_back(std::move(s.profile));
  }
  return out;
}

}  // namespace hallux::fit_toe
