#include "hold_node.hpp"

#include <cstdio>

#include "hallux/joint_command_t.hpp"
#include "hallux/make_status.hpp"
#include "hallux/model/static_torques.hpp"

namespace hallux::tools {

HoldNode::HoldNode(lcm::LCM& lcm, const model::RobotModel& model, const HoldGains& gains,
                   const std::string& state_channel, const std::string& command_channel, int64_t run_id)
    : lcm_(lcm),
      model_(model),
      gains_(gains),
      command_channel_(command_channel),
      run_(run_id),
      inbox_(lcm, [this](const std::string& text) { warn("bad_message", text); }) {
  run_.on_foreign = [this](int64_t other) { warn("other_run", other_run_text(other, run_.run_id())); };
  inbox_.subscribe<robot_state_t>(
      state_channel, [this](const robot_state_t& m) { on_state(m); },
      [this](int64_t id) { return run_.accept_state(id); });
  inbox_.subscribe<status_t>(
      "STATUS", [this](const status_t& m) { run_.on_status(m); }, [this](int64_t id) { return run_.accept(id); });
}

void HoldNode::warn(const std::string& code, const std::string& text) {
  const status_t s = make_status(run_.run_id(), run_.last_tick(), 0, "hallux-hold", status_t::WARN, code, text);
  lcm_.publish("STATUS", &s);
  std::fprintf(stderr, "hallux-hold: %s\n", text.c_str());
}

void HoldNode::on_state(const robot_state_t& m) {
  const robot_state_t* msg = &m;
  run_.heard_tick(msg->tick);
  if (!have_reference_) {
    model::RobotPose pose;
    pose.q = Eigen::VectorXd::Zero(model_.num_joints());
    for (int i = 0; i < msg->num_joints; ++i) {
      const int j = model_.find_joint(msg->joint_name[i]);
      if (j >= 0) pose.q[j] = msg->q[i];
    }
    const Eigen::Quaterniond qb(msg->base_orientation[0], msg->base_orientation[1], msg->base_orientation[2],
                                msg->base_orientation[3]);
    pose.base.linear() = qb.normalized().toRotationMatrix();
    pose.base.translation() = Eigen::Vector3d(msg->base_position[0], msg->base_position[1], msg->base_position[2]);
    const Eigen::VectorXd ff = model::static_standing_torques(model_, pose, 9.81);
    q_ref_.assign(pose.q.data(), pose.q.data() + pose.q.size());
    feed_forward_.assign(ff.data(), ff.data() + ff.size());
    have_reference_ = true;
  }
  joint_command_t cmd;
  cmd.run_id = run_.run_id();
  cmd.tick = msg->tick;
  cmd.utime = msg->utime;
  cmd.source = "hallux-hold";
  for (int j : model_.actuated_joints()) {
    const std::string& name = model_.joints[j].name;
    const bool stiff = name.find("leg") != std::string::npos || name.find("back") != std::string::npos;
    cmd.joint_name.push_back(name);
    cmd.tau.push_back(feed_forward_[j]);
    cmd.q_des.push_back(q_ref_[j]);
    cmd.qd_des.push_back(0.0);
    cmd.kp.push_back(stiff ? gains_.kp_leg : gains_.kp_arm);
    cmd.kd.push_back(stiff ? gains_.kd_leg : gains_.kd_arm);
  }
  cmd.num_joints = static_cast<int32_t>(cmd.joint_name.size());
  cmd.knee_state[0] = cmd.knee_state[1] = -1;
  lcm_.publish(command_channel_, &cmd);
  ++sent_;
}

}  // namespace hallux::tools
