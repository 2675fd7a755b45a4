// Evaluation of INTER, HERMITE, ARTN and ARTN+ on a set of windows (paper §6): per-animation Eq. 1
// errors over whole transitions (Table 2) and from the ARTN+ index to f (Table 3), in every named
// space, and per-frame error curves (Figures 5, 6). Not for: printing or plotting (app/cli/).
#pragma once

#include "core/key_velocity.hpp"

#include <array>
#include <string>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/data/metrics.hpp"
#include "core/io/model_file.hpp"
#include "core/method.hpp"
#include "core/motion/foot_cleanup.hpp"

namespace inbetween {

// The methods evaluated (core/method.hpp, ground truth aside); arrays below are indexed by
// position in kMethods.
inline constexpr int kMethodCount = 5;
inline constexpr int kSpaceCount = 3;
// Table column order: the classical baselines, then the network.
inline constexpr std::array<Method, kMethodCount> kMethods = {Method::kInter, Method::kSlerp, Method::kHermite,
                                                              Method::kArtn, Method::kArtnPlus};
inline constexpr std::array<ErrorSpace, kSpaceCount> kSpaces = {ErrorSpace::kFeatures, ErrorSpace::kGlobal,
                                                                ErrorSpace::kNormalized};

// Position of m in kMethods: the method index k of the arrays below.
constexpr int method_index(Method m) {
  for (int k = 0; k < kMethodCount; ++k)
    if (kMethods[k] == m) return k;
  return -1;
}

// Motion quality of one motion (motion_quality.hpp, docs/metrics.md "Motion quality"), cm-based.
// The velocity changes are max over joints (cm/frame); start_dv and end_dv need the clip's frames
// just before x_1 and just after x_f (has_neighbours).
struct MotionQuality {
  double start_dv = 0;   // |(p_2 − x_1) − (x_1 − x_0)|, the jump at the start key when spliced
  double end_dv = 0;     // |(x_{f+1} − x_f) − (x_f − p_{f−1})|, the jump at the end key
  double switch_dv = 0;  // the velocity change at the ARTN+ index (frame index, 1-based)
  double skate_cm = 0;   // foot travel while the truth's foot is planted, cm per contact frame
  double bone_cm = 0;    // bone-length deviation
  double jerk = 0;       // mean |third difference|, cm/frame³
};

// One test animation: errors[space][method] over the whole transition and over index … f.
struct AnimationErrors {
  Window window;
  std::string source;  // clip file
  double whole[kSpaceCount][kMethodCount] = {};
  double tail[kSpaceCount][kMethodCount] = {};
  double mpjpe_cm[kMethodCount] = {};
  // The field's metrics (field_metrics.hpp, docs/metrics.md) over the transition frames 2 … f − 1:
  // L2P (global positions z-scored by Evaluation::position_mean/std) and L2Q (global quaternions).
  double l2p[kMethodCount] = {}, l2q[kMethodCount] = {};
  // Motion quality per method, and of the ground truth itself (its own jumps and skate, the floor
  // of what any method can reach); clip_dv_p95: the 95th percentile of the whole clip's
  // frame-to-frame velocity change (cm/frame), the scale the velocity changes are read against.
  MotionQuality quality[kMethodCount], truth_quality;
  bool has_neighbours = false;
  double clip_dv_p95 = 0;
  // Per-frame error e_t (the paper's Figures 5–6), [space][method](f).
  std::array<std::array<Eigen::VectorXf, kMethodCount>, kSpaceCount> curve;
};

struct Evaluation {
  int frames = 0;
  bool key_velocity = false;  // EvaluationOptions::key_velocity
  int index = 0;  // ARTN+ index used (1-based)
  std::vector<AnimationErrors> animations;
  // Averages over animations: [space][method].
  double whole[kSpaceCount][kMethodCount] = {};
  double tail[kSpaceCount][kMethodCount] = {};
  double mpjpe_cm[kMethodCount] = {};
  double l2p[kMethodCount] = {}, l2q[kMethodCount] = {};
  double npss[kMethodCount] = {};  // pooled over every animation (field_metrics.hpp npss)
  // Motion quality averaged over animations (start_dv and end_dv over those with neighbours,
  // quality_neighbours of them); *_ratio: each animation's velocity change over its clip's
  // clip_dv_p95, averaged (≤ 1: no larger than the clip's own usual velocity changes).
  MotionQuality quality[kMethodCount], truth_quality;
  double start_dv_ratio[kMethodCount] = {}, end_dv_ratio[kMethodCount] = {}, switch_dv_ratio[kMethodCount] = {};
  double truth_switch_dv_ratio = 0;
  size_t quality_neighbours = 0;
  // L2P's statistics: per-coordinate mean and std (3J, cm) of the global positions of the
  // dataset's training windows, each moved so its first frame's root is at the origin of the
  // floor plane (so they do not depend on where in the room a take was captured).
  Eigen::RowVectorXf position_mean, position_std;
  bool feet_cleaned = false;    // every method's motion went through clean_foot_contacts first
  bool feet_by_method = false;  // ... with foot_cleanup_default's options per method
};

// How the methods' motions are treated before they are measured.
struct EvaluationOptions {
  // Every method's (f, 3J) motion through clean_foot_contacts (motion/foot_cleanup.hpp) before
  // every error and motion-quality measure; off by default so the tables stay the paper's.
  bool clean_feet = false;
  FootCleanupOptions foot_cleanup;
  // With clean_feet: each method with foot_cleanup_default(method, f) instead of foot_cleanup
  // (what the studio and export apply by default).
  bool feet_by_method = false;
  // Every method leaves x_1 and arrives at x_f with the clip's velocity there (core/key_velocity.hpp:
  // the clip's frames just before and after each window, turned and mirrored as the window is),
  // after the foot clean-up (the order of TransitionGenerator::generate). Windows at a clip's first or last frame keep the paper's keys.
  bool key_velocity = false;
  // The correction's window (seconds); 0 = kKeyVelocityWindowS. Given (> 0), it also applies to
  // the learned methods on short transitions (key_velocity_applies), to measure that rule.
  double key_velocity_window_s = 0;
};

// L2P's statistics over `windows` of d (see Evaluation::position_mean); at most 4000 windows,
// evenly spaced, are read.
void position_statistics(const Dataset& d, const std::vector<Window>& windows, Eigen::RowVectorXf& mean,
                         Eigen::RowVectorXf& std);

// Runs the methods on every window (batched ARTN; HERMITE with kHermiteEnd) and measures them;
// L2P's statistics come from d.train (the windows themselves when d has none).
Evaluation evaluate(const Model& m, const Dataset& d, const std::vector<Window>& windows,
                    const EvaluationOptions& options = {});

}  // namespace inbetween
