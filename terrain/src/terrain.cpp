#include "hallux/terrain/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>

namespace hallux::terrain {
namespace {

std::string where(const std::string& source, const std::vector<std::string>& origins, size_t i) {
  if (i < origins.size() && !origins[i].empty()) return origins[i];
  return (source.empty() ? std::string("terrain") : "terrain '" + source + "'") + " box " + std::to_string(i + 1);
}

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

Terrain::Terrain(std::vector<Box> boxes, std::string source, std::vector<std::string> origins)
    : boxes_(std::move(boxes)), source_(std::move(source)) {
  for (size_t i = 0; i < boxes_.size(); ++i) {
    const Box& b = boxes_[i];
    const std::string at = where(source_, origins, i) + ": ";
    for (double v : {b.x0, b.x1, b.y0, b.y1, b.top})
      if (!std::isfinite(v)) throw TerrainError(at + "every value must be a finite number (got " + text(v) + ")");
    if (!(b.x0 < b.x1))
      throw TerrainError(at + "x0 = " + text(b.x0) + " is not below x1 = " + text(b.x1) + " (a box needs x0 < x1)");
    if (!(b.y0 < b.y1))
      throw TerrainError(at + "y0 = " + text(b.y0) + " is not below y1 = " + text(b.y1) + " (a box needs y0 < y1)");
    for (size_t j = 0; j < i; ++j) {
      const Box& o = boxes_[j];
      if (b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1)
        throw TerrainError(at + "overlaps " + where(source_, origins, j) +
                           " (boxes may share an edge but not overlap: split them)");
    }
  }
}

int Terrain::box_at(double x, double y) const {
  for (size_t i = 0; i < boxes_.size(); ++i)
    if (boxes_[i].contains(x, y)) return static_cast<int>(i);
  return -1;
}

double Terrain::height(double x, double y) const {
  const int i = box_at(x, y);
  return i < 0 ? 0.0 : boxes_[i].top;
}

HeightRange Terrain::heights_under(const Eigen::Vector2d& centre, double yaw, double back, double front,
                                   double half_width, double spacing) const {
  const Eigen::Rotation2Dd R(yaw);
  const int nx = std::max(1, static_cast<int>(std::ceil((front - back) / spacing)));
  const int ny = std::max(1, static_cast<int>(std::ceil(2.0 * half_width / spacing)));
  HeightRange r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const Eigen::Vector2d local(back + (front - back) * i / nx, -half_width + 2.0 * half_width * j / ny);
      const Eigen::Vector2d p = centre + R * local;
      const double h = height(p.x(), p.y());
      r.low = std::min(r.low, h);
      r.high = std::max(r.high, h);
    }
  return r;
}

}  // namespace hallux::terrain
