// The colour each method is drawn in, indexed by core's Method (core/method.hpp has the names):
// the paper's figures draw INTER red, ARTN green, ARTN+ blue; ground truth is grey; HERMITE (this
// project's baseline, not the paper's) amber; SLERP (the DCC baseline) purple. Not for: names or how a method computes its frames.
#pragma once

#include <glm/glm.hpp>

#include "core/method.hpp"

namespace inbetween::render {

// sRGB, opaque; indexed by static_cast<int>(Method).
inline constexpr glm::vec4 kMethodColours[kMethodIds] = {
    {0.86f, 0.17f, 0.15f, 1.0f},  // kInter
    {0.16f, 0.66f, 0.22f, 1.0f},  // kArtn
    {0.15f, 0.38f, 0.88f, 1.0f},  // kArtnPlus
    {0.93f, 0.62f, 0.08f, 1.0f},  // kHermite
    {0.50f, 0.50f, 0.52f, 1.0f},  // kGroundTruth
    {0.62f, 0.32f, 0.78f, 1.0f},  // kSlerp
};

constexpr glm::vec4 method_colour(Method m) { return kMethodColours[static_cast<int>(m)]; }

}  // namespace inbetween::render
