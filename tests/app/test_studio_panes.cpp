// The studio's pane builder (app/studio/view/panes.cpp): what each pane draws, without GL.
// Playing and scrubbing must only change the live pose, so the renderer's static-layer cache
// (Scene::cache_static) holds: keys and onion skin are static, the current frame is live. And the
// layout: ground truth + four methods in 3 + 2 panes, 2×2 without ground truth, 1 overlaid.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/view/panes.hpp"
#include "core/motion/profile.hpp"
#include "render/methods.hpp"

namespace inbetween::studio {
namespace {

const render::Viewport kArea{0, 0, 1280, 720};
constexpr int kGapSlackPx = 4;  // a pane is its share of the area less the gaps between panes

ViewInput six_tracks(int frame, bool onion) {
  ViewInput in;
  in.parents = cmu_aclstm_22_names().parents;
  const int J = static_cast<int>(in.parents.size());
  for (const char* label : {"Ground truth", "INTER", "SLERP", "HERMITE", "ARTN", "ARTN+"}) {
    PaneTrack t{label, {0.5f, 0.5f, 0.5f, 1}, JointPositions::Zero(30, 3 * J)};
    for (int r = 0; r < 30; ++r) t.frames.row(r).setConstant(static_cast<float>(r));  // frame r sits at r cm
    in.tracks.push_back(t);
  }
  in.has_ground_truth = true;
  in.first = in.tracks[0].frames.row(0);
  in.last = in.tracks[0].frames.row(29);
  in.frame = frame;
  in.onion_skin = onion;
  in.area = kArea;
  return in;
}

// The same without ground truth (posed or edited keys): the five methods only.
ViewInput method_tracks_only() {
  ViewInput in = six_tracks(3, false);
  in.tracks.erase(in.tracks.begin());
  in.has_ground_truth = false;
  in.ground_truth_note = "No ground truth: the keys are posed.";
  return in;
}

bool overlap(const render::Viewport& a, const render::Viewport& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

bool inside(const render::Viewport& v, const render::Viewport& area) {
  return v.width > 0 && v.height > 0 && v.x >= area.x && v.y >= area.y && v.x + v.width <= area.x + area.width &&
         v.y + v.height <= area.y + area.height;
}

// Every viewport inside `area`, none overlapping another.
void expect_disjoint_inside(const std::vector<render::Viewport>& v, const render::Viewport& area) {
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_TRUE(inside(v[i], area)) << "pane " << i;
    for (size_t k = i + 1; k < v.size(); ++k) EXPECT_FALSE(overlap(v[i], v[k])) << "panes " << i << " and " << k;
  }
}

void expect_same(const render::Viewport& a, const render::Viewport& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
}

std::vector<std::string> titles(const std::vector<render::Scene>& panes) {
  std::vector<std::string> out;
  for (const auto& p : panes) out.push_back(p.overlay.labels.empty() ? "" : p.overlay.labels.front().text);
  return out;
}

// The framed motion stays clear of each pane's title band and frame label: no title is drawn
// over a head. A body 170 cm tall walking 60 cm, every joint of every frame projected.
TEST(StudioPanes, FramingKeepsTheBodyBelowTheTitlesAndAboveTheFrameLabel) {
  constexpr float kEdgeTolerancePx = 1;
  ViewInput in = six_tracks(0, false);
  const int J = static_cast<int>(in.parents.size());
  for (PaneTrack& t : in.tracks)
    for (int r = 0; r < 30; ++r)
      for (int j = 0; j < J; ++j) t.frames.block<1, 3>(r, 3 * j) << 2.0f * r, 170.0f * j / (J - 1), 0;
  in.first = in.tracks[0].frames.row(0);
  in.last = in.tracks[0].frames.row(29);
  for (const render::Viewport pane : {render::Viewport{0, 0, 420, 280}, render::Viewport{0, 0, 190, 140}}) {
    const render::OrbitCamera camera = frame_camera(in, pane, 30, 12);
    float top = 1e9f, bottom = -1e9f;
    for (const PaneTrack& t : in.tracks)
      for (int r = 0; r < 30; ++r)
        for (int j = 0; j < J; ++j) {
          const glm::vec3 q = render::project_to_pixels(camera, pane, {t.frames(r, 3 * j), t.frames(r, 3 * j + 1), t.frames(r, 3 * j + 2)});
          top = std::min(top, q.y), bottom = std::max(bottom, q.y);
        }
    EXPECT_GE(top, kTitleRoomPx - kEdgeTolerancePx) << pane.width << "x" << pane.height;
    EXPECT_LE(bottom, pane.height - kFrameLabelRoomPx + kEdgeTolerancePx) << pane.width << "x" << pane.height;
    EXPECT_GT(bottom - top, 0.5f * (pane.height - kTitleRoomPx - kFrameLabelRoomPx)) << "the body is framed, not lost";
  }
}

TEST(StudioPanes, CurrentFrameIsLiveAndTheRestIsStatic) {
  for (bool onion : {false, true}) {
    const auto a = build_panes(six_tracks(7, onion)), b = build_panes(six_tracks(12, onion));
    ASSERT_EQ(a.size(), 6u);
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

TEST(StudioPanes, MethodTracksPutSlerpAndHermiteBetweenInterAndArtn) {
  Transition t;
  t.inter = JointPositions::Constant(30, 66, 1.0f);
  t.slerp = JointPositions::Constant(30, 66, 2.0f);
  t.hermite = JointPositions::Constant(30, 66, 3.0f);
  t.artn = JointPositions::Constant(30, 66, 4.0f);
  t.artn_plus = JointPositions::Constant(30, 66, 5.0f);
  const JointPositions gt = JointPositions::Zero(30, 66);
  for (bool with_gt : {true, false}) {
    const auto tracks = method_tracks(with_gt ? std::optional<JointPositions>(gt) : std::nullopt, t);
    const std::vector<std::string> expected =
        with_gt ? std::vector<std::string>{"Ground truth", "INTER", "SLERP", "HERMITE", "ARTN", "ARTN+"}
                : std::vector<std::string>{"INTER", "SLERP", "HERMITE", "ARTN", "ARTN+"};
    ASSERT_EQ(tracks.size(), expected.size());
    for (size_t i = 0; i < tracks.size(); ++i) {
      EXPECT_EQ(tracks[i].label, expected[i]);
      EXPECT_EQ(tracks[i].frames(0, 0), with_gt ? static_cast<float>(i) : static_cast<float>(i + 1)) << expected[i];
    }
    const auto& hermite = tracks[with_gt ? 3 : 2];
    EXPECT_EQ(hermite.colour, render::method_colour(Method::kHermite));
    EXPECT_EQ(tracks[with_gt ? 2 : 1].colour, render::method_colour(Method::kSlerp));
  }
}

TEST(StudioPanes, FivePanesThreeOnTopAndTwoBelow) {
  const auto v = pane_viewports(kArea, Layout::kPanes, 5);
  ASSERT_EQ(v.size(), 5u);
  expect_disjoint_inside(v, kArea);
  for (int i : {1, 2}) EXPECT_EQ(v[i].y, v[0].y) << "top row";
  EXPECT_EQ(v[4].y, v[3].y) << "bottom row";
  EXPECT_GT(v[3].y, v[0].y + v[0].height - 1);
  for (const auto& p : v) EXPECT_EQ(p.height, v[0].height) << "one height: a body is as big in every pane";
  for (int first : {0, 3}) EXPECT_EQ(v[first].x, kArea.x) << "both rows span the area";
  for (int last : {2, 4}) EXPECT_EQ(v[last].x + v[last].width, kArea.x + kArea.width);
  EXPECT_EQ(v[3].y + v[3].height, kArea.y + kArea.height);
  EXPECT_NEAR(v[0].width, kArea.width / 3, kGapSlackPx);
  EXPECT_NEAR(v[3].width, kArea.width / 2, kGapSlackPx);

  // build_panes lays the five methods out the same, in order, when there is no ground truth.
  const ViewInput in = method_tracks_only();
  const auto panes = build_panes(in);
  ASSERT_EQ(panes.size(), 5u);
  for (size_t p = 0; p < panes.size(); ++p) expect_same(panes[p].viewport, v[p]);
  EXPECT_EQ(titles(panes), (std::vector<std::string>{"INTER", "SLERP", "HERMITE", "ARTN", "ARTN+"}));
  EXPECT_EQ(pane_count(in), 5);
}

TEST(StudioPanes, SixPanesThreeOnTopAndThreeBelowWithGroundTruth) {
  const auto v = pane_viewports(kArea, Layout::kPanes, 6);
  ASSERT_EQ(v.size(), 6u);
  expect_disjoint_inside(v, kArea);
  for (int i : {1, 2}) EXPECT_EQ(v[i].y, v[0].y) << "top row";
  for (int i : {4, 5}) EXPECT_EQ(v[i].y, v[3].y) << "bottom row";
  for (const auto& p : v) EXPECT_NEAR(p.width, kArea.width / 3, kGapSlackPx);
  const auto panes = build_panes(six_tracks(5, false));
  ASSERT_EQ(panes.size(), 6u);
  for (size_t p = 0; p < panes.size(); ++p) expect_same(panes[p].viewport, v[p]);
  EXPECT_EQ(titles(panes), (std::vector<std::string>{"Ground truth", "INTER", "SLERP", "HERMITE", "ARTN", "ARTN+"}));
  EXPECT_EQ(pane_count(six_tracks(5, false)), 6);
}

// Four panes (a layout of pane_viewports kept for four tracks) are two by two.
TEST(StudioPanes, FourPanesTwoByTwo) {
  const auto v = pane_viewports(kArea, Layout::kPanes, 4);
  ASSERT_EQ(v.size(), 4u);
  expect_disjoint_inside(v, kArea);
  EXPECT_EQ(v[1].y, v[0].y);
  EXPECT_EQ(v[3].y, v[2].y);
  EXPECT_EQ(v[2].x, v[0].x);
  EXPECT_EQ(v[3].x, v[1].x);
  EXPECT_GT(v[2].y, v[0].y + v[0].height - 1);
  EXPECT_NEAR(v[0].width, kArea.width / 2, kGapSlackPx);
  EXPECT_NEAR(v[0].height, kArea.height / 2, kGapSlackPx);
}

TEST(StudioPanes, BeforeAResultEveryPaneIsLaidOutWithItsTitle) {
  // Keys from a clip (ground truth) but nothing generated yet: the six panes, keys only.
  ViewInput in = six_tracks(0, false);
  in.tracks.clear();
  in.has_ground_truth = false;
  const auto panes = build_panes(in);
  ASSERT_EQ(panes.size(), 6u);
  EXPECT_EQ(titles(panes), (std::vector<std::string>{"Ground truth", "INTER", "SLERP", "HERMITE", "ARTN", "ARTN+"}));
  for (const auto& p : panes) EXPECT_TRUE(p.live.empty());
  in.ground_truth_note = "No ground truth: the keys are posed.";
  EXPECT_EQ(build_panes(in).size(), 5u);
}

TEST(StudioPanes, OverlayIsOnePaneWithEveryTrack) {
  ViewInput in = six_tracks(3, false);
  in.layout = Layout::kOverlay;
  EXPECT_EQ(pane_viewports(kArea, Layout::kOverlay, 6).size(), 1u);
  EXPECT_EQ(pane_count(in), 1);
  const auto panes = build_panes(in);
  ASSERT_EQ(panes.size(), 1u);
  EXPECT_EQ(panes[0].live.size(), 6u);
  std::vector<std::string> labels;
  for (const auto& l : panes[0].overlay.labels) labels.push_back(l.text);
  EXPECT_NE(std::find(labels.begin(), labels.end(), "HERMITE"), labels.end());
}

}  // namespace
}  // namespace inbetween::studio
