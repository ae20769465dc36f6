#pragma once
// From a robot_state_t to link poses: pick the model the state names, match
// its joints by name, run forward kinematics.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "hallux/model/robot_model.hpp"
#include "hallux/robot_state_t.hpp"

namespace hallux::render {

// Directories searched for <model_name>.urdf: `extra`, $HALLUX_MODEL_PATH
// (colon-separated), then the source tree's plant/models.
std::vector<std::string> model_search_dirs(const std::vector<std::string>& extra = {});

// The URDF for a state: a file in `dirs` whose robot name or file name is
// `model_name` and whose joints include every name in `joint_names` (the flat
// and toe models may share a robot name; the toe joints tell them apart).
// Throws RenderError naming the model, the directories and --model.
std::string find_model_urdf(const std::string& model_name, const std::vector<std::string>& joint_names,
                            const std::vector<std::string>& dirs);

// Maps a state's joints onto a model by name (cached while the names repeat,
// which they do in every message of a run).
class StatePoser {
 public:
  explicit StatePoser(const model::RobotModel& model) : model_(model) {}

  // World link poses for `s`.  Throws RenderError for a joint the model does
  // not have, or for sizes that disagree; returns false (and fills *why) for
  // a state with NaN/inf or a zero quaternion, which callers skip.
  bool link_poses(const robot_state_t& s, std::vector<Eigen::Isometry3d>& out, std::string* why = nullptr);
  // Model joints the last state did not name (they are drawn at q = 0).
  const std::vector<std::string>& unnamed_joints() const { return unnamed_; }

 private:
  void remap(const robot_state_t& s);
  const model::RobotModel& model_;
  std::vector<std::string> names_;  // the names the mapping was built for
  std::vector<int> index_;          // state joint i -> model joint
  std::vector<std::string> unnamed_;
};

}  // namespace hallux::render
