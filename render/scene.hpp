// What one pane shows: camera, viewport, skeletons (single poses or onion-skin ghosts), ground
// and a 2D overlay (labels, rectangles, polylines for plots). Plain data, no GL.
// Not for: drawing (renderer.hpp) or building onion skins (onion_skin.hpp).
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "render/camera.hpp"

namespace inbetween::render {

// One skeleton in one or several poses. Colours are sRGB in [0, 1]. Opaque poses (opacity 1)
// are lit joints and bones; translucent poses are ghosts: bones only, flat tubes, far to near.
struct SkeletonDraw {
  JointPositions poses;      // (N, 3J) cm, Y up: N = 1 for a single pose, N > 1 for ghosts
  std::vector<int> parents;  // J entries, -1 for a root: bone from joint j to parents[j]
  glm::vec4 colour{0.5f, 0.5f, 0.5f, 1.0f};  // rgb, a = opacity of the whole skeleton
  std::vector<float> pose_opacity;           // N entries in [0, 1] times colour.a, or empty (= 1)
  std::vector<unsigned char> pose_highlight;  // N flags (key poses x_1, x_f) or empty (none)
  float joint_radius_cm = 2.8f;
  float bone_radius_cm = 1.7f;
  float shadow = 1.0f;  // strength of the ground shadow its opaque poses cast, 0 = none (ghosts cast none)
};

enum class Anchor { kTopLeft, kTopCentre, kTopRight, kCentre, kBottomLeft, kBottomCentre };

// 2D items in pixels of the pane's viewport (origin top-left), drawn after the 3D scene.
struct TextLabel {
  std::string text;  // printable ASCII; other bytes draw as '?'
  glm::vec2 position_px{0, 0};
  glm::vec4 colour{0.1f, 0.1f, 0.1f, 1.0f};
  int scale = 2;  // integer magnification of the 5x7 font (cell 6x10 px at scale 1, render/font.hpp)
  Anchor anchor = Anchor::kTopLeft;
};
struct Rect2D {
  glm::vec2 min_px{0, 0}, max_px{0, 0};
  glm::vec4 colour{0, 0, 0, 1};
};
struct Polyline2D {
  std::vector<glm::vec2> points_px;
  glm::vec4 colour{0, 0, 0, 1};
  float width_px = 2.0f;
};
struct Overlay {
  std::vector<Rect2D> rects;  // drawn first
  std::vector<Polyline2D> lines;
  std::vector<TextLabel> labels;  // drawn last
  bool empty() const { return rects.empty() && lines.empty() && labels.empty(); }
};

struct GroundStyle {
  bool visible = true;
  float height_cm = 0.0f;      // the floor plane y
  float cell_cm = 25.0f;       // minor grid spacing; every 4th line is major
  float fade_radius_cm = 0.0f;  // grid fully faded at this distance from the target; 0 = auto
  glm::vec3 colour{0.80f, 0.80f, 0.78f};
  glm::vec3 line_colour{0.58f, 0.58f, 0.56f};
  float shadow_strength = 0.55f;  // darkening of the floor under a fully opaque body
  float shadow_blur_cm = 7.0f;    // soft edge of the shadow footprints
};

struct Scene {
  Viewport viewport;
  OrbitCamera camera;  // panes that share a camera each hold a copy of it
  std::vector<SkeletonDraw> skeletons;
  // Drawn every frame over the rest (the current pose while scrubbing or playing). Without
  // cache_static the same as appending them to `skeletons`.
  std::vector<SkeletonDraw> live;
  // Keep sky, floor, shadows and `skeletons` of this pane in an offscreen image, stored once
  // they, the camera and the viewport have stood still for a frame (compared by value each
  // frame; while they change every frame the pane is drawn in full, with no copies); while the
  // image holds, only `live` and the overlay are drawn. Differences from drawing everything:
  // ghosts never cover a live pose (they lie under it), and a live pose's shadow darkens the
  // cached image (ghosts on the floor included) instead of joining the static shadows. Ignored
  // with MSAA.
  bool cache_static = false;
  // A pane with more than ghost_layer_min_bones ghost bones (dense onion skins: about 48 ghost
  // poses or more, e.g. every frame of a 60-frame transition) draws its ghosts, and its floor
  // shadow under them, into a layer of ghost_resolution of the pane's pixels (per side),
  // composited under the opaque poses. In llvmpipe a ghost costs a fixed part per primitive plus
  // about its length in pixels; so many ghosts blur into one translucent sheet anyway, and the
  // soft shadow loses nothing. Fewer ghosts (the studio's onion skins, every f/6-th frame), or
  // ghost_resolution 1 (PNG figures), go straight into the pane at full resolution,
  // depth-tested, nearer ghosts over the opaque poses.
  float ghost_resolution = 0.3f;
  int ghost_layer_min_bones = 1000;
  // In the ghost layer, a ghost bone within this many layer pixels (both ends) of an earlier
  // drawn copy of the same bone is folded into it (render/ghost_merge.hpp); 0 = draw every one.
  float ghost_merge_px = 0.5f;
  GroundStyle ground;
  Overlay overlay;
  glm::vec3 background_top{0.97f, 0.97f, 0.96f};
  glm::vec3 background_bottom{0.86f, 0.87f, 0.88f};
};

}  // namespace inbetween::render
