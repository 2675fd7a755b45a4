// HERMITE: cubic Hermite curve per coordinate between x_1 and x_f (see hermite.hpp for the
// formula and the choice of tangents).
#include "core/hermite.hpp"

#include <cassert>

namespace inbetween {

const char* hermite_end_key(HermiteEnd end) {
  switch (end) {
    case HermiteEnd::kRest: return "rest";
    case HermiteEnd::kChord: return "chord";
  }
  return "?";
}

JointPositions interpolate_hermite(const TransitionKeys& keys, HermiteEnd end) {
  const int f = keys.frames;
  const Eigen::Index n = keys.first.size();  // 3J
  assert(f >= 2 && keys.last.size() == n && n % 3 == 0);
  // Tangents in cm per unit s (s runs 0 … 1 over f − 1 frames), each (3J).
  Eigen::RowVectorXf m0(n);
  const Eigen::RowVector3f root_tangent = keys.root_velocity.transpose() * static_cast<float>(f - 1);
  for (Eigen::Index j = 0; j < n / 3; ++j) m0.segment<3>(3 * j) = root_tangent;
  const Eigen::RowVectorXf m1 =
      end == HermiteEnd::kChord ? Eigen::RowVectorXf(keys.last - keys.first) : Eigen::RowVectorXf::Zero(n);

  JointPositions out(f, n);
  for (int t = 1; t < f - 1; ++t) {
    const double s = static_cast<double>(t) / static_cast<double>(f - 1);
    const double s2 = s * s, s3 = s2 * s;
    const float h00 = static_cast<float>(2 * s3 - 3 * s2 + 1);
    const float h10 = static_cast<float>(s3 - 2 * s2 + s);
    const float h01 = static_cast<float>(-2 * s3 + 3 * s2);
    const float h11 = static_cast<float>(s3 - s2);
    out.row(t) = h00 * keys.first + h10 * m0 + h01 * keys.last + h11 * m1;
  }
  out.row(0) = keys.first;     // exact keys, no rounding drift
  out.row(f - 1) = keys.last;
  return out;
}

}  // namespace inbetween
