#include "synthetic_walk.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "hallux/joint_command_t.hpp"
#include "hallux/robot_state_t.hpp"
#include "hallux/status_t.hpp"
#include "hallux/walking_plan_t.hpp"

namespace hallux::walk_report::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kW = 2.0 * kPi;  // 1 Hz

bool in(double t, double a, double b) { return t >= a && t < b; }

// Left foot on the ground (sole or toe link), with chatter at the first
// touchdown and at the second lift-off that the tool must filter.
bool left_down(double t) {
  if (in(t, kLand1, kLand1 + 0.003) || in(t, kLand1 + 0.006, kSwing3 - 0.004)) return true;
  if (in(t, kSwing3 - 0.002, kSwing3)) return true;  // lifts at kSwing3 - 0.004, 2 ms blip, off at kSwing3
  if (t >= kLand3) return true;
  return t < kSwing1;
}
bool right_down(double t) { return !in(t, kSwing2, kLand2); }

int support(double t) {
  if (t < kSwing1 || t >= kStand) return 3;
  if (in(t, kSwing1, kLand1) || in(t, kSwing3, kLand3)) return 2;  // right single while the left swings
  if (in(t, kSwing2, kLand2)) return 1;
  return 0;
}

std::vector<std::string> joint_names(const SyntheticWalk& w) {
  std::vector<std::string> n = {w.knees ? "l_leg_kny" : "l_leg_knee", w.knees ? "r_leg_kny" : "r_leg_knee", "l_leg_hpy",
                                "r_leg_hpy", "back_bkz"};
  if (w.toes) {
    n.push_back("l_leg_toe");
    n.push_back("r_leg_toe");
  }
  return n;
}

template <class Msg>
void write(lcm::LogFile& log, const std::string& channel, const Msg& m, int64_t utime, int64_t& eventnum) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  lcm::LogEvent e;
  e.eventnum = eventnum++;
  e.timestamp = utime;
  e.channel = channel;
  e.datalen = static_cast<int32_t>(buf.size());
  e.data = buf.data();
  if (log.writeEvent(&e) != 0) throw std::runtime_error("cannot write the synthetic log");
}

status_t status(const std::string& code, int8_t level, int64_t tick, const std::string& text) {
  status_t s;
  s.run_id = 1;
  s.utime = tick * 1000;
  s.tick = tick;
  s.process = "hallux-plant";
  s.level = level;
  s.code = code;
  s.message = text;
  s.solve_time_us = 0.0;
  s.deadline_misses = 0;
  return s;
}

}  // namespace

double com_x(double t) { return 0.4 * t; }
double com_z(double t) { return 1.0 + 0.02 * std::sin(kW * t); }
double left_knee(double t) { return 0.5 + (t < 2.5 ? 0.3 : 0.1) * std::sin(kW * t); }

double left_grf_x(double t) {
  if (!in(t, kLand1, kSwing3)) return 0.0;
  // Rises through the stance; a larger spike early in it must not count as toe-off.
  return 100.0 * (t - kLand1) + (std::abs(t - 1.3) < 0.01 ? 300.0 : 0.0);
}

double left_grf_z(double t) {
  if (!in(t, kLand1, kSwing3)) return t < kSwing1 ? 700.0 : 0.0;
  // Humps broad enough that the 20 Hz low-pass keeps their peaks.
  auto hump = [t](double centre, double half_width) { return std::max(0.0, 1.0 - std::abs(t - centre) / half_width); };
  return 800.0 + 700.0 * hump(1.5, 0.15)  // outside the last 30 %
         + 400.0 * hump(2.2, 0.12);       // inside
}

// l_leg_hpy: tau = 30 sin(wt), qd = 2 sin(wt): power 60 sin^2(wt) >= 0.
// r_leg_hpy: tau = -20 cos(wt), qd = 1: positive on the lobes where cos < 0.
double positive_work(double t) {
  const double hip_l = 60.0 * (t / 2.0 - std::sin(2.0 * kW * t) / (4.0 * kW));
  // integral of max(-20 cos(wt), 0): 20/pi per whole period, plus the part of
  // the current period (negative lobe on [0.25, 0.75) of each period).
  const double periods = std::floor(t), f = t - periods;
  auto lobe = [](double a, double b) { return 20.0 * (std::sin(kW * a) - std::sin(kW * b)) / kW; };
  const double hip_r = 20.0 / kPi * periods + (f > 0.25 ? lobe(0.25, std::min(f, 0.75)) : 0.0);
  return hip_l + hip_r;
}

int left_knee_state(double t) {
  if (t < kSwing1) return -1;
  if (t < kSwing1 + 0.28) return 3;  // Bent, then Straight at 40 % of the 0.7 s swing
  if (t < kLand1) return 1;
  if (t < kLand1 + 0.14) return 0;   // Straighten, Straight at 20 %
  if (t < kSwing2 + 0.35) return 1;  // Collapse at 50 % of the right swing
  if (t < kSwing3) return 2;
  if (t < kSwing3 + 0.28) return 3;
  if (t < kLand3) return 1;
  if (t < kLand3 + 0.14) return 0;
  return 1;
}

std::string write_synthetic_log(const std::string& path, const SyntheticWalk& w) {
  lcm::LogFile log(path, "w");
  if (!log.good()) throw std::runtime_error("cannot create " + path);
  int64_t eventnum = 0;
  const std::vector<std::string> names = joint_names(w);
  const int nj = static_cast<int>(names.size());
  const int64_t ticks = static_cast<int64_t>(kDuration * 1000.0 + 0.5);
  for (int64_t k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    const int64_t utime = k * 1000;
    if (w.fall_at > 0 && t >= w.fall_at) {
      write(log, "STATUS", status("fell", status_t::FATAL, k, "fell at t=" + std::to_string(t)), utime, eventnum);
      write(log, "STATUS", status("end", status_t::FATAL, k, "fell"), utime, eventnum);
      return path;
    }
    if (w.states) {
      robot_state_t s{};
      s.run_id = 1;
      s.plan_tick = k - 1;
      s.tick = k;
      s.utime = utime;
      s.model_name = w.toes ? "synthetic_toe" : "synthetic_flat";
      s.num_joints = nj;
      s.joint_name = names;
      s.q.assign(nj, 0.0);
      s.qd.assign(nj, 0.0);
      s.tau.assign(nj, 0.0);
      s.q[0] = left_knee(t) + w.shift;
      s.q[1] = 0.2;
      s.tau[2] = 30.0 * std::sin(kW * t);
      s.qd[2] = 2.0 * std::sin(kW * t);
      s.tau[3] = -20.0 * std::cos(kW * t);
      s.qd[3] = 1.0;
      s.tau[4] = -5.0;  // negative power: counts as 0
      s.qd[4] = 1.0;
      if (w.toes) {  // passive springs: large power that must not count as work
        s.q[5] = 0.1 * std::sin(kW * t);
        s.tau[5] = -300.0 * s.q[5];
        s.qd[5] = 10.0;
        s.tau[6] = 100.0;
        s.qd[6] = 10.0;
      }
      s.com[0] = com_x(t);
      s.com[2] = com_z(t) + 0.1 * w.shift;
      s.base_position[0] = com_x(t) - 0.05;
      s.base_position[2] = com_z(t) - 0.15;
      s.base_orientation[0] = 1.0;
      // The plant's first state has no contact force yet: tick 0 reads "no contact".
      const bool first = k == 0;
      const bool l = !first && left_down(t), r = !first && right_down(t);
      // With toes the left load moves to the toe link at heel rise; split
      // 60/40 otherwise, so only the sum is the GRF.
      const bool heel_up = w.toes && in(t, kHeelRise, kSwing3);
      s.foot_contact[0] = l && !heel_up;
      s.toe_contact[0] = l && w.toes;
      s.foot_contact[1] = r;
      s.toe_contact[1] = r && w.toes;
      const double share = heel_up ? 0.0 : (w.toes ? 0.6 : 1.0);
      s.foot_wrench[0][0] = share * left_grf_x(t);
      s.foot_wrench[0][2] = share * (left_grf_z(t) + 1000.0 * w.shift);
      s.toe_wrench[0][0] = (1.0 - share) * left_grf_x(t);
      s.toe_wrench[0][2] = (1.0 - share) * (left_grf_z(t) + 1000.0 * w.shift);
      s.foot_wrench[1][2] = r ? 700.0 : 0.0;
      write(log, "ROBOT_STATE", s, utime, eventnum);
      if (k == 1000) {  // the lockstep plant re-sends an unanswered state: the copy is ignored
        robot_state_t again = s;
        again.com[0] = 99.0;
        write(log, "ROBOT_STATE", again, utime, eventnum);
      }
    }
    walking_plan_t p{};
    p.run_id = 1;
    p.tick = k;
    p.utime = utime;
    p.support = static_cast<int8_t>(support(t));
    p.swing_side = static_cast<int8_t>(p.support == 2 ? 0 : p.support == 1 ? 1 : -1);
    p.swing_phase = -1.0;
    p.toe_off[0] = w.toes && in(t, kSwing2 + 0.7, kSwing3);
    p.num_footsteps = 0;
    write(log, "WALKING_PLAN", p, utime, eventnum);

    joint_command_t c{};
    c.run_id = 1;
    c.tick = k;
    c.utime = utime;
    c.source = "synthetic";
    for (int j = 0; j < nj; ++j)
      if (names[j].find("_toe") == std::string::npos) c.joint_name.push_back(names[j]);
    c.num_joints = static_cast<int32_t>(c.joint_name.size());
    c.tau.assign(c.num_joints, 0.0);
    c.q_des = c.qd_des = c.kp = c.kd = c.tau;
    c.knee_state[0] = static_cast<int8_t>(left_knee_state(t));
    c.knee_state[1] = -1;
    write(log, "JOINT_COMMAND", c, utime, eventnum);
  }
  if (w.plant_end) write(log, "STATUS", status("end", status_t::OK, ticks, "finished"), ticks * 1000, eventnum);
  return path;
}

}  // namespace hallux::walk_report::test
