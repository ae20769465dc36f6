#pragma once
// Finds and loads the robot's meshes.  The URDF says
// package://atlas_description/meshes_v3/<link>.stl; Debian's dart-doc package
// installs the same STL files flat under /usr/share/doc/dart/data/sdf/atlas/.
// Loading goes through assimp (when hallux was built with it).

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hallux::render {

// Indexed triangles with smooth per-vertex normals, in the mesh's own frame.
struct TriangleMesh {
  std::vector<float> positions;   // x y z per vertex
  std::vector<float> normals;     // x y z per vertex
  std::vector<unsigned> indices;  // 3 per triangle
  size_t triangles() const { return indices.size() / 3; }
};

class MeshLibrary {
 public:
  // Searched in order: `dirs`, then $HALLUX_MESH_PATH (colon-separated), then
  // the dart-doc directory.
  explicit MeshLibrary(std::vector<std::string> dirs = {});

  // True when this build can read meshes at all (assimp was found).
  static bool loader_available();
  const std::vector<std::string>& search_dirs() const { return dirs_; }

  // A readable file for a URDF mesh reference (package://, file:// or a
  // plain path), or nothing.
  std::optional<std::string> resolve(const std::string& uri) const;

  // Loads (once) and returns the mesh; throws RenderError naming the file.
  const TriangleMesh& load(const std::string& path);

 private:
  std::vector<std::string> dirs_;
  std::map<std::string, TriangleMesh> cache_;
};

}  // namespace hallux::render
