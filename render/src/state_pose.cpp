#include "hallux/render/state_pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "hallux/model/kinematics.hpp"
#include "hallux/render/image.hpp"

namespace hallux::render {
namespace fs = std::filesystem;

std::vector<std::string> model_search_dirs(const std::vector<std::string>& extra) {
  std::vector<std::string> dirs = extra;
  if (const char* env = std::getenv("HALLUX_MODEL_PATH")) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty()) dirs.push_back(d);
  }
  dirs.push_back(HALLUX_MODELS_DIR);
  return dirs;
}

std::string find_model_urdf(const std::string& model_name, const std::vector<std::string>& joint_names,
                            const std::vector<std::string>& dirs) {
  std::string tried;
  for (const std::string& dir : dirs) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".urdf") files.push_back(e.path());
    std::sort(files.begin(), files.end());  // deterministic choice
    // Exact file name first, then any file whose <robot name> matches.
    std::stable_partition(files.begin(), files.end(), [&](const fs::path& p) { return p.stem() == model_name; });
    for (const fs::path& f : files) {
      model::RobotModel m;
      try {
        m = model::load_urdf(f.string());
      } catch (const model::ModelError&) {
        continue;  // someone else's half-written file; not ours to judge here
      }
      if (m.name != model_name && f.stem() != model_name) continue;
      tried += (tried.empty() ? "" : ", ") + f.string();
      bool all = true;
      for (const std::string& j : joint_names)
        if (m.find_joint(j) < 0) {
          all = false;
          break;
        }
      if (all) return f.string();
    }
  }
  std::string where;
  for (const auto& d : dirs) where += (where.empty() ? "" : ", ") + d;
  throw RenderError("no URDF for model '" + model_name + "' with the state's " + std::to_string(joint_names.size()) +
                    " joints in " + where + (tried.empty() ? "" : " (looked at " + tried + ")") +
                    "; pass --model URDF or add its directory to HALLUX_MODEL_PATH");
}

void StatePoser::remap(const robot_state_t& s) {
  names_ = s.joint_name;
  index_.assign(names_.size(), -1);
  std::set<int> seen;
  for (size_t i = 0; i < names_.size(); ++i) {
    const int j = model_.find_joint(names_[i]);
    if (j < 0)
      throw RenderError("state joint '" + names_[i] + "' is not in model '" + model_.name + "' (" + model_.source +
                        "); pass --model with the URDF the plant ran");
    index_[i] = j;
    seen.insert(j);
  }
  unnamed_.clear();
  for (int j = 0; j < model_.num_joints(); ++j)
    if (!seen.count(j)) unnamed_.push_back(model_.joints[static_cast<size_t>(j)].name);
}

bool StatePoser::link_poses(const robot_state_t& s, std::vector<Eigen::Isometry3d>& out, std::string* why) {
  if (s.num_joints < 0 || static_cast<size_t>(s.num_joints) != s.joint_name.size() || s.q.size() != s.joint_name.size())
    throw RenderError("robot_state_t has num_joints " + std::to_string(s.num_joints) + " but " +
                      std::to_string(s.joint_name.size()) + " names and " + std::to_string(s.q.size()) +
                      " angles; the sender is broken");
  if (s.joint_name != names_) remap(s);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model_.num_joints());
  for (size_t i = 0; i < index_.size(); ++i) {
    if (!std::isfinite(s.q[i])) {
      if (why) *why = "joint '" + names_[i] + "' is not finite";
      return false;
    }
    q[index_[i]] = s.q[i];
  }
  const double* p = s.base_position;
  const double* o = s.base_orientation;
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(p[k])) {
      if (why) *why = "base_position is not finite";
      return false;
    }
  Eigen::Quaterniond quat(o[0], o[1], o[2], o[3]);
  if (!(quat.norm() > 1e-6) || !std::isfinite(quat.norm())) {
    if (why) *why = "base_orientation is not a unit quaternion";
    return false;
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = quat.normalized().toRotationMatrix();
  base.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  out = model::forward_kinematics(model_, base, q);
  return true;
}

}  // namespace hallux::render
