#include "hallux/controller/icp_feedback.hpp"

#include <cmath>

namespace hallux::controller {

IcpFeedbackResult icp_feedback(const Eigen::Vector3d& com, const Eigen::Vector3d& com_velocity,
                               const Eigen::Vector3d& L, double mass, double gravity, const IcpReference& ref,
                               const SupportPolygon& support, const IcpGains& gains) {
  IcpFeedbackResult r;
  const double z = std::max(com.z() - ref.ground_height, 0.1);
  r.omega = std::sqrt(gravity / z);
  const Eigen::Vector2d x = com.head<2>(), xd = com_velocity.head<2>();
  r.icp = x + xd / r.omega;
  r.cmp_unclamped = r.icp - ref.icp_velocity / r.omega + gains.k_icp * (r.icp - ref.icp);
  r.cmp = support.clamp(r.cmp_unclamped, gains.cmp_margin);
  // Linear inverted pendulum about the CMP: m xdd = m omega^2 (x - r_cmp).
  r.hdot_des.segment<2>(3) = mass * r.omega * r.omega * (x - r.cmp);
  r.hdot_des.head<3>() = -gains.k_angular * L;
  return r;
}

}  // namespace hallux::controller
