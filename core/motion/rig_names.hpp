// Joint names of other exporters' rigs, reduced to what the mapper compares: a side (left, right
// or none) and a base word ("LeftUpLeg" → left + "upleg", "mixamorig:RightForeArm" → right +
// "forearm", "Bip01 L Thigh" → left + "thigh", "upperleg01.L" → left + "upperleg", "lShldr" →
// left + "shldr"). Not for: choosing which joint is which (rig_mapping.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/motion/sides.hpp"

namespace inbetween {

struct JointWords {
  Side side = Side::kNone;
  std::string base;  // lower case, letters only: separators, digits and the side word removed
  // Where the side word is in the full name (characters), for swapping it (sides.hpp
  // mirrored_name); side_length = 0 when side is kNone.
  std::size_t side_at = 0, side_length = 0;
};

// Reading of one name: the namespace (text up to the last ':' or '|') and a rig prefix ("Bip01",
// "Bip001", "DEF-", "mixamorig") are dropped; the rest is cut into words at separators
// (space . _ - :) and at case changes ("LeftUpLeg" → Left Up Leg, "LHipJoint" → L Hip Joint);
// a first or last word "left"/"l" or "right"/"r" (any case) is the side. A single lower-case word
// that is "l"/"r" + a known base ("lhand", "rfoot") also counts (CMU's amc2bvh names).
JointWords joint_words(std::string_view name);

}  // namespace inbetween
