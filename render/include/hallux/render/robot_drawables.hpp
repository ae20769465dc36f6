#pragma once
// The robot's geometry compiled into GL display lists, one set per link:
// either the URDF's primitive visuals or its meshes.  Lists hold geometry
// only (no colour), so the same lists draw the robot, ghosts and the shadow.

#include <Eigen/Geometry>
#include <set>
#include <string>
#include <vector>

#include "hallux/model/robot_model.hpp"
#include "hallux/render/mesh_library.hpp"

namespace hallux::render {

enum class MeshMode { Auto, On, Off };
// "auto", "on", "off"; throws RenderError otherwise.
MeshMode parse_mesh_mode(const std::string& s);

class RobotDrawables {
 public:
  // Needs the GL context current (the lists live in it).  Auto draws a
  // link's meshes when all of them resolve and load, else its primitives;
  // On throws RenderError when any mesh reference is missing; Off never
  // reads meshes.
  RobotDrawables(const model::RobotModel& model, MeshMode mode, MeshLibrary& meshes);
  ~RobotDrawables();
  RobotDrawables(const RobotDrawables&) = delete;
  RobotDrawables& operator=(const RobotDrawables&) = delete;

  // Draws link `link` at world pose `pose` with the current colour.
  void draw_link(int link, const Eigen::Isometry3d& pose) const;

  int links_with_meshes() const { return links_with_meshes_; }
  size_t mesh_triangles() const { return mesh_triangles_; }
  // Why some links fell back to primitives (auto mode); empty otherwise.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  struct Part {
    Eigen::Isometry3d origin;  // in the link frame
    Eigen::Vector3d scale;
    unsigned list = 0;
    bool owns_list = true;
    // Keep only a*x + b*y + c*z + d >= 0 (link frame); used to split one
    // foot mesh between the heel part and the toe link.
    bool clipped = false;
    Eigen::Vector4d clip = Eigen::Vector4d::Zero();
  };
  void split_foot_meshes(const model::RobotModel& model);
  std::vector<std::vector<Part>> parts_;  // per link
  std::set<unsigned> is_mesh_list_;
  int links_with_meshes_ = 0;
  size_t mesh_triangles_ = 0;
  std::vector<std::string> notes_;
};

}  // namespace hallux::render
