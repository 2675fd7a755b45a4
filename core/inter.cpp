// INTER: x̂_t = x_1 + (t − 1)/(f − 1) · (x_f − x_1), t = 1 … f (see inter.hpp).
#include "core/inter.hpp"

#include <cassert>

namespace inbetween {

JointPositions interpolate_linear(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                  const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames) {
  assert(frames >= 2 && first.size() == last.size());
  JointPositions out(frames, first.size());
  for (int t = 0; t < frames; ++t) {
    const float w = static_cast<float>(t) / static_cast<float>(frames - 1);
    out.row(t) = (1.0f - w) * first + w * last;
  }
  out.row(frames - 1) = last;  // exact end key, no rounding drift
  return out;
}

}  // namespace inbetween
