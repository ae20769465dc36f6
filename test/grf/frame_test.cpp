// The OpenSim -> hallux axis change is a rotation (x kept, y up -> z up,
// OpenSim z right -> our -y), not a mirror.
#include <gtest/gtest.h>

#include "grf/frame.hpp"

namespace hallux::grf {
namespace {

TEST(GrfFrame, OpenSimYUpBecomesZUp) {
  const Force f = to_hallux_frame(1.0, 2.0, 3.0, UpAxis::y);  // x fwd, y up, z right
  EXPECT_DOUBLE_EQ(f.x, 1.0);
  EXPECT_DOUBLE_EQ(f.z, 2.0);
  EXPECT_DOUBLE_EQ(f.y, -3.0);  // right in OpenSim is -y (left is +y) in ours
}

TEST(GrfFrame, RotationKeepsHandedness) {
  // Map the OpenSim basis and check the image is right-handed: ex' x ey' = ez'.
  const Force ex = to_hallux_frame(1, 0, 0, UpAxis::y), ey = to_hallux_frame(0, 1, 0, UpAxis::y),
              ez = to_hallux_frame(0, 0, 1, UpAxis::y);
  EXPECT_DOUBLE_EQ(ex.y * ey.z - ex.z * ey.y, ez.x);
  EXPECT_DOUBLE_EQ(ex.z * ey.x - ex.x * ey.z, ez.y);
  EXPECT_DOUBLE_EQ(ex.x * ey.y - ex.y * ey.x, ez.z);
}

TEST(GrfFrame, ZUpIsIdentity) {
  const Force f = to_hallux_frame(1.0, 2.0, 3.0, UpAxis::z);
  EXPECT_DOUBLE_EQ(f.x, 1.0);
  EXPECT_DOUBLE_EQ(f.y, 3.0);
  EXPECT_DOUBLE_EQ(f.z, 2.0);
}

}  // namespace
}  // namespace hallux::grf
