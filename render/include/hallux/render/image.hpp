#pragma once
// An 8-bit RGB image, rows top-down (the order PNG, ffmpeg and people expect).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hallux::render {

// Thrown for anything the renderer cannot do; what() names the thing and the fix.
struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row 0 at the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}
  const std::uint8_t* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
  std::uint8_t* at(int x, int y) { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

// Copy `src` into `dst` with its top-left corner at (x0, y0); clipped to dst.
void blit(const Image& src, Image& dst, int x0, int y0);

}  // namespace hallux::render
