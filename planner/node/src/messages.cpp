#include "hallux/planner/messages.hpp"

#include <cmath>
#include <cstdio>

namespace hallux::planner {
namespace {

bool finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

double yaw_of(const double q[4]) {
  const Eigen::Quaterniond r(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d x = r.normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

}  // namespace

footstep_t to_message(const Footstep& s) {
  footstep_t m;
  m.side = static_cast<int8_t>(s.foothold.side);
  for (int i = 0; i < 3; ++i) m.position[i] = s.foothold.position[i];
  const Eigen::Quaterniond q(Eigen::AngleAxisd(s.foothold.yaw, Eigen::Vector3d::UnitZ()));
  m.orientation[0] = q.w();
  m.orientation[1] = q.x();
  m.orientation[2] = q.y();
  m.orientation[3] = q.z();
  m.swing_height = s.swing_height;
  m.swing_time = s.swing_time;
  m.transfer_time = s.transfer_time;
  return m;
}

Footstep from_message(const footstep_t& m) {
  Footstep s;
  s.foothold.side = m.side;
  s.foothold.position = Eigen::Vector3d(m.position[0], m.position[1], m.position[2]);
  s.foothold.yaw = yaw_of(m.orientation);
  s.swing_height = m.swing_height;
  s.swing_time = m.swing_time;
  s.transfer_time = m.transfer_time;
  return s;
}

footstep_plan_t to_message(const std::vector<Footstep>& steps, bool replace, int64_t utime) {
  footstep_plan_t m;
  m.run_id = 0;  // for every run
  m.utime = utime;
  m.replace = replace;
  for (const Footstep& s : steps) m.steps.push_back(to_message(s));
  m.num_steps = static_cast<int32_t>(m.steps.size());
  return m;
}

std::string check_footstep_plan(const footstep_plan_t& m) {
  if (m.num_steps != static_cast<int32_t>(m.steps.size()) || m.num_steps <= 0)
    return "FOOTSTEP_PLAN with num_steps = " + std::to_string(m.num_steps) + " and " + std::to_string(m.steps.size()) +
           " steps (needs at least one)";
  for (size_t i = 0; i < m.steps.size(); ++i) {
    const footstep_t& s = m.steps[i];
    const std::string which = "FOOTSTEP_PLAN step " + std::to_string(i) + ": ";
    if (s.side != 0 && s.side != 1) return which + "side must be 0 (left) or 1 (right)";
    if (!finite(s.position, 3) || !finite(s.orientation, 4)) return which + "position/orientation not finite";
    const double qn = std::sqrt(s.orientation[0] * s.orientation[0] + s.orientation[1] * s.orientation[1] +
                                s.orientation[2] * s.orientation[2] + s.orientation[3] * s.orientation[3]);
    if (std::abs(qn - 1.0) > 1e-3) return which + "orientation is not a unit quaternion (w, x, y, z)";
    if (!(s.swing_height >= 0.0 && s.swing_height <= 0.5)) return which + "swing_height must be 0..0.5 m";
    if (!(s.swing_time >= 0.05 && s.swing_time <= 20.0) || !(s.transfer_time >= 0.05 && s.transfer_time <= 20.0))
      return which + "swing_time and transfer_time must be 0.05..20 s";
  }
  return "";
}

std::string check_reach(const footstep_plan_t& m, const std::vector<Foothold>& before) {
  auto where = [](const Eigen::Vector3d& p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", p.x(), p.y(), p.z());
    return std::string(buf);
  };
  for (size_t i = 0; i < m.steps.size(); ++i) {
    const Eigen::Vector3d p(m.steps[i].position[0], m.steps[i].position[1], m.steps[i].position[2]);
    const Eigen::Vector3d* previous = nullptr;
    Eigen::Vector3d step_before;
    if (i > 0) {
      step_before = Eigen::Vector3d(m.steps[i - 1].position[0], m.steps[i - 1].position[1], m.steps[i - 1].position[2]);
      previous = &step_before;
    } else {
      for (const Foothold& f : before)
        if (!previous || (f.xy() - p.head<2>()).norm() < (previous->head<2>() - p.head<2>()).norm())
          previous = &f.position;
    }
    if (!previous) continue;
    // hypot: a squared norm overflows for a step at 1e300.
    const double across = std::hypot(p.x() - previous->x(), p.y() - previous->y());
    const double rise = std::abs(p.z() - previous->z());
    if (!(across <= kStepReach && rise <= kStepRise)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " is %.3g m across and %.3g m up or down from ", across, rise);
      char reach[160];
      std::snprintf(reach, sizeof reach, ": a step must land within %.1f m across and %.1f m up or down of it",
                    kStepReach, kStepRise);
      return "FOOTSTEP_PLAN step " + std::to_string(i) + " at " + where(p) + buf +
             (i > 0 ? "the step before it " : "the nearest foothold ") + where(*previous) + reach;
    }
  }
  return "";
}

namespace {

bool in_model_order(const robot_state_t& m, const model::RobotModel& model) {
  if (m.joint_name.size() != model.joints.size()) return false;
  for (size_t i = 0; i < model.joints.size(); ++i)
    if (m.joint_name[i] != model.joints[i].name) return false;
  return true;
}

// The model's index of the state's joint i, -1 if the model lacks it.
int model_joint(const robot_state_t& m, const model::RobotModel& model, int i) {
  const auto k = static_cast<size_t>(i);
  if (k < model.joints.size() && m.joint_name[k] == model.joints[k].name) return i;
  return model.find_joint(m.joint_name[k]);
}

}  // namespace

std::string check_state(const robot_state_t& m, const model::RobotModel& model) {
  const auto n = static_cast<size_t>(m.num_joints);
  if (m.num_joints < 0 || m.joint_name.size() != n || m.q.size() != n)
    return "ROBOT_STATE tick " + std::to_string(m.tick) + ": num_joints does not match the joint arrays";
  if (!finite(m.com, 3) || !finite(m.com_velocity, 3) || !finite(m.base_position, 3) ||
      !finite(m.base_orientation, 4) || !finite(m.q.data(), m.num_joints))
    return "ROBOT_STATE tick " + std::to_string(m.tick) + ": NaN or infinite values";
  // The plant sends the model's joints in the model's order: then every one
  // is known and present, without the searches below.
  if (in_model_order(m, model)) return "";
  for (const std::string& name : m.joint_name)
    if (model.find_joint(name) < 0)
      return "ROBOT_STATE has joint '" + name + "' that model '" + model.name +
             "' lacks (give hallux-planner the plant's --model)";
  // The feet are placed by forward kinematics: every joint above them must be there.
  for (int link : {model.foot_link[0], model.foot_link[1], model.toe_link[0], model.toe_link[1]}) {
    for (int l = link; l >= 0 && model.links[l].parent_joint >= 0;) {
      const model::Joint& joint = model.joints[model.links[l].parent_joint];
      bool found = false;
      for (const std::string& name : m.joint_name) found = found || name == joint.name;
      if (!found)
        return "ROBOT_STATE lacks joint '" + joint.name + "' of model '" + model.name +
               "' (give hallux-planner the plant's --model)";
      l = joint.parent_link;
    }
  }
  return "";
}

model::RobotPose pose_from_state(const robot_state_t& m, const model::RobotModel& model) {
  model::RobotPose pose;
  pose.q = Eigen::VectorXd::Zero(model.num_joints());
  for (int i = 0; i < m.num_joints; ++i) {
    const int j = model_joint(m, model, i);
    if (j >= 0) pose.q[j] = m.q[i];
  }
  const Eigen::Quaterniond qb(m.base_orientation[0], m.base_orientation[1], m.base_orientation[2],
                              m.base_orientation[3]);
  pose.base.linear() = qb.normalized().toRotationMatrix();
  pose.base.translation() = Eigen::Vector3d(m.base_position[0], m.base_position[1], m.base_position[2]);
  return pose;
}

walking_plan_t to_message(const WalkingPlan& plan, const PlanSample& s, int64_t tick, int64_t utime, int preview) {
  walking_plan_t m;
  m.run_id = 0;  // the node sets the run it answers
  m.tick = tick;
  m.utime = utime;
  for (int i = 0; i < 2; ++i) {
    m.icp_des[i] = s.icp.xi[i];
    m.icp_vel_des[i] = s.icp.xi_dot[i];
    m.cmp_des[i] = s.icp.cmp[i];
    m.toe_off[i] = s.toe_off[i];
  }
  // Over terrain the CoM height follows the ground under the feet.
  m.com_height_des = plan.setup().com_height + s.ground_height;
  m.omega = plan.setup().omega;
  m.support = static_cast<int8_t>(s.support);
  m.swing_side = static_cast<int8_t>(s.swing_side);
  m.swing_phase = s.swing_phase;
  m.transfer_phase = s.transfer_phase;
  m.unloading_side = static_cast<int8_t>(s.unloading_side);
  for (int i = 0; i < 3; ++i) {
    m.swing_position[i] = s.swing.position[i];
    m.swing_velocity[i] = s.swing.velocity[i];
    m.swing_acceleration[i] = s.swing.acceleration[i];
  }
  m.swing_orientation[0] = s.swing.orientation.w();
  m.swing_orientation[1] = s.swing.orientation.x();
  m.swing_orientation[2] = s.swing.orientation.y();
  m.swing_orientation[3] = s.swing.orientation.z();
  const int n = static_cast<int>(plan.steps().size());
  const int first = std::max(s.step, 0);
  const int last = preview > 0 ? std::min(n, first + preview) : n;
  for (int k = first; k < last; ++k) m.footsteps.push_back(to_message(plan.steps()[k]));
  m.num_footsteps = static_cast<int32_t>(m.footsteps.size());
  return m;
}

}  // namespace hallux::planner
