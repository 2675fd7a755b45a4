// Left and right in one place: the side word of a joint name and the name mirrored, a profile's
// left/right partner table, and the right/left joint pairs that span the body. Used by the
// mirroring augmentation and the facing turn (body_frame.hpp), the rig mapper's left/right
// checks (rig_mapping.hpp) and the studio's Mirror. Not for: the rest of a name (rig_names.hpp).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/motion/profile.hpp"

namespace inbetween {

enum class Side : unsigned char { kNone, kLeft, kRight };

const char* side_name(Side s);  // "left", "right", "none"
// A whole word that names a side: "left"/"l" or "right"/"r", any case.
Side side_word(std::string_view word);

// The name with its side word (rig_names.hpp joint_words: first or last word, or the "l"/"r" of
// "lhand") swapped for the other side's, in the same letter case: "rHand" → "lHand", "LeftUpLeg"
// → "RightUpLeg", "thigh.L" → "thigh.R", "Bip01 L Thigh" → "Bip01 R Thigh", "RIGHT_ARM" →
// "LEFT_ARM". "" when the name carries no side ("hip", "Neck1").
std::string mirrored_name(std::string_view name);

// A profile's left/right partners: partner[j] is the joint named mirrored_name(j), j itself
// for a joint without a side. `unpaired` lists the joints with a side whose mirror name is not
// in the profile (their partner is themselves).
struct SidePartners {
  std::vector<int> partner;   // (J)
  std::vector<int> unpaired;  // profile order
};
SidePartners side_partners(const JointProfile& p);

// The right/left pairs (right joint, left joint) that span the body from right to left: thighs
// and upper arms (base words "thigh", "shldr", "upleg", "arm": rThigh, rShldr, RightUpLeg,
// RightArm), in that order of base words; when the profile has none of them, buttocks and collars
// ("buttock", "collar"). Empty when it has none of those either.
std::vector<std::pair<int, int>> body_across_pairs(const JointProfile& p);

}  // namespace inbetween
