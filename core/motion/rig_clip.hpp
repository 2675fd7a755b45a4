// A BVH clip of any rig as the methods use it: the clip, FK of every joint (file units and
// axes), its mapping onto the model's profile, units and up axis, and the retargeting when the
// mapping is usable. Shared by the command line (with its rig flags) and the studio.
// Not for: the model's own datasets (dataset.hpp) or the steps of retargeting (retarget.hpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/motion/motion_clip.hpp"
#include "core/motion/kinematics.hpp"
#include "core/motion/retarget.hpp"
#include "core/motion/rig_mapping.hpp"
#include "core/motion/rig_space.hpp"

namespace inbetween {

struct RigClip {
  Clip clip;
  std::vector<std::string> warnings;  // from the reader
  JointPositions positions;           // (frames, 3 × joints) FK, file units and axes
  RigMapping mapping;
  RigSpace space;
  std::optional<Retarget> retarget;  // when mapping.usable(); else only INTER and HERMITE run
};

struct RigClipOptions {
  const UserMapping* user = nullptr;  // the user's mapping file, or none
  std::string units, up;              // "" = guess (rig_space.hpp names)
};

// Reads `path` and maps it onto `profile`. A rig the model cannot use still loads (retarget
// empty, mapping.problems says why, also for a mapped rig without height); errors are for what
// cannot be read: the file (with its line), a unit or up axis that is not known.
Result<RigClip> read_rig_clip(const std::filesystem::path& path, const JointProfile& profile,
                              const RigClipOptions& options = {});

// The same clip mapped again (another user mapping, units or up axis): mapping, space and
// retargeting recomputed from rig.clip and rig.positions, nothing read from disk.
Result<RigClip> remap_rig_clip(RigClip rig, const JointProfile& profile, const RigClipOptions& options = {});

// The clip as the model sees it (retarget present): the profile's joints in model cm, Y up,
// resampled to `fps` when the clip's rate differs from it by more than 0.1 % (0 = the clip's
// rate); the model's own rig at its own rate exactly as load_clips reads it.
MotionClip model_view(const RigClip& rig, double fps);

// The clip's own skeleton seen in the model's space without changing its lengths: file positions
// turned to Y up and scaled to model cm (the retargeting's axes and scale, or the guessed unit
// and up axis without a usable mapping). (frames, 3 × joints).
JointPositions display_positions(const RigClip& rig, const JointPositions& file_positions);

// The bones to draw for a clip's own skeleton: each joint's parent, except that a joint whose
// parent is a reference node (the file's root, standing still for the whole clip, e.g. Bandai
// Namco's joint_Root at the origin, MotionBuilder's Reference) while the joint's distance to it
// changes by more than kReferenceTravelCm is drawn as a root itself: that "bone" is the body's
// path across the room, not part of the body. positions: forward_kinematics (frames, 3 × joints).
inline constexpr double kReferenceTravelCm = 20;
std::vector<int> drawn_parents(const Skeleton& s, const JointPositions& positions, double cm_per_unit = 1);

// The nearest file frame to frame `frame` of the model's view at `model_fps` (both 0-based): the
// same frame for the model's own rig and for a rig the model cannot use.
int clip_frame_of(const RigClip& rig, int frame, double model_fps);

}  // namespace inbetween
