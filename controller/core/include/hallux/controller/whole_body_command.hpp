#pragma once
// What the whole-body core is asked to do in one tick, as plain data.  A
// behaviour (the walking layer, a standing balance, a test) fills it; the core
// (whole_body_core.hpp) turns it into one QP.  Nothing here knows about gaits:
// feet, knees and plans are the caller's business.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "hallux/controller/robot_dynamics.hpp"
#include "hallux/controller/tasks.hpp"

namespace hallux::controller {

// One motion task: a desired acceleration of a link, a point on a link or a
// joint, tracked in the least-squares sense with `weight`.
struct MotionTask {
  enum class Kind {
    Orientation,        // link orientation to target.linear(): alpha = kp log(R_des R') - kd omega
    Pose,               // link origin pose to target, with feed-forward `velocity` and `acceleration`
    Pivot,              // `point` (link frame) held at `hold` (world), roll and yaw rates damped, pitch free
    JointAcceleration,  // the acceleration of `joint` to `joint_acceleration`
  };
  Kind kind = Kind::Pose;
  std::string name;
  int link = -1;   // model link (all kinds but JointAcceleration)
  int joint = -1;  // model joint (JointAcceleration)
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s, Pose
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2, Pose
  Eigen::Vector3d point = Eigen::Vector3d::Zero();         // link frame, Pivot
  Eigen::Vector3d hold = Eigen::Vector3d::Zero();          // world, Pivot
  double joint_acceleration = 0.0;                         // rad/s^2, JointAcceleration
  double kp = 0.0, kd = 0.0;                               // 1/s^2, 1/s
  double weight = 0.0;
};

// One sole contact point (same order as ContactSet::points()): whether it may
// push, the bounds of each of its friction-cone multipliers and their
// regularisation weight.
struct ContactCommand {
  bool active = true;
  double rho_min = 0.0;  // N per basis vector, when active
  double rho_max = std::numeric_limits<double>::infinity();
  double rho_weight = 1e-5;
};

// A desired net force and centre of pressure of a group of contact points (a
// foot): rows sum_i f_i = force (weighted per axis) and the horizontal moment
// of the forces about `cop` = 0 (weighted per axis).  Both are objectives,
// not constraints: the QP trades them against the momentum task.
struct ContactWrenchGoal {
  std::string name;
  std::vector<int> points;                                 // ContactSet indices
  Eigen::Vector3d force = Eigen::Vector3d::Zero();         // N, world
  Eigen::Vector3d force_weight = Eigen::Vector3d::Zero();  // N^-2
  Eigen::Vector3d cop = Eigen::Vector3d::Zero();           // world point the group's CoP should be at
  double cop_weight = 0.0;                                 // (N m)^-2
};

// A passive joint (a toe spring): its torque is known, so its row of the
// equations of motion is an equality.  `hold_still` plans it with zero
// acceleration instead (a light link whose spring rings faster than the
// control loop can follow, e.g. a toe in the air).
struct PassiveJointCommand {
  int joint = -1;       // model joint
  double torque = 0.0;  // N m, the spring and damper's torque this tick
  bool hold_still = false;
};

struct WholeBodyCommand {
  Vector6 momentum_rate = Vector6::Zero();      // desired centroidal momentum rate (angular about the CoM; linear)
  Vector6 momentum_weight = Vector6::Zero();    // per row
  std::vector<MotionTask> motion;               // stacked in this order; the posture acts in their null space
  PrivilegedPosture posture;                    // joint-space objective projected into the motion tasks' null space
  std::vector<ContactCommand> contacts;         // one per ContactSet point
  std::vector<ContactWrenchGoal> wrench_goals;  // per-foot force and CoP references (may be empty)
  std::vector<PassiveJointCommand> passive;     // one per passive joint
  Eigen::VectorXd vdot_weight;                  // nv, regularisation of the accelerations
};

}  // namespace hallux::controller
