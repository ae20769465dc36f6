#include "hallux/render/mesh_library.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "hallux/render/image.hpp"

#ifdef HALLUX_HAVE_ASSIMP
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#endif

namespace hallux::render {
namespace fs = std::filesystem;

namespace {
const char* kDartAtlasDir = "/usr/share/doc/dart/data/sdf/atlas";

bool readable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);  // follows symlinks (r_lleg.stl -> l_lleg.stl)
}
}  // namespace

MeshLibrary::MeshLibrary(std::vector<std::string> dirs) : dirs_(std::move(dirs)) {
  if (const char* env = std::getenv("HALLUX_MESH_PATH")) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty()) dirs_.push_back(d);
  }
  dirs_.push_back(kDartAtlasDir);
}

bool MeshLibrary::loader_available() {
#ifdef HALLUX_HAVE_ASSIMP
  return true;
#else
  return false;
#endif
}

std::optional<std::string> MeshLibrary::resolve(const std::string& uri) const {
  std::string rel = uri;
  const std::string pkg = "package://", file = "file://";
  if (rel.compare(0, pkg.size(), pkg) == 0) {
    rel = rel.substr(pkg.size());  // <package>/<path inside it>
  } else if (rel.compare(0, file.size(), file) == 0) {
    rel = rel.substr(file.size());
  }
  if (fs::path(rel).is_absolute()) {
    if (readable_file(rel)) return rel;
    rel = rel.substr(1);
  }
  // Try the path below each directory with fewer and fewer leading parts, so
  // both a ROS-style tree (atlas_description/meshes_v3/x.stl) and a flat
  // directory of STL files (dart-doc) work.
  for (const std::string& dir : dirs_) {
    fs::path tail(rel);
    while (!tail.empty()) {
      const fs::path candidate = fs::path(dir) / tail;
      if (readable_file(candidate)) return candidate.string();
      auto it = tail.begin();
      if (++it == tail.end()) break;
      fs::path shorter;
      for (; it != tail.end(); ++it) shorter /= *it;
      tail = shorter;
    }
  }
  return std::nullopt;
}

const TriangleMesh& MeshLibrary::load(const std::string& path) {
  auto it = cache_.find(path);
  if (it != cache_.end()) return it->second;
#ifdef HALLUX_HAVE_ASSIMP
  Assimp::Importer importer;
  // STL carries one normal per facet; drop them, weld the vertices and let
  // assimp compute smooth normals up to a crease angle, so curved parts look
  // curved and sharp edges stay sharp.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 50.0f);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode)
    throw RenderError("cannot read mesh '" + path + "': " + importer.GetErrorString() +
                      "; check the file or run with --meshes off");
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto base = static_cast<unsigned>(out.positions.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.positions.insert(out.positions.end(), {p.x, p.y, p.z});
      const aiVector3D n = mesh->HasNormals() ? mesh->mNormals[v] : aiVector3D(0, 0, 1);
      out.normals.insert(out.normals.end(), {n.x, n.y, n.z});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by Triangulate
      for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (out.indices.empty())
    throw RenderError("mesh '" + path + "' has no triangles; check the file or run with --meshes off");
  return cache_.emplace(path, std::move(out)).first->second;
#else
  throw RenderError("cannot read mesh '" + path +
                    "': hallux was built without assimp (install libassimp-dev and rebuild), "
                    "or run with --meshes off");
#endif
}

}  // namespace hallux::render
