// What an animator sees in a transition that error tables miss (docs/metrics.md "Motion
// quality"): the velocity change at the keys and at the ARTN+ switch, foot skate while a foot
// should be planted, bone-length deviation and jerk. Measured on global positions (cm, Y up) of
// the 22-joint profile. Not for: errors against the ground truth (metrics.hpp, field_metrics.hpp).
#pragma once

#include <vector>

#include "core/motion/kinematics.hpp"
#include "core/motion/profile.hpp"

namespace inbetween {

// Velocity change at row t of positions (rows, 3J): max over joints of
// |(p_{t+1} − p_t) − (p_t − p_{t−1})|, cm/frame. 1 ≤ t ≤ rows − 2 (asserted).
double max_velocity_change_at(const JointPositions& p, int t);

// The 95th percentile of max_velocity_change_at over rows 1 … rows − 2 of p (cm/frame): how large
// a velocity change the motion itself has; 0 when p has fewer than 3 rows.
double velocity_change_p95(const JointPositions& p);

// Mean |third difference| over rows 1 … rows − 3 and joints, cm/frame³:
// (1 / ((rows − 3)·J)) Σ_t Σ_j |p_{t+2} − 3 p_{t+1} + 3 p_t − p_{t−1}|. 0 below 4 rows.
double mean_jerk(const JointPositions& p);

// Mean over rows and bones of | |p_k − p_parent(k)| − |rest offset_k| | (cm); bones of length 0 in
// the rest pose (virtual joints) are skipped.
double bone_length_deviation_cm(const JointProfile& profile, const JointPositions& p);

// Foot contact of the ground truth (docs/metrics.md): foot joint j at row t (1 ≤ t) is planted when
// its height is within kContactHeightCm of the lowest height of that foot over the truth's rows
// and its speed |p_t − p_{t−1}| is below kContactSpeedCmPerS at `fps`.
inline constexpr double kContactHeightCm = 5.0;
inline constexpr double kContactSpeedCmPerS = 50.0;
// The profile's foot joints (lFoot, rFoot, their End Sites when present): indices into the profile.
std::vector<int> foot_joints(const JointProfile& profile);
// (rows, feet) contact flags of the truth; row 0 is never in contact (no speed).
std::vector<std::vector<bool>> foot_contacts(const JointPositions& truth, const std::vector<int>& feet, double fps);

// Foot skate of `p` while the truth's feet are planted: the mean horizontal (XZ) travel
// |p_{t,j} − p_{t−1,j}|_xz over the (row t, foot j) pairs in contact, cm per contact frame; 0 when
// there is no contact. `contacts` from foot_contacts on the same rows.
double foot_skate_cm(const JointPositions& p, const std::vector<int>& feet, const std::vector<std::vector<bool>>& contacts);

}  // namespace inbetween
