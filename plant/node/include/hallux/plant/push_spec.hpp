#pragma once
// Pushes: the bounds every push must keep (scheduled or from SIM_CONTROL),
// and a scheduled push written as text for command lines:
// "T:FX,FY,FZ:DURATION[:BODY]" (s, N, s; BODY a URDF link, default the
// pelvis), e.g. "2.5:400,0,0:0.1".

#include <Eigen/Core>
#include <string>

#include "hallux/plant/plant_node.hpp"

namespace hallux::plant {

// About seven times the robot's weight, for at most 10 s, at a point within
// 1 m of the body's origin: enough to knock it over or throw it (which ends
// the run as a fall), not so much that one step of the integrator is lost.
constexpr double kMaxPushForce = 1e4;      // N
constexpr double kMaxPushDuration = 10.0;  // s
constexpr double kMaxPushArm = 1.0;        // m

// "" for a push within those bounds (finite force and point, finite
// duration > 0), else what is wrong.
std::string check_push(const Eigen::Vector3d& force, const Eigen::Vector3d& point, double duration);

// Throws std::invalid_argument naming the text and the expected form, or
// what check_push() finds wrong.
ScheduledPush parse_push(const std::string& text);

}  // namespace hallux::plant
