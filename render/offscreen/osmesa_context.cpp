// OSMesa core-profile context (see osmesa_context.hpp). OSMESA_CORE_PROFILE 3.3 gives a 4.5
// core context on llvmpipe (FACTS.md); the colour buffer is memory we own.
#include "render/offscreen/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <string>

namespace inbetween::render {

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // width * height * 4, bottom row first (GL order)
  int width = 0, height = 0;
  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }
};

OffscreenContext::OffscreenContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OffscreenContext::OffscreenContext(OffscreenContext&&) noexcept = default;
OffscreenContext& OffscreenContext::operator=(OffscreenContext&&) noexcept = default;
OffscreenContext::~OffscreenContext() = default;

Result<OffscreenContext> OffscreenContext::create(int width_px, int height_px) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  auto impl = std::make_unique<Impl>();
  impl->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl->context) return Error{"OSMesa: cannot create an OpenGL 3.3 core-profile context"};
  OffscreenContext context(std::move(impl));
  if (Status s = context.resize(width_px, height_px); !s) return Error{s.message()};
  return context;
}

Status OffscreenContext::resize(int width_px, int height_px) {
  constexpr int kMaxSide = 16384;
  if (width_px <= 0 || height_px <= 0 || width_px > kMaxSide || height_px > kMaxSide)
    return Error{"OSMesa: image size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                 " is outside 1.." + std::to_string(kMaxSide)};
  impl_->buffer.assign(static_cast<size_t>(width_px) * height_px * 4, 0);
  impl_->width = width_px;
  impl_->height = height_px;
  return make_current();
}

Status OffscreenContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width, impl_->height))
    return Error{"OSMesa: cannot make the context current at " + std::to_string(impl_->width) + "x" +
                 std::to_string(impl_->height)};
  return Status::ok();
}

int OffscreenContext::width() const { return impl_->width; }
int OffscreenContext::height() const { return impl_->height; }

Image OffscreenContext::read_pixels() const { return read_framebuffer(0, impl_->width, impl_->height); }

}  // namespace inbetween::render
