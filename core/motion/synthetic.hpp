// A built-in synthetic humanoid and clip (our own proportions and motion, no mocap), with the
// joint names of the CMU acLSTM skeleton so the 22-joint profile maps onto it. Used by the demo
// when ../shared/data is absent and by tests as a fixture.
#pragma once

#include "core/motion/skeleton.hpp"

namespace inbetween {

// A 24-joint humanoid (hip, abdomen, chest, neck, head, arms, legs, toe End Sites), cm, Y up.
Skeleton synthetic_skeleton();

// `frames` frames at `fps` of a stepping, arm-swinging motion on synthetic_skeleton().
Clip synthetic_clip(int frames, double fps = 120.0);

}  // namespace inbetween
