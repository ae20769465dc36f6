#include "hallux/model/standing_pose.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <sstream>

#include "hallux/model/kinematics.hpp"

namespace hallux::model {
namespace {

// Joints from the root down to `link`, root first.
std::vector<int> chain_to(const RobotModel& model, int link) {
  std::vector<int> chain;
  for (int l = link; model.links[l].parent_joint >= 0; l = model.joints[model.links[l].parent_joint].parent_link)
    chain.insert(chain.begin(), model.links[l].parent_joint);
  return chain;
}

// sin(angle) * axis of R: zero exactly when R is the identity (near it).
Eigen::Vector3d rotation_error(const Eigen::Matrix3d& R) {
  return 0.5 * Eigen::Vector3d(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
}

struct Problem {
  const RobotModel& model;
  const StandingPoseOptions& options;
  std::vector<int> free_joints;  // leg chains
  Eigen::VectorXd q_nominal;
  Eigen::Vector3d sole_offset[2];  // sole centre in foot frame
  int evaluations = 0;

  RobotPose pose(const double* x) const {
    RobotPose p;
    p.q = q_nominal;
    p.base.translation() = Eigen::Vector3d(x[0], x[1], options.root_height);
    for (size_t i = 0; i < free_joints.size(); ++i) p.q[free_joints[i]] = x[2 + i];
    return p;
  }

  // 14 residuals: per foot 3 position + 3 orientation, then CoM x, y.
  Eigen::VectorXd residuals(const double* x) {
    ++evaluations;
    const RobotPose p = pose(x);
    const auto X = forward_kinematics(model, p.base, p.q);
    Eigen::VectorXd r(14);
    for (int side = 0; side < 2; ++side) {
      const Eigen::Isometry3d& F = X[model.foot_link[side]];
      const Eigen::Vector3d target(0.0, side == 0 ? options.stance_width / 2 : -options.stance_width / 2, 0.0);
      r.segment<3>(6 * side) = F * sole_offset[side] - target;
      r.segment<3>(6 * side + 3) = rotation_error(F.linear());
    }
    r.tail<2>() = centre_of_mass(model, X).head<2>();
    return r;
  }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  double f = 0.0;
  for (unsigned i = 2; i < n; ++i) {
    const double d = x[i] - p->q_nominal[p->free_joints[i - 2]];
    f += d * d;
    if (grad) grad[i] = 2 * d;
  }
  if (grad) grad[0] = grad[1] = 0.0;
  return f;
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  const Eigen::VectorXd r = p->residuals(x);
  for (unsigned i = 0; i < m; ++i) result[i] = r[i];
  if (!grad) return;
  // Forward differences: FK is cheap and the residuals are smooth.
  std::vector<double> xp(x, x + n);
  const double h = 1e-7;
  for (unsigned j = 0; j < n; ++j) {
    xp[j] += h;
    const Eigen::VectorXd rp = p->residuals(xp.data());
    xp[j] = x[j];
    for (unsigned i = 0; i < m; ++i) grad[i * n + j] = (rp[i] - r[i]) / h;
  }
}

}  // namespace

Eigen::Vector3d sole_centre_in_foot(const RobotModel& model, int side) {
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_joints());
  const auto X = forward_kinematics(model, Eigen::Isometry3d::Identity(), q);
  const Eigen::Isometry3d foot_inv = X[model.foot_link[side]].inverse();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const ContactPoint& c : model.contacts) {
    if (c.foot != side) continue;
    sum += foot_inv * (X[c.link] * c.sole_point());
    ++n;
  }
  return sum / n;
}

StandingPoseResult solve_standing_pose(const RobotModel& model, const StandingPoseOptions& options) {
  Problem problem{model, options, {}, Eigen::VectorXd::Zero(model.num_joints()), {}, 0};
  for (const auto& [name, angle] : options.upper_body) {
    const int j = model.find_joint(name);
    if (j >= 0) problem.q_nominal[j] = angle;
  }
  for (int side = 0; side < 2; ++side) {
    problem.sole_offset[side] = sole_centre_in_foot(model, side);
    for (int j : chain_to(model, model.foot_link[side])) problem.free_joints.push_back(j);
  }
  const unsigned n = 2 + static_cast<unsigned>(problem.free_joints.size());
  std::vector<double> x(n, 0.0), lower(n), upper(n);
  lower[0] = lower[1] = -1.0;
  upper[0] = upper[1] = 1.0;
  for (size_t i = 0; i < problem.free_joints.size(); ++i) {
    const Joint& j = model.joints[problem.free_joints[i]];
    lower[2 + i] = j.lower;
    upper[2 + i] = j.upper;
    // Start from a mildly crouched leg so the knee bends forwards.
    double guess = 0.0;
    if (std::abs(j.axis.y()) > 0.9) guess = (j.name.find("kn") != std::string::npos) ? 0.6 : -0.3;
    x[2 + i] = std::min(std::max(guess, j.lower), j.upper);
  }
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(objective, &problem);
  opt.add_equality_mconstraint(constraints, &problem, std::vector<double>(14, options.tolerance));
  opt.set_xtol_abs(1e-12);
  opt.set_maxeval(500);
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception& e) {
    // SLSQP may stop with a roundoff-limited status at a feasible point; the
    // residual check below decides.
  }
  const Eigen::VectorXd r = problem.residuals(x.data());
  StandingPoseResult result;
  result.pose = problem.pose(x.data());
  result.foot_error = r.head<12>().cwiseAbs().maxCoeff();
  result.com_error = r.tail<2>().norm();
  result.evaluations = problem.evaluations;
  if (result.foot_error > 1e-6 || result.com_error > 1e-6) {
    std::ostringstream msg;
    msg << model.source << ": no standing posture with root height " << options.root_height << " m and stance width "
        << options.stance_width << " m (foot residual " << result.foot_error << ", CoM residual " << result.com_error
        << "); choose a root height the legs can reach (--pelvis-height) or a narrower stance (--stance-width)";
    throw ModelError(msg.str());
  }
  return result;
}

}  // namespace hallux::model
