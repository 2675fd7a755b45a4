// An OpenGL 3.3 core-profile context without any window system (OSMesa, llvmpipe), for the
// CLI, tests and benches. The executable that links this links no other GL library.
// Not for: windows (app/ uses GLFW) or drawing (render/renderer.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/result.hpp"
#include "render/image.hpp"

namespace inbetween::render {

class OffscreenContext {
 public:
  // Creates the context and makes it current with a width x height RGBA colour buffer.
  static Result<OffscreenContext> create(int width_px, int height_px);

  OffscreenContext(OffscreenContext&&) noexcept;
  OffscreenContext& operator=(OffscreenContext&&) noexcept;
  ~OffscreenContext();

  // Re-binds a colour buffer of a new size (contents undefined) and keeps the context current.
  Status resize(int width_px, int height_px);
  Status make_current();
  int width() const;
  int height() const;
  // The default framebuffer (where a frame begun with target 0 ends up), row 0 at the top.
  Image read_pixels() const;

 private:
  struct Impl;
  explicit OffscreenContext(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace inbetween::render
