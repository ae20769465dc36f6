// The plant's LCM loop in one process over memq://: lockstep with a hold,
// determinism, and rejection of bad commands.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "hallux/plant/plant_node.hpp"
#include "hallux/status_t.hpp"
#include "hold_node.hpp"
#include "plant_test_support.hpp"

namespace hallux {
namespace {

// Every distinct ROBOT_STATE (by tick), as the bytes on the wire.
struct StateRecorder {
  explicit StateRecorder(lcm::LCM& lcm) { lcm.subscribe("ROBOT_STATE", &StateRecorder::on, this); }
  void on(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    robot_state_t msg;
    msg.decode(rbuf->data, 0, rbuf->data_size);
    if (!ticks.empty() && msg.tick <= ticks.back()) return;  // a re-sent state
    ticks.push_back(msg.tick);
    const auto* bytes = static_cast<const uint8_t*>(rbuf->data);
    stream.insert(stream.end(), bytes, bytes + rbuf->data_size);
    last = msg;
  }
  std::vector<int64_t> ticks;
  std::vector<uint8_t> stream;
  robot_state_t last;
};

struct StatusRecorder {
  explicit StatusRecorder(lcm::LCM& lcm) { lcm.subscribe("STATUS", &StatusRecorder::on, this); }
  void on(const lcm::ReceiveBuffer*, const std::string&, const status_t* msg) { all.push_back(*msg); }
  std::vector<status_t> all;
};

std::vector<uint8_t> lockstep_stream(const std::string& file, double seconds, long long* last_tick) {
  lcm::LCM lcm("memq://");
  const model::RobotModel model = model::load_urdf(test::model_path(file));
  plant::Plant plant(model, {});
  const auto standing = model::solve_standing_pose(model, {});
  tools::HoldNode hold(lcm, model);
  StateRecorder states(lcm);
  plant::PlantNodeOptions options;
  options.duration = seconds;
  options.quiet = true;
  options.run_id = 5;  // the same in both runs: it is in every state
  plant::PlantNode node(lcm, plant, standing.pose, options);
  EXPECT_EQ(node.run(), plant::RunEnd::Finished);
  *last_tick = plant.tick();
  EXPECT_EQ(hold.commands_sent(), plant.tick());
  // one state per tick, no gaps: k = 0 .. N-1 (the final state is not re-published)
  for (size_t i = 0; i < states.ticks.size(); ++i) EXPECT_EQ(states.ticks[i], static_cast<int64_t>(i));
  EXPECT_EQ(states.last.joint_name.size(), static_cast<size_t>(model.num_joints()));
  return states.stream;
}

TEST(PlantNode, LockstepRunsEveryTickAndIsByteIdenticalTwice) {
  long long ticks_a = 0, ticks_b = 0;
  const auto a = lockstep_stream("atlas_v3_toe.urdf", 2.0, &ticks_a);
  const auto b = lockstep_stream("atlas_v3_toe.urdf", 2.0, &ticks_b);
  EXPECT_EQ(ticks_a, 2000);
  EXPECT_EQ(ticks_b, 2000);
  ASSERT_GT(a.size(), 2000u * 1000u);
  EXPECT_TRUE(a == b) << "two lockstep runs gave different ROBOT_STATE streams";
}

// Answers each state with a command spoiled by `spoil`.
struct BadController {
  BadController(lcm::LCM& lcm, const model::RobotModel& model, std::function<void(joint_command_t&)> spoil)
      : lcm_(lcm), model_(model), spoil_(std::move(spoil)) {
    lcm.subscribe("ROBOT_STATE", &BadController::on, this);
  }
  void on(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* s) {
    joint_command_t cmd;
    cmd.run_id = s->run_id;
    cmd.tick = s->tick;
    cmd.utime = s->utime;
    cmd.source = "bad-controller";
    for (int j : model_.actuated_joints()) {
      cmd.joint_name.push_back(model_.joints[j].name);
      for (auto* v : {&cmd.tau, &cmd.q_des, &cmd.qd_des, &cmd.kp, &cmd.kd}) v->push_back(0.0);
    }
    cmd.num_joints = static_cast<int32_t>(cmd.joint_name.size());
    cmd.knee_state[0] = cmd.knee_state[1] = -1;
    spoil_(cmd);
    lcm_.publish("JOINT_COMMAND", &cmd);
  }
  lcm::LCM& lcm_;
  const model::RobotModel& model_;
  std::function<void(joint_command_t&)> spoil_;
};

void expect_rejected(std::function<void(joint_command_t&)> spoil, const std::string& expected_text) {
  lcm::LCM lcm("memq://");
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  plant::Plant plant(model, {});
  const auto standing = model::solve_standing_pose(model, {});
  BadController bad(lcm, model, spoil);
  StatusRecorder status(lcm);
  plant::PlantNodeOptions options;
  options.duration = 1.0;
  options.peer_timeout = 0.3;
  options.quiet = true;
  plant::PlantNode node(lcm, plant, standing.pose, options);
  EXPECT_EQ(node.run(), plant::RunEnd::PeerSilent);
  while (lcm.handleTimeout(0) > 0) {  // deliver what the node published last
  }
  EXPECT_EQ(plant.tick(), 0) << "a bad command reached the integrator";
  EXPECT_GT(node.rejected_commands(), 0);
  bool found = false;
  for (const status_t& s : status.all)
    if (s.level == status_t::ERROR && s.code == "bad_command" && s.message.find(expected_text) != std::string::npos)
      found = true;
  EXPECT_TRUE(found) << "no bad_command status containing '" << expected_text << "'";
  ASSERT_FALSE(status.all.empty());
  EXPECT_EQ(status.all.back().code, "end");  // the run still says how it ended
}

TEST(PlantNode, RejectsAWrongSizeCommand) {
  expect_rejected(
      [](joint_command_t& c) {
        c.num_joints -= 1;
        for (auto* v : {&c.tau, &c.q_des, &c.qd_des, &c.kp, &c.kd}) v->pop_back();
        c.joint_name.pop_back();
      },
      "names 27 joints; the model 'atlas_v3' has 28 actuated joints");
}

TEST(PlantNode, RejectsANanTorque) {
  expect_rejected([](joint_command_t& c) { c.tau[3] = std::nan(""); }, "has tau = nan for joint");
}

TEST(PlantNode, RejectsAnUnknownJoint) {
  expect_rejected([](joint_command_t& c) { c.joint_name[0] = "l_leg_wing"; }, "unknown joint 'l_leg_wing'");
}

}  // namespace
}  // namespace hallux
