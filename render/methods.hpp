// The methods a pane can show and their colours, as data: the paper's figures draw INTER red,
// ARTN green, ARTN+ blue; ground truth is grey; HERMITE (ours, not the paper's) amber. Adding a
// method is one row. Not for: how a method computes its frames (core/, app/).
#pragma once

#include <glm/glm.hpp>
#include <span>
#include <string_view>

namespace inbetween::render {

struct MethodStyle {
  std::string_view id;     // command-line name: "gt", "inter", "artn", "artn+", "hermite"
  std::string_view label;  // pane title: "Ground truth", "INTER", ...
  glm::vec4 colour;        // sRGB, opaque
};

inline constexpr MethodStyle kMethodStyles[] = {
    {"gt", "Ground truth", {0.50f, 0.50f, 0.52f, 1.0f}},
    {"inter", "INTER", {0.86f, 0.17f, 0.15f, 1.0f}},
    {"artn", "ARTN", {0.16f, 0.66f, 0.22f, 1.0f}},
    {"artn+", "ARTN+", {0.15f, 0.38f, 0.88f, 1.0f}},
    // Last, so the rows above keep their indices (render tests and the bench index this table).
    {"hermite", "HERMITE", {0.93f, 0.62f, 0.08f, 1.0f}},
};

// The style with this id, or nullptr.
inline const MethodStyle* find_method_style(std::string_view id) {
  for (const auto& m : kMethodStyles)
    if (m.id == id) return &m;
  return nullptr;
}

}  // namespace inbetween::render
