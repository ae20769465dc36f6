#pragma once
// Shared set-up for the planner tests: the committed models, their standing
// feet, and the default plan on them (cached: the standing IK takes a while).

#include <map>
#include <string>

#include "hallux/model/kinematics.hpp"
#include "hallux/model/standing_pose.hpp"
#include "hallux/planner/walking_plan.hpp"

namespace hallux::planner::test {

inline std::string model_path(const std::string& file) {
  return std::string(HALLUX_SOURCE_DIR) + "/plant/models/" + file;
}

struct Standing {
  model::RobotModel model;
  model::RobotPose pose;
  std::vector<Foothold> feet;
  Eigen::Vector3d com;
};

// "flat" or "toe".
inline const Standing& standing(const std::string& which) {
  static std::map<std::string, Standing> cache;
  auto it = cache.find(which);
  if (it != cache.end()) return it->second;
  Standing s;
  s.model = model::load_urdf(model_path(which == "flat" ? "atlas_v3_flat.urdf" : "atlas_v3_toe.urdf"));
  s.pose = model::solve_standing_pose(s.model, {}).pose;
  s.feet = footholds_from_pose(s.model, s.pose);
  s.com = model::centre_of_mass(s.model, model::forward_kinematics(s.model, s.pose.base, s.pose.q));
  return cache.emplace(which, std::move(s)).first->second;
}

// The default walk (paper's gait), starting at t = 1 s, on flat ground or `terrain`.
inline WalkingPlan default_plan(const std::string& which, const GaitParameters& gait = {},
                                const terrain::Terrain& terrain = {}) {
  const Standing& s = standing(which);
  WalkingPlan plan(make_setup(s.model, gait, s.com.z(), terrain), s.feet, s.com.head<2>());
  const Foothold initial[2] = {s.feet[0], s.feet[1]};
  plan.start(1.0, make_footsteps(initial, gait));
  return plan;
}

// Largest change between samples 1 ms apart over [t0, t1].
struct Jumps {
  double xi = 0.0, xi_dot = 0.0, cmp = 0.0;
  double t_xi = 0.0, t_xi_dot = 0.0;
  // Largest |xi(t+dt) - xi(t) - dt (xi_dot(t) + xi_dot(t+dt)) / 2|: the
  // trapezoid residual, ~dt^2 / 8 |jump of xi_ddot| (~1e-6 m) where the
  // reference is C1; any seam in xi shows up here at full size.
  double seam = 0.0, t_seam = 0.0;
};
inline Jumps max_jumps(const WalkingPlan& plan, double t0, double t1) {
  Jumps j;
  PlanSample prev = plan.sample(t0);
  for (double t = t0 + 1e-3; t <= t1; t += 1e-3) {
    const PlanSample s = plan.sample(t);
    const double dx = (s.icp.xi - prev.icp.xi).norm(), dv = (s.icp.xi_dot - prev.icp.xi_dot).norm();
    if (dx > j.xi) {
      j.xi = dx;
      j.t_xi = t;
    }
    if (dv > j.xi_dot) {
      j.xi_dot = dv;
      j.t_xi_dot = t;
    }
    j.cmp = std::max(j.cmp, (s.icp.cmp - prev.icp.cmp).norm());
    const double r = (s.icp.xi - prev.icp.xi - 0.5e-3 * (s.icp.xi_dot + prev.icp.xi_dot)).norm();
    if (r > j.seam) {
      j.seam = r;
      j.t_seam = t;
    }
    prev = s;
  }
  return j;
}

}  // namespace hallux::planner::test
