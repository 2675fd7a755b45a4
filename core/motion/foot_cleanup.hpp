// Foot-contact clean-up of a transition made by any method (docs/metrics.md "Foot clean-up"):
// contacts found on the keys and the generated frames, each planted ankle held in place, the leg
// solved with analytic two-bone IK, blended in and out. Works on global positions only, so INTER,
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

struct FootCleanupOptions {
  bool enabled = true;                                     // false: the motion is returned unchanged
  double contact_height_cm = kFootContactHeightCm;         // ankle within this of the window's lowest ankle
  double contact_speed_cm_per_s = kFootContactSpeedCmPerS;  // and moving slower than this
  int blend_frames = kFootBlendFrames;                     // fade in/out, frames (0: a hard hold)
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

// A maximal run of rows [first, last] (0-based rows of the transition) in which a leg's ankle is
// planted; `anchor` (cm) is where the ankle is held: the key's ankle when the run contains row 0 or
// row f − 1 (a run containing both is split in two at its middle, each half taking its key), else
// the ankle's mean position over the run.
struct FootContact {
  int first = 0, last = 0;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
};
// Contacts of `leg` in p ((f, 3J) cm, Y up): the ankle is planted at row t ≥ 1 when its height is
// within contact_height_cm of the lowest height of any ankle of `legs` over the rows and its speed
// |p_t − p_{t−1}| · fps is below contact_speed_cm_per_s; a run of planted rows t₀ … t₁ is the contact
// [t₀ − 1, t₁] (both ends of each slow step are held, so the skate measure's travel is 0).
std::vector<FootContact> foot_contacts_of_leg(const JointPositions& p, const std::vector<Leg>& legs, size_t leg,
                                              double fps, const FootCleanupOptions& options);

// Analytic two-bone IK: the knee and ankle for `target` (cm) with the hip fixed, the thigh |knee −
// hip| and shin |ankle − knee| of the given pose kept exactly, and the knee in the plane through
// the hip, the target and the given knee (on the given knee's side). A target out of reach is
// approached along the hip → target line as far as the leg reaches.
void solve_two_bone_ik(const Eigen::Vector3d& hip, const Eigen::Vector3d& knee, const Eigen::Vector3d& ankle,
                       const Eigen::Vector3d& target, Eigen::Vector3d& out_knee, Eigen::Vector3d& out_ankle);

// The clean-up. transition: (f, 3J) global positions (cm, Y up) on `profile`, row 0 = x_1 and
// row f − 1 = x_f (the keys, returned bit for bit); fps: the transition's frame rate. Every row in
// which no contact's weight reaches is returned bit for bit too, and so is the whole motion when
// no leg has a contact, when options.enabled is false, or when the profile has no legs.
JointPositions clean_foot_contacts(const JointPositions& transition, const JointProfile& profile, double fps,
                                   const FootCleanupOptions& options = {});

// Whether a method's transitions of `frames` frames get the clean-up by default (studio, export):
// where it lowers foot skate without raising Eq. 1 by more than kFootCleanupMaxEq1Rise, measured on
// the general model's validation takes (the .cpp gives the command and the numbers).
inline constexpr double kFootCleanupMaxEq1Rise = 0.02;
bool foot_cleanup_by_default(Method method, int frames);

}  // namespace inbetween
