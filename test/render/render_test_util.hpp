#pragma once
// Shared by the image tests: model paths, pixel classifiers, masks.

#include <filesystem>
#include <string>
#include <vector>

#include "hallux/render/image.hpp"

namespace render_test {

inline std::string flat_model() { return std::string(HALLUX_SOURCE_DIR) + "/plant/models/atlas_v3_flat.urdf"; }
inline std::string toe_model() { return std::string(HALLUX_SOURCE_DIR) + "/plant/models/atlas_v3_toe.urdf"; }
inline bool have_toe_model() { return std::filesystem::exists(toe_model()); }

// The toe colour under any of the scene's lighting: clearly orange, i.e. red
// dominant, green 20-70 % of red, little blue.  No other colour in the
// palette (body grey, ground, red/blue outlines, yellow, cyan, magenta,
// green) falls in this box.
inline bool is_toe_colour(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  return r > 60 && g >= 0.2 * r && g <= 0.7 * r && b < 0.3 * r;
}

inline int count_toe_pixels(const hallux::render::Image& im) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += is_toe_colour(im.at(x, y));
  return n;
}

// Pixels that differ between two renders of the same scene with and without
// the robot: its silhouette, whatever the colours.
struct Mask {
  int width = 0, height = 0;
  std::vector<bool> on;
  int count = 0;
  int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
  bool at(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height && on[static_cast<size_t>(y) * width + x];
  }
};

inline Mask difference(const hallux::render::Image& a, const hallux::render::Image& b) {
  Mask m;
  m.width = a.width;
  m.height = a.height;
  m.on.assign(static_cast<size_t>(a.width) * a.height, false);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto* p = a.at(x, y);
      const auto* q = b.at(x, y);
      if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) {
        m.on[static_cast<size_t>(y) * a.width + x] = true;
        ++m.count;
        m.min_x = std::min(m.min_x, x);
        m.max_x = std::max(m.max_x, x);
        m.min_y = std::min(m.min_y, y);
        m.max_y = std::max(m.max_y, y);
      }
    }
  return m;
}

}  // namespace render_test
