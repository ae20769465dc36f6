#pragma once
// What the controller takes from the planner's WALKING_PLAN: the ICP
// reference, which feet support, the swing foot's target (as the foot
// link's pose, converted from the plan's sole frame) and the toe-off hints.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "hallux/controller/icp_feedback.hpp"
#include "hallux/model/robot_model.hpp"

namespace hallux {
class walking_plan_t;
}

namespace hallux::controller {

// walking_plan_t.support
enum class PlanSupport { Double = 0, Left = 1, Right = 2, Standing = 3 };

struct SwingTarget {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // foot link origin, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // of the foot link origin
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

struct WalkingCommand {
  long long tick = -1;
  IcpReference icp;
  PlanSupport support = PlanSupport::Standing;
  int swing_side = -1;           // -1 none
  double swing_phase = -1.0;     // 0..1
  double swing_time = 0.0;       // s, of the step now swinging (or next)
  double transfer_phase = -1.0;  // 0..1 in a double-support transfer, else -1
  int unloading_side = -1;       // the foot the transfer unloads, -1 none
  SwingTarget swing;
  bool toe_off[2] = {false, false};
  bool walking() const { return support != PlanSupport::Standing; }
};

class WalkingPlanDecoder {
 public:
  explicit WalkingPlanDecoder(const model::RobotModel& model);
  // False (with `error`) for non-finite values or an out-of-range support or
  // swing side.  The sole-frame swing target becomes the foot link's.
  bool decode(const walking_plan_t& msg, WalkingCommand& out, std::string& error) const;

 private:
  Eigen::Vector3d sole_in_foot_[2];  // sole centre in the foot link frame
};

}  // namespace hallux::controller
