// Framebuffer read-back and PNG files (see image.hpp). stb is compiled here with static
// linkage, so it never clashes with another copy in the same executable.
#include "render/image.hpp"
#include "core/io/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace inbetween::render {

Image read_framebuffer(GLuint framebuffer, int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<size_t>(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> bottom_up(image.rgba.size());
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  const size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(&image.rgba[static_cast<size_t>(y) * row], &bottom_up[static_cast<size_t>(height - 1 - y) * row], row);
  return image;
}

Status write_png(const Image& image, const std::string& path, int compression_level) {
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4)
    return Error{path + ": refusing to write an empty or inconsistent image"};
  const std::filesystem::path target(path);
  std::error_code ec;
  if (target.has_parent_path() && !std::filesystem::is_directory(target.parent_path(), ec))
    return Error{path + ": folder " + target.parent_path().string() + " does not exist"};
  stbi_write_png_compression_level = compression_level;
  // One filter for every row (Sub: our images are smooth left to right) instead of trying all
  // five per row: about 2x faster to write and no larger for rendered frames.
  stbi_write_force_png_filter = 1;
  // The core's atomic writer: a temporary beside the target, flushed, renamed, removed on failure.
  return write_file_atomic_with(target, [&](const std::filesystem::path& temporary) -> Status {
    if (!stbi_write_png(temporary.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
      return Error{path + ": cannot write PNG (" + std::strerror(errno) + ")"};
    return Status::ok();
  });
}

Result<Image> read_png(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  std::uint8_t* data = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (!data) return Error{path + ": cannot read PNG (" + stbi_failure_reason() + ")"};
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(data, data + static_cast<size_t>(width) * height * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace inbetween::render
