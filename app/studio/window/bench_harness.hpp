// `inbetween-studio --bench` (bench/bench_studio runs it): frame time over the first frames, then
// the latency from a pose edit (as the gizmo makes it) to panes that show its result, printed as
// one JSON line. Not for: anything the studio does without --bench.
#pragma once

#include <cstdint>

#include "app/studio/window/app.hpp"

namespace inbetween::studio {

class BenchHarness {
 public:
  // Called once per frame after drawing: dt_s the frame's time, now_ms since start, `stale` true
  // while the panes show an older result. Returns false when done (the JSON line printed).
  bool after_frame(App& app, double dt_s, double now_ms, bool stale, int fb_width, int fb_height, int panes);

 private:
  static constexpr int kWarmup = 30, kFrames = 240, kEdits = 20;
  int frame_ = 0;
  double frame_ms_sum_ = 0;
  int frames_measured_ = 0;
  int edits_ = 0;
  double edit_started_ms_ = -1;
  std::uint64_t edit_revision_ = 0;
  double latency_sum_ms_ = 0, latency_max_ms_ = 0, generate_sum_ms_ = 0;
};

}  // namespace inbetween::studio
