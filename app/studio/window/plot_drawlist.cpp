// Plot overlays through ImGui's draw list (see plot_drawlist.hpp).
#include "app/studio/window/plot_drawlist.hpp"

#include <vector>

namespace inbetween::studio {
namespace {

ImU32 colour_u32(const glm::vec4& c) { return ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, c.a)); }

// Top-left corner of a label of `size` placed at `at` by its anchor.
ImVec2 anchored(const ImVec2& at, const ImVec2& size, render::Anchor anchor) {
  switch (anchor) {
    case render::Anchor::kTopLeft: return at;
    case render::Anchor::kTopCentre: return {at.x - size.x / 2, at.y};
    case render::Anchor::kTopRight: return {at.x - size.x, at.y};
    case render::Anchor::kCentre: return {at.x - size.x / 2, at.y - size.y / 2};
    case render::Anchor::kBottomLeft: return {at.x, at.y - size.y};
    case render::Anchor::kBottomCentre: return {at.x - size.x / 2, at.y - size.y};
  }
  return at;
}

}  // namespace

void draw_overlay(ImDrawList* dl, const render::Overlay& overlay, ImVec2 clip_min, ImVec2 clip_max) {
  dl->PushClipRect(clip_min, clip_max, true);
  for (const render::Rect2D& r : overlay.rects)
    dl->AddRectFilled({r.min_px.x, r.min_px.y}, {r.max_px.x, r.max_px.y}, colour_u32(r.colour));
  std::vector<ImVec2> points;
  for (const render::Polyline2D& line : overlay.lines) {
    points.clear();
    for (const glm::vec2& p : line.points_px) points.push_back({p.x, p.y});
    dl->AddPolyline(points.data(), static_cast<int>(points.size()), colour_u32(line.colour), 0, line.width_px);
  }
  for (const render::TextLabel& l : overlay.labels) {
    if (l.text.empty()) continue;
    const ImVec2 size = ImGui::CalcTextSize(l.text.c_str());
    dl->AddText(anchored({l.position_px.x, l.position_px.y}, size, l.anchor), colour_u32(l.colour), l.text.c_str());
  }
  dl->PopClipRect();
}

}  // namespace inbetween::studio
