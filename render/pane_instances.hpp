// A pane's skeletons as the impostor shaders read them (one instance per joint or bone), and the
// hash of everything a pane's cached static layer depends on. Plain CPU work, no GL.
// Not for: drawing (renderer.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "render/scene.hpp"

namespace inbetween::render {

// Floats per instance: end a xyz + radius (cm), end b xyz + 0, colour rgb + opacity,
// extra (x: highlight, y: shadow weight, 0, 0) — capsule.vert, ghost.vert, shadow.vert.
constexpr int kFloatsPerInstance = 16;
constexpr float kOpaque = 0.999f;      // opacity at or above this draws as opaque
constexpr float kMinOpacity = 0.002f;  // poses fainter than this are skipped

// Which of a Scene's skeleton lists a pass draws: both, `skeletons` (the cacheable static
// layer) or `live`.
enum class SkeletonParts { kAll, kStatic, kLive };

struct InstanceCounts {
  int opaque = 0;  // opaque poses' joints and bones, first
  int ghosts = 0;  // then translucent poses' bones, far to near
};

// Reused buffers, so a warm frame allocates nothing.
struct InstanceScratch {
  std::vector<float> unsorted;
  struct PoseRun {
    int first = 0, count = 0;  // instances in `unsorted`
    float opacity = 1;
    float view_depth = 0;  // along the view direction, for far-to-near sorting
    int first_bone_id = 0;  // bone id of its first instance (ghosts: instance k is bone k)
  };
  std::vector<PoseRun> runs, ghost_runs;
  // Filled by append_pane_instances: per ghost instance appended, in order, its bone's id (the
  // same skeleton's same bone has the same id in every pose), and how many ids there are.
  std::vector<int> ghost_bone_ids;
  int bone_id_count = 0;
};

// Appends the instances of `parts` of the scene to `out` (opaque poses get bones then joints,
// so joint edges blend over bones; ghosts get bones only). An opaque pose that repeats an earlier
// one (same geometry and shadow: every method's keys in one pane) is left out; the first one
// drawn shows. Malformed skeletons (poses not 3J wide) are skipped.
InstanceCounts append_pane_instances(const Scene& scene, SkeletonParts parts, std::vector<float>& out,
                                     InstanceScratch& scratch);

// FNV-1a over everything a pane's cached static layer depends on: viewport size, camera,
// ground, background, ghost resolution and `skeletons`.
std::uint64_t static_content_key(const Scene& scene);

// FNV-1a over what a pane's backdrop (sky and floor grid, no shadows) depends on: viewport
// size, camera, ground and background.
std::uint64_t backdrop_key(const Scene& scene);

}  // namespace inbetween::render
