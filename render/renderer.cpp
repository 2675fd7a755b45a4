// Renderer (see renderer.hpp). draw() only records the pane; end_frame() draws the whole frame
// in three steps, so that llvmpipe rasterises the offscreen work of all panes in two scenes
// instead of waiting for each pane's textures in turn (that serialised its threads):
//   1. every pane's top-down shadow map into one atlas (shadow.*);
//   2. the ghosts of panes with dense onion skins into one layer at Scene::ghost_resolution (ghost.*);
//   3. per pane into the frame: sky, floor grid, floor shadow, the ghost layer (ghost_layer.*),
//      opaque poses as ray-cast impostors (capsule.*), then the 2D overlay.
// Edges are anti-aliased analytically, so no MSAA (3-4x the cost in llvmpipe) is needed. Every
// pane keeps its backdrop (sky and floor grid) in an image while the camera stands still, and a
// pane with Scene::cache_static keeps all but its live poses in another (pane_cache.cpp); which
// passes each pane draws and which images it uses is planned without GL (frame_plan.hpp).
#include "render/renderer_impl.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "render/font.hpp"
#include "render/ghost_cover.hpp"
#include "render/ghost_merge.hpp"
#include "render/overlay_geometry.hpp"
#include "render/pane_instances.hpp"
#include "render/shader.hpp"

namespace inbetween::render {

Renderer::Impl::~Impl() {
  const GLuint buffers[] = {instance_vbo, overlay_vbo, layer_vbo};
  glDeleteBuffers(3, buffers);
  const GLuint arrays[] = {capsule_vao, empty_vao, overlay_vao, layer_vao};
  glDeleteVertexArrays(4, arrays);
  const GLuint textures[] = {font_texture, shadow_texture, layer_texture};
  glDeleteTextures(3, textures);
  const GLuint renderbuffers[] = {msaa_colour, msaa_depth};
  glDeleteRenderbuffers(2, renderbuffers);
  const GLuint framebuffers[] = {msaa_fbo, shadow_fbo, layer_fbo};
  glDeleteFramebuffers(3, framebuffers);
  for (PaneCache& c : caches) free_cache(c);
  for (PaneCache& c : backdrops) free_cache(c);
}

Status Renderer::Impl::init() {
  struct ProgramSpec {
    ShaderProgram* program;
    const char* vertex;
    const char* fragment;
  };
  const ProgramSpec specs[] = {{&capsule, "capsule.vert", "capsule.frag"},
                               {&ghost, "ghost.vert", "ghost.frag"},
                               {&ghost_layer, "ghost_layer.vert", "ghost_layer.frag"},
                               {&shadow, "shadow.vert", "shadow.frag"},
                               {&sky, "sky.vert", "sky.frag"},
                               {&floor, "floor.vert", "floor.frag"},
                               {&floor_shadow, "floor.vert", "floor_shadow.frag"},
                               {&overlay, "overlay.vert", "overlay.frag"}};
  for (const ProgramSpec& spec : specs) {
    auto vs = load_shader(spec.vertex, options.shader_folder);
    if (!vs) return vs.error();
    auto fs = load_shader(spec.fragment, options.shader_folder);
    if (!fs) return fs.error();
    auto program = compile_program(*vs, *fs);
    if (!program) return program.error();
    *spec.program = std::move(*program);
  }

  // Instances only: the quad corners come from gl_VertexID.
  glGenVertexArrays(1, &capsule_vao);
  glBindVertexArray(capsule_vao);
  glGenBuffers(1, &instance_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  for (GLuint location = 1; location <= 4; ++location) {
    glEnableVertexAttribArray(location);
    glVertexAttribDivisor(location, 1);
  }
  glBindVertexArray(0);

  glGenVertexArrays(1, &empty_vao);
  glGenVertexArrays(1, &layer_vao);  // ghost layer cover: one rectangle (4 ints) per instance
  glBindVertexArray(layer_vao);
  glGenBuffers(1, &layer_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, layer_vbo);
  static_assert(sizeof(PixelRect) == 4 * sizeof(int));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_INT, GL_FALSE, sizeof(PixelRect), nullptr);
  glVertexAttribDivisor(0, 1);
  glGenVertexArrays(1, &overlay_vao);
  glBindVertexArray(overlay_vao);
  glGenBuffers(1, &overlay_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
  constexpr GLsizei stride = kOverlayFloatsPerVertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(2 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(4 * sizeof(float)));
  glBindVertexArray(0);

  const FontAtlas atlas = make_font_atlas();
  glGenTextures(1, &font_texture);
  glBindTexture(GL_TEXTURE_2D, font_texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width, atlas.height, 0, GL_RED, GL_UNSIGNED_BYTE, atlas.coverage.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);

  shadow_capacity = std::max(32, options.shadow_map_px);
  frame_plan.shadow_capacity = shadow_capacity;
  glGenTextures(1, &shadow_texture);
  glGenFramebuffers(1, &shadow_fbo);
  if (!ensure_shadow_atlas(1)) return Error{"shadow map framebuffer incomplete"};
  glGenTextures(1, &layer_texture);
  glGenFramebuffers(1, &layer_fbo);

  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(options.msaa_samples, 0, static_cast<int>(max_samples));
  if (samples == 1) samples = 0;
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return Error{"OpenGL error " + std::to_string(error) + " while creating the renderer"};
  return Status::ok();
}

// (Re)allocates `texture` as a width x height image of `internal_format` and attaches it to
// `fbo` as its colour; false if the framebuffer is incomplete. Leaves draw_target bound.
bool Renderer::Impl::make_colour_target(GLuint fbo, GLuint texture, GLint internal_format, GLenum format, int width,
                                        int height, GLint filter) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
  return complete;
}

// Copies the pane's rectangle of draw_target into `image` (into_image) or back. Leaves
// draw_target bound with the pane's viewport and scissor.
// Grows the shadow atlas to hold `slots` squares; false if the framebuffer cannot be made.
bool Renderer::Impl::ensure_shadow_atlas(int slots) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  int grid = 1;
  while (grid * grid < slots) ++grid;
  if (grid <= shadow_grid) return true;
  if (grid * shadow_capacity > max_size) return false;
  const int side = grid * shadow_capacity;
  const bool complete = make_colour_target(shadow_fbo, shadow_texture, GL_R8, GL_RED, side, side, GL_LINEAR);
  shadow_grid = complete ? grid : 0;
  return complete;
}

// Grows the ghost layer to at least width x height; false if the framebuffer cannot be made.
bool Renderer::Impl::ensure_layer(int width, int height) {
  if (width <= layer_capacity_w && height <= layer_capacity_h) return true;
  const int w = std::max(width, layer_capacity_w), h = std::max(height, layer_capacity_h);
  const bool complete = make_colour_target(layer_fbo, layer_texture, GL_RGBA8, GL_RGBA, w, h, GL_LINEAR);
  layer_capacity_w = complete ? w : 0;
  layer_capacity_h = complete ? h : 0;
  return complete;
}

void Renderer::Impl::set_viewport(const Viewport& vp) const {
  const int gl_y = frame_height - vp.y - vp.height;  // GL counts rows from the bottom
  glViewport(vp.x, gl_y, vp.width, vp.height);
  glScissor(vp.x, gl_y, vp.width, vp.height);
}

// x, y (GL, from the bottom), width, height of `vp` in framebuffer pixels.
glm::vec4 Renderer::Impl::viewport_gl(const Viewport& vp) const {
  return {static_cast<float>(vp.x), static_cast<float>(frame_height - vp.y - vp.height), static_cast<float>(vp.width),
          static_cast<float>(vp.height)};
}

void Renderer::Impl::bind_instances(int first) const {
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  constexpr GLsizei stride = kFloatsPerInstance * sizeof(float);
  for (GLuint i = 0; i < 4; ++i) {
    const std::size_t offset = (static_cast<std::size_t>(first) * kFloatsPerInstance + 4 * i) * sizeof(float);
    glVertexAttribPointer(1 + i, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
  }
}

// One impostor quad per instance, instances [first, first + count) of the frame's buffer.
void Renderer::Impl::draw_quads(int first, int count) {
  if (count <= 0) return;
  bind_instances(first);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count);
  ++stats.draw_calls;
  stats.instances += count;
  stats.triangles += 2L * count;
}

// ---- Step 0: what each recorded pane draws -------------------------------------------------

// Decides the passes of one recorded pane (frame_plan.hpp) and which of its images it uses.
void Renderer::Impl::plan(PendingItem& item) {
  if (item.scene < 0) return;
  const Scene& scene = pending_scenes[static_cast<std::size_t>(item.scene)];
  if (samples == 0) item.backdrop = use_image(backdrops, scene.viewport, backdrop_key(scene));
  if (scene.cache_static && samples == 0) item.cache = use_image(caches, scene.viewport, static_content_key(scene));
  plan_passes(scene, item.cache, frame_plan, item.passes);
}

// ---- Steps 1 and 2: the offscreen passes of every pane -------------------------------------

// Binds `fbo` and clears all of it to 0, with no scissor or depth test.
void Renderer::Impl::begin_offscreen(GLuint fbo) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Renderer::Impl::draw_shadow_maps(const std::vector<PanePass*>& passes,
                                      const std::vector<const Scene*>& scenes) {
  begin_offscreen(shadow_fbo);  // the whole atlas, so texels outside each square read 0
  glEnable(GL_BLEND);
  glBlendEquation(GL_MAX);
  glUseProgram(shadow.id());
  glUniform1f(shadow.uniform("u_falloff_cm"), kShadowFalloffCm);
  glUniform1f(shadow.uniform("u_widen_cm"), kShadowWidenCm);
  glBindVertexArray(capsule_vao);
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const PanePass& pass = *passes[i];
    const int slot = pass.shadow_slot;
    glViewport((slot % shadow_grid) * shadow_capacity, (slot / shadow_grid) * shadow_capacity, pass.shadow_px,
               pass.shadow_px);
    glUniformMatrix4fv(shadow.uniform("u_map"), 1, GL_FALSE, glm::value_ptr(pass.shadow_map));
    glUniform1f(shadow.uniform("u_ground_height"), scenes[i]->ground.height_cm);
    glUniform1f(shadow.uniform("u_blur_cm"), std::max(0.5f, scenes[i]->ground.shadow_blur_cm));
    draw_quads(pass.first, pass.counts.opaque);
  }
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_BLEND);
}

// Ghosts far to near into each pass's part of the layer, with no depth test, over the pass's
// floor shadow when it goes there too; composite_ghost_layer puts them under the pane's opaque
// poses. In llvmpipe a ghost costs a fixed part per primitive plus about its rasterised length,
// so the layer (and merge_coincident_ghosts) cut both; the soft shadow loses nothing at the
// layer's resolution and covers a tenth of the pixels.
void Renderer::Impl::draw_ghost_layers(const std::vector<PanePass*>& passes,
                                       const std::vector<const Scene*>& scenes) {
  begin_offscreen(layer_fbo);
  glEnable(GL_SCISSOR_TEST);
  // Colour accumulates premultiplied (each ghost: rgb * a over the rest), alpha as coverage.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  for (std::size_t i = 0; i < passes.size(); ++i) {
    const PanePass& pass = *passes[i];
    const Scene& scene = *scenes[i];
    const glm::vec4 pane_gl = viewport_gl(scene.viewport);
    const int x = static_cast<int>(pane_gl.x), y = static_cast<int>(pane_gl.y);
    glViewport(x, y, pass.layer_width, pass.layer_height);
    glScissor(x, y, pass.layer_width, pass.layer_height);
    const glm::mat4 view_projection = scene.camera.projection(scene.viewport.aspect()) * scene.camera.view();
    if (pass.shadow_in_layer()) draw_floor_shadow(scene, view_projection, pass, true);
    const float pixel_scale =
        2.0f * std::tan(glm::radians(scene.camera.fov_y_deg) * 0.5f) / static_cast<float>(pass.layer_height);
    draw_ghosts(view_projection, pixel_scale,
                glm::vec4(x, y, static_cast<float>(pass.layer_width), static_cast<float>(pass.layer_height)),
                pass.first + pass.counts.opaque, pass.counts.ghosts);
  }
  glDisable(GL_SCISSOR_TEST);
}

// Ghost instances [first, first + count) as flat tubes into the bound framebuffer, whose
// viewport is `viewport_gl` (x, y from the bottom, width, height; pixel_scale = cm per pixel at
// view distance 1). Blend and depth state are the caller's.
void Renderer::Impl::draw_ghosts(const glm::mat4& view_projection, float pixel_scale, const glm::vec4& vp_gl,
                                 int first, int count) {
  glBindVertexArray(capsule_vao);
  glUseProgram(ghost.id());
  glUniformMatrix4fv(ghost.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform4fv(ghost.uniform("u_viewport"), 1, glm::value_ptr(vp_gl));
  glUniform1f(ghost.uniform("u_focal_px"), 1.0f / pixel_scale);
  draw_quads(first, count);
}

// ---- Step 3: the panes in the frame ---------------------------------------------------------

// The sky gradient over the whole pane. begin_frame cleared the depth of the frame, and panes do
// not overlap, so the sky neither tests nor writes depth.
void Renderer::Impl::draw_sky(const Scene& scene) {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glUseProgram(sky.id());
  glUniform3fv(sky.uniform("u_top"), 1, glm::value_ptr(scene.background_top));
  glUniform3fv(sky.uniform("u_bottom"), 1, glm::value_ptr(scene.background_bottom));
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ++stats.draw_calls;
}

// The fading grid (draw_floor_shadow darkens it only over the shadow map's square: sampling a
// texture on every floor pixel would cost more than the grid itself).
void Renderer::Impl::draw_floor(const Scene& scene, const glm::mat4& view_projection) {
  const GroundStyle& g = scene.ground;
  const OrbitCamera& cam = scene.camera;
  const float fade_end = g.fade_radius_cm > 0 ? g.fade_radius_cm : std::max(300.0f, 1.1f * cam.distance_cm);
  const glm::vec3 centre(cam.target_cm.x, g.height_cm, cam.target_cm.z);
  glDisable(GL_DEPTH_TEST);  // the floor is the backdrop: bodies always draw over it
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glBindVertexArray(empty_vao);
  glUseProgram(floor.id());
  glUniformMatrix4fv(floor.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3fv(floor.uniform("u_centre"), 1, glm::value_ptr(centre));
  glUniform1f(floor.uniform("u_half_size"), fade_end);
  glUniform1f(floor.uniform("u_fade_start"), 0.3f * fade_end);
  glUniform1f(floor.uniform("u_fade_end"), fade_end);
  glUniform1f(floor.uniform("u_cell"), g.cell_cm);
  glUniform3fv(floor.uniform("u_floor_colour"), 1, glm::value_ptr(g.colour));
  glUniform3fv(floor.uniform("u_line_colour"), 1, glm::value_ptr(g.line_colour));
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  ++stats.draw_calls;
}

// Blends the pass's shadow square of the floor dark. In the pane it is depth-tested (LESS, no
// writes), so over a cached image it darkens what lies at the far plane (sky, floor, ghosts) but
// not the bodies; into the ghost layer (no depth) it goes under the ghosts.
void Renderer::Impl::draw_floor_shadow(const Scene& scene, const glm::mat4& view_projection, const PanePass& pass,
                                       bool into_layer) {
  const GroundStyle& g = scene.ground;
  glEnable(GL_BLEND);
  if (!into_layer) {  // (the layer's own blending makes it premultiplied black, alpha as coverage)
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
  }
  glBindVertexArray(empty_vao);
  const glm::vec4& rect = pass.shadow_rect;
  const float half = 0.5f / rect.z;
  const glm::vec3 shadow_centre(rect.x + half, g.height_cm, rect.y + half);
  const float atlas = static_cast<float>(shadow_grid * shadow_capacity);
  const int slot = pass.shadow_slot;
  glUseProgram(floor_shadow.id());
  glUniformMatrix4fv(floor_shadow.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3fv(floor_shadow.uniform("u_centre"), 1, glm::value_ptr(shadow_centre));
  glUniform1f(floor_shadow.uniform("u_half_size"), half);
  glUniform4f(floor_shadow.uniform("u_shadow_rect"), rect.x, rect.y, rect.z,
              static_cast<float>(pass.shadow_px) / atlas);
  glUniform2f(floor_shadow.uniform("u_slot_origin"), static_cast<float>((slot % shadow_grid) * shadow_capacity) / atlas,
              static_cast<float>((slot / shadow_grid) * shadow_capacity) / atlas);
  glUniform1f(floor_shadow.uniform("u_strength"), g.shadow_strength);
  glUniform1i(floor_shadow.uniform("u_shadow_map"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  ++stats.draw_calls;
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
}

// Blends the pass's part of the ghost layer into the pane over its cover rectangles only (a
// full-pane textured pass costs as much in llvmpipe as the ghosts themselves).
void Renderer::Impl::composite_ghost_layer(const PanePass& pass) {
  if (pass.cover.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glUseProgram(ghost_layer.id());
  const glm::vec4 pane_gl = viewport_gl(pane);
  glUniform4fv(ghost_layer.uniform("u_pane"), 1, glm::value_ptr(pane_gl));
  const glm::vec2 capacity(static_cast<float>(layer_capacity_w), static_cast<float>(layer_capacity_h));
  glUniform2fv(ghost_layer.uniform("u_layer_origin"), 1, glm::value_ptr(glm::vec2(pane_gl) / capacity));
  glUniform2f(ghost_layer.uniform("u_extent"), static_cast<float>(pass.layer_width) / capacity.x,
              static_cast<float>(pass.layer_height) / capacity.y);
  glUniform2f(ghost_layer.uniform("u_layer_px"), static_cast<float>(pass.layer_width),
              static_cast<float>(pass.layer_height));
  glUniform1i(ghost_layer.uniform("u_layer"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, layer_texture);
  glBindVertexArray(layer_vao);
  glBindBuffer(GL_ARRAY_BUFFER, layer_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(pass.cover.size() * sizeof(PixelRect)), pass.cover.data(),
               GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(pass.cover.size()));
  ++stats.draw_calls;
}

// The pass's opaque poses, then (when not layered) its ghosts straight into the pane: far to
// near, tested against the opaque poses but not writing depth.
void Renderer::Impl::draw_skeletons(const Scene& scene, const PanePass& pass) {
  const glm::mat4 view = scene.camera.view(), projection = scene.camera.projection(scene.viewport.aspect());
  // Lights fixed to the camera (key from the upper left, fill from the right), in view space.
  const glm::vec3 key = glm::normalize(glm::vec3(-0.5f, 0.9f, 0.6f));
  const glm::vec3 fill = glm::normalize(glm::vec3(0.8f, -0.1f, 0.3f));
  const glm::vec3 up = glm::mat3(view) * glm::vec3(0, 1, 0);
  const float pixel_scale =
      2.0f * std::tan(glm::radians(scene.camera.fov_y_deg) * 0.5f) / static_cast<float>(pane.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_BLEND);  // the anti-aliased edges blend even on opaque poses
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (pass.counts.opaque > 0) {
    glUseProgram(capsule.id());
    glUniformMatrix4fv(capsule.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(capsule.uniform("u_projection"), 1, GL_FALSE, glm::value_ptr(projection));
    glUniform1f(capsule.uniform("u_pixel_scale"), pixel_scale);
    glUniform3fv(capsule.uniform("u_key_light"), 1, glm::value_ptr(key));
    glUniform3fv(capsule.uniform("u_fill_light"), 1, glm::value_ptr(fill));
    glUniform3fv(capsule.uniform("u_up"), 1, glm::value_ptr(up));
    glBindVertexArray(capsule_vao);
    draw_quads(pass.first, pass.counts.opaque);
  }
  if (!pass.layered && pass.counts.ghosts > 0) {
    glDepthMask(GL_FALSE);
    draw_ghosts(projection * view, pixel_scale, viewport_gl(pane), pass.first + pass.counts.opaque, pass.counts.ghosts);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
}

// Sky and floor grid: a copy of the pane's backdrop image, or drawn (and stored in it).
void Renderer::Impl::draw_backdrop(const Scene& scene, PendingItem& item) {
  PaneCache* b = item.backdrop.index >= 0 ? &backdrops[static_cast<std::size_t>(item.backdrop.index)] : nullptr;
  if (b && item.backdrop.hit) {
    ++stats.backdrop_hits;
    copy_pane(*b, false);
    return;
  }
  draw_sky(scene);
  if (scene.ground.visible)
    draw_floor(scene, scene.camera.projection(scene.viewport.aspect()) * scene.camera.view());
  if (b && item.backdrop.store) {  // only when drawn: a pane drawn from its static cache stores nothing
    ++stats.backdrop_stores;
    store_image(*b, item.backdrop.key);
  }
}

void Renderer::Impl::draw_pass(const Scene& scene, const PanePass& pass, PendingItem& item) {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
  glEnable(GL_SCISSOR_TEST);
  set_viewport(pane);
  if (pass.depth_only) {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_skeletons(scene, pass);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    return;
  }
  const glm::mat4 view_projection = scene.camera.projection(scene.viewport.aspect()) * scene.camera.view();
  if (pass.background) draw_backdrop(scene, item);
  if (pass.shadow_slot >= 0 && !pass.shadow_in_layer()) draw_floor_shadow(scene, view_projection, pass, false);
  if (pass.layered) composite_ghost_layer(pass);
  draw_skeletons(scene, pass);
}

// One recorded pane (its passes, the cache copies between them, its overlay) or frame overlay.
void Renderer::Impl::draw_item(PendingItem& item) {
  if (item.scene < 0) {
    glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
    const Viewport whole{0, 0, frame_width, frame_height};
    glEnable(GL_SCISSOR_TEST);
    set_viewport(whole);
    draw_overlay(pending_overlays[static_cast<std::size_t>(item.overlay)], whole);
    return;
  }
  const Scene& scene = pending_scenes[static_cast<std::size_t>(item.scene)];
  pane = scene.viewport;
  ++stats.panes;
  const Viewport& vp = scene.viewport;
  PaneCache* cache = item.cache.index >= 0 ? &caches[static_cast<std::size_t>(item.cache.index)] : nullptr;
  if (cache && item.cache.hit) {  // colour: a same-size copy; depth: the static opaque poses again
    ++stats.cache_hits;
    copy_pane(*cache, false);
  }
  for (std::size_t i = 0; i < item.passes.size(); ++i) {
    draw_pass(scene, item.passes[i], item);
    if (cache && item.cache.store && i == 0) {  // the static layer just drawn becomes the cache
      ++stats.cache_misses;
      store_image(*cache, item.cache.key);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
  glEnable(GL_SCISSOR_TEST);
  set_viewport(vp);
  draw_overlay(scene.overlay, vp);
  glDisable(GL_SCISSOR_TEST);
}

// Draws everything recorded since begin_frame (or the last flush) into draw_target.
void Renderer::Impl::flush() {
  if (pending.empty()) return;
  frame_plan.instances.clear();
  frame_plan.next_shadow_slot = 0;
  for (PendingItem& item : pending) plan(item);
  const auto total = static_cast<GLsizeiptr>(frame_plan.instances.size() * sizeof(float));
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  glBufferData(GL_ARRAY_BUFFER, total, nullptr, GL_STREAM_DRAW);  // orphan the previous frame's data
  glBufferSubData(GL_ARRAY_BUFFER, 0, total, frame_plan.instances.data());

  std::vector<PanePass*> shadow_passes, layer_passes;
  std::vector<const Scene*> shadow_scenes, layer_scenes;
  for (PendingItem& item : pending) {
    if (item.scene < 0) continue;  // a frame overlay
    for (PanePass& pass : item.passes) {
      const Scene* scene = &pending_scenes[static_cast<std::size_t>(item.scene)];
      if (pass.shadow_slot >= 0) shadow_passes.push_back(&pass), shadow_scenes.push_back(scene);
      if (pass.layered) layer_passes.push_back(&pass), layer_scenes.push_back(scene);
    }
  }
  if (!shadow_passes.empty() && !ensure_shadow_atlas(static_cast<int>(shadow_passes.size())))
    for (PendingItem& item : pending)  // no atlas this large: no shadows this frame
      for (PanePass& pass : item.passes) pass.shadow_slot = -1;
  else if (!shadow_passes.empty())
    draw_shadow_maps(shadow_passes, shadow_scenes);
  if (!layer_passes.empty() && !ensure_layer(frame_width, frame_height)) {
    for (PanePass* pass : layer_passes) pass->layered = false;  // no layer: ghosts straight into the panes
  } else if (!layer_passes.empty()) {
    draw_ghost_layers(layer_passes, layer_scenes);
    for (std::size_t i = 0; i < layer_passes.size(); ++i) {
      const Scene& scene = *layer_scenes[i];
      PanePass& pass = *layer_passes[i];
      const glm::mat4 view_projection = scene.camera.projection(scene.viewport.aspect()) * scene.camera.view();
      const float focal_px = static_cast<float>(pass.layer_height) /
                             (2.0f * std::tan(glm::radians(scene.camera.fov_y_deg) * 0.5f));
      std::vector<glm::vec3> square;  // the floor shadow's corners, when it is in the layer
      if (pass.shadow_in_layer()) {
        const float side = 1.0f / pass.shadow_rect.z, h = scene.ground.height_cm;
        const float x = pass.shadow_rect.x, z = pass.shadow_rect.y;
        square = {{x, h, z}, {x + side, h, z}, {x, h, z + side}, {x + side, h, z + side}};
      }
      pass.cover = ghost_cover(
          frame_plan.instances.data() + static_cast<std::ptrdiff_t>(pass.first + pass.counts.opaque) * kFloatsPerInstance,
          pass.counts.ghosts, kFloatsPerInstance, view_projection, pass.layer_width, pass.layer_height, focal_px, square);
    }
  }
  for (PendingItem& item : pending) draw_item(item);
  glBindVertexArray(0);
  pending.clear();
  pending_scenes.clear();
  pending_overlays.clear();
}

void Renderer::Impl::draw_overlay(const Overlay& items, const Viewport& vp) {
  if (items.empty()) return;
  overlay_vertices.clear();
  append_overlay_triangles(items, overlay_vertices);
  if (overlay_vertices.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(overlay.id());
  glUniform2f(overlay.uniform("u_viewport_px"), static_cast<float>(vp.width), static_cast<float>(vp.height));
  glUniform1i(overlay.uniform("u_font"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, font_texture);
  glBindVertexArray(overlay_vao);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(overlay_vertices.size() * sizeof(float)),
               overlay_vertices.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(overlay_vertices.size() / kOverlayFloatsPerVertex));
  ++stats.draw_calls;
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create(const RendererOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  if (Status s = impl->init(); !s) return Error{s.message()};
  return Renderer(std::move(impl));
}

Status Renderer::begin_frame(int width_px, int height_px, const glm::vec3& clear_srgb, GLuint target_framebuffer) {
  Impl& r = *impl_;
  if (width_px <= 0 || height_px <= 0)
    return Error{"frame size " + std::to_string(width_px) + "x" + std::to_string(height_px) + " is empty"};
  r.pending.clear();
  r.pending_scenes.clear();
  r.pending_overlays.clear();
  r.target = target_framebuffer;
  r.draw_target = target_framebuffer;
  if (r.samples > 1) {
    if (width_px != r.frame_width || height_px != r.frame_height || !r.msaa_fbo) {
      if (!r.msaa_fbo) {
        glGenFramebuffers(1, &r.msaa_fbo);
        glGenRenderbuffers(1, &r.msaa_colour);
        glGenRenderbuffers(1, &r.msaa_depth);
      }
      glBindRenderbuffer(GL_RENDERBUFFER, r.msaa_colour);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, r.samples, GL_RGBA8, width_px, height_px);
      glBindRenderbuffer(GL_RENDERBUFFER, r.msaa_depth);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, r.samples, GL_DEPTH_COMPONENT24, width_px, height_px);
      glBindFramebuffer(GL_FRAMEBUFFER, r.msaa_fbo);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r.msaa_colour);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, r.msaa_depth);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        r.frame_width = r.frame_height = 0;
        return Error{"cannot create a " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                     " framebuffer with " + std::to_string(r.samples) + " samples"};
      }
    }
    r.draw_target = r.msaa_fbo;
  }
  r.frame_width = width_px;
  r.frame_height = height_px;
  r.stats = {};
  ++r.frame_serial;
  glBindFramebuffer(GL_FRAMEBUFFER, r.draw_target);
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, width_px, height_px);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glClearColor(clear_srgb.r, clear_srgb.g, clear_srgb.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  return Status::ok();
}

void Renderer::draw(const Scene& scene) {
  Impl& r = *impl_;
  if (scene.viewport.width <= 0 || scene.viewport.height <= 0) return;
  if (r.pending_scenes.size() >= static_cast<std::size_t>(kMaxPendingPanes)) r.flush();
  PendingItem item;
  item.scene = static_cast<int>(r.pending_scenes.size());
  r.pending_scenes.push_back(scene);
  r.pending.push_back(std::move(item));
}

void Renderer::draw_overlay(const Overlay& overlay) {
  Impl& r = *impl_;
  PendingItem item;
  item.overlay = static_cast<int>(r.pending_overlays.size());
  r.pending_overlays.push_back(overlay);
  r.pending.push_back(std::move(item));
}

void Renderer::end_frame() {
  Impl& r = *impl_;
  r.flush();
  glDisable(GL_SCISSOR_TEST);
  if (r.draw_target != r.target) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r.draw_target);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r.target);
    glBlitFramebuffer(0, 0, r.frame_width, r.frame_height, 0, 0, r.frame_width, r.frame_height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, r.target);
  // Panes not drawn this frame (a changed layout) free their images.
  const auto unused = [&r](const PaneCache& c) { return c.state.last_frame != r.frame_serial; };
  for (std::vector<PaneCache>* list : {&r.caches, &r.backdrops}) {
    for (PaneCache& c : *list)
      if (unused(c)) r.free_cache(c);
    std::erase_if(*list, unused);
  }
  r.stats.cached_panes =
      static_cast<int>(std::count_if(r.caches.begin(), r.caches.end(), [](const PaneCache& c) { return c.state.valid; }));
}

const FrameStats& Renderer::stats() const { return impl_->stats; }
int Renderer::msaa_samples() const { return impl_->samples; }

}  // namespace inbetween::render
