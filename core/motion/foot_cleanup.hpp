// Foot-contact clean-up of a transition made by any method (docs/metrics.md "Foot clean-up"):
// contacts found on the keys and the generated frames, each planted foot held in place (the toe
// or the heel that bears the weight), the leg solved with analytic two-bone IK, blended in and out. Works on global positions only, so INTER,
// HERMITE, SLERP, ARTN and ARTN+ all use it. Not for: measuring skate (data/motion_quality.hpp).
#pragma once

#include <vector>

#include "core/method.hpp"
#include "core/motion/kinematics.hpp"
#include "core/motion/profile.hpp"

namespace inbetween {

// Contact thresholds: the same as the skate measure's (kContactHeightCm, kContactSpeedCmPerS in
// data/motion_quality.hpp), so a foot the clean-up holds is one the measure would call planted.
inline constexpr double kFootContactHeightCm = 5.0;
inline constexpr double kFootContactSpeedCmPerS = 50.0;
// Frames over which the hold fades in before a contact and out after it (weight 1 inside the
// contact, smoothstep down to 0 over this many frames on each side; 4 frames = 0.13 s at 30 fps).
inline constexpr int kFootBlendFrames = 4;
// The horizontal speed a planted foot keeps (each planted step is shortened by this much, at
// least to 0): 0 holds it still.
inline constexpr double kFootResidualSlideCmPerS = 0.0;

struct FootCleanupOptions {
  bool enabled = true;                                     // false: the motion is returned unchanged
  double contact_height_cm = kFootContactHeightCm;         // ankle (toe) within this of the lowest ankle (toe)
  double contact_speed_cm_per_s = kFootContactSpeedCmPerS;  // and moving slower than this
  int blend_frames = kFootBlendFrames;                     // fade in/out, frames (0: a hard hold)
  double residual_slide_cm_per_s = kFootResidualSlideCmPerS;  // slide left in, per planted step
};

// One leg of a profile, found by joint names (as foot_joints() in data/motion_quality does): the
// ankle is lFoot / rFoot, the knee its parent, the hip the knee's parent; `foot` are the ankle's
// descendants (the toe End Site), carried rigidly with it. Indices into the profile.
struct Leg {
  int hip = -1, knee = -1, ankle = -1;
  std::vector<int> foot;
};
// The legs found (left, then right); a side whose ankle, knee or hip is missing is left out.
std::vector<Leg> profile_legs(const JointProfile& profile);

// A contact of one leg: rows [first, last] of the transition (0-based) and, per row, the
// horizontal move (cm, Y 0) that holds the foot there: offset[t − first]. Where the foot is held:
// the key's foot when the contact contains row 0 or row f − 1 (containing both, each key's, handed
// over around the middle over about 2 · blend_frames rows), otherwise where it stood on average.
struct FootContact {
  int first = 0, last = 0;
  std::vector<Eigen::Vector3d> offset;
};
// Contacts of `leg` in p ((f, 3J) cm, Y up). The ankle (the toe, the ankle's last descendant) is
// planted at row t ≥ 1 when its height is within contact_height_cm of the lowest ankle (toe) of
// any of `legs` over the rows and its speed |p_t − p_{t−1}| · fps is below contact_speed_cm_per_s;
// a run of rows t₀ … t₁ where either is planted is the contact [t₀ − 1, t₁] (both ends of each slow
// step are held, so the skate measure's travel is 0). Each of its steps is cancelled for the joint
// that bears the weight: the toe when it is planted, else the ankle (so the foot's own roll from
// heel to toe is kept).
std::vector<FootContact> foot_contacts_of_leg(const JointPositions& p, const std::vector<Leg>& legs, size_t leg,
                                              double fps, const FootCleanupOptions& options);

// Analytic two-bone IK: the knee and ankle for `target` (cm) with the hip fixed, the thigh |knee −
// hip| and shin |ankle − knee| of the given pose kept exactly, and the knee in the plane of the given
// hip, knee and ankle turned about the hip to pass through the target (on the given knee's side).
// `forward` (any length; the foot's toe − ankle) is the side a straight leg (knee within
// kStraightLegCm of its hip → ankle line) bends to. A target out of reach is approached along the
// hip → target line as far as the leg reaches.
inline constexpr double kStraightLegCm = 2.0;
void solve_two_bone_ik(const Eigen::Vector3d& hip, const Eigen::Vector3d& knee, const Eigen::Vector3d& ankle,
                       const Eigen::Vector3d& target, const Eigen::Vector3d& forward, Eigen::Vector3d& out_knee,
                       Eigen::Vector3d& out_ankle);

// The clean-up (docs/metrics.md "Foot clean-up"). transition: (f, 3J) global positions (cm, Y up)
// on `profile`, row 0 = x_1 and row f − 1 = x_f (the keys, returned bit for bit); fps: the
// transition's frame rate. Each leg's contacts (foot_contacts_of_leg) move its ankle by their
// offsets, faded over blend_frames outside them; the knee and ankle are solved by
// solve_two_bone_ik for that target and the foot joints move with the ankle. Every row no contact's
// weight reaches is returned bit for bit, and so is the whole motion when no leg has a contact,
// when options.enabled is false, or when the profile has no legs or does not match the columns.
JointPositions clean_foot_contacts(const JointPositions& transition, const JointProfile& profile, double fps,
                                   const FootCleanupOptions& options = {});

// The clean-up the studio and export apply by default to a method's transition of `frames` frames:
// on where it lowers foot skate without raising Eq. 1 by more than kFootCleanupMaxEq1Rise, measured
// on the general model's validation takes at 5, 15, 30, 45 and 60 frames (a length in between
// takes the nearest one's decision; the .cpp gives the commands and the numbers). Where the full
// hold raises Eq. 1 too much but a hold that keeps kFootLearnedResidualSlideCmPerS of the slide does
// not, the options say so (residual_slide_cm_per_s); where neither lowers skate, enabled is false.
inline constexpr double kFootCleanupMaxEq1Rise = 0.02;
inline constexpr double kFootLearnedResidualSlideCmPerS = 15.0;  // 0.5 cm a frame at 30 fps
FootCleanupOptions foot_cleanup_default(Method method, int frames);
inline bool foot_cleanup_by_default(Method method, int frames) { return foot_cleanup_default(method, frames).enabled; }

}  // namespace inbetween
