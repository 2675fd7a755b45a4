// The paper's input representation (§3.1): root velocity + root-relative joints, z-scored.
// x̃_t = [g_t, j_1t − j_rt, …, j_Jt − j_rt] with g_t = j_r,t+1 − j_r,t; i_t = (x̃_t − μ) / σ.
// Not for: choosing joints (profile.hpp) or windows (dataset.hpp).
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <vector>

#include "core/motion/kinematics.hpp"

namespace inbetween {

// Unnormalized (cm) or normalized features, (frames, D) row-major, D = 3J; slot 0 is the root.
using FeatureMatrix = JointPositions;

// Global positions (f, 3J) -> x̃ (f, 3J). The last frame has no t+1, so g_f = g_{f−1} (backward
// difference; it never enters the inverse). A single frame gets g = 0.
FeatureMatrix to_features(const JointPositions& positions);

// Exact inverse of to_features given the first root position j_r1 (cm):
// j_r,1 = root_start, j_r,t+1 = j_r,t + g_t, joints = relative + j_r,t.
JointPositions from_features(const FeatureMatrix& features, const Eigen::Vector3f& root_start);

// The conditioning target c for the network (docs/artn.md): x̃ of x_f with the root slot replaced
// by the mean root velocity (j_r,f − j_r,1) / (f − 1), since g_f needs frame f+1 (Definition 3).
Eigen::RowVectorXf target_features(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                   const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames);

// Z-score normalisation with μ, σ over training frames; σ is floored so constant coordinates
// (e.g. joints at a fixed offset from the root) do not blow up.
struct Normalizer {
  static constexpr float kStdFloor = 1e-2f;  // cm: below this a coordinate counts as constant
  Eigen::RowVectorXf mean;                   // (D)
  Eigen::RowVectorXf std;                    // (D), ≥ kStdFloor

  // Fits over every row of every matrix (each (frames, D)).
  static Normalizer fit(const std::vector<FeatureMatrix>& feature_windows);
  FeatureMatrix normalize(const FeatureMatrix& x) const;
  FeatureMatrix denormalize(const FeatureMatrix& i) const;
  Eigen::RowVectorXf normalize_row(const Eigen::Ref<const Eigen::RowVectorXf>& x) const;
  int dim() const { return static_cast<int>(mean.size()); }
};

}  // namespace inbetween
