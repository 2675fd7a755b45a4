// Scene::cache_static: a pane's static layer (sky, floor, shadows, onion skin, keys) kept in an
// offscreen image. The cached picture must equal the one drawn in full, on the frame that fills
// the cache and on the frames that reuse it; any change of content or camera must redraw it; live
// poses go over it and still hide behind its opaque poses. Every pane's backdrop (sky, floor) is
// kept the same way once the camera stands still, with the skeletons drawn over it each frame.
#include <gtest/gtest.h>

#include "render/methods.hpp"
#include "render/onion_skin.hpp"
#include "render_fixtures.hpp"

namespace inbetween::render {
namespace {

// The figures' order, left to right: ground truth, INTER, ARTN, ARTN+.
constexpr Method kFigureMethods[] = {Method::kGroundTruth, Method::kInter, Method::kArtn, Method::kArtnPlus};

constexpr int kWidth = 320, kHeight = 240;
constexpr int kSameThreshold = 2;      // 0..255: a cached pixel may differ this much (8-bit copy)
constexpr double kSameTolerance = 0.0;  // fraction of pixels allowed beyond it: none
constexpr int kInkThreshold = 40;      // max channel difference that counts as "drawn"

// A walk of the fixture figure along +Z (frames, 66).
JointPositions walk(int frames) {
  JointPositions out(frames, 66);
  for (int t = 0; t < frames; ++t) out.row(t) = test::figure_pose(0, 4.0f * static_cast<float>(t)).row(0);
  return out;
}

// An onion skin (ghosts and highlighted opaque keys) on the floor, two panes side by side.
std::vector<Scene> onion_panes(bool cache, float yaw_deg = 50) {
  std::vector<Scene> panes(2);
  for (int p = 0; p < 2; ++p) {
    Scene& s = panes[static_cast<size_t>(p)];
    s.viewport = {p * kWidth / 2, 0, kWidth / 2, kHeight};
    s.camera.target_cm = {0, 90, 40};
    s.camera.yaw_deg = yaw_deg;
    s.camera.distance_cm = 450;
    OnionSkinStyle style;
    style.every = 3;
    s.skeletons.push_back(onion_skin(walk(24), test::figure_parents(), method_colour(kFigureMethods[p]), style));
    s.cache_static = cache;
  }
  return panes;
}

// A fresh renderer (no images kept) draws `panes` once: the reference picture. Then `back`'s
// context is current again.
Image drawn_fresh(const std::vector<Scene>& panes, test::OffscreenRig& back) {
  Image image;
  {
    auto rig = test::OffscreenRig::make(kWidth, kHeight);
    EXPECT_TRUE(rig.ok());
    if (rig.ok()) image = rig.render(panes);
  }
  EXPECT_TRUE(back.context->make_current().is_ok());
  return image;
}

TEST(RenderCache, CachedPanesLookLikePanesDrawnInFull) {
  auto rig = test::OffscreenRig::make(kWidth, kHeight);
  ASSERT_TRUE(rig.ok());
  const Image full = rig.render(onion_panes(false));
  const Image first = rig.render(onion_panes(true));  // first sight: drawn in full, nothing stored
  EXPECT_EQ(rig.renderer->stats().cache_misses, 0);
  EXPECT_EQ(rig.renderer->stats().cache_hits, 0);
  const Image filling = rig.render(onion_panes(true));  // unchanged for a frame: stored
  EXPECT_EQ(rig.renderer->stats().cache_misses, 2);
  EXPECT_EQ(rig.renderer->stats().cache_hits, 0);
  const Image reusing = rig.render(onion_panes(true));
  EXPECT_EQ(rig.renderer->stats().cache_misses, 0);
  EXPECT_EQ(rig.renderer->stats().cache_hits, 2);
  EXPECT_EQ(rig.renderer->stats().cached_panes, 2);
  EXPECT_LE(test::fraction_differing(first, full, kSameThreshold), kSameTolerance);
  EXPECT_LE(test::fraction_differing(filling, full, kSameThreshold), kSameTolerance);
  EXPECT_LE(test::fraction_differing(reusing, full, kSameThreshold), kSameTolerance);
}

TEST(RenderCache, ChangedCameraOrGhostsRedrawTheCache) {
  auto rig = test::OffscreenRig::make(kWidth, kHeight);
  ASSERT_TRUE(rig.ok());
  for (int frame = 0; frame < 3; ++frame) (void)rig.render(onion_panes(true));  // held
  EXPECT_EQ(rig.renderer->stats().cache_hits, 2);
  // Camera: neither pane reuses its image, both show the new view (drawn in full), and store
  // it once it stood still for a frame.
  const Image turned = rig.render(onion_panes(true, 70));
  EXPECT_EQ(rig.renderer->stats().cache_hits, 0);
  EXPECT_EQ(rig.renderer->stats().cache_misses, 0);
  EXPECT_LE(test::fraction_differing(turned, drawn_fresh(onion_panes(false, 70), rig), kSameThreshold), kSameTolerance);
  const Image stored = rig.render(onion_panes(true, 70));
  EXPECT_EQ(rig.renderer->stats().cache_misses, 2);
  EXPECT_LE(test::fraction_differing(stored, drawn_fresh(onion_panes(false, 70), rig), kSameThreshold), kSameTolerance);
  // One ghost's opacity in pane 1: only that pane stops reusing its image.
  for (int frame = 0; frame < 3; ++frame) (void)rig.render(onion_panes(true));
  std::vector<Scene> fainter = onion_panes(true);
  fainter[1].skeletons[0].pose_opacity[3] *= 0.5f;
  const Image changed = rig.render(fainter);
  EXPECT_EQ(rig.renderer->stats().cache_hits, 1);
  EXPECT_EQ(rig.renderer->stats().cache_misses, 0);
  (void)rig.render(fainter);
  EXPECT_EQ(rig.renderer->stats().cache_misses, 1);
  std::vector<Scene> fainter_full = fainter;
  for (Scene& s : fainter_full) s.cache_static = false;
  EXPECT_LE(test::fraction_differing(changed, drawn_fresh(fainter_full, rig), kSameThreshold), kSameTolerance);
  EXPECT_LE(test::fraction_differing(rig.render(fainter), drawn_fresh(fainter_full, rig), kSameThreshold), kSameTolerance);
}

TEST(RenderCache, BackdropIsKeptWhileTheCameraStandsStillAndSkeletonsChange) {
  auto rig = test::OffscreenRig::make(kWidth, kHeight);
  ASSERT_TRUE(rig.ok());
  (void)rig.render(onion_panes(false));  // first sight of this camera: nothing stored
  EXPECT_EQ(rig.renderer->stats().backdrop_stores, 0);
  (void)rig.render(onion_panes(false));  // the camera stood still: both panes store theirs
  EXPECT_EQ(rig.renderer->stats().backdrop_stores, 2);
  EXPECT_EQ(rig.renderer->stats().backdrop_hits, 0);
  // Skeletons change, the camera does not: the backdrop is copied, the ghosts drawn anew.
  std::vector<Scene> moved = onion_panes(false);
  for (Scene& s : moved)
    for (Eigen::Index r = 0; r < s.skeletons[0].poses.rows(); ++r)
      for (int j = 0; j < 22; ++j) s.skeletons[0].poses(r, 3 * j) += 15.0f;
  const Image reused = rig.render(moved);
  EXPECT_EQ(rig.renderer->stats().backdrop_hits, 2);
  EXPECT_LE(test::fraction_differing(reused, drawn_fresh(moved, rig), kSameThreshold), kSameTolerance);
  // A turned camera or another floor colour draws the backdrop again, and stores nothing yet.
  const Image turned = rig.render(onion_panes(false, 80));
  EXPECT_EQ(rig.renderer->stats().backdrop_hits, 0);
  EXPECT_EQ(rig.renderer->stats().backdrop_stores, 0);
  EXPECT_LE(test::fraction_differing(turned, drawn_fresh(onion_panes(false, 80), rig), kSameThreshold), kSameTolerance);
  std::vector<Scene> recoloured = onion_panes(false, 80);
  recoloured[0].ground.colour = {0.6f, 0.7f, 0.8f};
  (void)rig.render(recoloured);  // pane 1 saw this camera last frame: it stores; pane 0 does not
  EXPECT_EQ(rig.renderer->stats().backdrop_hits, 0);
  EXPECT_EQ(rig.renderer->stats().backdrop_stores, 1);
  const Image floor = rig.render(recoloured);  // pane 1 copies, pane 0 stores its new floor
  EXPECT_EQ(rig.renderer->stats().backdrop_hits, 1);
  EXPECT_EQ(rig.renderer->stats().backdrop_stores, 1);
  EXPECT_LE(test::fraction_differing(floor, drawn_fresh(recoloured, rig), kSameThreshold), kSameTolerance);
  EXPECT_LE(test::fraction_differing(rig.render(recoloured), drawn_fresh(recoloured, rig), kSameThreshold), kSameTolerance);
}

TEST(RenderCache, LivePosesGoOverTheCacheAndBehindItsOpaquePoses) {
  auto rig = test::OffscreenRig::make(kWidth, kHeight);
  ASSERT_TRUE(rig.ok());
  Scene s;
  s.viewport = {0, 0, kWidth, kHeight};
  s.camera.target_cm = {0, 90, 0};
  s.camera.yaw_deg = 0;  // the eye on +Z: larger z is nearer
  s.camera.distance_cm = 400;
  s.ground.visible = false;
  s.cache_static = true;
  SkeletonDraw front;
  front.poses = test::figure_pose(0, 0);
  front.parents = test::figure_parents();
  front.colour = {0.9f, 0.1f, 0.1f, 1};
  s.skeletons.push_back(front);
  SkeletonDraw live = front;
  live.colour = {0.1f, 0.1f, 0.9f, 1};
  live.poses = test::figure_pose(0, -60);  // behind the static pose
  s.live.push_back(live);
  const glm::vec3 px = project_to_pixels(s.camera, s.viewport, {0, 126, -1});  // the chest joint
  for (int frame = 0; frame < 3; ++frame) {  // in full, stored, reused (depth rebuilt from the keys)
    const Image image = rig.render({s});
    const std::uint8_t* c = image.pixel(static_cast<int>(px.x), static_cast<int>(px.y));
    EXPECT_GT(int(c[0]), int(c[2]) + kInkThreshold) << "frame " << frame << ": the live pose shows through the static one";
  }
  s.live[0].poses = test::figure_pose(70, 0);  // beside it: drawn
  const Image image = rig.render({s});
  const glm::vec3 side = project_to_pixels(s.camera, s.viewport, {70, 126, -1});
  const std::uint8_t* c = image.pixel(static_cast<int>(side.x), static_cast<int>(side.y));
  EXPECT_GT(int(c[2]), int(c[0]) + kInkThreshold) << "the live pose is missing";
  EXPECT_EQ(rig.renderer->stats().cache_hits, 1);
}

}  // namespace
}  // namespace inbetween::render
