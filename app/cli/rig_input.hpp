// A BVH file from any exporter as the commands use it: the clip, FK of every joint, its mapping
// onto the model's profile (--mapping), units and up axis (--units, --up: guessed when absent).
// Shared by `info`, `generate`, `render` and `export`, and for whole datasets by `dataset`,
// `train`, `eval` and `select` (read_rig_inputs).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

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

// Every clip of `paths` (folders or files, any rig) onto `profile` with the rig flags, as
// `generate` maps and retargets one (core/data/any_rig_clips.hpp): what `dataset`, `train`,
// `eval` and `select` read. Prints a progress line to stderr for more than 200 files.
Result<std::vector<MotionClip>> read_rig_inputs(const std::vector<std::filesystem::path>& paths,
                                                const JointProfile& profile, const RigFlags& flags);

}  // namespace inbetween::cli
