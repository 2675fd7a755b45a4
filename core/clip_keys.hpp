// The one route from a clip's key frames to the network's inputs: two frames of a clip of any
// rig (in the clip's own frames and rate) → the model's length f and the keys of Definition 3 on
// the model's profile. `generate`, `render`, `export`, clip_transition and the studio all take
// their keys here, so panes and exports of the same keys feed the network the same numbers.
// Not for: the paper's evaluation on profile windows (evaluation.hpp, keys_of on dataset windows).
#pragma once

#include "core/io/model_file.hpp"
#include "core/motion/kinematics.hpp"
#include "core/motion/retarget.hpp"
#include "core/motion/rig_clip.hpp"
#include "core/result.hpp"
#include "core/transition.hpp"

namespace inbetween {

// Clip frames the model's f frames span at the model's rate: round((f − 1) · clip fps / model fps).
// 29 for f = 30 on a 120 fps clip (the model's own rate), 7 on a 30 fps clip.
int model_span_frames(double clip_fps, const ModelInfo& model);

// A key span's network length (README "The general model"): keys n clip frames apart (n = end −
// start + 1, keys included) at clip_fps last (n − 1)/clip_fps seconds; the model generates
// f = round((n − 1) · model fps / clip fps) + 1 frames at its own rate, the same duration, when it
// covers f (covers_length). A fixed-length model, or a span outside a variable-length model's
// range, gets the nearest length it has and the motion is stretched in time:
// time_stretch = (n − 1) / round((f − 1) · clip fps / model fps) ≠ 1.
struct ModelLength {
  int frames = 0;           // f, the network's transition length
  double time_stretch = 1;  // 1 = played at the clip's own pace
};
ModelLength model_length_for_span(const ModelInfo& model, double clip_fps, int n);

// The default key span in clip frames (keys included): a variable-length model's 1 s at the
// clip's rate (inside its range), a fixed model's f at its rate. The studio's, `generate`'s,
// `render`'s and `export`'s default.
int default_span_frames(const ModelInfo& model, double clip_fps);

struct ClipKeys {
  ModelLength length;  // f and the time stretch of the span (model_length_for_span)
  // (f, 3J) model cm, Y up: the clip at the model's f frame times spread evenly over the key span
  // (clip row start + k · (n − 1)/(f − 1) for k = 0 … f − 1, linear between the clip's frames, rows
  // 0 and f − 1 the key frames exactly), retargeted (to_model). What the network sees of the clip:
  // its ground truth.
  JointPositions window;
  // keys_of(window): x_1 = row 0, g_2 = the root's move over one model frame (row 1 − row 0, cm
  // per model frame), x_f = row f − 1, keys.frames = f; keys.velocities the clip's steps into x_1
  // and out of x_f (cm per model frame), each where the clip has that frame. A caller that wants
  // the paper's keys only clears them.
  TransitionKeys keys;
};

// Keys at clip frames `start` and `end` (0-based, the clip's own frames; end ≥ start + 2).
// `positions`: forward_kinematics(clip), (frames, 3 × clip joints) file units and axes; `retarget`
// onto `model`'s profile. Errors name the clip and the frames.
Result<ClipKeys> clip_keys(const Clip& clip, const JointPositions& positions, const Retarget& retarget,
                           const ModelInfo& model, int start, int end);
// The same for a clip read by read_rig_clip; an error when the model cannot use its rig.
Result<ClipKeys> clip_keys(const RigClip& rig, const ModelInfo& model, int start, int end);

}  // namespace inbetween
