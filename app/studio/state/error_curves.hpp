// What the error panel shows: per-frame errors of INTER, ARTN and ARTN+ against the ground truth
// and each method's Eq. 1 total, in one named space (core/metrics.hpp). Not for: plotting.
#pragma once
#include <array>
#include <string>

#include "core/metrics.hpp"
#include "core/model_file.hpp"
#include "core/transition.hpp"

namespace inbetween::studio {

struct ErrorCurves {
  ErrorSpace space = ErrorSpace::kFeatures;
  std::array<Eigen::VectorXf, 3> per_frame;  // [INTER, ARTN, ARTN+], (f)
  std::array<float, 3> eq1{};                // Eq. 1 over the whole transition
  float max_error = 0;                       // over all curves (plot scale)
  int index = 0;                             // ARTN+ index (1-based)
};

// Curves of the transition against `truth` (f, 3J); the normalizer is read for kNormalized.
// The caller checks the frame counts match.
ErrorCurves error_curves(const Transition& t, const JointPositions& truth, ErrorSpace space, const Normalizer& z);

}  // namespace inbetween::studio
