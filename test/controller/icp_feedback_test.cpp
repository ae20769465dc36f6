// ICP feedback: the pendulum's height is the CoM's above the ground the feet
// stand on, and the desired CMP and momentum rate follow the ICP error.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hallux/controller/icp_feedback.hpp"

namespace hallux::controller {
namespace {

constexpr double kGravity = 9.81, kMass = 150.0;

SupportPolygon square(double half, double centre_x) {
  SupportPolygon s;
  s.set(std::vector<Eigen::Vector2d>{
      {centre_x - half, -half}, {centre_x + half, -half}, {centre_x + half, half}, {centre_x - half, half}});
  return s;
}

TEST(IcpFeedback, PendulumHeightIsAboveTheGroundTheFeetStandOn) {
  IcpReference ref;
  ref.ground_height = 0.15;  // on a block
  const IcpFeedbackResult r = icp_feedback(Eigen::Vector3d(0, 0, 1.22), Eigen::Vector3d(0.3, 0, 0),
                                           Eigen::Vector3d::Zero(), kMass, kGravity, ref, square(1.0, 0.0), {});
  EXPECT_NEAR(r.omega, std::sqrt(kGravity / 1.07), 1e-12);
  EXPECT_NEAR(r.icp.x(), 0.3 / r.omega, 1e-12);
}

TEST(IcpFeedback, LaggingIcpPutsTheCmpBehindAndPushesForward) {
  IcpReference ref;
  ref.icp = Eigen::Vector2d(0.05, 0.0);  // the reference ICP is 5 cm ahead of the CoM at rest
  IcpGains gains;
  gains.k_icp = 2.0;
  const IcpFeedbackResult r = icp_feedback(Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                           kMass, kGravity, ref, square(0.5, 0.0), gains);
  EXPECT_NEAR(r.cmp.x(), -0.10, 1e-12);                             // xi + k (xi - xi_ref) = 0 + 2 (0 - 0.05)
  EXPECT_NEAR(r.hdot_des[3], kMass * kGravity / 1.0 * 0.10, 1e-9);  // m omega^2 (x - r_cmp): forward
  // The CMP is kept inside the support, near its rear edge.
  const IcpFeedbackResult clamped =
      icp_feedback(Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kMass, kGravity, ref,
                   square(0.05, 0.0), gains);
  EXPECT_NEAR(clamped.cmp_unclamped.x(), -0.10, 1e-12);
  EXPECT_GT(clamped.cmp.x(), -0.05);
  EXPECT_LT(clamped.cmp.x(), -0.05 + 2.0 * gains.cmp_margin);
}

}  // namespace
}  // namespace hallux::controller
