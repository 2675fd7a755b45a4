// Generating one or many transitions from their keys (Definition 3: x_1, g_2 = x_2 − x_1 at the
// root, x_f) with INTER, ARTN and ARTN+ (Algorithm 2). Shared by `generate`, `eval`, Algorithm 1
// and the studio's worker thread. Not for: training.
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <functional>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/key_velocity.hpp"
#include "core/motion/kinematics.hpp"
#include "core/io/model_file.hpp"
#include "core/data/network_inputs.hpp"

namespace inbetween {

// The inputs of Definition 3, global positions in cm.
struct TransitionKeys {
  Eigen::RowVectorXf first;        // x_1, (3J)
  Eigen::Vector3f root_velocity;   // g_2 = j_r,2 − j_r,1 (cm per frame)
  Eigen::RowVectorXf last;         // x_f, (3J)
  int frames = 30;                 // f: the transition has frames 1 … f, keys included
  // Beyond Definition 3, when known (a clip's frames outside the transition, a posed key's
  // handle): every joint's step into x_1 and out of x_f, (3J) cm per frame. Every method then
  // leaves and arrives with them (key_velocity.hpp); empty = the paper's keys only.
  KeyVelocities velocities;
};

// Keys of a ground-truth window (f, 3J): its first frame, root velocity and last frame.
TransitionKeys keys_of(const JointPositions& window);

struct Transition {
  JointPositions inter, hermite, artn, artn_plus;  // each (f, 3J), global cm; row 0 = x_1
  JointPositions slerp;                            // (f, 3J): local rotations slerped on the profile (core/slerp.hpp)
  int index = 0;                                   // 1-based ARTN+ switch frame used
};

// ARTN+ from an ARTN motion (Algorithm 2, as §4 and Algorithm 1 describe it): frames 1 … index
// are ARTN's, frames index+1 … f interpolate linearly from ARTN's frame `index` to x_f. (Algorithm 2
// line 2 says "with i_1 and i_f"; §4 and Algorithm 1 interpolate from î_index, which we follow.)
// The interpolation runs on global positions, so x_f is reached exactly, root included.
// blend > 0 (ModelInfo::artn_plus_blend) hands over smoothly instead: with the tail's linear frames
// l_t (ARTN's frame `index` to x_f) and W = blend · (f − index) frames, frame t ≥ index is
// (1 − s) · artn_t + s · l_t, s = smoothstep((t − index) / W) clamped to 1, so position and
// velocity are continuous at the index (s = s' = 0 there) and x_f is still reached exactly
// (W ≤ f − index). blend = 0 is the hard switch above, bit for bit.
JointPositions artn_plus_from_artn(const JointPositions& artn, const Eigen::Ref<const Eigen::RowVectorXf>& last,
                                   int index, double blend = 0);

// One method's frames (f, 3J) given the keys' velocities (keys.velocities, when known; nothing
// otherwise): where key_velocity_applies for the transition's duration at `fps` (or at any length
// with `every_length`, eval's measurement of the rule), ARTN's and ARTN+'s first and last frames
// land on the keys, then match_key_velocities over `window_s` seconds. Shared by
// TransitionGenerator::generate and the evaluation.
void arrive_with_key_velocities(Method method, JointPositions& motion, const TransitionKeys& keys, double fps,
                                double window_s = kKeyVelocityWindowS, bool every_length = false);

// The foot-contact clean-up (motion/foot_cleanup.hpp) on every method of `t` with the options the
// studio and export apply by default (foot_cleanup_default(method, f)); `fps` the frames' rate.
// The keys stay bit for bit.
void clean_transition_feet(Transition& t, const JointProfile& profile, double fps);

// Bends the path of a motion (f, 3J) so that its last frame's root is `last`'s root (x_f) while
// x_1 and x_2 = x_1 + g_2 stay: frame t (1-based) moves by (t − 2)/(f − 2) of the root's miss at
// frame f, every joint alike, so each pose relative to its root is kept. f < 3 is left as it is.
// The recipe's pin_root applies it to ARTN.
void pin_root_path(JointPositions& motion, const Eigen::Ref<const Eigen::RowVectorXf>& last);

// Runs the model. One generator per thread (it owns the network workspace); the model must
// outlive it and keep its weights. Allocation-free after the first call with the same batch size
// and f. At batches below nn::ArtnWorkspace::kPackedMinBatch (B = 1: `generate`, the studio) the
// per-step weights stream from a snapshot taken here: the same float values (kFloat), or fp16
// copies (kHalf: about 2× faster, the studio's drag preview; drift measured by
// measure_snapshot_drift in core/data/half_precision.hpp). Larger batches always run exact float.
class TransitionGenerator {
 public:
  explicit TransitionGenerator(const Model& model,
                               nn::InferencePrecision precision = nn::InferencePrecision::kFloat);

  // ARTN for a batch of keys (all with the same f), global positions, one matrix per key.
  void artn(const std::vector<TransitionKeys>& keys, std::vector<JointPositions>& out);
  // Every method (INTER, HERMITE of core/hermite.hpp, SLERP, ARTN, ARTN+) for one key; index 0 = the
  // model's stored ARTN+ index (f when unset), clamped to [2, f]. Keys with velocities: each method's
  // frames are matched to them (match_key_velocities over the method's key_velocity_window_s at the
  // model's rate; ARTN+ is made from the unmatched ARTN, then matched; ARTN's last frame, a prediction near
  // x_f, is x_f itself then, as in a splice).
  // clean_feet: each method through the foot clean-up with its default options first
  // (clean_transition_feet), before the key-velocity match.
  Transition generate(const TransitionKeys& keys, int index = 0, bool clean_feet = false);

 private:
  const Model& model_;
  InputPrep prep_;  // from the model's recipe
  nn::ArtnWorkspace<float> ws_;
  nn::Matrix<float> first_, target_, out_, base_;  // (D, B), (D, B), (D, f·B), (D, f·B) residual only
  std::vector<VerticalTurn> turns_;                // (B) each key's turn to face +Z
};

// ARTN on every window of `d`, batched for speed; calls visit(n, truth, keys, artn) for window n
// in order (truth and artn: (f, 3J) global cm). Shared by Algorithm 1 and the evaluation.
using WindowVisitor = std::function<void(size_t n, const JointPositions& truth, const TransitionKeys& keys,
                                         const JointPositions& artn)>;
void for_each_artn_window(const Model& m, const Dataset& d, const std::vector<Window>& windows,
                          const WindowVisitor& visit);

}  // namespace inbetween
