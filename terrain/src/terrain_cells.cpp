#include "hallux/terrain/terrain_cells.hpp"

#include <algorithm>

namespace hallux::terrain {
namespace {

std::vector<double> cuts(double lo, double hi, const std::vector<Box>& boxes, double Box::*a, double Box::*b) {
  std::vector<double> v{lo, hi};
  for (const Box& box : boxes)
    for (double c : {box.*a, box.*b})
      if (c > lo && c < hi) v.push_back(c);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

CellMap terrain_cells(const Terrain& terrain, double x0, double x1, double y0, double y1) {
  const std::vector<double> xs = cuts(x0, x1, terrain.boxes(), &Box::x0, &Box::x1);
  const std::vector<double> ys = cuts(y0, y1, terrain.boxes(), &Box::y0, &Box::y1);
  const size_t nx = xs.size() - 1, ny = ys.size() - 1;
  CellMap map;
  for (size_t i = 0; i < nx; ++i)
    for (size_t j = 0; j < ny; ++j) {
      const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
      const int box = terrain.box_at(cx, cy);
      map.cells.push_back({xs[i], xs[i + 1], ys[j], ys[j + 1], terrain.height(cx, cy), box});
    }
  auto at = [&](size_t i, size_t j) -> const Cell& { return map.cells[i * ny + j]; };
  for (size_t i = 0; i < nx; ++i)
    for (size_t j = 0; j < ny; ++j) {
      const Cell& c = at(i, j);
      if (i + 1 < nx && at(i + 1, j).height != c.height)
        map.walls.push_back(
            {c.x1, c.y0, c.x1, c.y1, std::min(c.height, at(i + 1, j).height), std::max(c.height, at(i + 1, j).height)});
      if (j + 1 < ny && at(i, j + 1).height != c.height)
        map.walls.push_back(
            {c.x0, c.y1, c.x1, c.y1, std::min(c.height, at(i, j + 1).height), std::max(c.height, at(i, j + 1).height)});
    }
  return map;
}

}  // namespace hallux::terrain
