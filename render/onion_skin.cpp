// Onion-skin selection and opacity ramp (see onion_skin.hpp).
#include "render/onion_skin.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace inbetween::render {

std::vector<int> onion_skin_frames(int frame_count, const OnionSkinStyle& style) {
  std::vector<int> frames;
  if (frame_count <= 0) return frames;
  const int every = std::max(1, style.every);
  for (int t = 0; t < frame_count; t += every) frames.push_back(t);
  if (frames.back() != frame_count - 1) frames.push_back(frame_count - 1);
  if (style.current >= 0 && style.current < frame_count &&
      !std::binary_search(frames.begin(), frames.end(), style.current)) {
    frames.insert(std::upper_bound(frames.begin(), frames.end(), style.current), style.current);
  }
  return frames;
}

SkeletonDraw onion_skin(const JointPositions& transition, const std::vector<int>& parents,
                        const glm::vec4& colour, const OnionSkinStyle& style) {
  assert(transition.cols() == 3 * static_cast<Eigen::Index>(parents.size()));
  const int frame_count = static_cast<int>(transition.rows());
  const std::vector<int> frames = onion_skin_frames(frame_count, style);
  SkeletonDraw draw;
  draw.parents = parents;
  draw.colour = colour;
  draw.poses.resize(static_cast<Eigen::Index>(frames.size()), transition.cols());
  const float span = static_cast<float>(std::max(1, frame_count - 1));
  for (size_t i = 0; i < frames.size(); ++i) {
    const int t = frames[i];
    draw.poses.row(static_cast<Eigen::Index>(i)) = transition.row(t);
    const bool key = style.highlight_keys && (t == 0 || t == frame_count - 1);
    float weight = 0;  // 0 → min_opacity, 1 → max_opacity
    if (style.current >= 0)
      weight = 1.0f - std::abs(static_cast<float>(t - style.current)) / span;
    else
      weight = static_cast<float>(t) / span;
    float opacity = style.min_opacity + (style.max_opacity - style.min_opacity) * weight;
    if (key || t == style.current) opacity = 1.0f;
    draw.pose_opacity.push_back(opacity);
    draw.pose_highlight.push_back(key ? 1 : 0);
  }
  return draw;
}

}  // namespace inbetween::render
