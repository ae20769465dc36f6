#pragma once
// The simulated robot, advanced one control tick at a time with the joint
// torques held for the tick (zero-order hold, as a 1 kHz servo would).

#include <Eigen/Core>
#include <Eigen/LU>
#include <memory>
#include <vector>

#include "hallux/model/robot_pose.hpp"
#include "hallux/plant/simbody_robot.hpp"
#include "hallux/plant/tree_inertia.hpp"

namespace hallux {
class robot_state_t;
}

namespace hallux::plant {
using model::RobotPose;

using Wrench = Eigen::Matrix<double, 6, 1>;  // fx fy fz mx my mz; world axes, moment about world origin

struct FootWrenches {
  Wrench foot[2] = {Wrench::Zero(), Wrench::Zero()};  // sole excluding the toe link
  Wrench toe[2] = {Wrench::Zero(), Wrench::Zero()};   // toe link only
};

class Plant {
 public:
  Plant(const model::RobotModel& model, const PlantOptions& options);

  const model::RobotModel& model() const { return robot_.model(); }
  const PlantOptions& options() const { return robot_.options(); }

  // Back to tick 0 at `pose`, at rest or with joint velocities `qd`.
  void reset(const RobotPose& pose);
  void reset(const RobotPose& pose, const Eigen::VectorXd& qd);
  // Integrate one tick with joint torques `tau` (one per model joint; toe
  // entries are ignored: the toe torque is the spring's).
  void step(const Eigen::VectorXd& tau);
  // External force (world axes, N) at `point` (link frame) for `duration` s.
  void push(int link, const Eigen::Vector3d& force, const Eigen::Vector3d& point, double duration);

  long long tick() const { return tick_; }
  double integrator_step() const;  // s, as used: the options' step, shortened to divide the tick
  double time() const;
  RobotPose pose() const;
  Eigen::VectorXd joint_velocities() const;
  Eigen::VectorXd joint_torques() const;  // last applied, toe: spring torque
  // Torques of the plant's own joint elements (toe springs, dampers, limit
  // stops), one per model joint, as Simbody applies them now.
  Eigen::VectorXd passive_joint_torques() const;
  Eigen::Isometry3d link_pose(int link) const;
  Eigen::Vector3d centre_of_mass() const;
  Eigen::Vector3d centre_of_mass_velocity() const;
  FootWrenches foot_wrenches() const;
  double total_energy() const;  // kinetic + gravitational + spring potential
  // Everything a controller sees, as the message hallux-plant publishes.
  void fill_state(robot_state_t& msg) const;

 private:
  const SimTK::State& state() const { return state_; }
  void apply_forces(const Eigen::VectorXd& tau);
  void substep(double h, double t_end, bool refresh_implicit);
  // See implicit_damping.cpp.
  void implicit_damping_correction(double h, SimTK::Vector& du, bool refresh);
  struct ToeJoint;
  struct ContactBody;
  void add_toe_column(ToeJoint& toe, double slope);
  void add_contact_body_columns(ContactBody& body, double h);
  void add_stiffness_prediction(double h, SimTK::Vector& du);
  int next_implicit_column();
  double default_step() const;                                                   // see PlantOptions::integrator_step
  void mass_centre(Eigen::Vector3d* position, Eigen::Vector3d* velocity) const;  // either may be null

  SimbodyRobot robot_;
  // The plant owns its State and steps it itself (fixed-step semi-explicit
  // Euler, see substep()); SimTK::Integrator's bookkeeping cost more than the
  // method it wraps here.
  SimTK::State state_;
  SimTK::Vector qdot_;                              // scratch for N(q) u
  std::vector<ContactAnchor> anchors_before_;       // stiction anchors at the start of a step
  mutable std::vector<SphereForce> sphere_forces_;  // scratch for foot_wrenches()
  int substeps_ = 1;                                // per tick
  // The toe joints and foot bodies the substep treats linearly implicitly
  // (see implicit_damping_correction()).
  struct ToeJoint {
    int side = 0, joint = -1;
    double slope = 0.0;      // joint rate slope W was built with (+ h angle slope with implicit stiffness)
    double stiffness = 0.0;  // angle slope W was built with (implicit stiffness only)
    SimTK::MobilizedBodyIndex body;
    SimTK::UIndex u;
    SimTK::Vec3 axis_B;  // pin axis in the toe body's frame (its origin is on the axis)
  };
  std::vector<ToeJoint> toes_;
  // Bodies with contact spheres (toe links only with implicit stiffness: else
  // their contact is in the toe joints' columns) and their contact stiffness
  // K as W was built (zero without implicit stiffness).
  struct ContactBody {
    SimTK::MobilizedBodyIndex body;
    Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
    bool stiff = false;  // stiffness non-zero
  };
  std::vector<ContactBody> contact_bodies_;
  bool implicit_stiffness_ = false;  // the option, with stiction contact
  struct ImplicitColumns {           // C ~ P Q^T, W = M^-1 P (n x count); storage reused across ticks
    int count = 0;
    Eigen::MatrixXd p, q, w;
    Eigen::MatrixXd a;  // I + h Q^T W
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
    Eigen::VectorXd b, y;
  } implicit_;
  std::unique_ptr<TreeInertia> tree_;             // M and the bodies' J for the implicit columns
  SimTK::Vector_<SimTK::SpatialVec> body_force_;  // scratch, one per body
  SimTK::Vector p_col_, w_col_;                   // scratch columns, one entry per mobility
  SimTK::State default_state_;
  long long tick_ = 0;
  Eigen::VectorXd applied_tau_;
  struct Push {
    int link = -1;
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), point = Eigen::Vector3d::Zero();
    long long end_tick = 0;
  } push_;
};

}  // namespace hallux::plant
