// Mutated messages of every type through each node's decode path, 10 000
// per node and channel, on memq:// (deterministic seeds): none may crash
// the process; every malformed message is dropped with a STATUS warning
// naming the channel (at most about one a second per channel), and the
// node still answers a good message after them.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include "hallux/controller/controller_node.hpp"
#include "hallux/make_status.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/planner/messages.hpp"
#include "hallux/planner/planner_node.hpp"
#include "hallux/plant/plant_node.hpp"
#include "hallux/safe_decode.hpp"
#include "hold_node.hpp"
#include "mutator.hpp"

namespace hallux {
namespace {

constexpr int kMutants = 10000;  // per node and channel
constexpr int64_t kRun = 7;

template <class Msg>
std::vector<uint8_t> encode(const Msg& m) {
  std::vector<uint8_t> buf(static_cast<size_t>(m.getEncodedSize()));
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

void deliver(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

void publish(lcm::LCM& lcm, const std::string& channel, const std::vector<uint8_t>& bytes) {
  lcm.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
}

// Mutants that still decode reach the node's own checks and logic: counted,
// so a test can show the fuzz gets past the decoder too.
struct Decodable {
  std::map<std::string, int> count;
  template <class Msg>
  const std::vector<uint8_t>& note(const std::string& channel, const std::vector<uint8_t>& b) {
    Msg m;
    if (safe_decode(b.data(), b.size(), m).empty()) ++count[channel];
    return b;
  }
  void expect_some(const std::vector<std::string>& channels) const {
    for (const std::string& ch : channels) {
      const int n = count.count(ch) ? count.at(ch) : 0;
      std::printf("%s: %d of %d mutants decode\n", ch.c_str(), n, kMutants);
      EXPECT_GT(n, kMutants / 10) << ch << ": too few mutants get past the decoder";
    }
  }
};

// Valid messages of every type for the toe model, standing: what the mutants start from.
struct Seeds {
  model::RobotModel model = model::load_urdf(std::string(HALLUX_SOURCE_DIR) + "/plant/models/atlas_v3_toe.urdf");
  model::RobotPose standing = model::solve_standing_pose(model, {}).pose;
  robot_state_t state;
  joint_command_t command;
  walking_plan_t plan;
  footstep_plan_t footsteps;
  sim_control_t push;
  status_t status;

  Seeds() {
    plant::Plant plant(model, {});
    plant.reset(standing);
    plant.fill_state(state);
    state.run_id = kRun;
    state.tick = 100;
    command.run_id = kRun;
    command.tick = 100;
    command.source = "fuzz";
    for (int j : model.actuated_joints()) {
      command.joint_name.push_back(model.joints[j].name);
      command.tau.push_back(0.0);
      command.q_des.push_back(standing.q[j]);
      command.qd_des.push_back(0.0);
      command.kp.push_back(300.0);
      command.kd.push_back(1.0);
    }
    command.num_joints = static_cast<int32_t>(command.joint_name.size());
    command.knee_state[0] = command.knee_state[1] = -1;
    // The planner's own answer to the state.
    lcm::LCM lcm("memq://");
    planner::PlannerNodeOptions po;
    po.quiet = true;
    planner::PlannerNode planner(lcm, model, po);
    struct Take {
      walking_plan_t* plan;
      void on(const lcm::ReceiveBuffer*, const std::string&, const walking_plan_t* m) { *plan = *m; }
    } take{&plan};
    lcm.subscribe("WALKING_PLAN", &Take::on, &take);
    lcm.publish("ROBOT_STATE", &state);
    deliver(lcm);
    const std::vector<planner::Foothold> feet = planner::footholds_from_pose(model, standing);
    planner::Footstep step;
    step.foothold = feet[0];
    step.foothold.position.x() += 0.3;
    footsteps = planner::to_message({step}, true, 0);
    footsteps.run_id = kRun;
    push.run_id = kRun;
    push.utime = 0;
    push.command = sim_control_t::PUSH;
    push.body = "pelvis";
    push.force[0] = 100.0;
    push.force[1] = push.force[2] = 0.0;
    for (double& p : push.point) p = 0.0;
    push.duration = 0.05;
    status = make_status(kRun, 100, 100000, "hallux-plant", status_t::OK, "qp", "tick 100 us");
  }
};

const Seeds& seeds() {
  static const Seeds s;
  return s;
}

// STATUS warnings about dropped messages, per channel named, and what a node answered.
struct Watch {
  explicit Watch(lcm::LCM& lcm) {
    lcm.subscribe("STATUS", &Watch::on_status, this);
    lcm.subscribe("JOINT_COMMAND", &Watch::on_command, this);
    lcm.subscribe("WALKING_PLAN", &Watch::on_plan, this);
  }
  void on_status(const lcm::ReceiveBuffer* r, const std::string&) {
    status_t s;
    if (!safe_decode(r->data, r->data_size, s).empty() || s.code != "bad_message") return;
    for (const char* ch : {"ROBOT_STATE", "JOINT_COMMAND", "WALKING_PLAN", "FOOTSTEP_PLAN", "SIM_CONTROL", "STATUS"})
      if (s.message.rfind(std::string(ch) + ":", 0) == 0) ++warnings[ch];
  }
  void on_command(const lcm::ReceiveBuffer* r, const std::string&) {
    joint_command_t c;
    if (safe_decode(r->data, r->data_size, c).empty()) command_ticks.insert(c.tick);
  }
  void on_plan(const lcm::ReceiveBuffer* r, const std::string&) {
    walking_plan_t p;
    if (safe_decode(r->data, r->data_size, p).empty()) plan_ticks.insert(p.tick);
  }
  std::map<std::string, int> warnings;
  std::set<int64_t> command_ticks, plan_ticks;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
};

// Every channel fuzzed was reported, and at most about once a second.
void expect_reported(const Watch& w, const std::vector<std::string>& channels) {
  for (const std::string& ch : channels) {
    const int n = w.warnings.count(ch) ? w.warnings.at(ch) : 0;
    EXPECT_GE(n, 1) << "no warning named " << ch;
    EXPECT_LE(n, static_cast<int>(w.seconds()) + 2) << ch << ": not rate-limited";
  }
}

// A clean state at a tick no mutant is likely to carry.
robot_state_t clean_state(int64_t tick) {
  robot_state_t s = seeds().state;
  s.tick = tick;
  s.utime = tick * 1000;
  s.plan_tick = -1;
  return s;
}

TEST(MessageFuzz, ControllerDropsMalformedMessagesAndKeepsAnswering) {
  lcm::LCM lcm("memq://");
  controller::WalkingController wbc(seeds().model, controller::ControllerParameters{});
  controller::ControllerNodeOptions o;
  o.run_id = kRun;
  o.quiet = true;
  o.status_every = 0;
  controller::ControllerNode node(lcm, wbc, o);
  Watch watch(lcm);
  test::Mutator m(11);
  const auto state = encode(seeds().state), plan = encode(seeds().plan), status = encode(seeds().status);
  int clean = 0;
  Decodable ok;
  for (int i = 0; i < kMutants; ++i) {
    publish(lcm, "ROBOT_STATE", ok.note<robot_state_t>("ROBOT_STATE", m.mutate(state, 16)));
    publish(lcm, "WALKING_PLAN", ok.note<walking_plan_t>("WALKING_PLAN", m.mutate(plan, 16)));
    publish(lcm, "STATUS", ok.note<status_t>("STATUS", m.mutate(status, 16)));
    deliver(lcm);
    if (i % 1000 == 999) {
      const robot_state_t s = clean_state(1000000 + ++clean);
      lcm.publish("ROBOT_STATE", &s);
      deliver(lcm);
      EXPECT_TRUE(watch.command_ticks.count(s.tick)) << "no answer to a good state after " << i << " mutants";
    }
  }
  EXPECT_GT(node.messages_dropped(), kMutants);
  expect_reported(watch, {"ROBOT_STATE", "WALKING_PLAN", "STATUS"});
  ok.expect_some({"ROBOT_STATE", "WALKING_PLAN", "STATUS"});
}

TEST(MessageFuzz, PlannerDropsMalformedMessagesAndKeepsAnswering) {
  lcm::LCM lcm("memq://");
  planner::PlannerNodeOptions o;
  o.run_id = kRun;
  o.quiet = true;
  planner::PlannerNode node(lcm, seeds().model, o);
  Watch watch(lcm);
  const robot_state_t first = clean_state(0);
  lcm.publish("ROBOT_STATE", &first);
  deliver(lcm);
  test::Mutator m(12);
  const auto state = encode(seeds().state), steps = encode(seeds().footsteps), status = encode(seeds().status);
  int clean = 0;
  Decodable ok;
  for (int i = 0; i < kMutants; ++i) {
    publish(lcm, "ROBOT_STATE", ok.note<robot_state_t>("ROBOT_STATE", m.mutate(state, 16)));
    publish(lcm, "FOOTSTEP_PLAN", ok.note<footstep_plan_t>("FOOTSTEP_PLAN", m.mutate(steps, 16)));
    publish(lcm, "STATUS", ok.note<status_t>("STATUS", m.mutate(status, 16)));
    deliver(lcm);
    if (i % 1000 == 999) {
      const robot_state_t s = clean_state(1000000 + ++clean);
      lcm.publish("ROBOT_STATE", &s);
      deliver(lcm);
      EXPECT_TRUE(watch.plan_ticks.count(s.tick)) << "no plan for a good state after " << i << " mutants";
    }
  }
  EXPECT_GT(node.messages_dropped(), kMutants);
  expect_reported(watch, {"ROBOT_STATE", "FOOTSTEP_PLAN", "STATUS"});
  ok.expect_some({"ROBOT_STATE", "FOOTSTEP_PLAN", "STATUS"});
}

TEST(MessageFuzz, HoldDropsMalformedMessagesAndKeepsAnswering) {
  lcm::LCM lcm("memq://");
  tools::HoldNode node(lcm, seeds().model, {}, "ROBOT_STATE", "JOINT_COMMAND", kRun);
  Watch watch(lcm);
  const robot_state_t first = clean_state(0);
  lcm.publish("ROBOT_STATE", &first);
  deliver(lcm);
  test::Mutator m(13);
  const auto state = encode(seeds().state), status = encode(seeds().status);
  int clean = 0;
  Decodable ok;
  for (int i = 0; i < kMutants; ++i) {
    publish(lcm, "ROBOT_STATE", ok.note<robot_state_t>("ROBOT_STATE", m.mutate(state, 16)));
    publish(lcm, "STATUS", ok.note<status_t>("STATUS", m.mutate(status, 16)));
    deliver(lcm);
    if (i % 1000 == 999) {
      const robot_state_t s = clean_state(1000000 + ++clean);
      lcm.publish("ROBOT_STATE", &s);
      deliver(lcm);
      EXPECT_TRUE(watch.command_ticks.count(s.tick)) << "no answer to a good state after " << i << " mutants";
    }
  }
  expect_reported(watch, {"ROBOT_STATE", "STATUS"});
  ok.expect_some({"ROBOT_STATE", "STATUS"});
}

// The plant takes its input while it runs: a peer answers each state with
// mutants on every channel the plant reads, then a good command.  Mutants
// that decode into a valid pause, resume, reset or stop are not sent (they
// are input, not malformed); a valid push or command may knock the robot
// over, which ends that run (as a fall) and starts another.
struct PlantFuzzPeer {
  PlantFuzzPeer(lcm::LCM& lcm, test::Mutator& m) : lcm_(lcm), m_(m) {
    lcm.subscribe("ROBOT_STATE", &PlantFuzzPeer::on_state, this);
  }
  void on_state(const lcm::ReceiveBuffer* r, const std::string&) {
    robot_state_t s;
    if (!safe_decode(r->data, r->data_size, s).empty() || s.tick <= last_tick) return;
    last_tick = s.tick;
    joint_command_t good = seeds().command;
    good.run_id = s.run_id;
    good.tick = s.tick;
    const auto command = encode(good), plan = encode(seeds().plan), push = encode(seeds().push);
    for (int i = 0; i < kPerTick && sent < kMutants; ++i, ++sent) {
      publish(lcm_, "JOINT_COMMAND", ok.note<joint_command_t>("JOINT_COMMAND", m_.mutate(command, 16)));
      publish(lcm_, "WALKING_PLAN", ok.note<walking_plan_t>("WALKING_PLAN", m_.mutate(plan, 16)));
      std::vector<uint8_t> control = m_.mutate(push, 16);
      sim_control_t c;
      if (safe_decode(control.data(), control.size(), c).empty() && c.command != sim_control_t::PUSH) continue;
      publish(lcm_, "SIM_CONTROL", ok.note<sim_control_t>("SIM_CONTROL", control));
    }
    lcm_.publish("JOINT_COMMAND", &good);
  }
  static constexpr int kPerTick = 50;
  lcm::LCM& lcm_;
  test::Mutator& m_;
  int64_t last_tick = -1;
  int sent = 0;
  Decodable ok;
};

TEST(MessageFuzz, PlantDropsMalformedMessagesAndRunsOn) {
  lcm::LCM lcm("memq://");
  test::Mutator m(14);
  PlantFuzzPeer peer(lcm, m);
  Watch watch(lcm);
  int runs = 0;
  while (peer.sent < kMutants && runs < 100) {
    ++runs;
    plant::Plant plant(seeds().model, {});
    plant::PlantNodeOptions o;
    o.run_id = kRun;
    o.duration = 0.5;
    o.quiet = true;
    o.peer_timeout = 2.0;
    plant::PlantNode node(lcm, plant, seeds().standing, o);
    peer.last_tick = -1;
    const plant::RunEnd end = node.run();
    deliver(lcm);
    // A mutant that is a valid command or push may throw the robot about: a
    // fall, or the integrator's own clean error, are fair ends.
    const bool integrator =
        end == plant::RunEnd::Error && node.end_message().find("integration failed") != std::string::npos;
    EXPECT_TRUE(end == plant::RunEnd::Finished || end == plant::RunEnd::Fell || integrator)
        << plant::to_string(end) << ": " << node.end_message();
    EXPECT_GT(node.messages_dropped(), 0);
  }
  EXPECT_GE(peer.sent, kMutants);
  expect_reported(watch, {"JOINT_COMMAND", "WALKING_PLAN", "SIM_CONTROL"});
  peer.ok.expect_some({"JOINT_COMMAND", "WALKING_PLAN", "SIM_CONTROL"});
}

}  // namespace
}  // namespace hallux
