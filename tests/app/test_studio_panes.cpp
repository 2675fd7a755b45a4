// The studio's pane builder (app/studio/view/panes.cpp): what each pane draws, without GL.
// Playing and scrubbing must only change the live pose, so the renderer's static-layer cache
// (Scene::cache_static) holds: keys and onion skin are static, the current frame is live.
#include <gtest/gtest.h>

#include "app/studio/view/panes.hpp"
#include "core/profile.hpp"

namespace inbetween::studio {
namespace {

ViewInput four_tracks(int frame, bool onion) {
  ViewInput in;
  in.parents = cmu_aclstm_22_names().parents;
  const int J = static_cast<int>(in.parents.size());
  for (const char* label : {"Ground truth", "INTER", "ARTN", "ARTN+"}) {
    PaneTrack t{label, {0.5f, 0.5f, 0.5f, 1}, JointPositions::Zero(30, 3 * J)};
    for (int r = 0; r < 30; ++r) t.frames.row(r).setConstant(static_cast<float>(r));  // frame r sits at r cm
    in.tracks.push_back(t);
  }
  in.has_ground_truth = true;
  in.first = in.tracks[0].frames.row(0);
  in.last = in.tracks[0].frames.row(29);
  in.frame = frame;
  in.onion_skin = onion;
  in.area = {0, 0, 1280, 720};
  return in;
}

TEST(StudioPanes, CurrentFrameIsLiveAndTheRestIsStatic) {
  for (bool onion : {false, true}) {
    const auto a = build_panes(four_tracks(7, onion)), b = build_panes(four_tracks(12, onion));
    ASSERT_EQ(a.size(), 4u);
    for (size_t p = 0; p < a.size(); ++p) {
      EXPECT_TRUE(a[p].cache_static);
      ASSERT_EQ(a[p].live.size(), 1u) << "pane " << p;
      EXPECT_FLOAT_EQ(a[p].live[0].poses(0, 0), 7.0f);  // the pose of frame 7
      EXPECT_FLOAT_EQ(b[p].live[0].poses(0, 0), 12.0f);
      // Everything else is the same whichever frame is shown: the cache stays valid.
      ASSERT_EQ(a[p].skeletons.size(), b[p].skeletons.size());
      EXPECT_EQ(a[p].skeletons.size(), onion ? 3u : 2u) << "keys (+ onion skin)";
      for (size_t k = 0; k < a[p].skeletons.size(); ++k) {
        EXPECT_EQ(a[p].skeletons[k].poses, b[p].skeletons[k].poses);
        EXPECT_EQ(a[p].skeletons[k].pose_opacity, b[p].skeletons[k].pose_opacity);
      }
    }
  }
}

}  // namespace
}  // namespace inbetween::studio
