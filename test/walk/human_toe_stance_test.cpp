// The toe model with a human-scaled toe spring (56 N m/rad, the top of the
// 22-56 N m/rad that people's MTP quasi-stiffness gives at Atlas' mass,
// docs/RESULTS.md) walks the paper's gait with the stance targets the
// default spring meets.  The toe-off bound's weight falls with the
// stiffness below toe_off.limit_reference_stiffness: at the full weight the
// bound's damping demand on the fast-bending soft toe took the load off the
// leading foot, and the plant's force reached 1.68 BW when it came back.
#include <gtest/gtest.h>

#include <cstdio>

#include "stance_targets.hpp"

namespace hallux {
namespace {

constexpr double kHumanScaledToe = 56.0;  // N m/rad

walk_report::StanceSummary human_toe_stance(const std::string& name, const controller::ControllerParameters& p) {
  walk::WalkOptions o;
  o.model = "toe";
  o.plant.toe_stiffness = kHumanScaledToe;
  o.controller = p;
  return test::logged_walk_stance(name, o);
}

TEST(HumanScaledToe, PaperWalkMeetsTheStanceTargets) {
  const walk_report::StanceSummary s = human_toe_stance("human-toe", controller::ControllerParameters{});
  test::expect_stance_targets(s, "toe at 56 N m/rad");
  std::printf("[ measured ] %g N m/rad: largest raw vertical force %.2f BW, RMS from people %.3f BW\n", kHumanScaledToe,
              s.max_raw_bw, s.rms_vertical_bw);
}

TEST(HumanScaledToe, TheFullBoundWeightSpikesTheLeadingFoot) {
  controller::ControllerParameters p;
  p.toe_off.limit_reference_stiffness = 0.0;  // the bound's weight as tuned at 300 N m/rad
  const walk_report::StanceSummary s = human_toe_stance("human-toe-full-bound", p);
  EXPECT_GT(s.max_raw_bw, 1.6) << "largest raw vertical force with the bound at its full weight, BW";
  std::printf("[ measured ] the bound at its full weight: largest raw vertical force %.2f BW\n", s.max_raw_bw);
}

}  // namespace
}  // namespace hallux
