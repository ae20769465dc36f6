#pragma once
// PNG files from RGB images.  libpng's default (zlib level 6) costs ~10 ms a
// frame; level 1 with the "sub" filter is several times faster for a few
// percent more bytes, which is the right trade for frame dumps.

#include <string>

#include "hallux/render/image.hpp"

namespace hallux::render {

// Throws RenderError naming the path.  level: zlib 0..9.
void write_png(const std::string& path, const Image& image, int level = 1);
// Reads an 8-bit RGB or RGBA PNG (tests, tools); throws RenderError.
Image read_png(const std::string& path);

}  // namespace hallux::render
