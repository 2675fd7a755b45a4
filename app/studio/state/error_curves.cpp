// Per-frame and Eq. 1 errors of the four methods (see error_curves.hpp).
#include "app/studio/state/error_curves.hpp"

namespace inbetween::studio {

ErrorCurves error_curves(const Transition& t, const JointPositions& truth, ErrorSpace space, const Normalizer& z) {
  ErrorCurves c;
  c.space = space;
  c.index = t.index;
  const FeatureMatrix gt = in_space(truth, space, &z);
  const std::array<const JointPositions*, kCurveMethods> methods = {&t.inter, &t.slerp, &t.hermite, &t.artn, &t.artn_plus};
  for (int m = 0; m < kCurveMethods; ++m) {
    if (methods[m]->rows() != truth.rows()) continue;  // not made (SLERP on a rig without rotations): no curve
    const FeatureMatrix p = in_space(*methods[m], space, &z);
    c.per_frame[m] = frame_errors(p, gt);
    c.eq1[m] = eq1_error(p, gt);
    if (c.per_frame[m].size() > 0) c.max_error = std::max(c.max_error, c.per_frame[m].maxCoeff());
  }
  return c;
}

}  // namespace inbetween::studio
