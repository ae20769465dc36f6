// The toe walk is repeatable: a change of a gain far below anything a user
// could mean (k_icp by 1e-9, relative) gives the same walk.  Until the foot
// contact had stiction and the toe rates an implicit step, such a change
// decided between "completed" and "fell" (the toe fit's cost was noise);
// this is what the fit's derivatives rely on.
#include <gtest/gtest.h>

#include "hallux/walk/walk_runner.hpp"

namespace hallux {
namespace {

walk::WalkResult toe_walk(double k_icp_scale) {
  walk::WalkOptions o;
  o.model = "toe";
  o.record_ticks = false;
  o.controller.balance.walking.k_icp *= k_icp_scale;
  return walk::run_walk(o);
}

TEST(RepeatableWalk, ToeWalkIgnoresARoundOffSizedChangeOfAGain) {
  const walk::WalkResult a = toe_walk(1.0), b = toe_walk(1.0 + 1e-9);
  ASSERT_STREQ(walk::to_string(a.end), "completed") << a.message;
  ASSERT_STREQ(walk::to_string(b.end), "completed") << b.message;
  for (int side = 0; side < 2; ++side)
    EXPECT_LT((a.feet[side].xy() - b.feet[side].xy()).norm(), 0.005) << "side " << side;
  EXPECT_LT((a.base.translation() - b.base.translation()).norm(), 0.005);
}

}  // namespace
}  // namespace hallux
