// The paper's walk seen as a gait lab sees it (hallux-walk-report's stance
// numbers, every clean stance of both feet): the load is handed over in
// double support, so a foot leaves the ground unloaded; the vertical force
// has its second hump; the fore-aft force brakes early in stance and
// propels late, as people's does (docs/human-grf.md).
#include <gtest/gtest.h>

#include <string>

#include "stance_targets.hpp"

namespace hallux {
namespace {

class Stance : public ::testing::TestWithParam<std::string> {};

TEST_P(Stance, LoadHandedOverBrakingThenPropulsion) {
  walk::WalkOptions o;
  o.model = GetParam();
  test::expect_stance_targets(test::logged_walk_stance("stance-" + o.model, o), o.model);
}

INSTANTIATE_TEST_SUITE_P(Models, Stance, ::testing::Values("toe", "flat"));

}  // namespace
}  // namespace hallux
