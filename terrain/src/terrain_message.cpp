#include "hallux/terrain/terrain_message.hpp"

namespace hallux::terrain {

terrain_t to_message(const Terrain& terrain, int64_t run_id, int64_t utime) {
  terrain_t m;
  m.run_id = run_id;
  m.utime = utime;
  m.source = terrain.source();
  for (const Box& b : terrain.boxes()) m.box.push_back({b.x0, b.x1, b.y0, b.y1, b.top});
  m.num_boxes = static_cast<int32_t>(m.box.size());
  return m;
}

Terrain from_message(const terrain_t& m) {
  if (m.num_boxes < 0 || static_cast<size_t>(m.num_boxes) != m.box.size())
    throw TerrainError("terrain_t: num_boxes = " + std::to_string(m.num_boxes) + " with " +
                       std::to_string(m.box.size()) + " boxes");
  std::vector<Box> boxes;
  for (const auto& b : m.box) boxes.push_back(Box{b[0], b[1], b[2], b[3], b[4]});
  return Terrain(std::move(boxes), m.source.empty() ? "TERRAIN message" : m.source);
}

}  // namespace hallux::terrain
