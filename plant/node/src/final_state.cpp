#include "hallux/plant/final_state.hpp"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace hallux::plant {
namespace {

template <class V>
void row(std::ostream& out, const char* name, const V& v) {
  out << name;
  for (int i = 0; i < v.size(); ++i) out << ' ' << v[i];
  out << '\n';
}

}  // namespace

void write_final_state(const Plant& plant, std::ostream& out) {
  const model::RobotModel& m = plant.model();
  const RobotPose pose = plant.pose();
  out << std::setprecision(17);
  out << "model " << m.name << "\ntick " << plant.tick() << "\ntime " << plant.time() << '\n';
  row(out, "base_position", pose.base.translation());
  const Eigen::Quaterniond q(pose.base.rotation());
  row(out, "base_orientation_wxyz", Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
  row(out, "q", pose.q);
  row(out, "qd", plant.joint_velocities());
  row(out, "com", plant.centre_of_mass());
  row(out, "com_velocity", plant.centre_of_mass_velocity());
  for (int side = 0; side < 2; ++side)
    row(out, side == 0 ? "left_foot_position" : "right_foot_position",
        plant.link_pose(m.foot_link[side]).translation());
}

void write_final_state_file(const Plant& plant, const std::string& path) {
  std::ofstream out(path);
  if (out) write_final_state(plant, out);
  if (!out) throw std::runtime_error("cannot write the final state to '" + path + "': check the directory");
}

}  // namespace hallux::plant
