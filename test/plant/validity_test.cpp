// What the plant refuses or survives: torques beyond the URDF effort limits
// (clamped and counted), gains beyond the plant's bounds (rejected), pushes
// that are not finite or too large (refused), and a robot that goes limp
// or is thrown (ends as a fall, exit code 3, with the state kept).
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include "hallux/model/static_torques.hpp"
#include "hallux/plant/plant_node.hpp"
#include "hallux/plant/push_spec.hpp"
#include "hallux/status_t.hpp"
#include "hold_node.hpp"
#include "plant_test_support.hpp"

namespace hallux {
namespace {

// Answers each state with the command `make` builds for it.
struct Scripted {
  Scripted(lcm::LCM& lcm, const model::RobotModel& model, std::function<void(joint_command_t&)> make)
      : lcm_(lcm), model_(model), make_(std::move(make)) {
    lcm.subscribe("ROBOT_STATE", &Scripted::on, this);
  }
  void on(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* s) {
    joint_command_t cmd;
    cmd.run_id = s->run_id;
    cmd.tick = s->tick;
    cmd.utime = s->utime;
    cmd.source = "scripted";
    for (int j : model_.actuated_joints()) {
      cmd.joint_name.push_back(model_.joints[j].name);
      for (auto* v : {&cmd.tau, &cmd.q_des, &cmd.qd_des, &cmd.kp, &cmd.kd}) v->push_back(0.0);
    }
    cmd.num_joints = static_cast<int32_t>(cmd.joint_name.size());
    cmd.knee_state[0] = cmd.knee_state[1] = -1;
    make_(cmd);
    lcm_.publish("JOINT_COMMAND", &cmd);
  }
  lcm::LCM& lcm_;
  const model::RobotModel& model_;
  std::function<void(joint_command_t&)> make_;
};

struct Statuses {
  explicit Statuses(lcm::LCM& lcm) { lcm.subscribe("STATUS", &Statuses::on, this); }
  void on(const lcm::ReceiveBuffer*, const std::string&, const status_t* m) { all.push_back(*m); }
  bool has(const std::string& code, const std::string& text) const {
    for (const status_t& s : all)
      if (s.code == code && s.message.find(text) != std::string::npos) return true;
    return false;
  }
  std::vector<status_t> all;
};

struct PlantRun {
  plant::RunEnd end;
  std::string message;
  plant::TorqueCounts torques;
  long long rejected = 0;
  double time = 0.0;
};

PlantRun run_plant(const std::string& file, lcm::LCM& lcm, double seconds, plant::PlantNodeOptions options = {}) {
  const model::RobotModel model = model::load_urdf(test::model_path(file));
  plant::Plant plant(model, {});
  options.duration = seconds;
  options.quiet = true;
  options.peer_timeout = 1.0;
  plant::PlantNode node(lcm, plant, model::solve_standing_pose(model, {}).pose, options);
  PlantRun r;
  r.end = node.run();
  while (lcm.handleTimeout(0) > 0) {
  }
  r.message = node.end_message();
  r.torques = node.torque_counts();
  r.rejected = node.rejected_commands();
  r.time = plant.time();
  return r;
}

// Every torque and gain zero: before the fall height caught it, the
// collapse broke the integrator ("Inertia matrix ... triangle inequality").
TEST(PlantValidity, ALimpRobotEndsAsAFall) {
  for (const char* file : {"atlas_v3_toe.urdf", "atlas_v3_flat.urdf"}) {
    lcm::LCM lcm("memq://");
    const model::RobotModel model = model::load_urdf(test::model_path(file));
    Scripted limp(lcm, model, [](joint_command_t&) {});
    const PlantRun r = run_plant(file, lcm, 5.0);
    EXPECT_EQ(r.end, plant::RunEnd::Fell) << file << ": " << r.message;
    EXPECT_NE(r.message.find("fell at t=0.2"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("below 0.50 m"), std::string::npos) << r.message;
  }
}

// The largest push the plant takes, up and forward for its whole 10 s: the
// robot leaves the ground and the run ends as a fall, not at its duration.
TEST(PlantValidity, AThrownRobotEndsAsAFall) {
  lcm::LCM lcm("memq://");
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  tools::HoldNode hold(lcm, model);
  plant::PlantNodeOptions o;
  plant::ScheduledPush push;
  push.time = 0.1;
  push.force = Eigen::Vector3d(7000, 0, 7000);
  push.duration = plant::kMaxPushDuration;
  o.pushes = {push};
  const PlantRun r = run_plant("atlas_v3_flat.urdf", lcm, 5.0, o);
  EXPECT_EQ(r.end, plant::RunEnd::Fell) << r.message;
  EXPECT_NE(r.message.find("no foot on the ground for 0.50 s"), std::string::npos) << r.message;
  EXPECT_LT(r.time, 1.5);
}

// 1e300 N m on every joint: each is clamped at its effort limit and counted.
// Every joint at full effort at once flails the robot; its wrists hit their
// stops at hundreds of rad/s and the integrator fails: the run then ends as
// an error of its own, with the state before the failed step kept and the
// end of the run on STATUS, never with non-finite torques in the integrator.
TEST(PlantValidity, TorquesBeyondTheEffortLimitsAreClampedAndCounted) {
  lcm::LCM lcm("memq://");
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  Scripted wild(lcm, model, [](joint_command_t& c) {
    for (double& t : c.tau) t = 1e300;
  });
  Statuses status(lcm);
  plant::PlantNodeOptions o;
  o.torque_limits.effort_scale = 1.0;
  const PlantRun r = run_plant("atlas_v3_flat.urdf", lcm, 0.05, o);
  const long long ticks = std::llround(r.time * 1000);
  EXPECT_EQ(r.rejected, 0);
  EXPECT_EQ(r.torques.over_limit, 28 * (ticks + (r.end == plant::RunEnd::Error)));
  EXPECT_EQ(r.torques.clamped, r.torques.over_limit);
  EXPECT_GT(r.torques.peak_ratio, 1e290);
  ASSERT_FALSE(status.all.empty());
  EXPECT_NE(status.all.back().message.find("clamped at 1x"), std::string::npos) << status.all.back().message;
  if (r.end == plant::RunEnd::Error) {
    EXPECT_NE(r.message.find("integration failed at t="), std::string::npos) << r.message;
    EXPECT_TRUE(status.has("integrator", "integration failed"));
    EXPECT_EQ(status.all.back().code, "end");
    EXPECT_EQ(status.all.back().level, +status_t::FATAL);
  } else {
    EXPECT_TRUE(r.end == plant::RunEnd::Finished || r.end == plant::RunEnd::Fell) << r.message;
  }
  EXPECT_EQ(r.message.find("non-finite"), std::string::npos) << r.message;
}

TEST(PlantValidity, GainsBeyondThePlantsBoundsAreRejected) {
  lcm::LCM lcm("memq://");
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  Scripted stiff(lcm, model, [](joint_command_t& c) { c.kp[2] = 1e12; });
  Statuses status(lcm);
  const PlantRun r = run_plant("atlas_v3_flat.urdf", lcm, 0.5);
  EXPECT_EQ(r.end, plant::RunEnd::PeerSilent);
  EXPECT_GT(r.rejected, 0);
  EXPECT_TRUE(status.has("bad_command", "gains must stay within 100000 N m/rad and 1000 N m s/rad"));
}

// SIM_CONTROL pushes that are not finite, too strong, too long or never
// ending are refused with a STATUS error; the run goes on untouched.
TEST(PlantValidity, BadPushesFromTheBusAreRefused) {
  lcm::LCM lcm("memq://");
  const model::RobotModel model = model::load_urdf(test::model_path("atlas_v3_flat.urdf"));
  tools::HoldNode hold(lcm, model);
  Statuses status(lcm);
  struct Pusher {
    lcm::LCM& lcm;
    bool sent = false;
    void on(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* s) {
      if (s->tick != 10 || sent) return;
      sent = true;
      const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
      const double cases[][3] = {{nan, 0, 0.1}, {0, nan, 0.1}, {1e9, 0, 0.1},
                                 {100, 0, inf}, {100, 0, -1},  {100, 5, 0.1}};
      for (const auto& c : cases) {  // force x, point x, duration
        sim_control_t m{};
        m.run_id = s->run_id;
        m.command = sim_control_t::PUSH;
        m.body = "pelvis";
        m.force[0] = c[0];
        m.point[0] = c[1];
        m.duration = c[2];
        lcm.publish("SIM_CONTROL", &m);
      }
    }
  } pusher{lcm};
  lcm.subscribe("ROBOT_STATE", &Pusher::on, &pusher);
  const PlantRun r = run_plant("atlas_v3_flat.urdf", lcm, 0.2);
  EXPECT_EQ(r.end, plant::RunEnd::Finished) << r.message;
  EXPECT_TRUE(status.has("bad_push", "the force and the point must be finite"));
  EXPECT_TRUE(status.has("bad_push", "more than the 10000 N a push may have"));
  EXPECT_TRUE(status.has("bad_push", "the duration must be > 0 and at most 10 s"));
  EXPECT_TRUE(status.has("bad_push", "more than 1.0 m"));
  int refused = 0;
  for (const status_t& s : status.all) refused += s.code == "bad_push";
  EXPECT_EQ(refused, 6);
}

TEST(PlantValidity, BadScheduledPushesAreRefusedWithTheirText) {
  for (const char* text : {"1:nan,0,0:0.1", "1:100,0,0:inf", "1:20000,0,0:0.1", "1:100,0,0:-1", "nan:1,0,0:0.1"}) {
    try {
      plant::parse_push(text);
      ADD_FAILURE() << text << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(plant::parse_push("2.5:400,0,0:0.1"));
}

}  // namespace
}  // namespace hallux
