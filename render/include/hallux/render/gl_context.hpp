#pragma once
// An OSMesa (software, llvmpipe) GL context drawing into client memory: no X
// server, no GPU.  It is a GL 4.5 compatibility profile, so the fixed-function
// pipeline the scene code uses is available.

#include <cstdint>
#include <vector>

#include "hallux/render/image.hpp"

namespace hallux::render {

class GlContext {
 public:
  // Creates the context and makes it current; throws RenderError.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Re-binds the context to a buffer of a new size (filmstrip tiles).
  void resize(int width, int height);
  void make_current();
  // Waits for GL and returns the colour buffer as RGB, top row first
  // (OSMesa's rows are bottom-up).
  Image read_rgb() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void* ctx_ = nullptr;  // OSMesaContext; kept opaque so callers need no osmesa.h
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;  // RGBA, bottom-up, what OSMesa renders into
};

}  // namespace hallux::render
