// Planning a frame, with no GL call: what each recorded pane draws (its passes: in full, or
// Scene::cache_static's static layer on a miss, only the static opaque poses' depth on a hit, then
// its live poses), which of its images (backdrop, static layer) it copies from or stores into,
// the shadow slot of each pass and whether its ghosts go through the ghost layer. The renderer
// (renderer.cpp) executes the plan; tests/render/test_frame_plan.cpp checks it without a context.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "render/ghost_cover.hpp"
#include "render/pane_instances.hpp"
#include "render/scene.hpp"

namespace inbetween::render {

inline constexpr float kShadowWidenCm = 5.0f;  // shadow footprint beyond a bone's drawn radius

// What one pane-sized image holds (its GL objects are the renderer's, pane_cache.hpp).
struct PaneImageState {
  Viewport viewport;      // where the pane is in the frame (identifies it: panes do not overlap)
  std::uint64_t key = 0;  // backdrop_key / static_content_key of the image held
  bool valid = false;
  std::uint64_t last_key = 0;  // the key of the previous frame, held or not
  long last_frame = -1;   // frame serial that last used it (unused ones are freed by end_frame)
};

// What a pane does with one of its images this frame (use_image): copy from it (hit), or draw
// its content and copy that into it (store), or neither (index -1: drawn, nothing kept).
struct ImageUse {
  int index = -1;         // into the list (backdrops or caches)
  bool hit = false;
  bool store = false;
  std::uint64_t key = 0;  // of the content this frame
};

// The pane's image for content `key` this frame: a hit when it holds that content; a store (the
// image made now) when the content is the same as last frame's, so it stood still and is likely
// to be reused; else neither (index -1), so content that changes every frame (an orbiting
// camera, a one-frame figure) pays no copies and no image. Records the key and frame.
ImageUse plan_image_use(PaneImageState& image, int index, std::uint64_t key, long frame_serial);

// The entry of the pane at `vp` in `list` (added, without an image, if new); T has `state`.
template <class T>
int find_pane(std::vector<T>& list, const Viewport& vp) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Viewport& c = list[i].state.viewport;
    if (c.x == vp.x && c.y == vp.y && c.width == vp.width && c.height == vp.height) return static_cast<int>(i);
  }
  T entry;
  entry.state.viewport = vp;
  list.push_back(entry);
  return static_cast<int>(list.size()) - 1;
}

// One drawing pass over a pane: which skeletons, where their instances are in the frame's
// instance buffer, and what it draws besides them.
struct PanePass {
  bool background = true;   // sky and floor (not over a cached image)
  bool depth_only = false;  // a cache hit: only the static opaque poses' depth
  int first = 0;            // first instance in frame_instances
  InstanceCounts counts;
  int shadow_slot = -1;     // square of the shadow atlas, -1 = no shadow
  glm::mat4 shadow_map{1};  // world xz -> clip xy of the slot
  int shadow_px = 0;        // side of the used square of the slot
  glm::vec4 shadow_rect{0};  // xz of the map's corner (cm), 1 / its side (cm), 0, 0
  bool layered = false;     // ghosts go through the ghost layer (else straight into the pane)
  int layer_width = 0, layer_height = 0;  // the pane's part of the layer (at its lower-left
                                          // corner's place in the frame, scaled)
  std::vector<PixelRect> cover;           // where its ghosts (and shadow) can be, in layer pixels
  // Its floor shadow goes into the layer too, under the ghosts: only when the pass draws its own
  // backdrop, so that nothing but sky and floor lies under the shadow.
  bool shadow_in_layer() const { return layered && background && shadow_slot >= 0; }
};

// One call of draw() or draw_overlay(), executed by end_frame.
struct PendingItem {
  int scene = -1;  // index into pending_scenes; -1 = a frame overlay
  int overlay = -1;  // index into pending_overlays
  ImageUse backdrop;  // sky and floor (none with MSAA)
  ImageUse cache;     // Scene::cache_static's layer; index -1 = drawn in full
  std::vector<PanePass> passes;  // 1 (in full) or 2 (static layer or its depth, then live)
};

// The instance buffer of the frame being planned, and the shadow slots handed out so far.
struct FramePlan {
  std::vector<float> instances;  // kFloatsPerInstance per instance, every pass of every pane
  InstanceScratch scratch;
  int next_shadow_slot = 0;      // slots are numbered in the order the passes are planned
  int shadow_capacity = 32;      // texels per side of one shadow slot (RendererOptions::shadow_map_px)
};

// Appends the passes of `scene` to `out` given what its static cache does this frame
// (`cache.index` < 0: drawn in full; a hit: the static opaque poses' depth, then its live poses;
// a store: the static layer, then its live poses).
void plan_passes(const Scene& scene, const ImageUse& cache, FramePlan& frame, std::vector<PanePass>& out);

}  // namespace inbetween::render
