// Onion skin: ghosts of every k-th frame of a transition with fading opacity, key poses
// (x_1, x_f) opaque and highlighted. Builds a SkeletonDraw; no GL. Not for: drawing.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "render/scene.hpp"

namespace inbetween::render {

struct OnionSkinStyle {
  int every = 5;        // a ghost every k-th frame (k >= 1); the keys are always drawn
  int current = -1;     // frame shown opaque, ghosts fade with distance from it; -1 = a trail
                        // that fades in from x_1 to x_f
  float min_opacity = 0.12f;
  float max_opacity = 0.55f;
  bool highlight_keys = true;  // x_1 and x_f opaque, with a highlight rim
};

// transition: (F, 3J) cm with F >= 1, row 0 = x_1, row F-1 = x_f.
SkeletonDraw onion_skin(const JointPositions& transition, const std::vector<int>& parents,
                        const glm::vec4& colour, const OnionSkinStyle& style);

// The frame indices onion_skin() draws: 0, k, 2k, ..., F-1 (and `current` when set), ascending.
std::vector<int> onion_skin_frames(int frame_count, const OnionSkinStyle& style);

}  // namespace inbetween::render
