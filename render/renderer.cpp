// Renderer (see renderer.hpp). Per pane: a top-down shadow map, sky, floor grid and shadow,
// opaque poses as ray-cast impostors (capsule.*) in one instanced draw, translucent ghosts as
// flat screen-space tubes (ghost.*) far to near in one draw, then the 2D overlay. Edges are
// anti-aliased analytically, so no MSAA (3-4x the cost in llvmpipe) is needed. A pane with
// Scene::cache_static keeps all but its live poses in an offscreen image (PaneCache).
#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "render/font.hpp"
#include "render/overlay_geometry.hpp"
#include "render/shader.hpp"

namespace inbetween::render {

namespace {

constexpr int kFloatsPerInstance = 16;   // end a + radius, end b, colour, extra (capsule.vert)
constexpr float kOpaque = 0.999f;        // opacity at or above this draws as opaque
constexpr float kShadowFalloffCm = 200.0f;  // parts this high above the floor cast no shadow
constexpr float kShadowWidenCm = 5.0f;      // shadow footprint beyond the drawn radius
constexpr float kMinOpacity = 0.002f;       // poses fainter than this are skipped

// Which of a Scene's skeleton lists a pass draws.
enum class Parts { kAll, kStatic, kLive };

// FNV-1a over the bytes of everything a pane's cached image depends on.
class ContentHash {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) value_ = (value_ ^ p[i]) * 1099511628211ull;
  }
  template <typename T>
  void add(const T& v) { bytes(&v, sizeof v); }
  template <typename T>
  void add_vector(const std::vector<T>& v) {
    add(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 14695981039346656037ull;
};

std::uint64_t static_content_key(const Scene& scene) {
  ContentHash h;
  h.add(scene.viewport.width);
  h.add(scene.viewport.height);
  h.add(scene.camera.view());
  h.add(scene.camera.projection(scene.viewport.aspect()));
  const GroundStyle& g = scene.ground;
  h.add(g.visible), h.add(g.height_cm), h.add(g.cell_cm), h.add(g.fade_radius_cm), h.add(g.colour);
  h.add(g.line_colour), h.add(g.shadow_strength), h.add(g.shadow_blur_cm);
  h.add(scene.background_top), h.add(scene.background_bottom);
  h.add(scene.skeletons.size());
  for (const SkeletonDraw& d : scene.skeletons) {
    h.add(d.poses.rows()), h.add(d.poses.cols());
    h.bytes(d.poses.data(), static_cast<std::size_t>(d.poses.size()) * sizeof(float));
    h.add_vector(d.parents), h.add_vector(d.pose_opacity), h.add_vector(d.pose_highlight);
    h.add(d.colour), h.add(d.joint_radius_cm), h.add(d.bone_radius_cm), h.add(d.shadow);
  }
  return h.value();
}

// The static layer of one pane: sky, floor, shadows and Scene::skeletons, pane-sized.
struct PaneCache {
  Viewport viewport;      // where the pane is in the frame (identifies it: panes do not overlap)
  std::uint64_t key = 0;  // static_content_key of the image held
  bool valid = false;
  long last_frame = -1;   // frame serial that last used it (unused ones are freed by end_frame)
  GLuint fbo = 0, colour = 0;  // colour only: depth is rebuilt from the static opaque poses
};

// One pose of one skeleton: a contiguous run of instances.
struct PoseBatch {
  int first = 0, count = 0;
  float opacity = 1;
  float view_depth = 0;  // along the view direction, for far-to-near sorting
};

}  // namespace

struct Renderer::Impl {
  RendererOptions options;
  ShaderProgram capsule, ghost, shadow, sky, floor, floor_shadow, overlay;
  GLuint instance_vbo = 0, capsule_vao = 0, empty_vao = 0, overlay_vao = 0, overlay_vbo = 0, font_texture = 0;
  // Multisampled frame (only when options.msaa_samples > 1), resolved by end_frame.
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0;
  int samples = 0;
  int frame_width = 0, frame_height = 0;
  GLuint target = 0;       // where this frame ends up
  GLuint draw_target = 0;  // what panes draw into: msaa_fbo or target
  GLuint shadow_fbo = 0, shadow_texture = 0;
  int shadow_capacity = 0;  // side of the shadow texture; a pane uses a square of it
  FrameStats stats;
  std::vector<PaneCache> caches;
  long frame_serial = 0;
  Viewport pane;  // the pane being drawn, in the current draw framebuffer (origin top-left)
  // Reused scratch, so a frame allocates nothing once warm.
  std::vector<float> instances, sorted_instances, overlay_vertices;
  std::vector<PoseBatch> batches, sorted_batches;

  ~Impl();
  Status init();
  void set_viewport(const Viewport& vp) const;
  void bind_instances(int first) const;
  void draw_quads(int first, int count);
  int build_instances(const Scene& scene, Parts parts);
  bool draw_shadow_map(const Scene& scene, int opaque_instances, glm::vec4& out_rect);
  void draw_sky(const Scene& scene);
  void draw_floor(const Scene& scene, const glm::mat4& view_projection);
  void draw_floor_shadow(const Scene& scene, const glm::mat4& view_projection, const glm::vec4& rect);
  void draw_skeletons(const Scene& scene, const glm::mat4& view, const glm::mat4& projection, int opaque_instances);
  void draw_pane(const Scene& scene, Parts parts);
  bool draw_cached(const Scene& scene);
  void free_cache(PaneCache& cache);
  void draw_overlay(const Overlay& overlay, const Viewport& vp);
};

Renderer::Impl::~Impl() {
  const GLuint buffers[] = {instance_vbo, overlay_vbo};
  glDeleteBuffers(2, buffers);
  const GLuint arrays[] = {capsule_vao, empty_vao, overlay_vao};
  glDeleteVertexArrays(3, arrays);
  const GLuint textures[] = {font_texture, shadow_texture};
  glDeleteTextures(2, textures);
  const GLuint renderbuffers[] = {msaa_colour, msaa_depth};
  glDeleteRenderbuffers(2, renderbuffers);
  const GLuint framebuffers[] = {msaa_fbo, shadow_fbo};
  glDeleteFramebuffers(2, framebuffers);
  for (PaneCache& c : caches) free_cache(c);
}

void Renderer::Impl::free_cache(PaneCache& c) {
  glDeleteFramebuffers(1, &c.fbo);
  glDeleteTextures(1, &c.colour);
  c = {};
}

Status Renderer::Impl::init() {
  struct ProgramSpec {
    ShaderProgram* program;
    const char* vertex;
    const char* fragment;
  };
  const ProgramSpec specs[] = {{&capsule, "capsule.vert", "capsule.frag"},
                               {&ghost, "ghost.vert", "ghost.frag"},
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
  glGenTextures(1, &shadow_texture);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, shadow_capacity, shadow_capacity, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, shadow_texture, 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) return Error{"shadow map framebuffer incomplete"};

  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(options.msaa_samples, 0, static_cast<int>(max_samples));
  if (samples == 1) samples = 0;
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return Error{"OpenGL error " + std::to_string(error) + " while creating the renderer"};
  return Status::ok();
}

void Renderer::Impl::set_viewport(const Viewport& vp) const {
  const int gl_y = frame_height - vp.y - vp.height;  // GL counts rows from the bottom
  glViewport(vp.x, gl_y, vp.width, vp.height);
  glScissor(vp.x, gl_y, vp.width, vp.height);
}

void Renderer::Impl::bind_instances(int first) const {
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  constexpr GLsizei stride = kFloatsPerInstance * sizeof(float);
  for (GLuint i = 0; i < 4; ++i) {
    const std::size_t offset = (static_cast<std::size_t>(first) * kFloatsPerInstance + 4 * i) * sizeof(float);
    glVertexAttribPointer(1 + i, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
  }
}

// One impostor quad per instance, instances [first, first + count).
void Renderer::Impl::draw_quads(int first, int count) {
  if (count <= 0) return;
  bind_instances(first);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count);
  ++stats.draw_calls;
  stats.instances += count;
  stats.triangles += 2L * count;
}

// Fills `sorted_instances` with opaque poses first, then translucent poses far to near.
// Opaque poses get joints and bones (bones first, so joint edges blend over them); ghosts get
// bones only, which is half the work and reads the same at low opacity. Returns the number of
// opaque instances.
int Renderer::Impl::build_instances(const Scene& scene, Parts parts) {
  const glm::vec3 eye = scene.camera.eye_cm(), forward = scene.camera.forward();
  instances.clear();
  batches.clear();
  const std::vector<SkeletonDraw>* lists[2] = {parts != Parts::kLive ? &scene.skeletons : nullptr,
                                               parts != Parts::kStatic ? &scene.live : nullptr};
  for (const std::vector<SkeletonDraw>* list : lists) {
   if (!list) continue;
   for (const SkeletonDraw& s : *list) {
    const int joints = static_cast<int>(s.parents.size());
    if (joints == 0 || s.poses.cols() != 3 * joints) continue;  // malformed: nothing to draw
    bool has_bones = false;
    for (int p : s.parents) has_bones = has_bones || (p >= 0 && p < joints);
    for (Eigen::Index row = 0; row < s.poses.rows(); ++row) {
      const auto r = static_cast<std::size_t>(row);
      const float opacity = s.colour.a * (r < s.pose_opacity.size() ? s.pose_opacity[r] : 1.0f);
      if (opacity <= kMinOpacity) continue;
      const bool opaque = opacity >= kOpaque;
      const float highlight = r < s.pose_highlight.size() && s.pose_highlight[r] ? 1.0f : 0.0f;
      const float* p = s.poses.row(row).data();
      PoseBatch batch;
      batch.first = static_cast<int>(instances.size() / kFloatsPerInstance);
      batch.opacity = opacity;
      auto push = [&](const float* a, const float* b, float radius) {
        instances.insert(instances.end(), {a[0], a[1], a[2], radius, b[0], b[1], b[2], 0.0f, s.colour.r, s.colour.g,
                                           s.colour.b, opacity, highlight, s.shadow * opacity, 0.0f, 0.0f});
      };
      const float ghost_radius = 0.5f * (s.joint_radius_cm + s.bone_radius_cm);
      for (int j = 0; j < joints; ++j)
        if (const int parent = s.parents[static_cast<std::size_t>(j)]; parent >= 0 && parent < joints)
          push(p + 3 * parent, p + 3 * j, opaque ? s.bone_radius_cm : ghost_radius);
      if (opaque || !has_bones)
        for (int j = 0; j < joints; ++j) push(p + 3 * j, p + 3 * j, s.joint_radius_cm);
      glm::vec3 centroid(0);
      for (int j = 0; j < joints; ++j) centroid += glm::vec3(p[3 * j], p[3 * j + 1], p[3 * j + 2]);
      batch.count = static_cast<int>(instances.size() / kFloatsPerInstance) - batch.first;
      batch.view_depth = glm::dot(centroid / static_cast<float>(joints) - eye, forward);
      batches.push_back(batch);
    }
   }
  }
  sorted_instances.clear();
  sorted_batches.clear();
  auto copy_batch = [&](PoseBatch b) {
    const auto begin = instances.begin() + static_cast<std::ptrdiff_t>(b.first) * kFloatsPerInstance;
    b.first = static_cast<int>(sorted_instances.size() / kFloatsPerInstance);
    sorted_instances.insert(sorted_instances.end(), begin, begin + static_cast<std::ptrdiff_t>(b.count) * kFloatsPerInstance);
    return b;
  };
  for (const PoseBatch& b : batches)
    if (b.opacity >= kOpaque) copy_batch(b);
  const int opaque_instances = static_cast<int>(sorted_instances.size() / kFloatsPerInstance);
  for (const PoseBatch& b : batches)
    if (b.opacity < kOpaque) sorted_batches.push_back(b);
  std::stable_sort(sorted_batches.begin(), sorted_batches.end(),
                   [](const PoseBatch& a, const PoseBatch& b) { return a.view_depth > b.view_depth; });
  for (PoseBatch& b : sorted_batches) b = copy_batch(b);
  return opaque_instances;
}

// Renders the top-down shadow map of the pane's opaque poses (the first `opaque_instances` of
// sorted_instances); false when nothing casts a shadow. Ghosts cast none: 60 translucent
// footprints per skeleton only blurred the floor into one dark blob, and cost a third of a frame
// in llvmpipe. out_rect: xz of the map's corner (cm), 1 / its side (cm), used fraction of the texture.
bool Renderer::Impl::draw_shadow_map(const Scene& scene, int opaque_instances, glm::vec4& out_rect) {
  const int count = opaque_instances;
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (int i = 0; i < count; ++i) {
    const float* inst = &sorted_instances[static_cast<std::size_t>(i) * kFloatsPerInstance];
    if (inst[13] <= 0) continue;
    lo = glm::min(lo, glm::vec2(std::min(inst[0], inst[4]), std::min(inst[2], inst[6])));
    hi = glm::max(hi, glm::vec2(std::max(inst[0], inst[4]), std::max(inst[2], inst[6])));
  }
  if (lo.x > hi.x) return false;
  const float blur_cm = std::max(0.5f, scene.ground.shadow_blur_cm);
  const float margin = kShadowWidenCm + 2.0f * blur_cm + 10.0f;
  const float side = std::max(hi.x - lo.x, hi.y - lo.y) + 2.0f * margin;
  // Texels of about blur_cm / 2: the footprints are soft already, bilinear filtering does the rest.
  const int px = std::clamp(static_cast<int>(std::ceil(side / (0.5f * blur_cm))), 32, shadow_capacity);
  const glm::vec2 corner = 0.5f * (lo + hi) - glm::vec2(0.5f * side);
  out_rect = glm::vec4(corner, 1.0f / side, static_cast<float>(px) / static_cast<float>(shadow_capacity));
  // world x -> clip x, world z -> clip y (= texture v); height ignored.
  glm::mat4 map(0.0f);
  map[0][0] = 2.0f / side;
  map[2][1] = 2.0f / side;
  map[3] = glm::vec4(-2.0f * corner.x / side - 1.0f, -2.0f * corner.y / side - 1.0f, 0.0f, 1.0f);

  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);  // the whole texture, so texels outside the square read 0
  glViewport(0, 0, px, px);
  glEnable(GL_BLEND);
  glBlendEquation(GL_MAX);
  glUseProgram(shadow.id());
  glUniformMatrix4fv(shadow.uniform("u_map"), 1, GL_FALSE, glm::value_ptr(map));
  glUniform1f(shadow.uniform("u_ground_height"), scene.ground.height_cm);
  glUniform1f(shadow.uniform("u_falloff_cm"), kShadowFalloffCm);
  glUniform1f(shadow.uniform("u_widen_cm"), kShadowWidenCm);
  glUniform1f(shadow.uniform("u_blur_cm"), blur_cm);
  glBindVertexArray(capsule_vao);
  draw_quads(0, count);
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_BLEND);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
  glEnable(GL_SCISSOR_TEST);
  set_viewport(pane);
  return true;
}

// The sky gradient over the whole pane, drawn at the far plane with depth test ALWAYS so it also
// resets the pane's depth (a scissored glClear is slow in llvmpipe).
void Renderer::Impl::draw_sky(const Scene& scene) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glUseProgram(sky.id());
  glUniform3fv(sky.uniform("u_top"), 1, glm::value_ptr(scene.background_top));
  glUniform3fv(sky.uniform("u_bottom"), 1, glm::value_ptr(scene.background_bottom));
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthFunc(GL_LESS);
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

// Blends the shadow map's square of the floor dark. Depth-tested (LESS, no writes), so over a
// cached image it darkens what lies at the far plane (sky, floor, ghosts) but not the bodies.
void Renderer::Impl::draw_floor_shadow(const Scene& scene, const glm::mat4& view_projection, const glm::vec4& rect) {
  const GroundStyle& g = scene.ground;
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE);
  glBindVertexArray(empty_vao);
  const float half = 0.5f / rect.z;
  const glm::vec3 shadow_centre(rect.x + half, g.height_cm, rect.y + half);
  glUseProgram(floor_shadow.id());
  glUniformMatrix4fv(floor_shadow.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3fv(floor_shadow.uniform("u_centre"), 1, glm::value_ptr(shadow_centre));
  glUniform1f(floor_shadow.uniform("u_half_size"), half);
  glUniform4fv(floor_shadow.uniform("u_shadow_rect"), 1, glm::value_ptr(rect));
  glUniform1f(floor_shadow.uniform("u_strength"), g.shadow_strength);
  glUniform1i(floor_shadow.uniform("u_shadow_map"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  ++stats.draw_calls;
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
}

void Renderer::Impl::draw_skeletons(const Scene& scene, const glm::mat4& view, const glm::mat4& projection,
                                    int opaque_instances) {
  // Lights fixed to the camera (key from the upper left, fill from the right), in view space.
  const glm::vec3 key = glm::normalize(glm::vec3(-0.5f, 0.9f, 0.6f));
  const glm::vec3 fill = glm::normalize(glm::vec3(0.8f, -0.1f, 0.3f));
  const glm::vec3 up = glm::mat3(view) * glm::vec3(0, 1, 0);
  const float pixel_scale =
      2.0f * std::tan(glm::radians(scene.camera.fov_y_deg) * 0.5f) / static_cast<float>(pane.height);
  glUseProgram(capsule.id());
  glUniformMatrix4fv(capsule.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(capsule.uniform("u_projection"), 1, GL_FALSE, glm::value_ptr(projection));
  glUniform1f(capsule.uniform("u_pixel_scale"), pixel_scale);
  glUniform3fv(capsule.uniform("u_key_light"), 1, glm::value_ptr(key));
  glUniform3fv(capsule.uniform("u_fill_light"), 1, glm::value_ptr(fill));
  glUniform3fv(capsule.uniform("u_up"), 1, glm::value_ptr(up));

  glBindVertexArray(capsule_vao);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_BLEND);  // the anti-aliased edges blend even on opaque poses
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  draw_quads(0, opaque_instances);

  // Ghosts: far to near in one draw, tested against the opaque poses but not writing depth.
  const int ghost_instances = static_cast<int>(sorted_instances.size() / kFloatsPerInstance) - opaque_instances;
  if (ghost_instances > 0) {
    const Viewport& vp = pane;
    const glm::vec4 viewport_gl(static_cast<float>(vp.x), static_cast<float>(frame_height - vp.y - vp.height),
                                static_cast<float>(vp.width), static_cast<float>(vp.height));
    const glm::mat4 view_projection = projection * view;
    glUseProgram(ghost.id());
    glUniformMatrix4fv(ghost.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniform4fv(ghost.uniform("u_viewport"), 1, glm::value_ptr(viewport_gl));
    glUniform1f(ghost.uniform("u_focal_px"), 1.0f / pixel_scale);
    glDepthMask(GL_FALSE);
    draw_quads(opaque_instances, ghost_instances);
  }
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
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

// Draws `parts` of the scene into `pane` of draw_target. kAll and kStatic draw sky and floor
// first; kLive goes over a cached image (its shadow darkens the image, see Scene::cache_static).
void Renderer::Impl::draw_pane(const Scene& scene, Parts parts) {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
  glEnable(GL_SCISSOR_TEST);
  set_viewport(pane);
  const glm::mat4 view = scene.camera.view(), projection = scene.camera.projection(scene.viewport.aspect());
  const glm::mat4 view_projection = projection * view;
  const int opaque = build_instances(scene, parts);
  const auto total = static_cast<GLsizeiptr>(sorted_instances.size() * sizeof(float));
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
  glBufferData(GL_ARRAY_BUFFER, total, nullptr, GL_STREAM_DRAW);  // orphan the previous pane's data
  glBufferSubData(GL_ARRAY_BUFFER, 0, total, sorted_instances.data());

  glm::vec4 rect(0);
  const bool has_shadow = scene.ground.visible && draw_shadow_map(scene, opaque, rect);
  if (parts != Parts::kLive) {
    draw_sky(scene);
    if (scene.ground.visible) draw_floor(scene, view_projection);
  }
  if (has_shadow) draw_floor_shadow(scene, view_projection, rect);
  draw_skeletons(scene, view, projection, opaque);
}

// Puts the pane's static layer into the frame: on a hit a copy of its cache plus the depth of its
// opaque poses (so live poses hide behind them); on a miss it draws the layer in place and copies
// it into the cache. False when the cache cannot be made (the caller then draws everything).
bool Renderer::Impl::draw_cached(const Scene& scene) {
  const Viewport& vp = scene.viewport;
  PaneCache* cache = nullptr;
  for (PaneCache& c : caches)
    if (c.viewport.x == vp.x && c.viewport.y == vp.y && c.viewport.width == vp.width && c.viewport.height == vp.height)
      cache = &c;
  if (!cache) {
    caches.emplace_back();
    cache = &caches.back();
    cache->viewport = vp;
    glGenFramebuffers(1, &cache->fbo);
    glGenTextures(1, &cache->colour);
    glBindTexture(GL_TEXTURE_2D, cache->colour);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, vp.width, vp.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, cache->fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, cache->colour, 0);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
    if (!complete) {
      free_cache(*cache);
      caches.pop_back();
      return false;
    }
  }
  cache->last_frame = frame_serial;
  const std::uint64_t key = static_content_key(scene);
  const int gl_y = frame_height - vp.y - vp.height;
  if (!cache->valid || cache->key != key) {
    ++stats.cache_misses;
    draw_pane(scene, Parts::kStatic);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_target);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, cache->fbo);
    glBlitFramebuffer(vp.x, gl_y, vp.x + vp.width, gl_y + vp.height, 0, 0, vp.width, vp.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
    cache->key = key;
    cache->valid = true;
    return true;
  }
  ++stats.cache_hits;
  // Colour: a same-size copy. Depth: begin_frame cleared it; the static opaque poses write theirs
  // again (cheap next to a depth copy, and no depth formats to match).
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, cache->fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_target);
  glBlitFramebuffer(0, 0, vp.width, vp.height, vp.x, gl_y, vp.x + vp.width, gl_y + vp.height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_target);
  glEnable(GL_SCISSOR_TEST);
  set_viewport(pane);
  const int opaque = build_instances(scene, Parts::kStatic);
  if (opaque > 0) {
    const auto total = static_cast<GLsizeiptr>(opaque * kFloatsPerInstance * sizeof(float));
    glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
    glBufferData(GL_ARRAY_BUFFER, total, nullptr, GL_STREAM_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, total, sorted_instances.data());
    sorted_instances.resize(static_cast<std::size_t>(opaque) * kFloatsPerInstance);  // no ghosts
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_skeletons(scene, scene.camera.view(), scene.camera.projection(vp.aspect()), opaque);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  return true;
}

void Renderer::draw(const Scene& scene) {
  Impl& r = *impl_;
  const Viewport& vp = scene.viewport;
  if (vp.width <= 0 || vp.height <= 0) return;
  ++r.stats.panes;
  r.pane = vp;
  if (scene.cache_static && r.samples == 0 && r.draw_cached(scene))
    r.draw_pane(scene, Parts::kLive);
  else
    r.draw_pane(scene, Parts::kAll);
  r.draw_overlay(scene.overlay, vp);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
}

void Renderer::draw_overlay(const Overlay& overlay) {
  Impl& r = *impl_;
  glBindFramebuffer(GL_FRAMEBUFFER, r.draw_target);
  const Viewport whole{0, 0, r.frame_width, r.frame_height};
  glEnable(GL_SCISSOR_TEST);
  r.set_viewport(whole);
  r.draw_overlay(overlay, whole);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
}

void Renderer::end_frame() {
  Impl& r = *impl_;
  glDisable(GL_SCISSOR_TEST);
  if (r.draw_target != r.target) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r.draw_target);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r.target);
    glBlitFramebuffer(0, 0, r.frame_width, r.frame_height, 0, 0, r.frame_width, r.frame_height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, r.target);
  // Panes not drawn this frame (a changed layout) free their caches.
  for (PaneCache& c : r.caches)
    if (c.last_frame != r.frame_serial) r.free_cache(c);
  std::erase_if(r.caches, [](const PaneCache& c) { return c.fbo == 0; });
  r.stats.cached_panes = static_cast<int>(r.caches.size());
}

const FrameStats& Renderer::stats() const { return impl_->stats; }
int Renderer::msaa_samples() const { return impl_->samples; }

}  // namespace inbetween::render
