// The studio's backend for render/plot.hpp: draws a plot's Overlay (rectangles, polylines,
// labels in pixels) with ImGui's draw list, in ImGui's own font. Not for: building the plot
// (render/plot.hpp) or the offscreen backend (render/renderer.hpp).
#pragma once
#include <imgui.h>

#include "render/scene.hpp"

namespace inbetween::studio {

// Draws `overlay`, whose pixels are screen coordinates, clipped to [clip_min, clip_max].
void draw_overlay(ImDrawList* dl, const render::Overlay& overlay, ImVec2 clip_min, ImVec2 clip_max);

}  // namespace inbetween::studio
