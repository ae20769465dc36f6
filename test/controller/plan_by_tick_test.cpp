// ControllerNode keeps plans by tick: a state is answered with the plan it
// names (robot_state_t.plan_tick), whatever else has arrived; a state whose
// plan is missing waits for it and is answered when it comes; a state
// naming no plan gets the newest.  Over memq://, with the planner's
// messages written by hand.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <map>

#include "controller_test_support.hpp"
#include "hallux/controller/controller_node.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/plant/plant.hpp"

namespace hallux {
namespace {

constexpr int64_t kRun = 9;

struct Fixture {
  model::RobotModel model = model::load_urdf(test::model_file("toe"));
  robot_state_t state;
  Fixture() {
    plant::Plant plant(model, {});
    plant.reset(model::solve_standing_pose(model, {}).pose);
    plant.fill_state(state);
    state.run_id = kRun;
  }
  robot_state_t at(int64_t tick, int64_t plan_tick) const {
    robot_state_t s = state;
    s.tick = tick;
    s.utime = tick * 1000;
    s.plan_tick = plan_tick;
    return s;
  }
  // A double-support plan whose ICP sits `dx` m ahead of the CoM: plans that differ.
  walking_plan_t plan(int64_t tick, double dx) const {
    walking_plan_t p{};
    p.run_id = kRun;
    p.tick = tick;
    p.utime = tick * 1000;
    p.icp_des[0] = state.com[0] + dx;
    p.icp_des[1] = state.com[1];
    p.cmp_des[0] = p.icp_des[0];
    p.cmp_des[1] = p.icp_des[1];
    p.com_height_des = state.com[2];
    p.omega = std::sqrt(9.81 / state.com[2]);
    p.support = 0;
    p.swing_side = -1;
    p.swing_phase = -1.0;
    p.swing_orientation[0] = 1.0;
    return p;
  }
};

const Fixture& fixture() {
  static const Fixture s;
  return s;
}

struct Commands {
  explicit Commands(lcm::LCM& lcm) { lcm.subscribe("JOINT_COMMAND", &Commands::on, this); }
  void on(const lcm::ReceiveBuffer* r, const std::string&) {
    joint_command_t c;
    c.decode(r->data, 0, r->data_size);
    bytes[c.tick] =
        std::vector<uint8_t>(static_cast<const uint8_t*>(r->data), static_cast<const uint8_t*>(r->data) + r->data_size);
    ++count;
  }
  std::map<int64_t, std::vector<uint8_t>> bytes;
  int count = 0;
};

void deliver(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

// A controller fed `feed`, which publishes the messages in order.
template <class Feed>
std::map<int64_t, std::vector<uint8_t>> run(Feed feed, long long* waited = nullptr) {
  lcm::LCM lcm("memq://");
  controller::WalkingController wbc(fixture().model, controller::ControllerParameters{});
  controller::ControllerNodeOptions o;
  o.quiet = true;
  controller::ControllerNode node(lcm, wbc, o);
  Commands out(lcm);
  feed(lcm, out);
  if (waited) *waited = node.plans_waited_for();
  return out.bytes;
}

template <class Msg>
void send(lcm::LCM& lcm, const char* channel, const Msg& m) {
  lcm.publish(channel, &m);
  deliver(lcm);
}

TEST(ControllerPlans, AStateIsAnsweredWithThePlanItNamesEvenWhenThatPlanComesLate) {
  const Fixture& s = fixture();
  // In order: plan 0 before state 1, as on a lossless bus.
  const auto in_order = run([&](lcm::LCM& lcm, Commands&) {
    send(lcm, "ROBOT_STATE", s.at(0, -1));
    send(lcm, "WALKING_PLAN", s.plan(0, 0.02));
    send(lcm, "ROBOT_STATE", s.at(1, 0));
  });
  // Plan 0 lost at first: state 1 waits, plan 1 (the answer to state 1) is
  // not taken instead, plan 0 sent again answers it.
  long long waited = 0;
  const auto late = run(
      [&](lcm::LCM& lcm, Commands& out) {
        send(lcm, "ROBOT_STATE", s.at(0, -1));
        send(lcm, "ROBOT_STATE", s.at(1, 0));
        EXPECT_EQ(out.bytes.count(1), 0u) << "answered without its plan";
        send(lcm, "WALKING_PLAN", s.plan(1, 0.06));
        send(lcm, "ROBOT_STATE", s.at(1, 0));  // sent again by the plant
        EXPECT_EQ(out.bytes.count(1), 0u) << "answered with another tick's plan";
        send(lcm, "WALKING_PLAN", s.plan(0, 0.02));
      },
      &waited);
  // What the old rule (the newest plan) would have answered.
  const auto newest = run([&](lcm::LCM& lcm, Commands&) {
    send(lcm, "ROBOT_STATE", s.at(0, -1));
    send(lcm, "WALKING_PLAN", s.plan(1, 0.06));
    send(lcm, "ROBOT_STATE", s.at(1, -1));
  });
  ASSERT_EQ(in_order.count(1), 1u);
  ASSERT_EQ(late.count(1), 1u);
  EXPECT_EQ(late.at(1), in_order.at(1)) << "the late plan gave another command";
  EXPECT_NE(newest.at(1), in_order.at(1)) << "the plans must differ enough to tell";
  EXPECT_EQ(waited, 1);
}

TEST(ControllerPlans, AStateNamingNoPlanGetsTheNewestAndASentAgainStateItsFirstAnswer) {
  const Fixture& s = fixture();
  int sent = 0;
  const auto out = run([&](lcm::LCM& lcm, Commands& c) {
    send(lcm, "ROBOT_STATE", s.at(0, -1));
    send(lcm, "WALKING_PLAN", s.plan(0, 0.0));
    send(lcm, "WALKING_PLAN", s.plan(1, 0.06));
    send(lcm, "ROBOT_STATE", s.at(1, -1));
    send(lcm, "ROBOT_STATE", s.at(1, -1));
    sent = c.count;
  });
  const auto reference = run([&](lcm::LCM& lcm, Commands&) {
    send(lcm, "ROBOT_STATE", s.at(0, -1));
    send(lcm, "WALKING_PLAN", s.plan(1, 0.06));
    send(lcm, "ROBOT_STATE", s.at(1, -1));
  });
  EXPECT_EQ(sent, 3) << "state 1 twice: the same command twice";
  EXPECT_EQ(out.at(1), reference.at(1));
}

TEST(ControllerPlans, AnotherRunsStateIsNotAnswered) {
  const Fixture& s = fixture();
  const auto out = run([&](lcm::LCM& lcm, Commands&) {
    send(lcm, "ROBOT_STATE", s.at(0, -1));
    robot_state_t other = s.at(1, -1);
    other.run_id = kRun + 1;
    send(lcm, "ROBOT_STATE", other);
  });
  EXPECT_EQ(out.count(0), 1u);
  EXPECT_EQ(out.count(1), 0u) << "answered a state of another run";
}

}  // namespace
}  // namespace hallux
