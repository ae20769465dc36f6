#include "hallux/render/robot_drawables.hpp"

#include <GL/gl.h>

#include <algorithm>

#include "hallux/render/image.hpp"
#include "hallux/render/shapes.hpp"

namespace hallux::render {
using model::Geometry;
using model::GeometryType;

MeshMode parse_mesh_mode(const std::string& s) {
  if (s == "auto") return MeshMode::Auto;
  if (s == "on") return MeshMode::On;
  if (s == "off") return MeshMode::Off;
  throw RenderError("unknown --meshes value '" + s + "'; use auto, on or off");
}

namespace {
unsigned compile_primitive(const Geometry& g) {
  const unsigned list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  switch (g.type) {
    case GeometryType::Box: shapes::box(g.size); break;
    case GeometryType::Sphere: shapes::sphere(g.radius); break;
    case GeometryType::Cylinder: shapes::cylinder(g.radius, g.length); break;
    case GeometryType::Mesh: break;
  }
  glEndList();
  return list;
}

unsigned compile_mesh(const TriangleMesh& m) {
  const unsigned list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  // Client arrays are dereferenced at compile time, so the list keeps a copy.
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, m.positions.data());
  glNormalPointer(GL_FLOAT, 0, m.normals.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glEndList();
  return list;
}
}  // namespace

RobotDrawables::RobotDrawables(const model::RobotModel& model, MeshMode mode, MeshLibrary& meshes)
    : parts_(model.links.size()) {
  if (mode == MeshMode::On && !MeshLibrary::loader_available())
    throw RenderError(
        "--meshes on: this hallux-render was built without assimp; install "
        "libassimp-dev and rebuild, or use --meshes auto/off");
  const bool try_meshes = mode != MeshMode::Off && MeshLibrary::loader_available();
  for (size_t i = 0; i < model.links.size(); ++i) {
    const model::Link& link = model.links[i];
    std::vector<Part> mesh_parts;
    bool meshes_ok = try_meshes;
    bool has_mesh = false;
    for (const Geometry& g : link.visuals) {
      if (g.type != GeometryType::Mesh) continue;
      has_mesh = true;
      if (!meshes_ok) break;
      const auto path = meshes.resolve(g.mesh_filename);
      if (!path) {
        std::string dirs;
        for (const auto& d : meshes.search_dirs()) dirs += (dirs.empty() ? "" : ", ") + d;
        const std::string msg = "mesh '" + g.mesh_filename + "' of link '" + link.name + "' not found in " + dirs;
        if (mode == MeshMode::On)
          throw RenderError(msg + "; install dart-doc, pass --mesh-dir DIR, or use --meshes auto/off");
        notes_.push_back(msg + "; drawing its primitives");
        meshes_ok = false;
        break;
      }
      try {
        const TriangleMesh& m = meshes.load(*path);
        Part part{g.origin, g.mesh_scale, compile_mesh(m)};
        is_mesh_list_.insert(part.list);
        mesh_parts.push_back(part);
        mesh_triangles_ += m.triangles();
      } catch (const RenderError& e) {
        if (mode == MeshMode::On) throw;
        notes_.push_back(std::string(e.what()) + "; drawing the primitives of '" + link.name + "'");
        meshes_ok = false;
        break;
      }
    }
    if (has_mesh && meshes_ok) {
      parts_[i] = std::move(mesh_parts);
      ++links_with_meshes_;
      continue;
    }
    for (const Part& p : mesh_parts) glDeleteLists(p.list, 1);
    for (const Geometry& g : link.visuals)
      if (g.type != GeometryType::Mesh)
        parts_[i].push_back(Part{g.origin, Eigen::Vector3d::Ones(), compile_primitive(g)});
  }
  split_foot_meshes(model);
}

void RobotDrawables::split_foot_meshes(const model::RobotModel& model) {
  // A toe model derived from a flat one keeps the whole foot mesh on the
  // heel part and gives the toe link only a box.  Cut the mesh at the toe
  // joint instead: the heel draws what is behind the joint, the toe link
  // draws the same mesh in its own frame in front of it, so the mesh toe
  // bends (and is coloured) with the toe joint.
  for (int side = 0; side < 2; ++side) {
    const int tj = model.toe_joint[side];
    if (tj < 0) continue;
    const model::Joint& joint = model.joints[static_cast<size_t>(tj)];
    auto& heel = parts_[static_cast<size_t>(joint.parent_link)];
    auto& toe = parts_[static_cast<size_t>(joint.child_link)];
    const bool toe_has_mesh = std::any_of(model.links[static_cast<size_t>(joint.child_link)].visuals.begin(),
                                          model.links[static_cast<size_t>(joint.child_link)].visuals.end(),
                                          [](const Geometry& g) { return g.type == GeometryType::Mesh; });
    std::vector<Part> heel_meshes;
    for (const Part& p : heel)
      if (p.owns_list && is_mesh_list_.count(p.list)) heel_meshes.push_back(p);
    if (toe_has_mesh || heel_meshes.empty()) continue;
    // The toe joint's x axis points forward along the sole.
    const Eigen::Vector3d n = joint.origin.linear().col(0);
    const Eigen::Vector3d o = joint.origin.translation();
    for (Part& p : heel) {
      if (!is_mesh_list_.count(p.list)) continue;
      p.clipped = true;
      p.clip << -n, n.dot(o);  // behind the joint
    }
    for (Part& p : toe) glDeleteLists(p.list, 1);
    toe.clear();
    for (const Part& h : heel_meshes) {
      Part p = h;
      p.origin = joint.origin.inverse() * h.origin;
      p.owns_list = false;
      p.clipped = true;
      p.clip << 1.0, 0.0, 0.0, 0.0;  // in front of the joint, toe frame
      toe.push_back(p);
    }
    ++links_with_meshes_;
  }
}

RobotDrawables::~RobotDrawables() {
  for (const auto& link : parts_)
    for (const Part& p : link)
      if (p.owns_list) glDeleteLists(p.list, 1);
}

void RobotDrawables::draw_link(int link, const Eigen::Isometry3d& pose) const {
  for (const Part& p : parts_[static_cast<size_t>(link)]) {
    glPushMatrix();
    glMultMatrixd(pose.data());
    if (p.clipped) {
      // The plane is taken in the current (link) frame.
      const GLdouble eq[4] = {p.clip[0], p.clip[1], p.clip[2], p.clip[3]};
      glClipPlane(GL_CLIP_PLANE0, eq);
      glEnable(GL_CLIP_PLANE0);
    }
    glMultMatrixd(p.origin.data());
    glScaled(p.scale.x(), p.scale.y(), p.scale.z());
    glCallList(p.list);
    if (p.clipped) glDisable(GL_CLIP_PLANE0);
    glPopMatrix();
  }
}

}  // namespace hallux::render
