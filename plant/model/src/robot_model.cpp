#include "hallux/model/robot_model.hpp"

namespace hallux::model {

double RobotModel::total_mass() const {
  double m = 0.0;
  for (const Link& link : links) m += link.inertial.mass;
  return m;
}

int RobotModel::find_link(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return static_cast<int>(i);
  return -1;
}

int RobotModel::find_joint(const std::string& joint_name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> RobotModel::joint_names() const {
  std::vector<std::string> names;
  names.reserve(joints.size());
  for (const Joint& j : joints) names.push_back(j.name);
  return names;
}

std::vector<int> RobotModel::actuated_joints() const {
  std::vector<int> out;
  for (size_t i = 0; i < joints.size(); ++i)
    if (!joints[i].is_toe) out.push_back(static_cast<int>(i));
  return out;
}

}  // namespace hallux::model
