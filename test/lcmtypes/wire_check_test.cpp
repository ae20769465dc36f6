// safe_decode(): every message type survives the round trip, and the
// malformed bodies that made lcm-gen's decoder throw inside liblcm (negative
// counts, zero-length strings) or allocate gigabytes (huge counts) are
// refused with the field named, before anything is allocated.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "hallux/make_status.hpp"
#include "hallux/run_id.hpp"
#include "hallux/safe_decode.hpp"
#include "hallux/warning_limiter.hpp"

namespace hallux {
namespace {

template <class Msg>
std::vector<uint8_t> encode(const Msg& m) {
  std::vector<uint8_t> buf(static_cast<size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

void put_be32(std::vector<uint8_t>& b, size_t at, int32_t v) {
  const auto u = static_cast<uint32_t>(v);
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(u >> (24 - 8 * i));
}

robot_state_t state() {
  robot_state_t m{};
  m.run_id = 42;
  m.tick = 7;
  m.utime = 7000;
  m.plan_tick = 6;
  m.model_name = "atlas_v3";
  m.joint_name = {"a", "bb", "ccc"};
  m.num_joints = 3;
  m.q = {0.1, 0.2, 0.3};
  m.qd = {1, 2, 3};
  m.tau = {4, 5, 6};
  m.base_orientation[0] = 1.0;
  m.foot_contact[0] = m.toe_contact[1] = 1;
  return m;
}

footstep_t step(double x) {
  footstep_t s{};
  s.side = 1;
  s.position[0] = x;
  s.orientation[0] = 1.0;
  s.swing_height = 0.1;
  s.swing_time = 0.7;
  s.transfer_time = 0.25;
  return s;
}

// Offsets in robot_state_t: fingerprint, 4 int64, tick_period, model_name (4 + 9), num_joints.
constexpr size_t kModelName = 8 + 32 + 8;
constexpr size_t kNumJoints = kModelName + 4 + 9;

TEST(SafeDecode, EveryTypeRoundTrips) {
  {
    const robot_state_t m = state();
    robot_state_t out;
    EXPECT_EQ(safe_decode(encode(m).data(), encode(m).size(), out), "");
    EXPECT_EQ(encode(out), encode(m));
  }
  {
    joint_command_t m{};
    m.run_id = 1;
    m.source = "x";
    m.joint_name = {"a", "b"};
    m.num_joints = 2;
    m.tau = m.q_des = m.qd_des = m.kp = m.kd = {1, 2};
    m.knee_state[0] = -1;
    const auto b = encode(m);
    joint_command_t out;
    EXPECT_EQ(safe_decode(b.data(), b.size(), out), "");
    EXPECT_EQ(encode(out), b);
  }
  {
    walking_plan_t m{};
    m.run_id = 3;
    m.footsteps = {step(0.5), step(1.0)};
    m.num_footsteps = 2;
    const auto b = encode(m);
    walking_plan_t out;
    EXPECT_EQ(safe_decode(b.data(), b.size(), out), "");
    EXPECT_EQ(encode(out), b);
  }
  {
    footstep_plan_t m{};
    m.steps = {step(0.3)};
    m.num_steps = 1;
    const auto b = encode(m);
    footstep_plan_t out;
    EXPECT_EQ(safe_decode(b.data(), b.size(), out), "");
    EXPECT_EQ(encode(out), b);
  }
  {
    sim_control_t m{};
    m.command = sim_control_t::PUSH;
    m.body = "pelvis";
    const auto b = encode(m);
    sim_control_t out;
    EXPECT_EQ(safe_decode(b.data(), b.size(), out), "");
    EXPECT_EQ(encode(out), b);
  }
  {
    terrain_t m{};
    m.run_id = 9;
    m.source = "step:1.25:0.15";
    m.box = {{1.25, 1001.25, -1000, 1000, 0.15}};
    m.num_boxes = 1;
    const auto b = encode(m);
    terrain_t out;
    EXPECT_EQ(safe_decode(b.data(), b.size(), out), "");
    EXPECT_EQ(encode(out), b);
    int64_t id = 0;
    ASSERT_TRUE(peek_run_id(b.data(), b.size(), id));
    EXPECT_EQ(id, 9);
  }
  {
    const status_t m = make_status(5, 1, 2, "hallux-plant", status_t::OK, "end", "finished");
    const auto b = encode(m);
    status_t out;
    EXPECT_EQ(safe_decode(b.data(), b.size(), out), "");
    EXPECT_EQ(encode(out), b);
    int64_t id = 0;
    ASSERT_TRUE(peek_run_id(b.data(), b.size(), id));
    EXPECT_EQ(id, 5);
  }
}

TEST(SafeDecode, RefusesANegativeCount) {
  auto b = encode(state());
  put_be32(b, kNumJoints, -1);
  robot_state_t out;
  EXPECT_EQ(safe_decode(b.data(), b.size(), out), "num_joints = -1: an array count must be >= 0");
}

TEST(SafeDecode, RefusesAHugeCountBeforeAllocating) {
  auto b = encode(state());
  put_be32(b, kNumJoints, std::numeric_limits<int32_t>::max());
  robot_state_t out;
  const std::string error = safe_decode(b.data(), b.size(), out);
  EXPECT_NE(error.find("the message ends inside joint_name"), std::string::npos) << error;
  EXPECT_TRUE(out.joint_name.capacity() < 1000) << "allocated before checking";
}

TEST(SafeDecode, RefusesAZeroLengthString) {
  auto b = encode(state());
  put_be32(b, kModelName, 0);
  robot_state_t out;
  EXPECT_NE(safe_decode(b.data(), b.size(), out).find("model_name: string length 0"), std::string::npos);
  put_be32(b, kModelName, -5);
  EXPECT_NE(safe_decode(b.data(), b.size(), out).find("model_name: string length -5"), std::string::npos);
}

TEST(SafeDecode, RefusesAStringWithoutItsNul) {
  auto b = encode(state());
  b[kNumJoints - 1] = 'x';  // model_name's NUL
  robot_state_t out;
  EXPECT_EQ(safe_decode(b.data(), b.size(), out), "model_name: the string does not end in a NUL");
}

TEST(SafeDecode, RefusesTruncatedAndPaddedMessages) {
  const auto good = encode(state());
  robot_state_t out;
  for (size_t n = 0; n < good.size(); n += 7) {
    const std::string error = safe_decode(good.data(), n, out);
    EXPECT_FALSE(error.empty()) << n << " bytes";
  }
  auto longer = good;
  longer.push_back(0);
  EXPECT_NE(safe_decode(longer.data(), longer.size(), out).find("1 bytes after the end"), std::string::npos);
}

TEST(SafeDecode, RefusesAnotherType) {
  const auto b = encode(make_status(1, 1, 1, "p", 0, "c", "m"));
  robot_state_t out;
  const std::string error = safe_decode(b.data(), b.size(), out);
  EXPECT_NE(error.find("another type than robot_state_t"), std::string::npos) << error;
}

TEST(SafeDecode, RefusesANegativeFootstepCount) {
  walking_plan_t m{};
  m.footsteps = {step(0.5)};
  m.num_footsteps = 1;
  auto b = encode(m);
  // num_footsteps: fingerprint, 3 int64, 8 doubles, 2 int8, 2 doubles (swing_phase,
  // transfer_phase), 1 int8 (unloading_side), 13 doubles, 2 booleans.
  put_be32(b, 8 + 24 + 64 + 2 + 16 + 1 + 104 + 2, -3);
  walking_plan_t out;
  EXPECT_EQ(safe_decode(b.data(), b.size(), out), "num_footsteps = -3: an array count must be >= 0");
}

TEST(WarningLimiter, FirstAtOnceThenHeldBackWithinTheInterval) {
  WarningLimiter limiter(3600.0);
  EXPECT_EQ(limiter.note("A", "one"), "one");
  EXPECT_EQ(limiter.note("A", "two"), "");
  EXPECT_EQ(limiter.note("B", "other"), "other");
  EXPECT_EQ(limiter.total(), 3);
  WarningLimiter now(0.0);
  EXPECT_EQ(now.note("A", "one"), "one");
  EXPECT_EQ(now.note("A", "two"), "two");
  EXPECT_EQ(WarningLimiter::kind("tick 5: NaN at 12"), "tick : NaN at ");
}

TEST(RunId, FreshIdsAreNonZeroAndDiffer) {
  const int64_t a = new_run_id(), b = new_run_id();
  EXPECT_GT(a, 0);
  EXPECT_LT(a, int64_t{1} << 53);
  EXPECT_NE(a, b);
}

}  // namespace
}  // namespace hallux
