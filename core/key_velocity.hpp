// The velocity at the keys when it is known: a clip's frames just outside the transition (the one
// before x_1, the one after x_f) or the user's velocity handles on posed keys. One correction,
// shared by every method (INTER, HERMITE, SLERP, ARTN, ARTN+), makes a transition leave x_1 and
// arrive at x_f with those velocities, so a transition spliced into its clip plays without a jump
// at either key (docs/metrics.md "Velocity at the keys"). Not for: measuring the velocity change
// (data/motion_quality.hpp) or HERMITE's tangents (hermite.hpp, which reads the same velocities).
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI

#include "core/method.hpp"
#include "core/motion/kinematics.hpp"

namespace inbetween {

// The key velocities of a transition, each (3 × joints) in position units per frame of the
// transition's rows; empty = not known (that side is left as the method made it).
//   start: x_1 − x_0, the step into the start key (x_0 the frame before it);
//   end:   x_{f+1} − x_f, the step out of the end key.
struct KeyVelocities {
  Eigen::RowVectorXf start, end;
  bool any() const { return start.size() > 0 || end.size() > 0; }
};

// The correction window, in seconds at either key (W = round(kKeyVelocityWindowS · fps) frames, at
// most f − 3 so the two sides never touch each other's first step), every method alike. Chosen on
// the general model's validation takes: the lowest mean Eq. 1 among the windows whose velocity
// change inside the transition stays within the clip's own p95 (key_velocity.cpp gives the command
// and the numbers).
inline constexpr double kKeyVelocityWindowS = 0.25;
// Whether `method` takes the correction on a transition lasting `duration_s` ((f − 1) / fps): INTER,
// HERMITE and SLERP always; ARTN and ARTN+ from kLearnedKeyVelocityMinS on. On very short ones the
// network's own first and last steps beat the clip's previous step as an estimate (validation Eq. 1
// of ARTN+ at 5 frames, 0.13 s: 1.37 cm with its own, 2.18 with the correction; at 10 frames,
// 0.3 s: 4.51 and 4.37), so the threshold lies between the two measured lengths.
inline constexpr double kLearnedKeyVelocityMinS = 0.23;
bool key_velocity_applies(Method method, double duration_s);
int key_velocity_window_frames(double fps, int frames, double window_s);

// `motion` (f, 3 × joints): rows 0 and f − 1 the keys, returned bit for bit. At the end key, with
// Δ = (x_f − m_{f−1}) − v_end (the method's last step minus the wanted one), row f − 1 − k moves by
//   o(k) = k · Δ · g(k),  g(k) = 1 − smoothstep((k − 1) / W)  for k = 1 … W, 0 beyond,
// so the last step becomes exactly v_end (o(1) = Δ), the steps before it bend towards it and the
// offset fades out smoothly (o and its slope are 0 at k = W + 1). The start key is the same
// mirrored (Δ = v_start − (m_1 − x_1), k counted from row 0). `window_frames` W is clamped to
// f − 3, so both sides are exact together; f = 3 moves its middle frame by the mean of the known
// sides' Δ (exact with one side), f < 3 is returned as it is. Every joint alike, no other change: where a method
// already has the key velocity, Δ = 0 and nothing moves.
JointPositions match_key_velocities(const JointPositions& motion, const KeyVelocities& velocities, int window_frames);

// The key velocities of rows start … end of `positions` (frames, 3 × joints): the steps into
// `start` and out of `end`, each empty where the frame is not there (start = 0, end = last).
KeyVelocities clip_key_velocities(const JointPositions& positions, int start, int end);

// One velocity (x, y, z per frame) for every one of `joints` joints: a posed key's handle.
Eigen::RowVectorXf every_joint(const Eigen::Vector3f& velocity, int joints);

}  // namespace inbetween
