// Transitions on a clip's own skeleton, whatever its rig: the keys are two frames of the clip
// (start and end, 0-based), INTER and HERMITE run on every joint of the clip directly, ARTN and
// ARTN+ run on the model's profile through retargeting (retarget.hpp) from the keys of the one
// route (clip_keys.hpp) and come back as channel values on the clip's skeleton. Shared by
// `generate`, `render`, `export` and the studio.
// Not for: the paper's evaluation on profile windows (transition.hpp, evaluation.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/clip_keys.hpp"  // the one route from key frames to the network's keys
#include "core/motion/kinematics.hpp"
#include "core/motion/retarget.hpp"
#include "core/transition.hpp"

namespace inbetween {

// What clip_transition adds to the methods beyond the paper's keys.
struct ClipTransitionOptions {
  int index = 0;  // ARTN+ switch frame (1-based, of the model's f), 0 = the model's
  // The clip's frames just outside the span give the velocity at both keys (key_velocity.hpp):
  // every method leaves x_1 and arrives at x_f with it, so the spliced clip does not jump there.
  // A side without a frame (start = 0, end = the last frame) is left as the method made it.
  bool key_velocity = false;
  // The foot-contact clean-up (motion/foot_cleanup.hpp) with each method's default options
  // (foot_cleanup_default at the span's length at the model's rate), on the profile's legs, before
  // the fit: needs a usable mapping (`retarget`); INTER, HERMITE and SLERP then go through the
  // profile and the fit like the learned methods.
  bool clean_feet = false;
};

struct ClipTransition {
  int start = 0, end = 0;  // key frames of the clip (0-based); n = end − start + 1 rows below
  // (n, 3 × clip joints) global positions in the file's units and axes, End Sites included. Each
  // method's positions are the forward kinematics of its channels below, so what the panes draw
  // is what export writes: the clip's own bone lengths, the keys bit for bit. (On a rig the model
  // cannot use, INTER and HERMITE are the positions themselves and their channels slerp.)
  JointPositions truth, inter, hermite, artn, artn_plus;
  // SLERP on the clip's own skeleton (core/slerp.hpp slerp_channels): what a DCC does between the
  // two keys; its channels are exported as they are (fitted after a key-velocity match). Empty
  // when the slerp cannot be made.
  JointPositions slerp;
  // (n, channels) each method as BVH channel values on the clip's skeleton: the fit of its
  // positions' directions laid out with the clip's lengths (fit_channels, retarget.hpp).
  ChannelMatrix inter_channels, hermite_channels, slerp_channels, artn_channels, artn_plus_channels;
  bool has_model = false;
  bool key_velocity_matched = false;  // ClipTransitionOptions::key_velocity applied (a side or both)
  bool feet_cleaned = false;          // ClipTransitionOptions::clean_feet applied
  // The network's inputs (clip_keys: x_1, g_2, x_f on the profile, model cm; frames = f), when has_model.
  TransitionKeys network_keys;
  int index = 0;            // ARTN+ index used (1-based, of the model's f frames)
  double time_stretch = 1;  // key span / the model's span (1 = the clip's own pace; model_length_for_span)
  // How far each method's fitted motion's mapped joints are from its targets (the directions laid
  // out with the clip's own lengths; cm of the clip's unit, mean over frames and mapped joints), and
  // how far the method's own positions were from a rigid skeleton before the fit (INTER, HERMITE:
  // rigid_deviation on the clip's joints, in file units; ARTN, ARTN+: mean | bone length − the
  // model's | over frames and profile bones, model cm).
  double inter_fit_cm = 0, hermite_fit_cm = 0, slerp_fit_cm = 0, artn_fit_cm = 0, artn_plus_fit_cm = 0;
  double inter_bone_deviation = 0, hermite_bone_deviation = 0;  // file units
  double artn_bone_deviation_cm = 0, artn_plus_bone_deviation_cm = 0;
};

// `positions`: forward_kinematics(clip). `retarget` and `generator` may be null (no model: INTER,
// HERMITE and SLERP only). Errors name the clip and the frames.
Result<ClipTransition> clip_transition(const Clip& clip, const JointPositions& positions, const Retarget* retarget,
                                       TransitionGenerator* generator, const ModelInfo* model, int start, int end,
                                       const ClipTransitionOptions& options = {});

// Channel values (n, channels) for positions of every clip joint ((n, 3 × clip joints), file
// units, e.g. INTER's or HERMITE's): the mapped joints' positions are the fit's targets
// (fit_channels); without a usable mapping (`retarget` null) the local rotations are slerped
// between the keys. Rows 0 and n − 1 are the clip's key rows bit for bit. The targets are the
// positions' directions laid out with the clip's lengths, as for ARTN; `out_fit` (may be null)
// gets the mean distance of the fitted mapped joints from them (file units).
ChannelMatrix channels_for_positions(const Clip& clip, const Retarget* retarget, int start, int end,
                                     const JointPositions& positions, double* out_fit = nullptr);

// How far positions of every clip joint are from a rigid skeleton: mean over frames and bones
// (joints with a parent and an OFFSET longer than 0) of | |p_j − p_parent| − |OFFSET_j| |, file units.
double rigid_deviation(const Skeleton& s, const JointPositions& positions);

// The largest change of a joint's velocity at frame t (1 ≤ t < frames − 1) of positions
// (frames, 3 × joints): max over joints of |(p_{t+1} − p_t) − (p_t − p_{t−1})|, file units per
// frame. A spliced transition plays without a jump when this at its keys is no larger than
// elsewhere in the clip (max_velocity_change over the clip's other frames).
double velocity_change(const JointPositions& positions, int t);
// The largest velocity_change over frames 1 … frames − 2 except those in [skip_from, skip_to].
double max_velocity_change(const JointPositions& positions, int skip_from = -1, int skip_to = -2);

}  // namespace inbetween
