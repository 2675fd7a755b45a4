// Resampling a clip to another rate (see motion_clip.hpp).
#include "core/motion/motion_clip.hpp"

#include <algorithm>
#include <cmath>

namespace inbetween {

MotionClip resample(const MotionClip& clip, double fps) {
  MotionClip out;
  out.source = clip.source;
  out.fps = fps;
  const int n = clip.frame_count();
  if (n < 2 || std::abs(fps - clip.fps) < 1e-9) {
    out.positions = clip.positions;
    out.fps = clip.fps;
    return out;
  }
  const double duration_s = (n - 1) / clip.fps;
  const int m = static_cast<int>(std::floor(duration_s * fps + 1e-9)) + 1;
  out.positions.resize(m, clip.positions.cols());
  for (int k = 0; k < m; ++k) {
    const double src = k * clip.fps / fps;  // fractional source frame
    const int a = std::min(static_cast<int>(std::floor(src)), n - 1);
    const int b = std::min(a + 1, n - 1);
    const float w = static_cast<float>(src - a);
    out.positions.row(k) = (1.0f - w) * clip.positions.row(a) + w * clip.positions.row(b);
  }
  return out;
}

}  // namespace inbetween
