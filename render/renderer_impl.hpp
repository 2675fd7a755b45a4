// The renderer's private state (Renderer::Impl), shared by its files: renderer.cpp (the frame's
// steps), pane_cache.cpp (the panes' images). Not for inclusion outside render/.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "render/frame_plan.hpp"
#include "render/renderer.hpp"
#include "render/shader.hpp"

namespace inbetween::render {

inline constexpr float kShadowFalloffCm = 200.0f;  // parts this high above the floor cast no shadow
inline constexpr int kMaxPendingPanes = 256;       // draw() flushes the frame so far beyond this

// A pane-sized image of one pane: its backdrop (sky and floor) or its static layer (backdrop,
// shadows and Scene::skeletons), and what it holds (frame_plan.hpp).
struct PaneCache {
  PaneImageState state;
  GLuint fbo = 0, colour = 0;  // colour only: depth is rebuilt from the static opaque poses
};

struct Renderer::Impl {
  RendererOptions options;
  ShaderProgram capsule, ghost, ghost_layer, shadow, sky, floor, floor_shadow, overlay;
  GLuint instance_vbo = 0, capsule_vao = 0, empty_vao = 0, overlay_vao = 0, overlay_vbo = 0, font_texture = 0;
  // Multisampled frame (only when options.msaa_samples > 1), resolved by end_frame.
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0;
  int samples = 0;
  int frame_width = 0, frame_height = 0;
  GLuint target = 0;       // where this frame ends up
  GLuint draw_target = 0;  // what panes draw into: msaa_fbo or target
  // Shadow atlas: shadow_grid x shadow_grid squares of shadow_capacity texels, one per pass.
  GLuint shadow_fbo = 0, shadow_texture = 0;
  int shadow_capacity = 0, shadow_grid = 0;
  // Ghost layer: premultiplied RGBA8 of at least the frame's size; a pane's ghosts go to its own
  // rectangle of the frame, shrunk towards its lower-left corner by Scene::ghost_resolution.
  GLuint layer_fbo = 0, layer_texture = 0, layer_vao = 0, layer_vbo = 0;
  int layer_capacity_w = 0, layer_capacity_h = 0;
  FrameStats stats;
  std::vector<PaneCache> caches, backdrops;
  long frame_serial = 0;
  Viewport pane;  // the pane being drawn (origin top-left)
  // The frame being recorded, and reused scratch so a warm frame allocates little.
  std::vector<Scene> pending_scenes;
  std::vector<Overlay> pending_overlays;
  std::vector<PendingItem> pending;
  FramePlan frame_plan;  // the instance buffer and shadow slots of the frame being planned
  std::vector<float> overlay_vertices;

  ~Impl();
  Status init();
  void set_viewport(const Viewport& vp) const;
  glm::vec4 viewport_gl(const Viewport& vp) const;
  void bind_instances(int first) const;
  void draw_quads(int first, int count);
  // end_frame's steps.
  void flush();
  void plan(PendingItem& item);
  bool make_colour_target(GLuint fbo, GLuint texture, GLint internal_format, GLenum format, int width, int height,
                          GLint filter);
  void copy_pane(const PaneCache& image, bool into_image);
  bool ensure_shadow_atlas(int slots);
  bool ensure_layer(int width, int height);
  void begin_offscreen(GLuint fbo);
  void draw_shadow_maps(const std::vector<PanePass*>& passes, const std::vector<const Scene*>& scenes);
  void draw_ghost_layers(const std::vector<PanePass*>& passes, const std::vector<const Scene*>& scenes);
  void draw_item(PendingItem& item);
  void draw_pass(const Scene& scene, const PanePass& pass, PendingItem& item);
  void draw_backdrop(const Scene& scene, PendingItem& item);
  void draw_sky(const Scene& scene);
  void draw_floor(const Scene& scene, const glm::mat4& view_projection);
  void draw_floor_shadow(const Scene& scene, const glm::mat4& view_projection, const PanePass& pass, bool into_layer);
  void composite_ghost_layer(const PanePass& pass);
  void draw_skeletons(const Scene& scene, const PanePass& pass);
  void draw_ghosts(const glm::mat4& view_projection, float pixel_scale, const glm::vec4& viewport_gl, int first,
                   int count);
  ImageUse use_image(std::vector<PaneCache>& list, const Viewport& vp, std::uint64_t key);
  bool make_image(PaneCache& c);
  void store_image(PaneCache& c, std::uint64_t key);
  void free_cache(PaneCache& cache);
  void draw_overlay(const Overlay& overlay, const Viewport& vp);
};

}  // namespace inbetween::render
