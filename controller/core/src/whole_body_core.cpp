#include "hallux/controller/whole_body_core.hpp"

#include <chrono>
#include <limits>
#include <stdexcept>

namespace hallux::controller {
namespace {

using Clock = std::chrono::steady_clock;
double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

// Rows of one motion task: 3 for an orientation, 6 for a pose, 5 for a
// pivot, 1 for a joint.
int motion_rows(const MotionTask& t) {
  switch (t.kind) {
    case MotionTask::Kind::Orientation: return 3;
    case MotionTask::Kind::Pose: return 6;
    case MotionTask::Kind::Pivot: return 5;
    case MotionTask::Kind::JointAcceleration: return 1;
  }
  throw std::logic_error("motion task '" + t.name + "': unknown kind");
}

void joint_acceleration_rows(const RobotDynamics& dyn, const MotionTask& t, TaskRows& r) {
  r.name = t.name;
  r.col = 0;
  r.identity = false;
  r.J.setZero(1, dyn.nv());
  r.J(0, dyn.joint_v(t.joint)) = 1.0;
  r.b.setConstant(1, t.joint_acceleration);
  r.w.setConstant(1, t.weight);
}

void fill_motion_rows(const RobotDynamics& dyn, const MotionTask& t, TaskScratch& scratch, TaskRows& r) {
  switch (t.kind) {
    case MotionTask::Kind::Orientation:
      return orientation_task(t.name, dyn, t.link, t.target.linear(), t.kp, t.kd, t.weight, r);
    case MotionTask::Kind::Pose:
      return link_pose_task(t.name, dyn, t.link, t.target, t.velocity, t.acceleration, t.kp, t.kd, t.weight, r);
    case MotionTask::Kind::Pivot:
      return pivot_task(t.name, dyn, t.link, t.point, t.hold, t.kp, t.kd, t.weight, scratch, r);
    case MotionTask::Kind::JointAcceleration: return joint_acceleration_rows(dyn, t, r);
  }
}

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// Rows on the rho block: the group's net force, then its moment about the
// goal's CoP (x and y).
void wrench_goal_rows(const ContactSet& contacts, int nv, const ContactWrenchGoal& g, TaskRows& r) {
  r.name = g.name;
  r.col = nv;
  r.identity = false;
  r.J.setZero(5, contacts.num_rho());
  for (int i : g.points) {
    const ContactPointState& p = contacts.points().at(static_cast<size_t>(i));
    const Eigen::Matrix<double, 3, kBasisPerContact> moment = skew(p.position - g.cop) * p.Q;
    r.J.block<3, kBasisPerContact>(0, kBasisPerContact * i) = p.Q;
    r.J.block<2, kBasisPerContact>(3, kBasisPerContact * i) = moment.topRows<2>();
  }
  r.b.setZero(5);
  r.b.head<3>() = g.force;
  r.w.setZero(5);
  r.w.head<3>() = g.force_weight;
  r.w.tail<2>().setConstant(g.cop_weight);
}

const PassiveJointCommand* find_passive(const WholeBodyCommand& command, int joint) {
  for (const PassiveJointCommand& p : command.passive)
    if (p.joint == joint) return &p;
  return nullptr;
}

}  // namespace

WholeBodyCore::WholeBodyCore(const model::RobotModel& model, const CoreParameters& parameters)
    : model_(model), parameters_(parameters), contacts_(model, parameters.mu) {
  for (int j = 0; j < model_.num_joints(); ++j)
    if (model_.joints[j].is_toe) passive_joints_.push_back(j);
  solver_.options().max_iterations = parameters_.qp_max_iterations;
  // The workspace, sized once: task slots of every shape the core builds,
  // kMaxMotionTasks of each motion kind (a guess at what a behaviour asks
  // for; more only cost an allocation the first time).
  constexpr int kMaxMotionTasks = 8, kMaxWrenchGoals = 4;
  const int nv = model_.num_joints() + 6, nrho = contacts_.num_rho();
  formulation_.reset(nv + nrho);
  for (int rows : {1, 3, 5, 6}) formulation_.reserve_tasks(rows, nv, false, kMaxMotionTasks);
  formulation_.reserve_tasks(6, nv, false, 1);   // momentum
  formulation_.reserve_tasks(nv, nv, false, 1);  // posture
  formulation_.reserve_tasks(5, nrho, false, kMaxWrenchGoals);
  formulation_.reserve_tasks(0, nv, true, 1);
  formulation_.reserve_tasks(0, nrho, true, 1);
  null_space_.reserve(6 * kMaxMotionTasks, nv);
  lower_.resize(nv + nrho);
  upper_.resize(nv + nrho);
  point_forces_.reserve(static_cast<size_t>(contacts_.size()));
  scratch_.J.setZero(6, nv);
  scratch_.row.setZero(nv);
  scratch_.a.setZero(nv);
}

bool WholeBodyCore::solve(const RobotDynamics& dyn, const WholeBodyCommand& command, WholeBodyOutput& out,
                          WholeBodyDiagnostics& diag) {
  const auto t0 = Clock::now();
  if (static_cast<int>(command.contacts.size()) != contacts_.size())
    throw std::invalid_argument("WholeBodyCore: " + std::to_string(command.contacts.size()) + " contact commands for " +
                                std::to_string(contacts_.size()) + " contact points");
  if (eq_rows_.empty()) {
    eq_rows_ = {0, 1, 2, 3, 4, 5};
    for (int j : passive_joints_) eq_rows_.push_back(dyn.joint_v(j));
  }
  for (int i = 0; i < contacts_.size(); ++i) contacts_.points()[i].active = command.contacts[i].active;
  contacts_.update(dyn);
  dyn.mass_matrix_rows(eq_rows_, M_rows_);
  dyn.bias_forces(h_);
  contacts_.generalized_force_map(dyn.nv(), JtQ_);
  const auto t1 = Clock::now();

  formulation_.reset(dyn.nv() + contacts_.num_rho());
  add_tasks(dyn, command);
  add_dynamics_rows(dyn, command);
  set_bounds(command);
  formulation_.build(problem_);
  const auto t2 = Clock::now();

  const qp::QpStatus status = solver_.solve(problem_, result_);
  const auto t3 = Clock::now();
  diag.kinematics_us = micros(t0, t1);
  diag.qp_build_us = micros(t1, t2);
  diag.qp_us = micros(t2, t3);
  diag.qp_iterations = result_.iterations;
  diag.active_set_size = static_cast<int>(result_.active_set.size());
  diag.qp_objective = result_.objective;
  diag.task_costs.clear();
  if (status != qp::QpStatus::Optimal) {
    out.ok = false;
    out.status = std::string("qp ") + qp::to_string(status) + ": " + result_.message;
    solver_.reset_warm_start();
    diag.id_us = 0.0;
    return false;
  }
  inverse_dynamics(dyn, command, out, diag);
  diag.id_us = micros(t3, Clock::now());
  return true;
}

// Momentum, the motion tasks in the command's order, the posture in their
// null space, then the regularisations.
void WholeBodyCore::add_tasks(const RobotDynamics& dyn, const WholeBodyCommand& command) {
  const int nv = dyn.nv(), nrho = contacts_.num_rho();
  const Centroidal& c = dyn.centroidal();
  momentum_rate_task(c.A, c.Adot_v, command.momentum_rate, command.momentum_weight, formulation_.add_task(6, nv));

  int rows = 0;
  for (const MotionTask& t : command.motion) {
    const int m = motion_rows(t);
    fill_motion_rows(dyn, t, scratch_, formulation_.add_task(m, nv));
    rows += m;
  }
  // The motion tasks are the formulation's tasks 1 .. motion.size().
  Eigen::Map<Eigen::MatrixXd, Eigen::Aligned16> J_motion = null_space_.J(rows);
  int r = 0;
  for (size_t k = 0; k < command.motion.size(); ++k) {
    const TaskRows& t = *formulation_.tasks()[1 + k];
    J_motion.middleRows(r, t.J.rows()) = t.J;
    r += static_cast<int>(t.J.rows());
  }
  null_space_.projector(rows, parameters_.null_space_damping, N_);
  privileged_posture_task(dyn, command.posture, N_, scratch_, formulation_.add_task(nv, nv));
  for (const ContactWrenchGoal& g : command.wrench_goals)
    wrench_goal_rows(contacts_, nv, g, formulation_.add_task(5, nrho));

  TaskRows& vdot = formulation_.add_task(0, nv, true);
  regularisation_task("vdot", 0, nv, 0.0, vdot);
  vdot.w = command.vdot_weight;
  TaskRows& rho = formulation_.add_task(0, nrho, true);
  regularisation_task("rho", nv, nrho, 0.0, rho);
  for (int i = 0; i < contacts_.size(); ++i)
    rho.w.segment<kBasisPerContact>(kBasisPerContact * i).setConstant(command.contacts[i].rho_weight);
}

// Floating-base and passive-joint rows of M vdot + h = J'Q rho + tau_passive.
void WholeBodyCore::add_dynamics_rows(const RobotDynamics& dyn, const WholeBodyCommand& command) {
  const int nv = dyn.nv(), nrho = contacts_.num_rho();
  const int me = static_cast<int>(eq_rows_.size());
  EqualityRows& rows = formulation_.add_equality(me);
  rows.name = "dynamics";
  for (int k = 0; k < me; ++k) {
    const int row = eq_rows_[k];
    rows.A.row(k).head(nv) = M_rows_.row(k);
    rows.A.row(k).tail(nrho) = -JtQ_.row(row);
    rows.b[k] = -h_[row];
  }
  for (size_t i = 0; i < passive_joints_.size(); ++i) {
    const int j = passive_joints_[i], k = 6 + static_cast<int>(i);
    const PassiveJointCommand* p = find_passive(command, j);
    if (!p) throw std::invalid_argument("WholeBodyCore: no command for passive joint " + model_.joints[j].name);
    rows.b[k] += p->torque;
    if (p->hold_still) {
      rows.A.row(k).setZero();
      rows.A(k, dyn.joint_v(j)) = 1.0;
      rows.b[k] = 0.0;
    }
  }
}

void WholeBodyCore::set_bounds(const WholeBodyCommand& command) {
  const int nv = static_cast<int>(formulation_.size()) - contacts_.num_rho();
  Eigen::VectorXd &lower = lower_, &upper = upper_;
  lower.resize(formulation_.size());
  upper.resize(formulation_.size());
  lower.head(nv).setConstant(-std::numeric_limits<double>::infinity());
  upper.setConstant(std::numeric_limits<double>::infinity());
  for (int i = 0; i < contacts_.size(); ++i) {
    const ContactCommand& c = command.contacts[i];
    lower.segment<kBasisPerContact>(nv + kBasisPerContact * i).setConstant(c.active ? c.rho_min : 0.0);
    upper.segment<kBasisPerContact>(nv + kBasisPerContact * i).setConstant(c.active ? c.rho_max : 0.0);
  }
  formulation_.set_bounds(lower, upper);
}

void WholeBodyCore::inverse_dynamics(const RobotDynamics& dyn, const WholeBodyCommand& command, WholeBodyOutput& out,
                                     WholeBodyDiagnostics& diag) {
  const int nv = dyn.nv(), nrho = contacts_.num_rho();
  out.vdot = result_.x.head(nv);
  out.rho = result_.x.tail(nrho);
  diag.equality_residual = formulation_.equality_residual(result_.x);
  for (const TaskRows* t : formulation_.tasks())
    diag.task_costs.emplace_back(t->name, formulation_.task_cost(*t, result_.x));
  contacts_.forces(out.rho, out.contact_forces);
  std::vector<PointForce>& forces = point_forces_;
  forces.clear();
  out.foot_force[0].setZero();
  out.foot_force[1].setZero();
  for (int i = 0; i < contacts_.size(); ++i) {
    const ContactPointState& p = contacts_.points()[i];
    forces.push_back({p.link, p.position, out.contact_forces[i]});
    out.foot_force[p.foot] += out.contact_forces[i];
  }
  Eigen::VectorXd& tau_v = tau_v_;
  dyn.inverse_dynamics(out.vdot, forces, tau_v);
  diag.id_base_residual = tau_v.head<6>().cwiseAbs().maxCoeff();
  out.tau.resize(model_.num_joints());
  for (int j = 0; j < model_.num_joints(); ++j) {
    const model::Joint& joint = model_.joints[j];
    if (joint.is_toe) {
      out.tau[j] = find_passive(command, j)->torque;
      continue;
    }
    out.tau[j] = tau_v[dyn.joint_v(j)];
    if (parameters_.compensate_joint_damping) out.tau[j] += joint.damping * dyn.v()[dyn.joint_v(j)];
  }
  out.ok = true;
  out.status = "optimal";
}

}  // namespace hallux::controller
