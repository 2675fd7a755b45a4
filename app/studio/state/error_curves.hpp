// What the error panel shows: per-frame errors of INTER, SLERP, HERMITE, ARTN and ARTN+ against the
// ground truth and each method's Eq. 1 total, in one named space (core/data/metrics.hpp). Not for: plotting.
#pragma once
#include <array>
#include <string>

#include "core/data/metrics.hpp"
#include "core/io/model_file.hpp"
#include "core/method.hpp"
#include "core/transition.hpp"

namespace inbetween::studio {

// The methods with a curve, in curve order (names in core/method.hpp, colours in render/methods.hpp).
inline constexpr int kCurveMethods = 5;
inline constexpr std::array<Method, kCurveMethods> kCurveMethodIds = {Method::kInter, Method::kSlerp, Method::kHermite,
                                                                      Method::kArtn, Method::kArtnPlus};
inline constexpr int kArtnPlusCurve = 4;  // ARTN+ equals ARTN up to its index: the panel draws it apart

struct ErrorCurves {
  ErrorSpace space = ErrorSpace::kFeatures;
  std::array<Eigen::VectorXf, kCurveMethods> per_frame;  // [INTER, SLERP, HERMITE, ARTN, ARTN+], each (f)
  std::array<float, kCurveMethods> eq1{};                // Eq. 1 over the whole transition, same order
  float max_error = 0;                                   // over all curves (plot scale)
  int index = 0;                                         // ARTN+ index (1-based)
  // Motion quality of each method's frames (core/data/motion_quality.hpp, docs/metrics.md), same
  // order: the velocity change at the ARTN+ index (cm/frame, max over joints), foot skate while the
  // ground truth's foot is planted (cm per planted frame; 0 without a planted foot), bone-length
  // deviation from the profile (cm) and jerk (cm/frame³); the ground truth's own last.
  std::array<float, kCurveMethods + 1> switch_dv{}, skate_cm{}, bone_cm{}, jerk{};
  // The velocity change at x_1 and at x_f against the clip's frames just outside the span
  // (cm/frame, max over joints), and the clip's own 95th percentile of it (velocity_change_p95 over
  // the truth with those frames); 0 when the clip has no frame there (has_key_dv false).
  std::array<float, kCurveMethods + 1> start_dv{}, end_dv{};
  float clip_dv_p95 = 0;
  bool has_key_dv = false;
};

// Curves of the transition against `truth` (f, 3J); the normalizer is read for kNormalized.
// The caller checks the frame counts match.
// `profile` (bone lengths, feet) and `fps` (the frames' rate, for the contacts' speed) give the
// motion-quality figures; without them (nullptr or fps 0) those stay 0.
// `around` (may be null): the clip's steps into x_1 and out of x_f (StudioState::clip_velocities),
// for the velocity change at the keys.
ErrorCurves error_curves(const Transition& t, const JointPositions& truth, ErrorSpace space, const Normalizer& z,
                         const JointProfile* profile = nullptr, double fps = 0, const KeyVelocities* around = nullptr);

}  // namespace inbetween::studio
