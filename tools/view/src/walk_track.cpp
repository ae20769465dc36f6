#include "hallux/view/walk_track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "hallux/render/image.hpp"
#include "hallux/render/state_pose.hpp"
#include "hallux/view/frame_selection.hpp"
#include "hallux/view/view_error.hpp"
#include "hallux/walk_report/gait_events.hpp"
#include "hallux/walk_report/run_outcome.hpp"
#include "hallux/walk_report/walk_series.hpp"

namespace hallux::view {
namespace {
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

void put2(float* at, const std::optional<Eigen::Vector2d>& p) {
  if (!p) return;
  at[0] = static_cast<float>(p->x());
  at[1] = static_cast<float>(p->y());
}

void put2(float* at, const double* p) {
  if (!std::isfinite(p[0]) || !std::isfinite(p[1])) return;
  at[0] = static_cast<float>(p[0]);
  at[1] = static_cast<float>(p[1]);
}

bool same_steps(const std::vector<footstep_t>& a, const std::vector<footstep_t>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].side != b[i].side) return false;
    for (int k = 0; k < 3; ++k)
      if (a[i].position[k] != b[i].position[k]) return false;
    for (int k = 0; k < 4; ++k)
      if (a[i].orientation[k] != b[i].orientation[k]) return false;
  }
  return true;
}

// The overlay numbers of one state under the plan in force.
void overlay_floats(const robot_state_t& s, const walking_plan_t* plan, const std::vector<Eigen::Isometry3d>& poses,
                    const int knee_link[2], float* out) {
  std::fill(out, out + overlay::kFloats, kNaNf);
  put2(out + overlay::kCom, s.com);
  put2(out + overlay::kIcp, render::measured_icp(s));
  put2(out + overlay::kCop, render::measured_cop(s));
  if (plan) {
    put2(out + overlay::kIcpDes, plan->icp_des);
    put2(out + overlay::kCmpDes, plan->cmp_des);
  }
  for (int side = 0; side < 2; ++side)
    for (int toe = 0; toe < 2; ++toe) {
      const double* w = toe ? s.toe_wrench[side] : s.foot_wrench[side];
      float* at = out + overlay::kWrench + overlay::kWrenchStride * (2 * side + toe);
      const auto cop = render::centre_of_pressure(w);
      if (!cop) continue;
      put2(at, cop);
      for (int k = 0; k < 3; ++k) at[2 + k] = static_cast<float>(w[k]);
    }
  for (int side = 0; side < 2; ++side) {
    if (knee_link[side] < 0) continue;
    const Eigen::Vector3d p = poses[static_cast<size_t>(knee_link[side])].translation();
    for (int k = 0; k < 3; ++k) out[overlay::kKnee + 3 * side + k] = static_cast<float>(p[k]);
  }
}

void append_pose(const Eigen::Isometry3d& pose, std::vector<float>& out) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.linear());
  out.insert(out.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                         static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()),
                         static_cast<float>(q.w())});
}

void add_series(const walk_report::WalkSeries& series, double weight, WalkTrack& t) {
  for (const walk_report::Sample& a : series.samples) {
    t.series_t.push_back(a.t);
    t.knee_left.push_back(static_cast<float>(a.knee[0]));
    t.com_z.push_back(static_cast<float>(a.com[2]));
    t.grf_x_bw.push_back(static_cast<float>(a.grf_x[0] / weight));
    t.grf_z_bw.push_back(static_cast<float>(a.grf_z[0] / weight));
  }
}

void add_events(const walk_report::WalkSeries& series, double contact_hold, WalkTrack& t) {
  for (int side = 0; side < 2; ++side) {
    const auto events = walk_report::contact_events(series, side, contact_hold);
    for (const auto& e : events)
      (e.edge == walk_report::ContactEdge::HeelStrike ? t.heel_strikes : t.toe_offs).push_back({e.t, side, e.index});
    if (side == 0)
      for (const auto& st : walk_report::complete_stances(events))
        t.left_stances.emplace_back(series.samples[st.begin].t, series.samples[st.end].t);
  }
  auto by_time = [](const GaitEvent& a, const GaitEvent& b) { return a.t < b.t; };
  std::sort(t.heel_strikes.begin(), t.heel_strikes.end(), by_time);
  std::sort(t.toe_offs.begin(), t.toe_offs.end(), by_time);
}

}  // namespace

WalkTrack make_track(const std::string& label, const run_log::RunLog& run, const model::RobotModel& model,
                     const std::string& urdf, const RobotGeometry& geometry, const TrackOptions& options) {
  if (run.states.empty())
    throw ViewError("'" + run.path + "' has no ROBOT_STATE messages (" + std::to_string(run.events) +
                    " LCM events); give the log of a hallux walk (hallux-walk --log, tools/hallux)");
  WalkTrack t;
  t.label = label;
  t.log_path = run.path;
  t.model_name = run.states.front().model_name;
  t.urdf = urdf;
  t.has_toes = model.has_toes();
  t.body_weight_n = model.total_mass() * render::kGravity;
  t.foot = render::FootOutline::from_model(model);
  t.log_states = run.states.size();

  walk_report::WalkSeries series;
  try {
    series = walk_report::make_series(run);
  } catch (const walk_report::InputError& e) {
    throw ViewError(e.what());
  }
  add_series(series, t.body_weight_n, t);
  add_events(series, options.contact_hold, t);
  t.outcome = walk_report::run_outcome(series, walk_report::walking_window(series)).text;

  int knee_link[2] = {-1, -1};
  for (int side = 0; side < 2; ++side) {
    const int j = model.find_joint(walk_report::kKneeJoint[side]);
    if (j >= 0) knee_link[side] = model.joints[static_cast<size_t>(j)].child_link;
  }

  std::vector<double> times;
  for (const robot_state_t& s : run.states) times.push_back(static_cast<double>(s.utime) * 1e-6);
  std::vector<std::size_t> frames = select_frames(times, options.rate_hz);
  for (const auto* events : {&t.heel_strikes, &t.toe_offs})
    for (const GaitEvent& e : *events) frames.push_back(e.state);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());

  render::StatePoser poser(model);
  std::vector<Eigen::Isometry3d> poses;
  std::size_t plan = 0, command = 0;  // both ascend in tick, like the states
  const walking_plan_t* plan_now = nullptr;
  for (std::size_t i : frames) {
    const robot_state_t& s = run.states[i];
    while (plan < run.plans.size() && run.plans[plan].tick <= s.tick) plan_now = &run.plans[plan++];
    while (command + 1 < run.commands.size() && run.commands[command + 1].tick <= s.tick) ++command;
    try {
      if (!poser.link_poses(s, poses)) {
        ++t.skipped_states;
        continue;
      }
    } catch (const render::RenderError& e) {
      throw ViewError("'" + run.path + "': " + e.what());
    }
    t.frame_t.push_back(times[i]);
    for (const LinkGeometry& lg : geometry.links) append_pose(poses[static_cast<size_t>(lg.link)], t.poses);
    t.overlays.resize(t.overlays.size() + overlay::kFloats);
    overlay_floats(s, plan_now, poses, knee_link, t.overlays.data() + t.overlays.size() - overlay::kFloats);
    const bool commanded = !run.commands.empty() && run.commands[command].tick <= s.tick;
    for (int side = 0; side < 2; ++side)
      t.knee_state.push_back(commanded ? run.commands[command].knee_state[side] : std::int8_t{-1});
    std::int32_t set = -1;
    if (plan_now && !plan_now->footsteps.empty()) {
      if (t.footstep_sets.empty() || !same_steps(t.footstep_sets.back(), plan_now->footsteps))
        t.footstep_sets.push_back(plan_now->footsteps);
      set = static_cast<std::int32_t>(t.footstep_sets.size() - 1);
    }
    t.footstep_set.push_back(set);
  }
  if (t.frame_t.empty())
    throw ViewError("'" + run.path + "': none of its " + std::to_string(run.states.size()) +
                    " states is drawable (NaN or a zero quaternion in every one)");
  return t;
}

}  // namespace hallux::view
