// HERMITE: a classical baseline stronger than INTER, a cubic Hermite curve through the keys of
// Definition 3 (x_1, the root velocity g_2, x_f) in global joint positions.
// Not for: INTER (core/inter.hpp), ARTN or ARTN+ (core/nn, core/transition.hpp).
#pragma once

#include "core/motion/kinematics.hpp"
#include "core/transition.hpp"

namespace inbetween {

// The tangent of every coordinate at x_f (Definition 3 gives no velocity there).
enum class HermiteEnd {
  kRest,   // m1 = 0: the body comes to rest on x_f
  kChord,  // m1 = x_f − x_1: arrives with the mean velocity of the whole transition
};
inline constexpr HermiteEnd kHermiteEnds[] = {HermiteEnd::kRest, HermiteEnd::kChord};
const char* hermite_end_key(HermiteEnd end);  // "rest", "chord": stable keys for --json

// The shipped end option, chosen on training clips only (every window of martial and indian, at
// f = 30 and 60) by the lower average Eq. 1 error in unnormalized features (cm) on the majority
// of those four. Printed by `inbetween baseline ../shared/data/cmu-aclstm/<style> --frames <f>`
// (stride 15, 120 fps), "average Eq. 1 error, unnormalized features (cm)", kRest / kChord:
//   martial f = 30 (1018 windows):  8.8472 /  9.3192   (INTER  8.7419)
//   martial f = 60 (1004 windows): 20.5885 / 21.3152   (INTER 21.0682)
//   indian  f = 30 (1039 windows): 14.8038 / 15.5607   (INTER 14.7459)
//   indian  f = 60 (1027 windows): 32.7085 / 33.5672   (INTER 33.1285)
// kRest is lower in all four. (In global positions kChord is lower in three of the four.)
inline constexpr HermiteEnd kHermiteEnd = HermiteEnd::kRest;

// Frames t = 1 … f (keys.frames ≥ 2 rows, (f, 3J), global cm). With s = (t − 1)/(f − 1), every
// coordinate of every joint follows
//   p(s) = h00(s) p0 + h10(s) m0 + h01(s) p1 + h11(s) m1,
//   h00 = 2s³ − 3s² + 1, h10 = s³ − 2s² + s, h01 = −2s³ + 3s², h11 = s³ − s²,
// with p0 = x_1, p1 = x_f, the start tangent m0 = g_2·(f − 1) (cm per unit s) for every joint
// (the only velocity Definition 3 gives: the body starts moving with its root), and the end
// tangent m1 chosen by `end`. Known key velocities (TransitionKeys::velocities) are not tangents
// here: with m0, m1 = v · (f − 1) the curve overshoots on long transitions (validation Eq. 1 at
// f = 60: 66.5 cm against 44.3 with the paper's tangents and the correction of key_velocity.hpp,
// tools/results_key_velocity), so HERMITE takes them through that correction like every method. Row 0 is x_1 and row f − 1 is x_f bit for bit (set directly).
JointPositions interpolate_hermite(const TransitionKeys& keys, HermiteEnd end = kHermiteEnd);

}  // namespace inbetween
