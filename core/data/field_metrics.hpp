// The in-betweening field's metrics beside the paper's Eq. 1 (metrics.hpp): L2P and L2Q of the
// LAFAN1 benchmark and NPSS, on global joint positions and global joint quaternions, and the
// global quaternions of a positions-only profile skeleton. docs/metrics.md gives every formula.
// Not for: MPJPE or Eq. 1 (metrics.hpp), generating motion.
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <Eigen/Geometry>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "core/motion/profile.hpp"

namespace inbetween {

// Global joint rotations as unit quaternions: (frames, 4J), row t = [w0 x0 y0 z0 w1 x1 y1 z1 …]
// (joint-major, w first), the rotation of joint j's frame in world coordinates (Y up).
using JointQuaternions = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// L2P of the LAFAN1 benchmark (Harvey et al. 2020, "Robust motion in-betweening", §5):
//   L2P = (1/T) Σ_t ||(p̂_t − μ) / σ − (p_t − μ) / σ||_2,
// p_t the global positions of frame t (3J, cm), μ, σ (3J) the per-coordinate mean and standard
// deviation of global positions over the training set, the division per coordinate. Unitless
// (z-scores). Averages over every row given: pass the transition frames only (keys excluded) to
// match the benchmark. predicted, truth: (T, 3J), T ≥ 1; mean, std: (3J), std > 0 (asserted).
float l2p(const JointPositions& predicted, const JointPositions& truth, const Eigen::RowVectorXf& mean,
          const Eigen::RowVectorXf& std);

// L2Q of the LAFAN1 benchmark: L2Q = (1/T) Σ_t ||q̂_t − q_t||_2 over the stacked global
// quaternions of frame t (4J), after each predicted quaternion is negated where its dot product
// with the ground truth's is negative (q and −q are the same rotation). Unitless. Quaternions are
// taken as given (unit, not renormalized). predicted, truth: (T, 4J), T ≥ 1.
float l2q(const JointQuaternions& predicted, const JointQuaternions& truth);

// NPSS, normalized power spectrum similarity (Gopalakrishnan et al. 2019, "A neural temporal
// model for human motion prediction", §4): for each feature dimension d (each column) the power
// spectrum over time P_d(k) = |Σ_n x_d(n) e^(−2πikn/T)|², k = 0 … T − 1 (a plain DFT, all T bins
// as numpy.fft.fft), normalized to sum 1 (a dimension without power stays all 0), its cumulative
// sum C_d(k), EMD_d = Σ_k |C_d^truth(k) − C_d^pred(k)|, and
//   NPSS = Σ_d w_d EMD_d / Σ_d w_d,   w_d = Σ_k P_d^truth(k) (the dimension's total power).
// Unitless, 0 for identical sequences. Any (T, D) series; the field applies it to global
// quaternions (T, 4J). Returns NaN when the ground truth has no power in any dimension.
// O(T² D): meant for transitions of ≤ 120 frames.
float npss(const JointQuaternions& predicted, const JointQuaternions& truth);
// The same pooled over many sequences (windows), as the reference code does: the weighted
// average runs over every (sequence, dimension) pair. Sequences may differ in length; each pair
// of predicted[i], truth[i] has equal shapes.
float npss(const std::vector<JointQuaternions>& predicted, const std::vector<JointQuaternions>& truth);

// Global rotation of every joint of a profile posed by joint positions only (the network outputs
// no rotations), one frame: positions (3J, cm) in profile order. The rotation of joint k turns its
// rest bones (the rest offsets of its children, profile.hpp) onto its posed bones (child − k):
//   one child: the shortest arc from the rest to the posed direction (no twist);
//   several: the best-fitting rotation of their unit directions, equal weights (Kabsch, 3×3 SVD,
//            determinant corrected); when the directions are nearly parallel (second singular
//            value < kRotationFitDegenerate × the first) they fix no twist, and the shortest
//            arc of their mean direction is taken instead;
//   none (a leaf, or only children whose rest or posed bone is shorter than
//            kRotationFitMinBoneCm): its parent's rotation, identity for a root.
// The rest pose gives identity everywhere. Returns J quaternions, unit, w ≥ 0.
inline constexpr double kRotationFitDegenerate = 0.1;
inline constexpr double kRotationFitMinBoneCm = 1e-4;
std::vector<Eigen::Quaterniond> profile_global_rotations(const JointProfile& p, const float* positions);

// profile_global_rotations for every frame: (T, 3J) positions → (T, 4J) quaternions. Each joint's
// quaternion starts with w ≥ 0 at frame 0 and then keeps the sign nearest the previous frame's
// (no ±q jumps in time, which NPSS would see as power).
JointQuaternions global_quaternions(const JointProfile& p, const JointPositions& positions);

}  // namespace inbetween
