// Error metrics of the paper (Eq. 1 and the per-frame curve of Figures 5–6) in named spaces,
// plus mean per-joint position error. Every printed number names its space (space_name()).
// Not for: generating motion.
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <string>

#include "core/data/features.hpp"

namespace inbetween {

enum class ErrorSpace {
  kFeatures,    // unnormalized features x̃ (cm): the paper's scale, our headline
  kGlobal,      // global joint positions (cm)
  kNormalized,  // normalized features i (z-scores)
};

// "unnormalized features (cm)", "global positions (cm)", "normalized features".
const char* space_name(ErrorSpace s);
// "features", "global", "normalized": stable keys for --json and CSV.
const char* space_key(ErrorSpace s);

// Per-frame error e_t = ||â_t − a_t||_2 over whole frame vectors, (frames).
Eigen::VectorXf frame_errors(const FeatureMatrix& predicted, const FeatureMatrix& truth);

// Eq. 1: error_a = (1/f) Σ_t ||â_t − a_t||_2. The ranged form sums frames [from, to] only
// (0-based, inclusive) and still divides by f, as Eq. 1 does for Table 3 (index … f).
float eq1_error(const FeatureMatrix& predicted, const FeatureMatrix& truth);
float eq1_error(const FeatureMatrix& predicted, const FeatureMatrix& truth, int from, int to);

// Mean over frames and joints of the Euclidean joint distance (cm), global positions.
float mpjpe_cm(const JointPositions& predicted, const JointPositions& truth);

// Both motions as global positions -> the matrix in the requested space (the normalizer is only
// read for kNormalized).
FeatureMatrix in_space(const JointPositions& positions, ErrorSpace space, const Normalizer* z);

}  // namespace inbetween
