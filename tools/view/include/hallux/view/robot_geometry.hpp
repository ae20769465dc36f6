#pragma once
// What the page draws for each link of a robot: its meshes (shared between
// robots through one MeshTable, so the toe and flat Atlas carry each STL
// once) or else the URDF's primitive shapes.  Follows hallux-render's rules:
// a link draws its meshes when all of them resolve and load (--meshes auto),
// and a toe model whose toe link has no mesh gets the foot mesh cut at the
// toe joint, the front part riding on the toe link.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "hallux/model/robot_model.hpp"
#include "hallux/render/mesh_library.hpp"
#include "hallux/render/robot_drawables.hpp"

namespace hallux::view {

// Meshes by key (resolved file path, or model/link for a cut foot), each once.
class MeshTable {
 public:
  // Index of the mesh stored under `key`, or -1.
  int find(const std::string& key) const;
  int add(const std::string& key, render::TriangleMesh mesh);
  const std::vector<render::TriangleMesh>& meshes() const { return meshes_; }
  const std::vector<std::string>& keys() const { return keys_; }

 private:
  std::map<std::string, int> index_;
  std::vector<render::TriangleMesh> meshes_;
  std::vector<std::string> keys_;
};

struct Part {
  int mesh = -1;                                             // into the MeshTable; -1: the primitive below
  model::Geometry primitive;                                 // box, sphere or cylinder (when mesh < 0)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

struct LinkGeometry {
  int link = -1;  // model link index
  std::string name;
  bool toe = false;  // a toe link: drawn in the toe colour
  std::vector<Part> parts;
};

struct RobotGeometry {
  std::vector<LinkGeometry> links;  // the root, then the links that draw something; model order
  int links_with_meshes = 0;
  std::vector<std::string> notes;  // why a link fell back to primitives
};

// Throws ViewError for --meshes on when a mesh is missing or unreadable.
RobotGeometry build_geometry(const model::RobotModel& model, render::MeshMode mode, render::MeshLibrary& library,
                             MeshTable& table);

}  // namespace hallux::view
