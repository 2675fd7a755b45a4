// merge_coincident_ghosts (see ghost_merge.hpp).
#include "render/ghost_merge.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace inbetween::render {

int merge_coincident_ghosts(float* instances, int count, int stride, const int* bone_ids, int id_count,
                            const glm::mat4& view_projection, int width, int height, float max_px) {
  if (max_px <= 0 || count <= 1 || id_count <= 0) return std::max(count, 0);
  constexpr float kMinW = 1e-3f;  // as ghost.vert: nearer than this the projection is not used
  struct Kept {
    int at = -1;          // output index of the bone's last kept copy, -1 = none
    glm::vec2 a{0}, b{0};  // its ends in pixels
  };
  std::vector<Kept> kept(static_cast<std::size_t>(id_count));
  const glm::vec2 half_size(0.5f * static_cast<float>(width), 0.5f * static_cast<float>(height));
  const float max_sq = max_px * max_px;
  int n = 0;
  for (int i = 0; i < count; ++i) {
    float* inst = instances + static_cast<std::ptrdiff_t>(i) * stride;
    const glm::vec4 ca = view_projection * glm::vec4(inst[0], inst[1], inst[2], 1.0f);
    const glm::vec4 cb = view_projection * glm::vec4(inst[4], inst[5], inst[6], 1.0f);
    const bool projectable = ca.w > kMinW && cb.w > kMinW;
    const int id = bone_ids[i];
    const bool known = id >= 0 && id < id_count;
    glm::vec2 pa(0), pb(0);
    if (projectable) {
      pa = (glm::vec2(ca) / ca.w + 1.0f) * half_size;
      pb = (glm::vec2(cb) / cb.w + 1.0f) * half_size;
    }
    if (projectable && known) {
      const Kept& k = kept[static_cast<std::size_t>(id)];
      const glm::vec2 da = pa - k.a, db = pb - k.b;
      if (k.at >= 0 && glm::dot(da, da) <= max_sq && glm::dot(db, db) <= max_sq) {
        float& alpha = instances[static_cast<std::ptrdiff_t>(k.at) * stride + 11];
        alpha = 1.0f - (1.0f - alpha) * (1.0f - inst[11]);
        continue;
      }
    }
    float* out = instances + static_cast<std::ptrdiff_t>(n) * stride;
    if (out != inst) std::copy(inst, inst + stride, out);
    if (known) kept[static_cast<std::size_t>(id)] = projectable ? Kept{n, pa, pb} : Kept{};
    ++n;
  }
  return n;
}

}  // namespace inbetween::render
