// The ICP reference: continuous when sampled at 1 ms, obeys
// xi_dot = omega (xi - r_cmp), keeps the CMP on the feet, ends at rest
// between the feet.
#include <gtest/gtest.h>

#include <algorithm>

#include "planner_test_support.hpp"

namespace hallux::planner {
namespace {

// The paper's gait has |xi_dot| up to 1.1 m/s and |xi_ddot| = omega |xi_dot -
// r_dot| up to about 7 m/s^2, so a continuous reference moves < 2 mm in xi and
// < 0.02 m/s in xi_dot per 1 ms; the trapezoid residual of a C1 reference is
// ~1e-6 m, and a jump shows in it at full size.
constexpr double kMaxXiStep = 2e-3;     // m per ms
constexpr double kMaxXiDotStep = 0.02;  // m/s per ms
constexpr double kMaxSeam = 1e-5;       // m

class IcpBothModels : public ::testing::TestWithParam<std::string> {};

TEST_P(IcpBothModels, ContinuousAtOneMillisecond) {
  const WalkingPlan plan = test::default_plan(GetParam());
  const test::Jumps j = test::max_jumps(plan, 0.0, plan.end_time() + 0.5);
  std::printf(
      "%s: largest 1 ms step: xi %.3g m (t %.3f s), xi_dot %.3g m/s (t %.3f s), cmp %.3g m; "
      "trapezoid residual %.3g m (t %.3f s)\n",
      GetParam().c_str(), j.xi, j.t_xi, j.xi_dot, j.t_xi_dot, j.cmp, j.seam, j.t_seam);
  EXPECT_LT(j.seam, kMaxSeam);
  EXPECT_LT(j.xi, kMaxXiStep);
  EXPECT_LT(j.xi_dot, kMaxXiDotStep);
  EXPECT_LT(j.cmp, 0.01);  // the CMP is continuous too (linear segments, C0)
}

TEST_P(IcpBothModels, NoSeamWhereThePreviewWindowMovesOn) {
  // Each transfer start switches to the next four-step window; the seam
  // connector makes that exact (the windows alone differ by ~5e-5 m).
  const WalkingPlan plan = test::default_plan(GetParam());
  for (const Phase& ph : plan.phases()) {
    if (ph.type != PhaseType::Transfer || ph.step == 0) continue;
    const IcpSample a = plan.sample(ph.t0 - 1e-9).icp, b = plan.sample(ph.t0).icp;
    EXPECT_LT((a.xi - b.xi).norm(), 1e-8) << "step " << ph.step;
    EXPECT_LT((a.xi_dot - b.xi_dot).norm(), 1e-7) << "step " << ph.step;
  }
}

TEST_P(IcpBothModels, EndsAtRestBetweenTheFeet) {
  const WalkingPlan plan = test::default_plan(GetParam());
  const auto& feet = plan.feet_before(static_cast<int>(plan.steps().size()));
  const Eigen::Vector2d middle = 0.5 * (feet[0].xy() + feet[1].xy());
  EXPECT_NEAR((plan.rest_point() - middle).norm(), 0.0, 1e-12);
  EXPECT_NEAR(middle.x(), 2.5 + test::standing(GetParam()).feet[0].position.x(), 1e-6);
  for (double t : {plan.end_time() - 1e-6, plan.end_time(), plan.end_time() + 2.0}) {
    const PlanSample s = plan.sample(t);
    EXPECT_LT((s.icp.xi - middle).norm(), 1e-6) << t;
    EXPECT_LT(s.icp.xi_dot.norm(), 1e-5) << t;
    EXPECT_LT((s.icp.cmp - middle).norm(), 1e-6) << t;
  }
  EXPECT_EQ(plan.sample(plan.end_time() + 0.1).support, kStanding);
}

TEST_P(IcpBothModels, SatisfiesTheIcpDynamics) {
  const WalkingPlan plan = test::default_plan(GetParam());
  const double omega = plan.setup().omega, h = 1e-6;
  double worst_reported = 0.0, worst_fd = 0.0;
  for (double t = 0.5; t < plan.end_time() + 0.3; t += 0.0037) {
    const PlanSample s = plan.sample(t);
    // The reported velocity is eq. 3 ...
    worst_reported = std::max(worst_reported, (s.icp.xi_dot - omega * (s.icp.xi - s.icp.cmp)).norm());
    // ... and it is the derivative of the reported position (central difference).
    const Eigen::Vector2d fd = (plan.sample(t + h).icp.xi - plan.sample(t - h).icp.xi) / (2 * h);
    worst_fd = std::max(worst_fd, (fd - omega * (s.icp.xi - s.icp.cmp)).norm());
  }
  std::printf("%s: |xi_dot - omega (xi - cmp)| <= %.2g (reported), %.2g m/s (finite difference)\n", GetParam().c_str(),
              worst_reported, worst_fd);
  EXPECT_LT(worst_reported, 1e-9);
  EXPECT_LT(worst_fd, 1e-5);  // central difference with h = 1 us: O(h^2 xi''') plus rounding
}

// Convex hull (monotone chain) and a point-in-hull test with a margin.
std::vector<Eigen::Vector2d> hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}
double inside_margin(const std::vector<Eigen::Vector2d>& h, const Eigen::Vector2d& q) {
  double m = 1e9;
  for (size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d a = h[i], b = h[(i + 1) % h.size()], e = (b - a).normalized();
    m = std::min(m, e.x() * (q - a).y() - e.y() * (q - a).x());  // > 0 left of the edge (inside, CCW)
  }
  return m;
}
std::vector<Eigen::Vector2d> polygon(const WalkingPlan& plan, const Foothold& f) {
  const FootCmpOffsets& c = plan.setup().cmp[f.side];
  const double w = c.sole_half_width;
  return {f.to_world({c.sole_back, -w}), f.to_world({c.sole_front, -w}), f.to_world({c.sole_front, w}),
          f.to_world({c.sole_back, w})};
}

TEST_P(IcpBothModels, CmpStaysInsideTheSupportPolygon) {
  const WalkingPlan plan = test::default_plan(GetParam());
  double worst = 1e9;
  for (double t = 0.0; t < plan.end_time() + 0.5; t += 1e-3) {
    const PlanSample s = plan.sample(t);
    std::vector<Eigen::Vector2d> pts;
    for (int side = 0; side < 2; ++side) {
      if (side == s.swing_side) continue;
      const auto p = polygon(plan, s.feet[side]);
      pts.insert(pts.end(), p.begin(), p.end());
    }
    worst = std::min(worst, inside_margin(hull(pts), s.icp.cmp));
  }
  std::printf("%s: CMP at least %.4f m inside the support polygon\n", GetParam().c_str(), worst);
  EXPECT_GT(worst, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Models, IcpBothModels, ::testing::Values("flat", "toe"));

TEST(Icp, SegmentClosedFormMatchesIntegration) {
  // One linear CMP segment: the backward closed form against a fine forward
  // Euler run started from its own initial ICP.
  const double omega = 3.0;
  const CmpSegment seg{0.0, 0.7, {0.1, -0.1}, {0.2, -0.1}};
  const IcpBackward icp({seg}, omega, Eigen::Vector2d(0.25, -0.05));
  Eigen::Vector2d xi = icp.at(0.0).xi;
  const int n = 700000;
  for (int i = 0; i < n; ++i) {
    const double t = 0.7 * i / n;
    xi += (0.7 / n) * omega * (xi - icp.at(t).cmp);
  }
  EXPECT_LT((xi - Eigen::Vector2d(0.25, -0.05)).norm(), 1e-5);
}

}  // namespace
}  // namespace hallux::planner
