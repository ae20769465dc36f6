#include "hallux/view/mesh_cut.hpp"

#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace hallux::view {
namespace {

Eigen::Vector3f vec(const std::vector<float>& a, unsigned i) {
  return Eigen::Vector3f(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
}

void push(std::vector<float>& a, const Eigen::Vector3f& v) { a.insert(a.end(), {v.x(), v.y(), v.z()}); }

// Builds the kept half: old vertices copied on first use, cut points made
// once per edge.
class HalfBuilder {
 public:
  HalfBuilder(const TriangleMesh& m, const std::vector<double>& side) : m_(m), side_(side) {}

  unsigned vertex(unsigned i) {
    auto [it, fresh] = old_.try_emplace(i, count());
    if (fresh) {
      push(out_.positions, vec(m_.positions, i));
      push(out_.normals, vec(m_.normals, i));
    }
    return it->second;
  }

  // The point where edge (a, b) meets the plane; a and b lie on opposite sides.
  unsigned cut(unsigned a, unsigned b) {
    const std::pair<unsigned, unsigned> key = a < b ? std::pair{a, b} : std::pair{b, a};
    auto [it, fresh] = edge_.try_emplace(key, count());
    if (fresh) {
      const double s = side_[key.first] / (side_[key.first] - side_[key.second]);
      const auto f = static_cast<float>(s);
      push(out_.positions, (1 - f) * vec(m_.positions, key.first) + f * vec(m_.positions, key.second));
      Eigen::Vector3f n = (1 - f) * vec(m_.normals, key.first) + f * vec(m_.normals, key.second);
      if (n.norm() > 1e-6f) n.normalize();
      push(out_.normals, n);
    }
    return it->second;
  }

  void triangle(unsigned a, unsigned b, unsigned c) { out_.indices.insert(out_.indices.end(), {a, b, c}); }
  TriangleMesh take() { return std::move(out_); }

 private:
  unsigned count() const { return static_cast<unsigned>(out_.positions.size() / 3); }
  const TriangleMesh& m_;
  const std::vector<double>& side_;
  TriangleMesh out_;
  std::map<unsigned, unsigned> old_;
  std::map<std::pair<unsigned, unsigned>, unsigned> edge_;
};

}  // namespace

TriangleMesh transformed(const TriangleMesh& m, const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale) {
  TriangleMesh out = m;
  const Eigen::Matrix3f R = pose.linear().cast<float>();
  const Eigen::Vector3f t = pose.translation().cast<float>();
  const Eigen::Vector3f s = scale.cast<float>();
  for (size_t v = 0; v < m.positions.size(); v += 3) {
    const Eigen::Vector3f p(m.positions[v], m.positions[v + 1], m.positions[v + 2]);
    const Eigen::Vector3f q = R * p.cwiseProduct(s) + t;
    Eigen::Vector3f n(m.normals[v], m.normals[v + 1], m.normals[v + 2]);
    n = R * n.cwiseQuotient(s);
    if (n.norm() > 1e-12f) n.normalize();
    for (int k = 0; k < 3; ++k) {
      out.positions[v + k] = q[k];
      out.normals[v + k] = n[k];
    }
  }
  // A mirroring scale flips the winding; flip it back so faces stay outward.
  if (s.x() * s.y() * s.z() < 0)
    for (size_t f = 0; f + 2 < out.indices.size(); f += 3) std::swap(out.indices[f + 1], out.indices[f + 2]);
  return out;
}

TriangleMesh keep_side(const TriangleMesh& m, const Eigen::Vector4d& plane) {
  const size_t nv = m.positions.size() / 3;
  std::vector<double> side(nv);
  for (size_t v = 0; v < nv; ++v)
    side[v] = plane.head<3>().dot(vec(m.positions, static_cast<unsigned>(v)).cast<double>()) + plane[3];
  HalfBuilder half(m, side);
  for (size_t f = 0; f + 2 < m.indices.size(); f += 3) {
    const unsigned v[3] = {m.indices[f], m.indices[f + 1], m.indices[f + 2]};
    int inside = 0;
    for (unsigned i : v) inside += side[i] >= 0;
    if (inside == 0) continue;
    if (inside == 3) {
      half.triangle(half.vertex(v[0]), half.vertex(v[1]), half.vertex(v[2]));
      continue;
    }
    // Sutherland-Hodgman against one plane: walk the edges in order, keep
    // the inside corners and the crossings; the polygon (3 or 4 corners)
    // keeps the triangle's winding and is fanned from its first corner.
    std::vector<unsigned> poly;
    for (int k = 0; k < 3; ++k) {
      const unsigned a = v[k], b = v[(k + 1) % 3];
      const bool a_in = side[a] >= 0, b_in = side[b] >= 0;
      if (a_in) poly.push_back(half.vertex(a));
      if (a_in != b_in) poly.push_back(half.cut(a, b));
    }
    for (size_t k = 1; k + 1 < poly.size(); ++k) half.triangle(poly[0], poly[k], poly[k + 1]);
  }
  return half.take();
}

double surface_area(const TriangleMesh& m) {
  double a = 0;
  for (size_t f = 0; f + 2 < m.indices.size(); f += 3) {
    const Eigen::Vector3d p = vec(m.positions, m.indices[f]).cast<double>();
    const Eigen::Vector3d q = vec(m.positions, m.indices[f + 1]).cast<double>();
    const Eigen::Vector3d r = vec(m.positions, m.indices[f + 2]).cast<double>();
    a += 0.5 * (q - p).cross(r - p).norm();
  }
  return a;
}

}  // namespace hallux::view
