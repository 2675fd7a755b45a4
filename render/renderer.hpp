// Draws Scenes (skeletons, onion skins, floor, shadow, labels) into the current OpenGL 3.3 core
// context — the same code for a GLFW window and an OSMesa offscreen context. A frame holds any
// number of panes (Scene::viewport). Joints and bones are ray-cast impostors whose edges are
// anti-aliased analytically (no MSAA needed; llvmpipe pays 3-4x for MSAA).
// Not for: context creation (offscreen/ or the app) or input handling.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>

#include "core/result.hpp"
#include "render/gl.hpp"
#include "render/scene.hpp"

namespace inbetween::render {

struct RendererOptions {
  int msaa_samples = 0;       // > 1: draw into a multisampled FBO resolved by end_frame (for
                              // overlays on a GPU); 0 = draw straight into the target
  std::string shader_folder;  // empty = the shaders embedded at build time; else read the
                              // .vert/.frag files from this folder (live editing, tests)
  int shadow_map_px = 256;    // largest side of the top-down shadow map (texels of ~blur/2)
};

struct FrameStats {
  int panes = 0;
  int draw_calls = 0;
  long instances = 0;  // joints + bones drawn (one impostor quad each), shadow pass included
  long triangles = 0;
  int cache_hits = 0;    // panes with Scene::cache_static whose static layer was reused
  int cache_misses = 0;  // ... whose static layer was redrawn and stored (unchanged for a frame,
                         // not yet held); a pane whose content changed since the last frame is
                         // drawn in full and counts as neither
  int cached_panes = 0;  // static layers held after end_frame (one pane-sized image each)
  int backdrop_hits = 0;    // panes whose sky and floor were copied from their backdrop image
  int backdrop_stores = 0;  // ... drawn and copied into it (the camera stood still a frame)
};

class Renderer {
 public:
  // Compiles the shaders and creates the GL objects; a GL 3.3 core context must be current.
  // Errors carry the shader file name and the driver's info log.
  static Result<Renderer> create(const RendererOptions& options = {});

  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  ~Renderer();  // needs the same context current (or none if it is already destroyed)

  // Starts a frame of width x height pixels, cleared to `clear_srgb`, that ends up in
  // `target_framebuffer` (0 = the window / the OSMesa buffer; it needs a depth buffer unless
  // msaa_samples > 1). Errors if the multisampled framebuffer cannot be made at that size.
  Status begin_frame(int width_px, int height_px, const glm::vec3& clear_srgb = {1, 1, 1},
                     GLuint target_framebuffer = 0);
  // Draws one pane into its viewport (clipped to it). Any number per frame; panes must not
  // overlap (each resets the depth of its rectangle).
  void draw(const Scene& scene);
  // 2D items over the whole frame, in frame pixels (titles, separators).
  void draw_overlay(const Overlay& overlay);
  // Finishes the frame (resolves the multisampled frame into the target, if any) and leaves
  // the target bound. The caller swaps buffers or reads the pixels.
  void end_frame();

  const FrameStats& stats() const;  // of the last frame
  int msaa_samples() const;         // samples actually used

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace inbetween::render
