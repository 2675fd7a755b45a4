// The panes' images (Renderer::Impl, renderer_impl.hpp): each pane keeps its backdrop (sky and
// floor grid) in an image while the camera stands still, and a pane with Scene::cache_static
// keeps all but its live poses in another. frame_plan.hpp decides when an image is used; this
// file makes, copies and frees them.
#include "render/renderer_impl.hpp"

namespace inbetween::render {

void Renderer::Impl::free_cache(PaneCache& c) {
  glDeleteFramebuffers(1, &c.fbo);
  glDeleteTextures(1, &c.colour);
  c = {};
}

void Renderer::Impl::copy_pane(const PaneCache& image, bool into_image) {
  const Viewport& vp = image.state.viewport;
  const int gl_y = frame_height - vp.y - vp.height;
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, into_image ? draw_target : image.fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, into_image ? image.fbo : draw_target);
  if (into_image)
    glBlitFramebuffer(vp.x, gl_y, vp.x + vp.width, gl_y + vp.height, 0, 0, vp.width, vp.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  else
    glBlitFramebuffer(0, 0, vp.width, vp.height, vp.x, gl_y, vp.x + vp.width, gl_y + vp.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
  glEnable(GL_SCISSOR_TEST);
  set_viewport(vp);
}

// The pane's entry in `list` for content `key` (frame_plan.hpp decides hit, store or neither),
// with its image made when it is used.
ImageUse Renderer::Impl::use_image(std::vector<PaneCache>& list, const Viewport& vp, std::uint64_t key) {
  const int i = find_pane(list, vp);
  PaneCache& c = list[static_cast<std::size_t>(i)];
  ImageUse use = plan_image_use(c.state, i, key, frame_serial);
  if (use.index >= 0 && !make_image(c)) use.index = -1, use.hit = use.store = false;  // no image: draw as usual
  return use;
}

// Copies what was just drawn into the pane's image, which now holds content `key`.
void Renderer::Impl::store_image(PaneCache& c, std::uint64_t key) {
  copy_pane(c, true);
  c.state.key = key;
  c.state.valid = true;
}

// Gives `c` its pane-sized image if it has none; false (and `c` emptied, so end_frame drops
// it) if the framebuffer cannot be made.
bool Renderer::Impl::make_image(PaneCache& c) {
  if (c.fbo) return true;
  glGenFramebuffers(1, &c.fbo);
  glGenTextures(1, &c.colour);
  if (make_colour_target(c.fbo, c.colour, GL_RGBA8, GL_RGBA, c.state.viewport.width, c.state.viewport.height, GL_NEAREST))
    return true;
  free_cache(c);
  return false;
}

}  // namespace inbetween::render
