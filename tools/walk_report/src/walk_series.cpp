#include "hallux/walk_report/walk_series.hpp"

#include <algorithm>

namespace hallux::walk_report {
namespace {

int find_joint(const robot_state_t& s, const std::string& name) {
  for (int i = 0; i < s.num_joints; ++i)
    if (s.joint_name[i] == name) return i;
  return -1;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Joint indices into a state, looked up again only if the state's joint list
// changes (it never does within a run, but a log is input).
struct JointIndex {
  int knee[2] = {-1, -1};
  int toe[2] = {-1, -1};
  std::vector<int> actuated;
  std::vector<std::string> actuated_names;
  int num_joints = -1;
  std::vector<std::string> names;

  bool matches(const robot_state_t& s) const { return s.num_joints == num_joints && s.joint_name == names; }

  void build(const robot_state_t& s, const std::vector<std::string>& command_joints, const std::string& path) {
    num_joints = s.num_joints;
    names = s.joint_name;
    for (int side = 0; side < 2; ++side) {
      knee[side] = find_joint(s, kKneeJoint[side]);
      toe[side] = find_joint(s, kToeJoint[side]);
    }
    if (knee[0] < 0 || knee[1] < 0)
      throw InputError("'" + path + "': model '" + s.model_name + "' has no knee joints " + kKneeJoint[0] + "/" +
                       kKneeJoint[1] + " in ROBOT_STATE (is this an Atlas log?)");
    actuated.clear();
    actuated_names.clear();
    for (int i = 0; i < s.num_joints; ++i) {
      const std::string& n = s.joint_name[i];
      const bool on = command_joints.empty()
                          ? !ends_with(n, "_toe")
                          : std::find(command_joints.begin(), command_joints.end(), n) != command_joints.end();
      if (on) {
        actuated.push_back(i);
        actuated_names.push_back(n);
      }
    }
  }
};

}  // namespace

WalkSeries make_series(const run_log::RunLog& run) {
  if (run.states.empty())
    throw InputError("'" + run.path + "' has no ROBOT_STATE messages (" + std::to_string(run.events) +
                     " LCM events): was the plant running, is it an LCM log?");
  WalkSeries w;
  w.path = run.path;
  w.model_name = run.states.front().model_name;
  w.statuses = run.statuses;
  // The controller names exactly the actuated joints (toe springs excluded).
  std::vector<std::string> command_joints;
  if (!run.commands.empty()) command_joints = run.commands.front().joint_name;
  w.actuated_from_command = !command_joints.empty();

  JointIndex idx;
  std::size_t ci = 0, pi = 0;  // both message lists ascend in tick, like the states
  w.samples.reserve(run.states.size());
  for (const robot_state_t& s : run.states) {
    if (!idx.matches(s)) idx.build(s, command_joints, run.path);
    Sample a;
    a.tick = s.tick;
    a.t = static_cast<double>(s.utime) * 1e-6;
    for (int k = 0; k < 3; ++k) a.com[k] = s.com[k];
    a.pelvis_x = s.base_position[0];
    a.pelvis_z = s.base_position[2];
    for (int side = 0; side < 2; ++side) {
      a.knee[side] = s.q[idx.knee[side]];
      if (idx.toe[side] >= 0) {
        a.toe[side] = s.q[idx.toe[side]];
        a.toe_tau[side] = s.tau[idx.toe[side]];
      }
      a.foot_contact[side] = s.foot_contact[side];
      a.toe_contact[side] = s.toe_contact[side];
    }
    for (int side = 0; side < 2; ++side) {
      a.grf_x[side] = s.foot_wrench[side][0] + s.toe_wrench[side][0];
      a.grf_z[side] = s.foot_wrench[side][2] + s.toe_wrench[side][2];
      // Moment about the world origin, ground at z = 0: CoP_x = -m_y / f_z.
      const double my = s.foot_wrench[side][4] + s.toe_wrench[side][4];
      if (a.grf_z[side] > 20.0) a.cop_x[side] = -my / a.grf_z[side];
    }
    for (int j : idx.actuated) a.positive_power += std::max(s.tau[j] * s.qd[j], 0.0);

    while (ci < run.commands.size() && run.commands[ci].tick < s.tick) ++ci;
    if (ci < run.commands.size() && run.commands[ci].tick == s.tick) {
      a.has_command = true;
      a.knee_state[0] = run.commands[ci].knee_state[0];
      a.knee_state[1] = run.commands[ci].knee_state[1];
      ++w.commands_matched;
    }
    while (pi < run.plans.size() && run.plans[pi].tick < s.tick) ++pi;
    if (pi < run.plans.size() && run.plans[pi].tick == s.tick) {
      const walking_plan_t& p = run.plans[pi];
      a.has_plan = true;
      a.support = p.support;
      a.plan_toe_off[0] = p.toe_off[0];
      a.plan_toe_off[1] = p.toe_off[1];
      ++w.plans_matched;
    }
    w.samples.push_back(a);
  }
  w.has_toes = idx.toe[0] >= 0 || idx.toe[1] >= 0;
  w.actuated_joints = idx.actuated_names;
  return w;
}

}  // namespace hallux::walk_report
