// Per-frame and Eq. 1 errors of the four methods (see error_curves.hpp).
#include "app/studio/state/error_curves.hpp"

#include "core/data/motion_quality.hpp"

namespace inbetween::studio {

ErrorCurves error_curves(const Transition& t, const JointPositions& truth, ErrorSpace space, const Normalizer& z,
                         const JointProfile* profile, double fps, const KeyVelocities* around) {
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
  if (!profile || fps <= 0 || truth.cols() != 3 * profile->joint_count()) return c;
  const Eigen::Index f = truth.rows();
  c.has_key_dv = around && around->start.size() == truth.cols() && around->end.size() == truth.cols() && f >= 3;
  auto with_neighbours = [&](const JointPositions& p) {  // (f + 2, 3J): x_0, p, x_{f+1}
    JointPositions w(f + 2, p.cols());
    w << truth.row(0) - around->start, p, truth.row(f - 1) + around->end;
    return w;
  };
  if (c.has_key_dv) c.clip_dv_p95 = static_cast<float>(velocity_change_p95(with_neighbours(truth)));
  const std::vector<int> feet = foot_joints(*profile);
  const auto contacts = foot_contacts(truth, feet, fps);
  for (int m = 0; m <= kCurveMethods; ++m) {
    const JointPositions& p = m < kCurveMethods ? *methods[m] : truth;
    if (p.rows() != truth.rows() || p.cols() != truth.cols()) continue;
    const int row = t.index - 1;  // the switch frame, 0-based
    if (row >= 1 && row + 1 < p.rows()) c.switch_dv[m] = static_cast<float>(max_velocity_change_at(p, row));
    c.skate_cm[m] = static_cast<float>(foot_skate_cm(p, feet, contacts));
    c.bone_cm[m] = static_cast<float>(bone_length_deviation_cm(*profile, p));
    c.jerk[m] = static_cast<float>(mean_jerk(p));
    if (c.has_key_dv) {
      const JointPositions w = with_neighbours(p);
      c.start_dv[m] = static_cast<float>(max_velocity_change_at(w, 1));
      c.end_dv[m] = static_cast<float>(max_velocity_change_at(w, static_cast<int>(f)));
    }
  }
  return c;
}

}  // namespace inbetween::studio
