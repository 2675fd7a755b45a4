// A BVH file from any exporter as the commands use it: the clip, FK of every joint, its mapping
// onto the model's profile (--mapping), units and up axis (--units, --up: guessed when absent).
// Shared by `info`, `generate`, `render` and `export`. Not for: the model's own datasets.
#pragma once

#include <string>

#include "app/cli/common.hpp"
#include "core/data/dataset.hpp"
#include "core/motion/kinematics.hpp"
#include "core/motion/retarget.hpp"
#include "core/motion/rig_clip.hpp"
#include "core/motion/rig_mapping.hpp"
#include "core/motion/rig_space.hpp"
#include "core/io/text_file.hpp"

namespace inbetween::cli {

// --mapping, --units and --up, declared once for the commands that read any rig.
struct RigFlags {
  explicit RigFlags(FlagSet& set);
  std::string mapping, units, up;  // "" = automatic / guessed
};

// The clip, FK, mapping, units and up axis, and the retargeting when the mapping is usable.
using RigInput = RigClip;

// The model's own rig (mapping.by_name()) as load_clips reads it: the profile's joints of the FK
// already computed, so the file is not read twice.
MotionClip profile_clip(const RigInput& in);

// Reads `path` and maps it onto `profile` with the rig flags; errors name the file or flag.
Result<RigInput> read_rig_input(const std::string& path, const JointProfile& profile, const RigFlags& flags);

}  // namespace inbetween::cli
