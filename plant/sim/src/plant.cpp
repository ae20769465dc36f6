#include "hallux/plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "eigen_simbody.hpp"
#include "hallux/robot_state_t.hpp"

namespace hallux::plant {
namespace {

const PlantOptions& validated(const PlantOptions& o) {
  validate(o);
  return o;
}

}  // namespace

void validate(const PlantOptions& o) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("plant option ") + what);
  };
  auto finite = [](double v) { return std::isfinite(v); };
  require(finite(o.tick) && o.tick >= 1e-4 && o.tick <= 0.1, "tick must be 0.1..100 ms");
  require(o.integrator_step == 0.0 ||
              (finite(o.integrator_step) && o.integrator_step >= kMinIntegratorStep && o.integrator_step <= o.tick),
          "integrator_step (--integrator-step) must be 0 (automatic) or between 10 us and the tick");
  require(finite(o.gravity) && o.gravity >= 0.0, "gravity must be finite and >= 0 m/s^2");
  require(finite(o.toe_stiffness) && o.toe_stiffness >= 0.0,
          "toe_stiffness (--toe-stiffness) must be finite and >= 0 N m/rad");
  require(finite(o.toe_damping) && o.toe_damping >= 0.0,
          "toe_damping (--toe-damping) must be finite and >= 0 N m s/rad");
  require(finite(o.limit_stiffness) && o.limit_stiffness >= 0.0, "limit_stiffness must be finite and >= 0");
  require(finite(o.limit_dissipation) && o.limit_dissipation >= 0.0, "limit_dissipation must be finite and >= 0");
  const ContactOptions& c = o.contact;
  require(finite(c.stiffness) && c.stiffness > 0.0, "contact stiffness must be finite and > 0 Pa");
  require(finite(c.dissipation) && c.dissipation >= 0.0,
          "contact dissipation (--contact-dissipation) must be finite and >= 0 s/m");
  require(finite(c.static_friction) && c.static_friction >= 0.0,
          "static friction (--friction) must be finite and >= 0");
  require(finite(c.dynamic_friction) && c.dynamic_friction >= 0.0,
          "dynamic friction (--dynamic-friction) must be finite and >= 0");
  require(finite(c.viscous_friction) && c.viscous_friction >= 0.0, "viscous friction must be finite and >= 0");
  require(finite(c.transition_velocity) && c.transition_velocity > 0.0,
          "transition velocity (--transition-velocity) must be finite and > 0 m/s");
  require(finite(c.tangential_stiffness) && c.tangential_stiffness > 0.0,
          "tangential stiffness (--tangential-stiffness) must be finite and > 0 N/m");
  require(finite(c.tangential_damping) && c.tangential_damping >= 0.0,
          "tangential damping (--tangential-damping) must be finite and >= 0 N s/m");
  require(finite(c.contact_threshold) && c.contact_threshold >= 0.0, "contact threshold must be finite and >= 0 N");
}

Plant::Plant(const model::RobotModel& model, const PlantOptions& options)
    : robot_(model, validated(options)), applied_tau_(Eigen::VectorXd::Zero(model.num_joints())) {
  default_state_ = robot_.initial_state();
  tree_ = std::make_unique<TreeInertia>(robot_.matter(), default_state_);
  // Fixed-step semi-explicit Euler (43 us/step and steady with compliant
  // contact at 0.5 ms; error-controlled integrators were 1.5-2.5x slower), a
  // whole number of substeps per tick so every tick ends exactly on its boundary.
  // A requested step that does not divide the tick is shortened to one that does.
  const double requested = options.integrator_step > 0.0 ? options.integrator_step : default_step();
  substeps_ = std::max(1, static_cast<int>(std::ceil(options.tick / requested - 1e-9)));
  if (options.implicit_toe) {
    for (int side = 0; side < 2; ++side) {
      const int j = model.toe_joint[side];
      if (j < 0) continue;
      const SimTK::MobilizedBody& mb = robot_.joint_body(j);
      const Eigen::Vector3d& a = model.joints[j].axis;
      toes_.push_back({side, j, 0.0, 0.0, mb.getMobilizedBodyIndex(), mb.getFirstUIndex(default_state_),
                       SimTK::Vec3(a.x(), a.y(), a.z())});
    }
  }
  implicit_stiffness_ = options.implicit_stiffness && robot_.sphere_contact();
  if ((options.implicit_contact || implicit_stiffness_) && robot_.sphere_contact()) {
    for (const ContactSphere& sp : robot_.sphere_contact()->spheres()) {
      const bool toe_link =
          std::any_of(toes_.begin(), toes_.end(), [&](const ToeJoint& t) { return t.body == sp.body; });
      const bool listed = std::any_of(contact_bodies_.begin(), contact_bodies_.end(),
                                      [&](const ContactBody& b) { return b.body == sp.body; });
      if ((implicit_stiffness_ || !toe_link) && !listed) contact_bodies_.push_back({sp.body});
    }
  }
  RobotPose zero;
  zero.q = Eigen::VectorXd::Zero(model.num_joints());
  reset(zero);
}

double Plant::default_step() const {
  // See PlantOptions::integrator_step for the sweeps behind this.
  const PlantOptions& o = options();
  const bool implicit_toe = o.implicit_toe && o.contact.friction == FrictionModel::Stiction;
  if (implicit_toe && o.implicit_stiffness) return o.tick;
  return implicit_toe ? o.tick / 3.0 : 0.25e-3;
}

double Plant::integrator_step() const { return options().tick / substeps_; }

double Plant::time() const { return static_cast<double>(tick_) * options().tick; }

void Plant::reset(const RobotPose& pose) { reset(pose, Eigen::VectorXd::Zero(model().num_joints())); }

void Plant::reset(const RobotPose& pose, const Eigen::VectorXd& qd) {
  if (qd.size() != model().num_joints())
    throw std::invalid_argument("Plant::reset: " + std::to_string(qd.size()) + " joint velocities for " +
                                std::to_string(model().num_joints()) + " joints");
  if (pose.q.size() != model().num_joints())
    throw std::invalid_argument("Plant::reset: pose has " + std::to_string(pose.q.size()) +
                                " joint angles, the model has " + std::to_string(model().num_joints()));
  SimTK::State s = default_state_;
  const Eigen::Quaterniond qb(pose.base.linear());
  robot_.body(0).setQToFitTransform(s,
                                    SimTK::Transform(SimTK::Rotation(SimTK::Quaternion(qb.w(), qb.x(), qb.y(), qb.z())),
                                                     to_vec3(pose.base.translation())));
  for (int j = 0; j < model().num_joints(); ++j) robot_.joint_body(j).setOneQ(s, 0, pose.q[j]);
  s.updU() = 0;
  for (int j = 0; j < model().num_joints(); ++j) robot_.joint_body(j).setOneU(s, 0, qd[j]);
  s.setTime(0);
  tick_ = 0;
  push_ = Push{};
  applied_tau_.setZero();
  state_ = s;
  // As SimTK::Integrator::initialize: quaternions normalised, then realised.
  robot_.system().realize(state_, SimTK::Stage::Position);
  robot_.system().projectQ(state_);
  if (SphereGroundContact* contact = robot_.sphere_contact()) {
    robot_.system().realize(state_, SimTK::Stage::Velocity);
    contact->reset_anchors();
    contact->update_anchors(state_);  // spheres touching at the start hold where they are
  }
  robot_.system().realize(state_, SimTK::Stage::Acceleration);
}

void Plant::push(int link, const Eigen::Vector3d& force, const Eigen::Vector3d& point, double duration) {
  if (link < 0 || link >= static_cast<int>(model().links.size()))
    throw std::invalid_argument("Plant::push: no link with index " + std::to_string(link));
  push_.link = link;
  push_.force = force;
  push_.point = point;
  push_.end_tick = tick_ + static_cast<long long>(duration / options().tick + 0.5);
}

void Plant::apply_forces(const Eigen::VectorXd& tau) {
  SimTK::State& s = state_;  // the discrete-variable update invalidates Stage::Dynamics
  SimTK::Vector f(robot_.system().getMatterSubsystem().getNumMobilities(), 0.0);
  for (int j = 0; j < model().num_joints(); ++j) {
    if (model().joints[j].is_toe) continue;
    f[robot_.joint_body(j).getFirstUIndex(s)] = tau[j];
  }
  robot_.discrete_forces().setAllMobilityForces(s, f);
  robot_.discrete_forces().clearAllBodyForces(s);
  if (push_.link >= 0 && tick_ < push_.end_tick) {
    robot_.discrete_forces().addForceToBodyPoint(s, robot_.body(push_.link), to_vec3(push_.point),
                                                 to_vec3(push_.force));
  }
}

// One semi-explicit Euler step, the update SimTK::SemiExplicitEulerIntegrator
// makes (u1 = u0 + h udot(q0, u0); q1 = q0 + h N(q0) u1; quaternions
// normalised), without that class's per-step cost: it re-realised Position at
// the old q for prescribed motion (there is none here) and copied the state's
// y and derivatives for error control and interpolation (it has neither).
void Plant::substep(double h, double t_end, bool refresh_implicit) {
  const SimTK::MultibodySystem& sys = robot_.system();
  SimTK::State& s = state_;
  sys.realize(s, SimTK::Stage::Acceleration);
  SimTK::Vector du = h * s.getUDot();
  implicit_damping_correction(h, du, refresh_implicit);
  s.updU() += du;                       // invalidates Velocity; Position at q0 stays valid
  sys.multiplyByN(s, s.getU(), qdot_);  // N(q0) u1
  s.updQ() += h * qdot_;
  s.setTime(t_end);
  sys.realize(s, SimTK::Stage::Position);
  sys.projectQ(s);  // no constraints: normalises the free root's quaternion
  sys.realize(s, SimTK::Stage::Velocity);
  // The contact forces depend on the anchors; Dynamics is not realised yet
  // (u changed), so the next step's forces see the updated ones.
  if (SphereGroundContact* contact = robot_.sphere_contact()) contact->update_anchors(s);
}

void Plant::step(const Eigen::VectorXd& tau) {
  if (tau.size() != model().num_joints())
    throw std::invalid_argument("Plant::step: " + std::to_string(tau.size()) + " torques for " +
                                std::to_string(model().num_joints()) + " joints");
  if (!tau.allFinite()) throw std::invalid_argument("Plant::step: non-finite torque");
  // A failed step leaves the last good state readable (q, u and time kept).
  const SimTK::Vector y_before = state_.getY();
  const double time_before = state_.getTime();
  SphereGroundContact* contact = robot_.sphere_contact();
  if (contact) anchors_before_ = contact->anchors();
  const double t0 = static_cast<double>(tick_) * options().tick, h = options().tick / substeps_;
  try {
    applied_tau_ = tau;
    apply_forces(tau);
    for (int k = 1; k <= substeps_; ++k)
      substep(h, k == substeps_ ? static_cast<double>(tick_ + 1) * options().tick : t0 + k * h, k == 1);
    // Semi-explicit Euler cannot fail softly; a blow-up (gains too high for
    // the step) shows as non-finite state, reported as the integrator did.
    if (!SimTK::isFinite(state_.getY().normRMS()))
      throw std::runtime_error("Plant::step: the state became non-finite at t=" + std::to_string(time()) + " s (step " +
                               std::to_string(h) + " s)");
  } catch (...) {
    state_.updY() = y_before;
    state_.setTime(time_before);
    if (contact) contact->set_anchors(anchors_before_);
    robot_.system().realize(state_, SimTK::Stage::Acceleration);
    throw;
  }
  ++tick_;
}

RobotPose Plant::pose() const {
  const SimTK::State& s = state();
  RobotPose p;
  p.base = link_pose(0);
  p.q.resize(model().num_joints());
  for (int j = 0; j < model().num_joints(); ++j) p.q[j] = robot_.joint_body(j).getOneQ(s, 0);
  return p;
}

Eigen::VectorXd Plant::joint_velocities() const {
  Eigen::VectorXd qd(model().num_joints());
  for (int j = 0; j < model().num_joints(); ++j) qd[j] = robot_.joint_body(j).getOneU(state(), 0);
  return qd;
}

Eigen::VectorXd Plant::joint_torques() const {
  Eigen::VectorXd tau = applied_tau_;
  for (int side = 0; side < 2; ++side) {
    const int j = model().toe_joint[side];
    if (j < 0) continue;
    const SimTK::MobilizedBody& mb = robot_.joint_body(j);
    tau[j] = -options().toe_stiffness * mb.getOneQ(state(), 0) - options().toe_damping * mb.getOneU(state(), 0);
  }
  return tau;
}

Eigen::VectorXd Plant::passive_joint_torques() const {
  const SimTK::State& s = state();
  robot_.system().realize(s, SimTK::Stage::Dynamics);
  const SimTK::Vector& f = robot_.system().getMobilityForces(s, SimTK::Stage::Dynamics);
  const SimTK::Vector& applied = robot_.discrete_forces().getAllMobilityForces(s);
  Eigen::VectorXd tau(model().num_joints());
  for (int j = 0; j < model().num_joints(); ++j) {
    const SimTK::UIndex u = robot_.joint_body(j).getFirstUIndex(s);
    tau[j] = f[u] - (applied.size() > 0 ? applied[u] : 0.0);
  }
  return tau;
}

Eigen::Isometry3d Plant::link_pose(int link) const {
  const SimTK::Transform& X = robot_.body(link).getBodyTransform(state());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = X.R()[r][c];
  T.translation() = to_eigen(X.p());
  return T;
}

// Mass-weighted sums over the links from the body poses and velocities the
// step already realised: one pass for both, where Simbody's two
// calcSystemMassCenter*InGround calls each re-fetched every body's mass
// properties and pose (~5 us a tick together).
void Plant::mass_centre(Eigen::Vector3d* position, Eigen::Vector3d* velocity) const {
  const SimTK::State& s = state();
  SimTK::Vec3 mp(0), mv(0);
  double mass = 0.0;
  for (size_t link = 0; link < model().links.size(); ++link) {
    const model::Inertial& in = model().links[link].inertial;
    const SimTK::MobilizedBody& mb = robot_.body(static_cast<int>(link));
    const SimTK::Transform& X = mb.getBodyTransform(s);
    const SimTK::Vec3 c = X.R() * SimTK::Vec3(in.com.x(), in.com.y(), in.com.z());  // origin to CoM, world axes
    mass += in.mass;
    mp += in.mass * (X.p() + c);
    if (velocity) {
      const SimTK::SpatialVec& V = mb.getBodyVelocity(s);
      mv += in.mass * (V[1] + V[0] % c);
    }
  }
  if (position) *position = to_eigen(mp / mass);
  if (velocity) *velocity = to_eigen(mv / mass);
}

Eigen::Vector3d Plant::centre_of_mass() const {
  Eigen::Vector3d p;
  mass_centre(&p, nullptr);
  return p;
}

Eigen::Vector3d Plant::centre_of_mass_velocity() const {
  Eigen::Vector3d v;
  mass_centre(nullptr, &v);
  return v;
}

FootWrenches Plant::foot_wrenches() const {
  const SimTK::State& s = state();
  // Contact forces need only Stage::Velocity: the compliant contact subsystem
  // computes them lazily into a Velocity-dependent cache entry, which the next
  // step's force evaluation then reuses.  Realising Dynamics here evaluated
  // every force element only for the next tick's torques to invalidate them.
  robot_.system().realize(s, SimTK::Stage::Velocity);
  FootWrenches out;
  if (const SphereGroundContact* contact = robot_.sphere_contact()) {
    contact->sphere_forces(s, sphere_forces_);
    for (size_t i = 0; i < sphere_forces_.size(); ++i) {
      const SphereForce& f = sphere_forces_[i];
      if (!f.touching) continue;
      const ContactSphere& sp = contact->spheres()[i];
      const Eigen::Vector3d p = to_eigen(f.point), force = to_eigen(f.force);
      Wrench& w = sp.on_toe ? out.toe[sp.foot] : out.foot[sp.foot];
      w.head<3>() += force;
      w.tail<3>() += p.cross(force);
    }
    return out;
  }
  const SimTK::ContactSnapshot& contacts = robot_.tracker().getActiveContacts(s);
  const int n = robot_.contact().getNumContactForces(s);
  for (int i = 0; i < n; ++i) {
    const SimTK::ContactForce& cf = robot_.contact().getContactForce(s, i);
    const SimTK::Contact& c = contacts.getContactById(cf.getContactId());
    // The force in ContactForce acts on surface 2, at the contact point.
    SurfaceOwner owner = robot_.surface_owner(c.getSurface2());
    double sign = 1.0;
    if (owner.foot < 0) {
      owner = robot_.surface_owner(c.getSurface1());
      sign = -1.0;
    }
    if (owner.foot < 0) continue;
    const Eigen::Vector3d p = to_eigen(cf.getContactPoint());
    const SimTK::SpatialVec& F = cf.getForceOnSurface2();  // (moment about contact point, force)
    const Eigen::Vector3d force = sign * to_eigen(F[1]);
    const Eigen::Vector3d moment = sign * to_eigen(F[0]) + p.cross(force);
    Wrench& w = owner.on_toe ? out.toe[owner.foot] : out.foot[owner.foot];
    w.head<3>() += force;
    w.tail<3>() += moment;
  }
  return out;
}

double Plant::total_energy() const {
  const SimTK::State& s = state();
  robot_.system().realize(s, SimTK::Stage::Dynamics);
  return robot_.system().calcEnergy(s);
}

void Plant::fill_state(robot_state_t& msg) const {
  const SimTK::State& s = state();
  const int n = model().num_joints();
  msg.run_id = 0;      // the node's to set
  msg.plan_tick = -1;  // likewise
  msg.tick = tick_;
  msg.utime = static_cast<int64_t>(tick_) * static_cast<int64_t>(options().tick * 1e6 + 0.5);
  msg.tick_period = options().tick;
  msg.toe_stiffness = options().toe_stiffness;
  msg.toe_damping = options().toe_damping;
  msg.model_name = model().name;
  msg.num_joints = n;
  msg.joint_name = model().joint_names();
  const RobotPose p = pose();
  const Eigen::VectorXd qd = joint_velocities();
  const Eigen::VectorXd tau = joint_torques();
  msg.q.assign(p.q.data(), p.q.data() + n);
  msg.qd.assign(qd.data(), qd.data() + n);
  msg.tau.assign(tau.data(), tau.data() + n);
  const Eigen::Quaterniond qb(p.base.linear());
  const double quat[4] = {qb.w(), qb.x(), qb.y(), qb.z()};
  const SimTK::MobilizedBody& base = robot_.body(0);
  const SimTK::Vec3 w = base.getBodyAngularVelocity(s), v = base.getBodyOriginVelocity(s);
  Eigen::Vector3d com, comd;
  mass_centre(&com, &comd);
  for (int k = 0; k < 3; ++k) {
    msg.base_position[k] = p.base.translation()[k];
    msg.base_angular_velocity[k] = w[k];
    msg.base_linear_velocity[k] = v[k];
    msg.com[k] = com[k];
    msg.com_velocity[k] = comd[k];
  }
  for (int k = 0; k < 4; ++k) msg.base_orientation[k] = quat[k];
  const FootWrenches fw = foot_wrenches();
  const double threshold = options().contact.contact_threshold;
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < 6; ++k) {
      msg.foot_wrench[side][k] = fw.foot[side][k];
      msg.toe_wrench[side][k] = fw.toe[side][k];
    }
    msg.foot_contact[side] = fw.foot[side][2] > threshold;
    msg.toe_contact[side] = fw.toe[side][2] > threshold;
  }
}

}  // namespace hallux::plant
