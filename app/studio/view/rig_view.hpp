// The clip's own skeleton in the panes: a transition made on every joint of the file
// (core/clip_transition.hpp, file units and axes, n clip frames) turned into what the panes draw:
// model cm, Y up (display_positions, the file's own bone lengths scaled to the model's height),
// resampled to the model's f frames so playback, scrubbing and the error curves stay in step.
// Not for: generating (the worker) or drawing (panes.hpp).
#pragma once
#include <vector>

#include "app/studio/state/pose_edit.hpp"
#include "core/clip_transition.hpp"
#include "core/motion/rig_clip.hpp"
#include "core/transition.hpp"

namespace inbetween::studio {

struct RigView {
  std::vector<int> parents;  // (K) the file's joints, End Sites included
  JointPositions truth;      // (f, 3K) the clip's own frames
  Transition transition;     // INTER, HERMITE, ARTN, ARTN+ on the file's joints, (f, 3K) each
  KeyPose first, last;       // (3K) the keys
};

// `frames` = f, the model-side transition's length (≥ 2). ARTN and ARTN+ need t.has_model.
RigView rig_view(const RigClip& rig, const ClipTransition& t, int frames);

// The file joint that shows profile joint `profile_joint` (−1: none, or a virtual joint).
int rig_joint_of(const RigClip& rig, int profile_joint);

}  // namespace inbetween::studio
