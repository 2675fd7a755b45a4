// Training and evaluation clips of any rig (README "The general model"): every BVH read through
// the same mapping and retargeting that generate, export and the studio use (rig_clip.hpp
// read_rig_clip → model_view), onto the model's 22-joint profile. Not for: one clip in the studio
// (rig_clip.hpp) or windows and splits (dataset.hpp).
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "core/motion/motion_clip.hpp"
#include "core/motion/profile.hpp"
#include "core/motion/rig_clip.hpp"
#include "core/result.hpp"

namespace inbetween {

// Every .bvh of `paths` (folders expand to their .bvh files sorted by name), mapped onto
// `profile` (names, parents and rest offsets in cm) and retargeted as read_rig_clip does, at each
// file's own rate (make_dataset resamples). A file that cannot be read is an error naming it and
// its line; a rig the model cannot use is an error naming the file and why (the missing joints).
// `progress` (optional) is told (files done, files) now and then.
Result<std::vector<MotionClip>> load_any_rig_clips(const std::vector<std::filesystem::path>& paths,
                                                   const JointProfile& profile, const RigClipOptions& options = {},
                                                   const std::function<void(size_t, size_t)>& progress = {});

// The profile (with rest offsets) a model trained on `paths` uses: the skeleton of the first input
// file whose rig is the profile's own (`names`, e.g. cmu-aclstm-22), so the default joints and
// proportions stay those of the shipped models whatever else is mixed in. An error names the
// profile when no input has it: give a model (`profile_from`, .safetensors) to take it from.
Result<JointProfile> profile_for_inputs(const std::vector<std::filesystem::path>& paths, const JointProfile& names);

}  // namespace inbetween
