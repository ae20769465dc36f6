#pragma once
// A robot_state_t of the robot standing still with its soles flat on z = 0,
// for tests, the benchmark and manual runs before a plant log exists.

#include <map>
#include <string>

#include "hallux/model/robot_model.hpp"
#include "hallux/robot_state_t.hpp"

namespace hallux::render {

// Joint angles by name (others 0).  The pelvis is placed over (x, y) at the
// height that puts the lowest sole contact on z = 0; CoM from the model; the
// body weight split evenly between the feet, each pushing at its sole centre.
robot_state_t standing_state(const model::RobotModel& model, const std::map<std::string, double>& q = {},
                             double x = 0.0, double y = 0.0, double time_s = 0.0);

// A mild bent-knee stance that keeps the soles flat (hip, knee and ankle
// pitch of both legs; names of the Atlas v3 joints).
std::map<std::string, double> bent_knee_pose(double knee = 0.6);

}  // namespace hallux::render
