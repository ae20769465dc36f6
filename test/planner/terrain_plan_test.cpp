// The plan on terrain: footholds at the height of the ground under their
// soles, swings whose soles clear every edge on the way, and flat ground
// giving exactly the plan of no terrain.
#include <gtest/gtest.h>

#include <sstream>

#include "hallux/planner/terrain_fit.hpp"
#include "hallux/terrain/terrain_spec.hpp"
#include "planner_test_support.hpp"

namespace hallux::planner {
namespace {

// Lowest height of the swinging sole above the highest ground under its
// outline over the swing of `step` (sampled every ms), and that at mid-swing.
struct Clearance {
  double lowest = 1e9, at_middle = 0.0;
};
Clearance swing_clearance(const WalkingPlan& plan, const terrain::Terrain& t, int step, double sole_offset) {
  const Phase& ph = plan.phases()[2 * step + 1];
  const FootCmpOffsets& sole = plan.setup().cmp[plan.steps()[step].foothold.side];
  Clearance c;
  for (double time = ph.t0 + 0.02; time < ph.t1 - 0.02; time += 1e-3) {
    const PlanSample s = plan.sample(time);
    const double yaw = 2.0 * std::atan2(s.swing.orientation.z(), s.swing.orientation.w());
    const double ground =
        t.heights_under(s.swing.position.head<2>(), yaw, sole.sole_back, sole.sole_front, sole.sole_half_width).high;
    const double above = s.swing.position.z() - sole_offset - ground;
    c.lowest = std::min(c.lowest, above);
    if (std::abs(time - 0.5 * (ph.t0 + ph.t1)) < 0.5e-3) c.at_middle = above;
  }
  return c;
}

double sole_offset(const WalkingPlan& plan) { return plan.feet_before(0)[0].position.z(); }

TEST(TerrainPlan, FootholdsStandOnTheGroundUnderThem) {
  for (double h : {0.15, -0.15}) {
    SCOPED_TRACE(h);
    const terrain::Terrain t = terrain::step_terrain(1.25, h);
    const WalkingPlan plan = test::default_plan("toe", {}, t);
    const double z0 = sole_offset(plan);
    for (const Footstep& s : plan.steps()) {
      const double expected = s.foothold.position.x() > 1.25 ? h : 0.0;
      EXPECT_NEAR(s.foothold.position.z(), z0 + expected, 1e-12) << s.foothold.position.x();
    }
    EXPECT_TRUE(plan.terrain_notes().empty()) << plan.terrain_notes().front();
    // The CoM height reference follows the ground under the feet.
    EXPECT_NEAR(plan.sample(plan.end_time() + 0.1).ground_height, h, 1e-12);
    EXPECT_EQ(plan.sample(0.5).ground_height, 0.0);
  }
}

TEST(TerrainPlan, SwingsClearTheEdge) {
  for (double h : {0.15, -0.15, 0.3}) {
    SCOPED_TRACE(h);
    const terrain::Terrain t = terrain::step_terrain(1.25, h);
    const WalkingPlan plan = test::default_plan("toe", {}, t);
    for (int k = 0; k < static_cast<int>(plan.steps().size()); ++k) {
      const Clearance c = swing_clearance(plan, t, k, sole_offset(plan));
      EXPECT_GT(c.lowest, -1e-3) << "step " << k << ": the sole dips into the ground";
      EXPECT_GT(c.at_middle, plan.setup().swing_clearance - 1e-3) << "step " << k;
    }
  }
  // A 0.3 m block needs a higher apex than the 0.15 m asked for; flat swings keep it.
  const WalkingPlan high = test::default_plan("toe", {}, terrain::step_terrain(1.25, 0.3));
  double highest = 0.0;
  for (const Footstep& s : high.steps()) highest = std::max(highest, s.swing_height);
  EXPECT_GT(highest, 0.2);
  EXPECT_EQ(high.steps()[0].swing_height, 0.15);
}

TEST(TerrainPlan, SoleAcrossAnEdgeIsNoted) {
  const WalkingPlan plan = test::default_plan("toe", {}, terrain::step_terrain(1.0, 0.15));
  ASSERT_EQ(plan.terrain_notes().size(), 1u);
  EXPECT_NE(plan.terrain_notes()[0].find("step 1 (right foot"), std::string::npos) << plan.terrain_notes()[0];
  EXPECT_NE(plan.terrain_notes()[0].find("across a terrain edge"), std::string::npos);
}

TEST(TerrainPlan, FlatTerrainIsThePlanWithoutTerrain) {
  const WalkingPlan none = test::default_plan("toe");
  std::istringstream far("10 11 5 6 0.2\n");  // a box nowhere near the walk
  const WalkingPlan with_box = test::default_plan("toe", {}, terrain::read_terrain(far, "far.terrain"));
  ASSERT_EQ(none.steps().size(), with_box.steps().size());
  for (size_t k = 0; k < none.steps().size(); ++k) {
    EXPECT_NEAR((none.steps()[k].foothold.position - with_box.steps()[k].foothold.position).norm(), 0.0, 1e-12);
    EXPECT_EQ(none.steps()[k].swing_height, with_box.steps()[k].swing_height);
  }
  for (double t = 0.0; t < none.end_time(); t += 0.01) {
    EXPECT_LT((none.sample(t).icp.xi - with_box.sample(t).icp.xi).norm(), 1e-12) << t;
    EXPECT_LT((none.sample(t).swing.position - with_box.sample(t).swing.position).norm(), 1e-12) << t;
  }
}

}  // namespace
}  // namespace hallux::planner
