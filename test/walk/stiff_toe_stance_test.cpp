// The default toe spring is human-scaled (56 N m/rad, the top of the 22-56
// N m/rad that people's MTP quasi-stiffness gives at Atlas' mass); the
// Stance test walks it.  Here: a stiff toe (300 N m/rad, 5-10x people's)
// meets the same stance targets, and the toe-off bound's weight must fall
// with the stiffness below toe_off.limit_reference_stiffness: at the full
// weight the bound's damping demand on the fast-bending soft toe took the
// load off the leading foot, and the plant's force reached 1.68 BW when it
// came back.
#include <gtest/gtest.h>

#include <cstdio>

#include "stance_targets.hpp"

namespace hallux {
namespace {

constexpr double kStiffToe = 300.0;  // N m/rad

walk_report::StanceSummary toe_stance(const std::string& name, double stiffness,
                                      const controller::ControllerParameters& p) {
  walk::WalkOptions o;
  o.model = "toe";
  o.plant.toe_stiffness = stiffness;
  o.controller = p;
  return test::logged_walk_stance(name, o);
}

TEST(ToeStiffness, AStiffToeMeetsTheStanceTargets) {
  const walk_report::StanceSummary s = toe_stance("stiff-toe", kStiffToe, controller::ControllerParameters{});
  test::expect_stance_targets(s, "toe at 300 N m/rad");
  std::printf("[ measured ] %g N m/rad: largest raw vertical force %.2f BW, RMS from people %.3f BW\n", kStiffToe,
              s.max_raw_bw, s.rms_vertical_bw);
}

TEST(ToeStiffness, TheFullBoundWeightSpikesTheLeadingFootOfASoftToe) {
  controller::ControllerParameters p;
  p.toe_off.limit_reference_stiffness = 0.0;  // the bound's weight as tuned at 300 N m/rad
  const walk_report::StanceSummary s = toe_stance("soft-toe-full-bound", plant::PlantOptions{}.toe_stiffness, p);
  EXPECT_GT(s.max_raw_bw, 1.6) << "largest raw vertical force with the bound at its full weight, BW";
  std::printf("[ measured ] the bound at its full weight: largest raw vertical force %.2f BW\n", s.max_raw_bw);
}

}  // namespace
}  // namespace hallux
