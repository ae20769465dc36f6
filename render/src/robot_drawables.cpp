#include "hallux/render/robot_drawables.hpp"

#include <GL/gl.h>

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
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT,
                 m.indices.data());
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glEndList();
  return list;
}
}  // namespace

RobotDrawables::RobotDrawables(const model::RobotModel& model, MeshMode mode, MeshLibrary& meshes)
    : parts_(model.links.size()) {
  if (mode == MeshMode::On && !MeshLibrary::loader_available())
    throw RenderError("--meshes on: this hallux-render was built without assimp; install "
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
        const std::string msg = "mesh '" + g.mesh_filename + "' of link '" + link.name +
                                "' not found in " + dirs;
        if (mode == MeshMode::On)
          throw RenderError(msg + "; install dart-doc, pass --mesh-dir DIR, or use --meshes auto/off");
        notes_.push_back(msg + "; drawing its primitives");
        meshes_ok = false;
        break;
      }
      try {
        const TriangleMesh& m = meshes.load(*path);
        mesh_parts.push_back(Part{g.origin, g.mesh_scale, compile_mesh(m)});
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
}

RobotDrawables::~RobotDrawables() {
  for (const auto& link : parts_)
    for (const Part& p : link) glDeleteLists(p.list, 1);
}

void RobotDrawables::draw_link(int link, const Eigen::Isometry3d& pose) const {
  for (const Part& p : parts_[static_cast<size_t>(link)]) {
    const Eigen::Isometry3d T = pose * p.origin;
    glPushMatrix();
    glMultMatrixd(T.data());
    glScaled(p.scale.x(), p.scale.y(), p.scale.z());
    glCallList(p.list);
    glPopMatrix();
  }
}

}  // namespace hallux::render
