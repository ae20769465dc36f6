#include "hallux/view/robot_geometry.hpp"

#include <algorithm>
#include <filesystem>

#include "hallux/render/image.hpp"
#include "hallux/view/mesh_cut.hpp"
#include "hallux/view/view_error.hpp"

namespace hallux::view {
using model::Geometry;
using model::GeometryType;

int MeshTable::find(const std::string& key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? -1 : it->second;
}

int MeshTable::add(const std::string& key, render::TriangleMesh mesh) {
  const int i = static_cast<int>(meshes_.size());
  index_.emplace(key, i);
  meshes_.push_back(std::move(mesh));
  keys_.push_back(key);
  return i;
}

namespace {

// A link's mesh parts, or nothing (with a note) when one of them is missing.
bool mesh_parts(const model::Link& link, render::MeshMode mode, render::MeshLibrary& library, MeshTable& table,
                std::vector<Part>& out, std::vector<std::string>& notes) {
  for (const Geometry& g : link.visuals) {
    if (g.type != GeometryType::Mesh) continue;
    const auto path = library.resolve(g.mesh_filename);
    if (!path) {
      std::string dirs;
      for (const auto& d : library.search_dirs()) dirs += (dirs.empty() ? "" : ", ") + d;
      const std::string msg = "mesh '" + g.mesh_filename + "' of link '" + link.name + "' not found in " + dirs;
      if (mode == render::MeshMode::On)
        throw ViewError(msg + "; install dart-doc, pass --mesh-dir DIR, or use --meshes auto/off");
      notes.push_back(msg + "; drawing its primitives");
      return false;
    }
    // Symlinked twins (r_lleg.stl -> l_lleg.stl) are one mesh.
    std::error_code ec;
    const std::string key = std::filesystem::canonical(*path, ec).string();
    int index = table.find(key.empty() ? *path : key);
    if (index < 0) {
      try {
        index = table.add(key.empty() ? *path : key, library.load(*path));
      } catch (const render::RenderError& e) {
        if (mode == render::MeshMode::On) throw ViewError(e.what());
        notes.push_back(std::string(e.what()) + "; drawing the primitives of '" + link.name + "'");
        return false;
      }
    }
    Part p;
    p.mesh = index;
    p.origin = g.origin;
    p.scale = g.mesh_scale;
    out.push_back(p);
  }
  return true;
}

bool has_mesh(const model::Link& link) {
  return std::any_of(link.visuals.begin(), link.visuals.end(),
                     [](const Geometry& g) { return g.type == GeometryType::Mesh; });
}

// The foot mesh split at the toe joint: the heel keeps what lies behind the
// joint's plane, the toe link gets the front in its own frame.
void split_foot(const model::RobotModel& model, int side, std::vector<LinkGeometry>& links, MeshTable& table) {
  const int tj = model.toe_joint[side];
  if (tj < 0) return;
  const model::Joint& joint = model.joints[static_cast<size_t>(tj)];
  LinkGeometry& heel = links[static_cast<size_t>(joint.parent_link)];
  LinkGeometry& toe = links[static_cast<size_t>(joint.child_link)];
  if (has_mesh(model.links[static_cast<size_t>(joint.child_link)])) return;
  if (std::none_of(heel.parts.begin(), heel.parts.end(), [](const Part& p) { return p.mesh >= 0; })) return;
  // The toe joint's x axis points forward along the sole.
  const Eigen::Vector3d n = joint.origin.linear().col(0);
  const Eigen::Vector3d o = joint.origin.translation();
  std::vector<Part> heel_parts, toe_parts;
  int k = 0;
  for (const Part& p : heel.parts) {
    if (p.mesh < 0) {
      heel_parts.push_back(p);
      continue;
    }
    const TriangleMesh link_frame = transformed(table.meshes()[static_cast<size_t>(p.mesh)], p.origin, p.scale);
    const std::string key = model.name + "/" + heel.name + "#" + std::to_string(k++);
    Part h, t;
    h.mesh = table.add(key + "/heel", keep_side(link_frame, Eigen::Vector4d(-n.x(), -n.y(), -n.z(), n.dot(o))));
    t.mesh = table.add(key + "/toe",
                       keep_side(transformed(link_frame, joint.origin.inverse()), Eigen::Vector4d(1, 0, 0, 0)));
    heel_parts.push_back(h);
    toe_parts.push_back(t);
  }
  heel.parts = heel_parts;
  toe.parts = toe_parts;
}

}  // namespace

RobotGeometry build_geometry(const model::RobotModel& model, render::MeshMode mode, render::MeshLibrary& library,
                             MeshTable& table) {
  if (mode == render::MeshMode::On && !render::MeshLibrary::loader_available())
    throw ViewError(
        "--meshes on: hallux was built without assimp; install libassimp-dev and rebuild, or use "
        "--meshes auto/off");
  const bool try_meshes = mode != render::MeshMode::Off && render::MeshLibrary::loader_available();
  RobotGeometry out;
  std::vector<LinkGeometry> links(model.links.size());
  for (size_t i = 0; i < model.links.size(); ++i) {
    const model::Link& link = model.links[i];
    LinkGeometry& lg = links[i];
    lg.link = static_cast<int>(i);
    lg.name = link.name;
    lg.toe = static_cast<int>(i) == model.toe_link[0] || static_cast<int>(i) == model.toe_link[1];
    if (has_mesh(link) && try_meshes && mesh_parts(link, mode, library, table, lg.parts, out.notes)) continue;
    lg.parts.clear();
    for (const Geometry& g : link.visuals) {
      if (g.type == GeometryType::Mesh) continue;
      Part p;
      p.primitive = g;
      p.origin = g.origin;
      lg.parts.push_back(p);
    }
  }
  for (int side = 0; side < 2; ++side) split_foot(model, side, links, table);
  for (LinkGeometry& lg : links) {
    // The root stays even without parts: the page follows it (the pelvis).
    if (lg.parts.empty() && lg.link != 0) continue;
    if (std::any_of(lg.parts.begin(), lg.parts.end(), [](const Part& p) { return p.mesh >= 0; }))
      ++out.links_with_meshes;
    out.links.push_back(std::move(lg));
  }
  return out;
}

}  // namespace hallux::view
