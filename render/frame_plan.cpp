// Frame planning (see frame_plan.hpp). No GL here.
#include "render/frame_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "render/ghost_merge.hpp"

namespace inbetween::render {

namespace {

// Shadows are planned before make_pass, which calls it.
void plan_shadow(const Scene& scene, PanePass& pass, FramePlan& frame);

// The instances of `parts` of the scene appended to the frame's buffer, with a shadow slot when
// its opaque poses cast a shadow.
PanePass make_pass(const Scene& scene, SkeletonParts parts, FramePlan& frame) {
  PanePass pass;
  pass.background = parts != SkeletonParts::kLive;
  pass.first = static_cast<int>(frame.instances.size() / kFloatsPerInstance);
  pass.counts = append_pane_instances(scene, parts, frame.instances, frame.scratch);
  if (scene.ground.visible) plan_shadow(scene, pass, frame);
  pass.layered = pass.counts.ghosts > std::max(0, scene.ghost_layer_min_bones) && scene.ghost_resolution < 1.0f;
  if (pass.layered) {
    const float scale = std::clamp(scene.ghost_resolution, 0.1f, 1.0f);
    pass.layer_width = std::max(1, static_cast<int>(std::lround(scale * static_cast<float>(scene.viewport.width))));
    pass.layer_height = std::max(1, static_cast<int>(std::lround(scale * static_cast<float>(scene.viewport.height))));
    const int first_ghost = pass.first + pass.counts.opaque;
    pass.counts.ghosts = merge_coincident_ghosts(
        frame.instances.data() + static_cast<std::ptrdiff_t>(first_ghost) * kFloatsPerInstance, pass.counts.ghosts,
        kFloatsPerInstance, frame.scratch.ghost_bone_ids.data(), frame.scratch.bone_id_count,
        scene.camera.projection(scene.viewport.aspect()) * scene.camera.view(), pass.layer_width, pass.layer_height,
        scene.ghost_merge_px);
    frame.instances.resize(static_cast<std::size_t>(first_ghost + pass.counts.ghosts) * kFloatsPerInstance);
  }
  return pass;
}

// The square of the floor the opaque poses' shadows fall in, and its map into a slot. Ghosts
// cast none: 60 translucent footprints per skeleton only blurred the floor into one dark blob,
// and cost a third of a frame in llvmpipe.
void plan_shadow(const Scene& scene, PanePass& pass, FramePlan& frame) {
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (int i = 0; i < pass.counts.opaque; ++i) {
    const float* inst = &frame.instances[static_cast<std::size_t>(pass.first + i) * kFloatsPerInstance];
    if (inst[13] <= 0) continue;
    lo = glm::min(lo, glm::vec2(std::min(inst[0], inst[4]), std::min(inst[2], inst[6])));
    hi = glm::max(hi, glm::vec2(std::max(inst[0], inst[4]), std::max(inst[2], inst[6])));
  }
  if (lo.x > hi.x) return;  // nothing casts a shadow
  const float blur_cm = std::max(0.5f, scene.ground.shadow_blur_cm);
  const float margin = kShadowWidenCm + 2.0f * blur_cm + 10.0f;
  const float side = std::max(hi.x - lo.x, hi.y - lo.y) + 2.0f * margin;
  // Texels of about blur_cm / 2: the footprints are soft already, bilinear filtering does the rest.
  pass.shadow_px = std::clamp(static_cast<int>(std::ceil(side / (0.5f * blur_cm))), 32, frame.shadow_capacity);
  const glm::vec2 corner = 0.5f * (lo + hi) - glm::vec2(0.5f * side);
  pass.shadow_rect = glm::vec4(corner, 1.0f / side, 0.0f);
  // world x -> clip x, world z -> clip y (= texture v); height ignored.
  glm::mat4 map(0.0f);
  map[0][0] = 2.0f / side;
  map[2][1] = 2.0f / side;
  map[3] = glm::vec4(-2.0f * corner.x / side - 1.0f, -2.0f * corner.y / side - 1.0f, 0.0f, 1.0f);
  pass.shadow_map = map;
  pass.shadow_slot = frame.next_shadow_slot++;
}

}  // namespace

ImageUse plan_image_use(PaneImageState& c, int index, std::uint64_t key, long frame_serial) {
  c.last_frame = frame_serial;
  ImageUse use;
  use.key = key;
  use.hit = c.valid && c.key == key;
  use.store = !use.hit && c.last_key == key;
  c.last_key = key;
  if (use.hit || use.store) use.index = index;
  return use;
}

void plan_passes(const Scene& scene, const ImageUse& cache, FramePlan& frame, std::vector<PanePass>& out) {
  if (cache.index < 0) {
    out.push_back(make_pass(scene, SkeletonParts::kAll, frame));
    return;
  }
  if (cache.hit) {
    PanePass depth;
    depth.background = false;
    depth.depth_only = true;
    depth.first = static_cast<int>(frame.instances.size() / kFloatsPerInstance);
    depth.counts = append_pane_instances(scene, SkeletonParts::kStatic, frame.instances, frame.scratch);
    depth.counts.ghosts = 0;  // their instances stay in the buffer, unused
    out.push_back(depth);
  } else {
    out.push_back(make_pass(scene, SkeletonParts::kStatic, frame));
  }
  out.push_back(make_pass(scene, SkeletonParts::kLive, frame));
}

}  // namespace inbetween::render
