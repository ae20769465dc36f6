#include "hallux/render/gl_context.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>
#include <string>

namespace hallux::render {

void blit(const Image& src, Image& dst, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    const int dy = y0 + y;
    if (dy < 0 || dy >= dst.height) continue;
    const int xa = std::max(0, -x0), xb = std::min(src.width, dst.width - x0);
    if (xb <= xa) continue;
    std::memcpy(dst.at(x0 + xa, dy), src.at(xa, y), static_cast<size_t>(xb - xa) * 3);
  }
}

GlContext::GlContext(int width, int height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is out of range; give --width/--height between 16 and 8192");
  // RGBA colour, 24-bit depth, 8-bit stencil (the planar shadow uses it), no accumulation.
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx)
    throw RenderError(
        "OSMesaCreateContextExt failed: is libosmesa6 installed and working? "
        "(try LIBGL_ALWAYS_SOFTWARE=1, GALLIUM_DRIVER=llvmpipe)");
  ctx_ = ctx;
  resize(width, height);
}

GlContext::~GlContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void GlContext::resize(int width, int height) {
  width_ = width;
  height_ = height;
  buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
  make_current();
}

void GlContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RenderError("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" + std::to_string(height_) +
                      " buffer; try a smaller --width/--height");
  glViewport(0, 0, width_, height_);
}

Image GlContext::read_rgb() const {
  glFinish();  // OSMesa draws straight into buffer_, but only once GL is done
  Image out(width_, height_);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = &buffer_[static_cast<size_t>(height_ - 1 - y) * width_ * 4];
    std::uint8_t* dst = out.at(0, y);
    for (int x = 0; x < width_; ++x) {
      dst[3 * x + 0] = src[4 * x + 0];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return out;
}

}  // namespace hallux::render
