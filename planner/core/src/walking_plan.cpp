#include "hallux/planner/walking_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "hallux/planner/terrain_fit.hpp"

namespace hallux::planner {

PlannerSetup make_setup(const model::RobotModel& model, const GaitParameters& p, double com_height,
                        const terrain::Terrain& terrain) {
  PlannerSetup s;
  s.com_height = p.com_height > 0.0 ? p.com_height : com_height;
  if (!(s.com_height > 0.2)) throw ConfigError("com_height = " + std::to_string(s.com_height) + ": must be > 0.2 m");
  s.omega = std::sqrt(p.gravity / s.com_height);
  for (int side = 0; side < 2; ++side) s.cmp[side] = compute_cmp_offsets(model, side, p.toe_fraction);
  s.preview_steps = p.preview_steps;
  s.final_transfer_time = p.final_transfer_time;
  s.min_initial_transfer = p.initial_transfer_time;
  s.terrain = terrain;
  s.swing_clearance = p.swing_clearance;
  s.adjust = step_adjust_options(p);
  s.landing = SwingLanding{p.touchdown_speed, p.touchdown_height};
  return s;
}

WalkingPlan::WalkingPlan(const PlannerSetup& setup, const std::vector<Foothold>& initial,
                         const Eigen::Vector2d& xi_rest)
    : setup_(setup), xi_start_(xi_rest), rest_(xi_rest) {
  initial_[0] = initial.at(0);
  initial_[1] = initial.at(1);
  initial_[0].side = kLeft;
  initial_[1].side = kRight;
  if (!setup_.terrain.flat()) {
    for (int side = 0; side < 2; ++side) {
      const double ground = ground_under(setup_.terrain, initial_[side], setup_.cmp[side]).high;
      sole_offset_[side] = initial_[side].position.z() - ground;
    }
  }
  rebuild();
}

void WalkingPlan::start(double t_start, std::vector<Footstep> steps) {
  t_start_ = t_start;
  steps_ = std::move(steps);
  shifted_.clear();
  retargets_.clear();
  fit_swing_from_ = 0;
  if (!steps_.empty()) steps_[0].transfer_time = std::max(steps_[0].transfer_time, setup_.min_initial_transfer);
  rebuild();
  if (!phases_.empty()) connect(t_start_, IcpSample{xi_start_, Eigen::Vector2d::Zero(), xi_start_});
}

void WalkingPlan::rebuild() {
  phases_.clear();
  windows_.clear();
  seams_.clear();
  feet_before_.assign(1, {initial_[0], initial_[1]});
  connector_ = IcpConnector();
  shifted_.resize(steps_.size(), Eigen::Vector2d::Zero());
  retargets_.resize(steps_.size());
  if (!setup_.terrain.flat()) fit_terrain(fit_swing_from_);
  if (steps_.empty()) {
    rest_ = xi_start_;
    return;
  }
  double t = t_start_;
  std::vector<Foothold> feet = feet_before_[0];
  Eigen::Vector2d r = xi_start_;  // at rest the CMP is under the ICP
  for (size_t k = 0; k < steps_.size(); ++k) {
    const Footstep& s = steps_[k];
    const Foothold& stance = feet[other(s.foothold.side)];
    const Eigen::Vector2d entry = entry_cmp(stance), exit = exit_cmp(stance);
    const int step = static_cast<int>(k);
    phases_.push_back({PhaseType::Transfer, t, t + s.transfer_time, step, r, entry});
    t += s.transfer_time;
    phases_.push_back({PhaseType::Swing, t, t + s.swing_time, step, entry, exit});
    t += s.swing_time;
    r = exit;
    feet[s.foothold.side] = s.foothold;
    feet_before_.push_back(feet);
  }
  rest_ = 0.5 * (feet[0].xy() + feet[1].xy());
  const int n = static_cast<int>(steps_.size());
  phases_.push_back({PhaseType::FinalTransfer, t, t + setup_.final_transfer_time, n, r, rest_});

  // One backward solution per preview window.
  const int preview = setup_.preview_steps > 0 ? setup_.preview_steps : n + 1;
  for (int k = 0; k <= n; ++k) {
    std::vector<CmpSegment> segments;
    for (const Phase& ph : phases_)
      if (ph.step >= k && ph.step < k + preview && (ph.step < n || k + preview > n))
        segments.push_back({ph.t0, ph.t1, ph.r0, ph.r1});
    const Eigen::Vector2d xi_end = segments.back().r1;
    windows_.emplace_back(std::move(segments), setup_.omega, xi_end);
  }
  // Seams: through each transfer after the first, from the previous window onto this one.
  seams_.resize(n + 1);
  for (const Phase& ph : phases_)
    if (ph.type != PhaseType::Swing && ph.step > 0)
      seams_[ph.step] =
          IcpConnector(ph.t0, windows_[ph.step - 1].at(ph.t0), ph.t1, windows_[ph.step].at(ph.t1), setup_.omega);
}

int WalkingPlan::phase_index(double t) const {
  if (phases_.empty() || t < phases_.front().t0) return -1;
  const auto it =
      std::upper_bound(phases_.begin(), phases_.end(), t, [](double v, const Phase& p) { return v < p.t0; });
  const int i = static_cast<int>(it - phases_.begin()) - 1;
  return t < phases_[i].t1 ? i : static_cast<int>(phases_.size());
}

void WalkingPlan::connect(double t_from, const IcpSample& from) {
  const int i = phase_index(t_from);
  if (i < 0 || i >= static_cast<int>(phases_.size())) return;
  int end = i;
  while (phases_[end].t1 - t_from < setup_.min_connector_time && end + 1 < static_cast<int>(phases_.size())) ++end;
  const double t_to = phases_[end].t1;
  if (!(t_to > t_from)) return;
  const IcpSample to = windows_[phases_[end].step].at(t_to);
  connector_ = IcpConnector(t_from, from, t_to, to, setup_.omega);
}

PlanSample WalkingPlan::sample(double t) const {
  PlanSample out;
  out.t = t;
  const int i = phase_index(t);
  if (i < 0 || i >= static_cast<int>(phases_.size())) {
    const bool before = i < 0;
    const Eigen::Vector2d xi = before ? xi_start_ : rest_;
    out.icp = IcpSample{xi, Eigen::Vector2d::Zero(), xi};
    out.step = before ? -1 : static_cast<int>(steps_.size());
    const auto& feet = before ? feet_before_.front() : feet_before_.back();
    out.feet[0] = feet[0];
    out.feet[1] = feet[1];
    if (!setup_.terrain.flat()) out.ground_height = 0.5 * (ground_offset(feet[0]) + ground_offset(feet[1]));
    return out;
  }
  const Phase& ph = phases_[i];
  out.phase = &ph;
  out.step = ph.step;
  if (connector_.covers(t))
    out.icp = connector_.at(t);
  else if (seams_[ph.step].covers(t))
    out.icp = seams_[ph.step].at(t);
  else
    out.icp = windows_[ph.step].at(t);
  const auto& feet = feet_before_[ph.step];
  out.feet[0] = feet[0];
  out.feet[1] = feet[1];
  out.support = kDoubleSupport;
  if (ph.type == PhaseType::Swing) {
    const Footstep& s = steps_[ph.step];
    const int side = s.foothold.side;
    out.support = side == kLeft ? kRightSupport : kLeftSupport;
    out.swing_side = side;
    out.swing_phase = std::clamp((t - ph.t0) / (ph.t1 - ph.t0), 0.0, 1.0);
    out.swing = swing_sample(ph.step, feet[side], t);
  } else {
    out.transfer_phase = std::clamp((t - ph.t0) / (ph.t1 - ph.t0), 0.0, 1.0);
    if (ph.type == PhaseType::Transfer) out.unloading_side = steps_[ph.step].foothold.side;
    // The foot about to swing trails: a hint that it may roll onto its toes
    // (or the front edge of a flat sole).
    if (ph.type == PhaseType::Transfer && ph.step > 0 && setup_.toe_off_hints)
      out.toe_off[steps_[ph.step].foothold.side] = true;
  }
  if (!setup_.terrain.flat()) {
    const Foothold& second = out.swing_side >= 0 ? steps_[ph.step].foothold : feet[1];
    out.ground_height =
        0.5 * (ground_offset(out.swing_side >= 0 ? feet[other(out.swing_side)] : feet[0]) + ground_offset(second));
  }
  return out;
}

double WalkingPlan::ground_offset(const Foothold& f) const {
  return ground_under(setup_.terrain, f, setup_.cmp[f.side]).high;
}

SwingSample WalkingPlan::swing_sample(int step, const Foothold& from, double t) const {
  const Footstep& s = steps_[step];
  const Phase& ph = phases_[2 * step + 1];
  // The swing as first planned, then each re-aiming blended in from its
  // time with a minimum-jerk s(u): position, velocity and acceleration stay
  // continuous, and the foot ends on the new target.
  Foothold target = s.foothold;
  for (const Retarget& r : retargets_[step]) target.position -= r.delta;
  SwingSample out = SwingTrajectory(from, target, s.swing_height, s.swing_time, setup_.landing).at(t - ph.t0);
  for (const Retarget& r : retargets_[step]) {
    if (!(t > r.t)) continue;
    const double T = ph.t1 - r.t, u = std::clamp((t - r.t) / T, 0.0, 1.0);
    const double u2 = u * u, u3 = u2 * u;
    out.position += (10 * u3 - 15 * u3 * u + 6 * u3 * u2) * r.delta;
    out.velocity += (30 * u2 - 60 * u3 + 30 * u3 * u) / T * r.delta;
    out.acceleration += (60 * u - 180 * u2 + 120 * u3) / (T * T) * r.delta;
  }
  return out;
}

void WalkingPlan::note(const std::string& text) {
  if (std::find(notes_.begin(), notes_.end(), text) == notes_.end()) notes_.push_back(text);
}

void WalkingPlan::fit_terrain(int first_swing) {
  Foothold feet[2] = {initial_[0], initial_[1]};
  char line[240];
  for (size_t k = 0; k < steps_.size(); ++k) {
    Footstep& s = steps_[k];
    const int side = s.foothold.side;
    const terrain::HeightRange g = ground_under(setup_.terrain, s.foothold, setup_.cmp[side]);
    if (!g.level()) {
      std::snprintf(line, sizeof line,
                    "step %zu (%s foot at x %.3f, y %.3f m) has its sole across a terrain edge (ground %.3f to "
                    "%.3f m under it): it rests on the higher part",
                    k, side_name(side), s.foothold.position.x(), s.foothold.position.y(), g.low, g.high);
      note(line);
    }
    s.foothold.position.z() = g.high + sole_offset_[side];
    if (static_cast<int>(k) >= first_swing) {
      const double h = clearing_swing_height(setup_.terrain, feet[side], s.foothold, s.swing_height, setup_.cmp[side],
                                             sole_offset_[side], setup_.swing_clearance);
      if (h > s.swing_height && h >= 0.5 - 1e-9) {
        std::snprintf(line, sizeof line,
                      "step %zu (%s foot): the swing cannot clear the terrain with %.2f m to spare within a 0.5 m "
                      "apex (a foothold next to an edge?)",
                      k, side_name(side), setup_.swing_clearance);
        note(line);
      }
      s.swing_height = h;
    }
    feet[side] = s.foothold;
  }
}

void WalkingPlan::touchdown(int step, const Foothold& measured, double t_now) {
  if (step < 0 || step >= static_cast<int>(steps_.size())) return;
  const IcpSample before = sample(t_now).icp;
  const Foothold planned = steps_[step].foothold;
  for (size_t j = step; j < steps_.size(); ++j) {
    const int side = steps_[j].foothold.side;
    steps_[j].foothold = move_with(steps_[j].foothold, planned, measured);
    steps_[j].foothold.side = side;
  }
  rebuild();
  connect(t_now, before);
}

void WalkingPlan::set_steps(double t_now, std::vector<Footstep> steps, bool replace) {
  const PlanSample now = sample(t_now);
  const int n = static_cast<int>(steps_.size());
  if (now.step < 0) {  // not started yet: keep the start time
    if (replace) steps_.clear();
    steps_.insert(steps_.end(), steps.begin(), steps.end());
    start(t_start_, std::move(steps_));
    return;
  }
  if (now.step >= n && now.phase == nullptr) {  // walk over: a new one from here
    initial_[0] = feet_before_.back()[0];
    initial_[1] = feet_before_.back()[1];
    xi_start_ = rest_;
    start(t_now, std::move(steps));
    return;
  }
  // Keep what has started: every step before the current one, and the current
  // one if it is swinging.
  int keep = now.step;
  if (now.phase->type == PhaseType::Swing) keep = now.step + 1;
  std::vector<Footstep> kept(steps_.begin(), steps_.begin() + std::min(keep, n));
  if (!replace) kept.insert(kept.end(), steps_.begin() + std::min(keep, n), steps_.end());
  const size_t first_new = kept.size();
  shifted_.resize(first_new);
  retargets_.resize(first_new);
  kept.insert(kept.end(), steps.begin(), steps.end());
  // A transfer already under way lasts at least until the join can finish.
  if (now.phase->type == PhaseType::Transfer && first_new == static_cast<size_t>(keep) && first_new < kept.size())
    kept[first_new].transfer_time =
        std::max(kept[first_new].transfer_time, t_now - now.phase->t0 + setup_.min_connector_time);
  steps_ = std::move(kept);
  rebuild();
  connect(t_now, now.icp);
}

std::optional<StepAdjustment> WalkingPlan::adjust_to_icp(double t_now, const Eigen::Vector2d& xi_measured) {
  const StepAdjustOptions& o = setup_.adjust;
  if (!o.enabled) return std::nullopt;
  const PlanSample now = sample(t_now);
  if (!now.phase || now.phase->type == PhaseType::FinalTransfer) return std::nullopt;
  const Eigen::Vector2d error = xi_measured - now.icp.xi;
  if (!(error.norm() > o.threshold)) return std::nullopt;
  const bool swinging = now.phase->type == PhaseType::Swing;
  int k = now.step;
  if (swinging && now.phase->t1 - t_now < o.min_time) ++k;  // too late to re-aim this foot: the next one
  if (k >= static_cast<int>(steps_.size())) return std::nullopt;
  const int side = steps_[k].foothold.side;
  Foothold planned = steps_[k].foothold;
  planned.position.head<2>() -= shifted_[k];
  const Eigen::Vector2d total =
      step_shift(planned, feet_before_[k][other(side)], shifted_[k], error, now.phase->t1 - t_now, setup_.omega, o);
  const Eigen::Vector2d delta = total - shifted_[k];
  // A step at its limit, or one that would hardly move, is left alone: a
  // restart of the reference without a foot to go with it would only
  // follow the ICP wherever it went.
  if (delta.norm() < 0.5 * o.threshold) return std::nullopt;
  const Eigen::Vector3d before = steps_[k].foothold.position;
  for (size_t j = k; j < steps_.size(); ++j) steps_[j].foothold.position.head<2>() += delta;
  shifted_[k] = total;
  const bool reaim = swinging && k == now.step;
  if (reaim) fit_swing_from_ = std::max(fit_swing_from_, k + 1);  // a swing under way keeps its apex
  rebuild();
  if (reaim) retargets_[k].push_back({t_now, steps_[k].foothold.position - before});
  // The reference restarts at the measured ICP with the CMP where it was.
  connect(t_now, IcpSample{xi_measured, setup_.omega * (xi_measured - now.icp.cmp), now.icp.cmp});
  return StepAdjustment{t_now, k, error, delta, total};
}

}  // namespace hallux::planner
