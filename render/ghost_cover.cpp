// ghost_cover (see ghost_cover.hpp).
#include "render/ghost_cover.hpp"

#include <algorithm>
#include <cmath>

namespace inbetween::render {

std::vector<PixelRect> ghost_cover(const float* instances, int count, int stride, const glm::mat4& view_projection,
                                   int width, int height, float focal_px, const std::vector<glm::vec3>& area,
                                   int cell_px, float pad_px) {
  if ((count <= 0 && area.empty()) || width <= 0 || height <= 0) return {};
  cell_px = std::max(1, cell_px);
  const int cols = (width + cell_px - 1) / cell_px, rows = (height + cell_px - 1) / cell_px;
  std::vector<unsigned char> marked(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), 0);
  constexpr float kMinW = 1e-3f;  // ghost.vert clamps clip w to this: nearer than that, cover all
  bool everything = false;
  auto window = [&](const glm::vec4& c) {
    return glm::vec2((0.5f * c.x / c.w + 0.5f) * static_cast<float>(width),
                     (0.5f * c.y / c.w + 0.5f) * static_cast<float>(height));
  };
  // Marks the cells of the pixel box [lo, hi] (clipped to the target).
  auto mark = [&](const glm::vec2& lo, const glm::vec2& hi) {
    if (hi.x < 0 || hi.y < 0 || lo.x >= static_cast<float>(width) || lo.y >= static_cast<float>(height)) return;
    const int c0 = std::max(0, static_cast<int>(std::floor(lo.x)) / cell_px);
    const int c1 = std::min(cols - 1, static_cast<int>(std::floor(std::min(hi.x, static_cast<float>(width - 1)))) / cell_px);
    const int r0 = std::max(0, static_cast<int>(std::floor(lo.y)) / cell_px);
    const int r1 = std::min(rows - 1, static_cast<int>(std::floor(std::min(hi.y, static_cast<float>(height - 1)))) / cell_px);
    for (int r = r0; r <= r1; ++r)
      std::fill_n(marked.begin() + static_cast<std::ptrdiff_t>(r) * cols + c0, c1 - c0 + 1, 1);
  };
  for (int i = 0; i < count && !everything; ++i) {
    const float* inst = instances + static_cast<std::ptrdiff_t>(i) * stride;
    const glm::vec4 a = view_projection * glm::vec4(inst[0], inst[1], inst[2], 1.0f);
    const glm::vec4 b = view_projection * glm::vec4(inst[4], inst[5], inst[6], 1.0f);
    if (a.w <= kMinW || b.w <= kMinW) {
      everything = true;
      break;
    }
    // ghost.vert's radius is r * focal * 2 / (w_a + w_b) <= r * focal / min(w_a, w_b).
    const float reach = inst[3] * focal_px / std::min(a.w, b.w) + 0.5f + pad_px;
    const glm::vec2 pa = window(a), pb = window(b);
    mark(glm::min(pa, pb) - reach, glm::max(pa, pb) + reach);
  }
  if (!area.empty() && !everything) {
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : area) {
      const glm::vec4 c = view_projection * glm::vec4(p, 1.0f);
      if (c.w <= kMinW) {
        everything = true;
        break;
      }
      const glm::vec2 q = window(c);
      lo = glm::min(lo, q), hi = glm::max(hi, q);
    }
    if (!everything) mark(lo - pad_px, hi + pad_px);
  }
  if (everything) return {{0, 0, width, height}};
  std::vector<PixelRect> rects;
  for (int r = 0; r < rows; ++r) {
    const unsigned char* row = marked.data() + static_cast<std::ptrdiff_t>(r) * cols;
    for (int c = 0; c < cols;) {
      if (!row[c]) {
        ++c;
        continue;
      }
      int end = c;
      while (end < cols && row[end]) ++end;
      rects.push_back({c * cell_px, r * cell_px, std::min(end * cell_px, width), std::min((r + 1) * cell_px, height)});
      c = end;
    }
  }
  return rects;
}

}  // namespace inbetween::render
