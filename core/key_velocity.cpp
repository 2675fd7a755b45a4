// Key velocities and the correction that matches them (see key_velocity.hpp).
//
// The windows: `tools/results_key_velocity validation` (README "Motion quality"), i.e. `inbetween eval
// --model assets/models/general.safetensors <cmu martial, indian, the Bandai takes> --on validation
// --stride 15 --length F --key-velocity clip --key-velocity-window S`, Eq. 1 (features, cm) at
// F = 15 / 30 / 60 (the paper's keys: ARTN+ 7.41 / 12.85 / 20.70, INTER 20.27 / 38.56 / 45.01):
//   S     ARTN+                  INTER                  HERMITE (no velocity tangents)
//   0.1   7.04 / 12.59 / 20.51   17.87 / 37.44 / 44.47  17.76 / 37.37 / 45.19
//   0.25  7.60 / 12.67 / 20.47   13.98 / 35.55 / 43.57  13.44 / 35.52 / 44.30
//   0.5  10.37 / 15.51 / 21.87   15.96 / 36.27 / 43.93  15.84 / 36.06 / 44.52
//   1    10.37 / 27.03 / 32.11   15.96 / 45.00 / 56.10
//   0.17  6.97 / 12.49 / 20.43   16.07 / 36.60 / 44.07
//   0.2   7.07 / 12.50 / 20.41   15.24 / 36.20 / 43.87
// ARTN+'s velocity change at its switch (÷ the clip's p95; the capture's own 0.50 / 0.50 / 0.53):
//   0.1   0.80 / 1.50 / 0.62;  0.17  0.61 / 1.01 / 1.13;  0.2  0.59 / 0.89 / 1.03;  0.25  0.57 / 0.76 / 0.85
// A short window bends the last steps hard (o(k) changes by about Δ a frame), a kink of its own
// near ARTN+'s late switch. 0.25 s is the shortest window measured that keeps ARTN+ within the
// clip's p95 at every length, and the lowest mean Eq. 1 for INTER (31.03) and HERMITE (31.09); for ARTN+ it costs
// 2 % against 0.17 s (13.58 against 13.30).
// Short transitions (key_velocity_applies): the same command with --length 5 and 10 and
// --key-velocity-window 0.1 (a window given applies at every length): ARTN+ 1.37 → 2.18 at 5 frames
// (1.83 with --key-velocity-window 0.034, one frame), 4.51 → 4.37 at 10.
#include "core/key_velocity.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace inbetween {

bool key_velocity_applies(Method method, double duration_s) {
  return !(method == Method::kArtn || method == Method::kArtnPlus) || duration_s >= kLearnedKeyVelocityMinS;
}

int key_velocity_window_frames(double fps, int frames, double window_s) {
  const int w = static_cast<int>(std::lround(window_s * fps));
  return std::clamp(w, 1, std::max(1, frames - 3));
}

JointPositions match_key_velocities(const JointPositions& m, const KeyVelocities& v, int window_frames) {
  const Eigen::Index f = m.rows(), n = m.cols();
  JointPositions out = m;
  if (f < 3 || !v.any()) return out;
  assert((v.start.size() == 0 || v.start.size() == n) && (v.end.size() == 0 || v.end.size() == n));
  // Δ of each side (3 × joints): how much the first / last step must change.
  const Eigen::RowVectorXf d_start =
      v.start.size() ? Eigen::RowVectorXf(v.start - (m.row(1) - m.row(0))) : Eigen::RowVectorXf::Zero(n);
  const Eigen::RowVectorXf d_end =
      v.end.size() ? Eigen::RowVectorXf((m.row(f - 1) - m.row(f - 2)) - v.end) : Eigen::RowVectorXf::Zero(n);
  if (f == 3) {  // one frame between the keys: each known side wants it moved by its Δ; the mean
    const float sides = (v.start.size() ? 1.0f : 0.0f) + (v.end.size() ? 1.0f : 0.0f);
    out.row(1) += (d_start + d_end) / sides;
    return out;
  }
  const int w = std::clamp(window_frames, 1, static_cast<int>(f) - 3);
  auto offset_scale = [w](int k) {  // k · g(k), k ≥ 1
    const double u = std::clamp((k - 1) / static_cast<double>(w), 0.0, 1.0);
    return static_cast<float>(k * (1 - u * u * (3 - 2 * u)));
  };
  for (int k = 1; k <= w; ++k) {
    const float s = offset_scale(k);
    if (v.start.size()) out.row(k) += s * d_start;
    if (v.end.size()) out.row(f - 1 - k) += s * d_end;
  }
  out.row(0) = m.row(0);  // the keys, bit for bit
  out.row(f - 1) = m.row(f - 1);
  return out;
}

KeyVelocities clip_key_velocities(const JointPositions& p, int start, int end) {
  KeyVelocities v;
  if (start >= 1 && start < p.rows()) v.start = p.row(start) - p.row(start - 1);
  if (end >= 0 && end + 1 < p.rows()) v.end = p.row(end + 1) - p.row(end);
  return v;
}

Eigen::RowVectorXf every_joint(const Eigen::Vector3f& velocity, int joints) {
  Eigen::RowVectorXf out(3 * joints);
  for (int j = 0; j < joints; ++j) out.segment<3>(3 * j) = velocity.transpose();
  return out;
}

}  // namespace inbetween
