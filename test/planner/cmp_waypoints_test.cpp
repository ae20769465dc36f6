// CMP way-points where the paper puts them (Fig. 1): entry at the centre of the
// sole without the toe link, exit at the toe joint axis, on the centre line;
// the flat foot gets the same places on its sole.
#include <gtest/gtest.h>

#include "hallux/planner/cmp_waypoints.hpp"
#include "planner_test_support.hpp"

namespace hallux::planner {
namespace {

// The sole box of a link (foot frame when the link is the foot).
const model::Geometry& sole(const model::RobotModel& m, int link) {
  for (const auto& g : m.links[link].collisions)
    if (g.name == "sole") return g;
  throw std::runtime_error("no sole box");
}

TEST(CmpWaypoints, ToeModelEntryAtHeelSoleCentreExitOnToeAxis) {
  const model::RobotModel& m = test::standing("toe").model;
  ASSERT_TRUE(m.has_toes());
  for (int side = 0; side < 2; ++side) {
    const FootCmpOffsets c = compute_cmp_offsets(m, side, 0.25);
    const model::Geometry& heel = sole(m, m.foot_link[side]);
    const double sole_z = heel.origin.translation().z() - 0.5 * heel.size.z();
    // Entry: the geometric centre of the heel part's sole (its box centre), on the ground.
    EXPECT_NEAR(c.entry_in_foot.x(), heel.origin.translation().x(), 1e-9);
    EXPECT_NEAR(c.entry_in_foot.z(), sole_z, 1e-9);
    // Exit: the toe joint axis projected straight down onto the sole plane.
    const model::Joint& toe = m.joints[m.toe_joint[side]];
    EXPECT_NEAR(c.exit_in_foot.x(), toe.origin.translation().x(), 1e-9);
    EXPECT_NEAR(c.exit_in_foot.z(), sole_z, 1e-9);
    // Both on the centre line, entry behind exit, both inside the contact polygon.
    EXPECT_EQ(c.entry.y(), 0.0);
    EXPECT_EQ(c.exit.y(), 0.0);
    EXPECT_LT(c.entry.x(), c.exit.x());
    EXPECT_GT(c.entry.x(), c.sole_back);
    EXPECT_LT(c.exit.x(), c.sole_front);
  }
  const FootCmpOffsets c = compute_cmp_offsets(m, 0, 0.25);
  std::printf("toe model, left foot frame: entry x %.5f, exit x %.5f, z %.5f m\n", c.entry_in_foot.x(),
              c.exit_in_foot.x(), c.exit_in_foot.z());
}

TEST(CmpWaypoints, FlatFootGetsTheSamePlacesOnItsSole) {
  const model::RobotModel& flat = test::standing("flat").model;
  const model::RobotModel& toe = test::standing("toe").model;
  ASSERT_FALSE(flat.has_toes());
  for (int side = 0; side < 2; ++side) {
    const FootCmpOffsets f = compute_cmp_offsets(flat, side, 0.25), t = compute_cmp_offsets(toe, side, 0.25);
    // The toe model's split is 25 % of the same sole box: same points in the foot frame.
    EXPECT_NEAR((f.entry_in_foot - t.entry_in_foot).head<2>().norm(), 0.0, 1e-6);
    EXPECT_NEAR(f.exit_in_foot.x(), t.exit_in_foot.x(), 1e-6);
    EXPECT_NEAR(f.entry_in_foot.z(), t.entry_in_foot.z(), 1e-9);
    EXPECT_LT(f.entry.x(), f.exit.x());
    EXPECT_LT(f.exit.x(), f.sole_front);
    // Exit three quarters along the flat sole box.
    const model::Geometry& box = sole(flat, flat.foot_link[side]);
    const double x0 = box.origin.translation().x() - 0.5 * box.size.x();
    EXPECT_NEAR(f.exit_in_foot.x(), x0 + 0.75 * box.size.x(), 1e-9);
  }
}

TEST(CmpWaypoints, WorldWayPointsFollowTheFootholdYaw) {
  const WalkingPlan plan = test::default_plan("toe");
  Foothold f = plan.steps()[0].foothold;
  f.yaw = M_PI / 2;
  const Eigen::Vector2d d = plan.exit_cmp(f) - plan.entry_cmp(f);
  EXPECT_NEAR(d.x(), 0.0, 1e-12);
  EXPECT_GT(d.y(), 0.05);  // forward is +y now
}

}  // namespace
}  // namespace hallux::planner
