#pragma once
// What every walk test asks of a walk that should complete.

#include <gtest/gtest.h>

#include <string>

#include "hallux/walk/walk_result.hpp"

namespace hallux::test {

constexpr double kFinalTolerance = 0.05;  // m a foot may end from its planned final foothold, as the paper's walk

// Completed, ran at least a second past the plan's end, each foot within
// kFinalTolerance of its planned final foothold, and the pelvis more than
// 0.7 m above `ground` (the level the walk ends on) at the end.  Fatal
// failures: call through ASSERT_NO_FATAL_FAILURE.
inline void expect_completed_where_planned(const walk::WalkResult& r, const std::string& model, double ground = 0.0) {
  ASSERT_STREQ(walk::to_string(r.end), "completed") << model << ": " << r.message;
  EXPECT_GE(r.end_time, r.plan_end_time + 1.0) << model << ": ran past the plan's end";
  for (int side = 0; side < 2; ++side)
    EXPECT_LT(r.foot_error(side), kFinalTolerance) << model << " side " << side << ": " << r.message;
  EXPECT_GT(r.base.translation().z() - ground, 0.7) << model << ": standing at the end";
}

}  // namespace hallux::test
