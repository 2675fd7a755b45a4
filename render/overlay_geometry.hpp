// Turns an Overlay (rectangles, polylines, text) into triangles for overlay.vert: GL-free so
// text layout is testable. Not for: drawing (renderer.cpp).
#pragma once

#include <vector>

#include "render/scene.hpp"

namespace inbetween::render {

// Vertex layout of overlay.vert: x, y (px, origin top-left), u, v (font texels; u < 0 = solid),
// r, g, b, a. Three vertices per triangle.
inline constexpr int kOverlayFloatsPerVertex = 8;

void append_overlay_triangles(const Overlay& overlay, std::vector<float>& out_vertices);

// Top-left corner of a label's text box after applying its anchor.
glm::vec2 label_origin(const TextLabel& label);

}  // namespace inbetween::render
