// Overlay triangles (see overlay_geometry.hpp).
#include "render/overlay_geometry.hpp"

#include <cmath>

#include "render/font.hpp"

namespace inbetween::render {

namespace {

void quad(std::vector<float>& out, glm::vec2 p0, glm::vec2 p1, glm::vec2 p2, glm::vec2 p3, glm::vec2 uv0,
          glm::vec2 uv2, const glm::vec4& c) {
  // p0 p1 p2 p3 clockwise from top-left; uv0 at p0, uv2 at p2.
  const float v[4][4] = {{p0.x, p0.y, uv0.x, uv0.y}, {p1.x, p1.y, uv2.x, uv0.y}, {p2.x, p2.y, uv2.x, uv2.y},
                         {p3.x, p3.y, uv0.x, uv2.y}};
  for (int i : {0, 1, 2, 0, 2, 3}) out.insert(out.end(), {v[i][0], v[i][1], v[i][2], v[i][3], c.r, c.g, c.b, c.a});
}

}  // namespace

glm::vec2 label_origin(const TextLabel& label) {
  const float w = static_cast<float>(text_width_px(label.text, label.scale));
  const float h = static_cast<float>(text_height_px(label.scale));
  glm::vec2 p = label.position_px;
  switch (label.anchor) {
    case Anchor::kTopLeft: break;
    case Anchor::kTopCentre: p.x -= w / 2; break;
    case Anchor::kTopRight: p.x -= w; break;
    case Anchor::kCentre: p -= glm::vec2(w / 2, h / 2); break;
    case Anchor::kBottomLeft: p.y -= h; break;
    case Anchor::kBottomCentre: p -= glm::vec2(w / 2, h); break;
  }
  return glm::round(p);  // whole pixels keep the glyphs crisp
}

void append_overlay_triangles(const Overlay& overlay, std::vector<float>& out) {
  const glm::vec2 solid(-1, -1);
  for (const Rect2D& r : overlay.rects)
    quad(out, r.min_px, {r.max_px.x, r.min_px.y}, r.max_px, {r.min_px.x, r.max_px.y}, solid, solid, r.colour);
  for (const Polyline2D& line : overlay.lines) {
    for (size_t i = 0; i + 1 < line.points_px.size(); ++i) {
      const glm::vec2 a = line.points_px[i], b = line.points_px[i + 1];
      const glm::vec2 d = b - a;
      const float len = std::sqrt(d.x * d.x + d.y * d.y);
      if (len < 1e-4f) continue;
      // Extend each segment by half the width so consecutive segments overlap at the joints.
      const glm::vec2 t = d / len * (0.5f * line.width_px), n(-t.y, t.x);
      quad(out, a - t + n, b + t + n, b + t - n, a - t - n, solid, solid, line.colour);
    }
  }
  for (const TextLabel& label : overlay.labels) {
    const glm::vec2 origin = label_origin(label);
    const float s = static_cast<float>(label.scale);
    for (size_t i = 0; i < label.text.size(); ++i) {
      if (label.text[i] == ' ') continue;
      const int cell = glyph_cell(label.text[i]);
      const glm::vec2 uv0((cell % kAtlasColumns) * kCellWidth, (cell / kAtlasColumns) * kCellHeight);
      const glm::vec2 uv2 = uv0 + glm::vec2(kGlyphWidth, kGlyphHeight);
      const glm::vec2 p0 = origin + glm::vec2(static_cast<float>(i) * kCellWidth * s, 0);
      const glm::vec2 p2 = p0 + glm::vec2(kGlyphWidth * s, kGlyphHeight * s);
      quad(out, p0, {p2.x, p0.y}, p2, {p0.x, p2.y}, uv0, uv2, label.colour);
    }
  }
}

}  // namespace inbetween::render
