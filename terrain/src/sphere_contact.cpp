#include "hallux/terrain/sphere_contact.hpp"

#include <algorithm>
#include <cmath>

namespace hallux::terrain {
namespace {

// Contact with a solid whose nearest point to the centre is q (outside it).
void consider(SphereContact& best, const Eigen::Vector3d& c, const Eigen::Vector3d& q, double radius, int feature) {
  const Eigen::Vector3d d = c - q;
  const double distance = d.norm();
  if (!(distance > 0.0) || distance >= radius) return;
  const double depth = radius - distance;
  if (best.touching && depth <= best.depth) return;
  best.touching = true;
  best.normal = d / distance;
  best.depth = depth;
  best.point = q - 0.5 * depth * best.normal;
  best.feature = feature;
}

}  // namespace

SphereContact sphere_contact(const Terrain& terrain, const Eigen::Vector3d& c, double radius) {
  SphereContact best;
  const std::vector<Box>& boxes = terrain.boxes();
  const int n = static_cast<int>(boxes.size());
  const int under = terrain.box_at(c.x(), c.y());
  const double h = under < 0 ? 0.0 : boxes[under].top;
  // The top face under the centre: a sphere on the plane z = h.
  const double depth = radius - (c.z() - h);
  if (depth > 0.0) {
    best.touching = true;
    best.point = Eigen::Vector3d(c.x(), c.y(), h - 0.5 * depth);
    best.normal = Eigen::Vector3d::UnitZ();
    best.depth = depth;
    best.feature = under + 1;
  }
  // Boxes rising beside it: their sides, and their top edges from above.
  for (int i = 0; i < n; ++i) {
    const Box& b = boxes[i];
    if (i == under || !(b.top > h) || c.z() - radius >= b.top) continue;
    const Eigen::Vector3d q(std::clamp(c.x(), b.x0, b.x1), std::clamp(c.y(), b.y0, b.y1), std::min(c.z(), b.top));
    consider(best, c, q, radius, 1 + n + i);
  }
  // In a pit: the walls of the ground around it (where the ground, not
  // another box, is on the far side of the edge).
  if (under >= 0 && h < 0.0 && c.z() - radius < 0.0) {
    const Box& b = boxes[under];
    const double z = std::min(c.z(), 0.0);
    const double y = std::clamp(c.y(), b.y0, b.y1), x = std::clamp(c.x(), b.x0, b.x1);
    const double outside = 1e-9;
    const Eigen::Vector3d walls[4] = {{b.x0, y, z}, {b.x1, y, z}, {x, b.y0, z}, {x, b.y1, z}};
    const Eigen::Vector2d beyond[4] = {{b.x0 - outside, y}, {b.x1, y}, {x, b.y0 - outside}, {x, b.y1}};
    for (int k = 0; k < 4; ++k)
      if (terrain.box_at(beyond[k].x(), beyond[k].y()) < 0) consider(best, c, walls[k], radius, 1 + 2 * n + under);
  }
  return best;
}

}  // namespace hallux::terrain
