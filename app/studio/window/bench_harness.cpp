// The studio's --bench measurement (see bench_harness.hpp).
#include "app/studio/window/bench_harness.hpp"

#include <algorithm>
#include <cstdio>

namespace inbetween::studio {

bool BenchHarness::after_frame(App& app, double dt_s, double now_ms, bool stale, int fb_width, int fb_height, int panes) {
  // Frame time over kFrames frames, then edit → updated panes latency over kEdits edits.
  ++frame_;
  if (frame_ > kWarmup && frames_measured_ < kFrames) {
    frame_ms_sum_ += dt_s * 1e3, ++frames_measured_;
    return true;
  }
  if (frames_measured_ < kFrames) return true;
  if (edit_started_ms_ >= 0 && app.result && app.result->revision >= edit_revision_ && !stale) {
    const double latency = now_ms - edit_started_ms_;
    latency_sum_ms_ += latency, latency_max_ms_ = std::max(latency_max_ms_, latency);
    generate_sum_ms_ += app.result->generate_ms;
    edit_started_ms_ = -1;
    ++edits_;
  }
  if (edits_ >= kEdits) {
    std::printf("{\"width\": %d, \"height\": %d, \"panes\": %d, \"frame_ms_mean\": %.3f, \"fps\": %.1f, "
                "\"edit_to_panes_ms_mean\": %.2f, \"edit_to_panes_ms_max\": %.2f, \"generate_ms_mean\": %.2f}\n",
                fb_width, fb_height, panes, frame_ms_sum_ / frames_measured_, 1e3 * frames_measured_ / frame_ms_sum_,
                latency_sum_ms_ / edits_, latency_max_ms_, generate_sum_ms_ / edits_);
    return false;
  }
  if (edit_started_ms_ < 0) {
    // A pose edit as the gizmo makes it: rotate the right shoulder's subtree by 3 degrees.
    const int j = std::min(5, app.state.profile().joint_count() - 1);
    app.state.rotate_joint(KeyId::kLast, j, Eigen::Quaternionf(Eigen::AngleAxisf(0.05f, Eigen::Vector3f::UnitZ())));
    edit_revision_ = app.state.revision();
    edit_started_ms_ = now_ms;
  }
  return true;
}

}  // namespace inbetween::studio
