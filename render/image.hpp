// RGBA8 images: read back from a GL framebuffer, written to / read from PNG (stb, compiled in
// here so the window app and the offscreen tools share it). Not for: image processing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "render/gl.hpp"

namespace inbetween::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the TOP
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// glReadPixels of framebuffer `framebuffer` (0 = default), flipped so row 0 is the top.
Image read_framebuffer(GLuint framebuffer, int width, int height);

// Writes `path` through a temporary name and a rename, so a failure never leaves half a file.
// compression_level: zlib 1 (fast) .. 9 (small).
Status write_png(const Image& image, const std::string& path, int compression_level = 6);

Result<Image> read_png(const std::string& path);

}  // namespace inbetween::render
