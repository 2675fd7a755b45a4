// Timeline playback: current frame, play/pause, loop, speed and frame stepping over a transition
// of f frames played at the model's fps. Plain data and arithmetic, no clock of its own.
// Not for: what is drawn at that frame (view/).
#pragma once
#include <algorithm>

namespace inbetween::studio {

struct Playback {
  int frame = 0;        // 0-based transition frame shown, [0, frames − 1]
  bool playing = true;
  bool loop = true;
  float speed = 1.0f;   // × real time, (0, 4]
  double phase = 0.0;   // fraction of a frame accumulated between UI frames

  // Advances by `seconds` of wall time at `fps`; stops at the last frame without loop.
  void advance(double seconds, double fps, int frames) {
    if (frames <= 0) return;
    frame = std::clamp(frame, 0, frames - 1);
    if (!playing) return;
    phase += seconds * fps * speed;
    while (phase >= 1.0) {
      phase -= 1.0;
      if (frame + 1 < frames) {
        ++frame;
      } else if (loop) {
        frame = 0;
      } else {
        playing = false, phase = 0;
        break;
      }
    }
  }
  // Steps one frame (±1), wrapping when looping; pauses.
  void step(int delta, int frames) {
    playing = false;
    if (frames <= 0) return;
    frame += delta;
    if (loop) frame = ((frame % frames) + frames) % frames;
    frame = std::clamp(frame, 0, frames - 1);
  }
  void toggle(int frames) {
    if (!playing && !loop && frame >= frames - 1) frame = 0;
    playing = !playing;
  }
};

}  // namespace inbetween::studio
