#pragma once
// Everything the page shows, as one JSON document: the meshes (each once),
// per robot its links' parts, frames, overlays, plot series and gait events,
// the human GRF band, and the colours (hallux-render's palette, so the page
// and the rendered frames agree).

#include <cstddef>
#include <string>
#include <vector>

#include "hallux/view/human_band.hpp"
#include "hallux/view/robot_geometry.hpp"
#include "hallux/view/walk_track.hpp"

namespace hallux::view {

struct RobotEntry {
  WalkTrack track;
  RobotGeometry geometry;
};

struct PageData {
  std::string json;
  // Bytes of the JSON taken by each kind of content (base64 included).
  std::size_t mesh_bytes = 0, frame_bytes = 0, series_bytes = 0;
  std::size_t mesh_triangles = 0;
};

PageData make_page_data(const std::vector<RobotEntry>& robots, const MeshTable& meshes, const HumanBand& human,
                        double rate_hz);

}  // namespace hallux::view
