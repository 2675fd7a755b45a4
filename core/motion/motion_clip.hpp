// A clip as the model sees it (profile joints only, global positions in cm, Y up, at its own
// rate) and resampling it to another rate. Not for: windows, splits or augmentation
// (core/data/dataset.hpp).
#pragma once

#include <string>

#include "core/motion/kinematics.hpp"

namespace inbetween {

// One clip as the model sees it: profile joints only, global positions in cm.
struct MotionClip {
  std::string source;       // file path
  double fps = 120.0;
  JointPositions positions;  // (frames, 3J)
  int frame_count() const { return static_cast<int>(positions.rows()); }
};

// Resamples positions linearly from the clip's rate to `fps`: floor(duration · fps) + 1 frames,
// the first at the clip's first frame; a clip of fewer than 2 frames or at `fps` comes back as is.
MotionClip resample(const MotionClip& clip, double fps);

}  // namespace inbetween
