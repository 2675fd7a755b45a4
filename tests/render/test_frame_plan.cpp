// Frame planning without a GL context (render/frame_plan.hpp): when a pane's image is a hit, a
// store or neither over a run of frames; the passes of a pane drawn in full, storing its static
// layer, or drawn from it; shadow slots numbered in planning order; dense ghosts into the layer.
#include <gtest/gtest.h>

#include "render/frame_plan.hpp"
#include "render/onion_skin.hpp"
#include "render_fixtures.hpp"

namespace inbetween::render {
namespace {

// A pane with one opaque pose (shadow on), a live pose, and `ghost_poses` ghosts of one figure.
Scene pane(int ghost_poses) {
  Scene s;
  s.viewport = {0, 0, 320, 240};
  s.camera.target_cm = {0, 90, 0};
  s.camera.distance_cm = 400;
  SkeletonDraw opaque;
  opaque.poses = test::figure_pose(-40);
  opaque.parents = test::figure_parents();
  s.skeletons.push_back(opaque);
  if (ghost_poses > 0) {
    SkeletonDraw ghosts;
    ghosts.poses.resize(ghost_poses, opaque.poses.cols());
    for (int k = 0; k < ghost_poses; ++k) ghosts.poses.row(k) = test::figure_pose(static_cast<float>(3 * k), 0).row(0);
    ghosts.parents = opaque.parents;
    ghosts.colour.a = 0.3f;
    s.skeletons.push_back(ghosts);
  }
  SkeletonDraw live = opaque;
  live.poses = test::figure_pose(40);
  s.live.push_back(live);
  return s;
}

TEST(FramePlan, AnImageIsStoredAfterOneStillFrameAndHitAfterThat) {
  PaneImageState image;
  // Frame 1: content A is new: neither (drawn, no image made).
  ImageUse use = plan_image_use(image, 3, 0xA, 1);
  EXPECT_EQ(use.index, -1);
  EXPECT_FALSE(use.hit || use.store);
  EXPECT_EQ(image.last_frame, 1);
  // Frame 2: A again, so it stood still: store it.
  use = plan_image_use(image, 3, 0xA, 2);
  EXPECT_EQ(use.index, 3);
  EXPECT_TRUE(use.store);
  EXPECT_FALSE(use.hit);
  image.key = use.key, image.valid = true;  // what the renderer does after drawing it
  // Frame 3: A held: a hit.
  use = plan_image_use(image, 3, 0xA, 3);
  EXPECT_TRUE(use.hit);
  EXPECT_FALSE(use.store);
  // An orbiting camera (new content every frame) never stores or hits.
  for (long frame = 4; frame < 8; ++frame) {
    use = plan_image_use(image, 3, 0x100 + frame, frame);
    EXPECT_EQ(use.index, -1) << frame;
  }
}

TEST(FramePlan, PanesFindTheirImageByViewport) {
  struct Entry {
    PaneImageState state;
  };
  std::vector<Entry> list;
  EXPECT_EQ(find_pane(list, Viewport{0, 0, 100, 100}), 0);
  EXPECT_EQ(find_pane(list, Viewport{100, 0, 100, 100}), 1);
  EXPECT_EQ(find_pane(list, Viewport{0, 0, 100, 100}), 0);
  EXPECT_EQ(list.size(), 2u);
}

TEST(FramePlan, PassesInFullStoringTheStaticLayerAndFromIt) {
  const Scene s = pane(4);
  FramePlan frame;
  std::vector<PanePass> full;
  plan_passes(s, ImageUse{}, frame, full);  // no cache: one pass of everything
  ASSERT_EQ(full.size(), 1u);
  EXPECT_TRUE(full[0].background);
  EXPECT_FALSE(full[0].depth_only);
  EXPECT_GT(full[0].counts.opaque, 0);
  EXPECT_GT(full[0].counts.ghosts, 0);
  EXPECT_EQ(full[0].shadow_slot, 0);
  const int all_opaque = full[0].counts.opaque;

  ImageUse store;
  store.index = 0, store.store = true;
  std::vector<PanePass> storing;
  plan_passes(s, store, frame, storing);  // the static layer (with its backdrop), then the live pose
  ASSERT_EQ(storing.size(), 2u);
  EXPECT_TRUE(storing[0].background);
  EXPECT_FALSE(storing[1].background);
  EXPECT_EQ(storing[0].counts.opaque + storing[1].counts.opaque, all_opaque);
  EXPECT_EQ(storing[1].counts.ghosts, 0);
  EXPECT_EQ(storing[0].shadow_slot, 1);  // numbered in planning order across panes
  EXPECT_EQ(storing[1].shadow_slot, 2);
  EXPECT_EQ(storing[1].first, storing[0].first + storing[0].counts.opaque + storing[0].counts.ghosts);

  ImageUse hit;
  hit.index = 0, hit.hit = true;
  std::vector<PanePass> from_cache;
  plan_passes(s, hit, frame, from_cache);  // the static opaque poses' depth only, then the live pose
  ASSERT_EQ(from_cache.size(), 2u);
  EXPECT_TRUE(from_cache[0].depth_only);
  EXPECT_FALSE(from_cache[0].background);
  EXPECT_EQ(from_cache[0].counts.ghosts, 0);
  EXPECT_EQ(from_cache[0].shadow_slot, -1);
  EXPECT_EQ(from_cache[0].counts.opaque, storing[0].counts.opaque);
  EXPECT_EQ(frame.next_shadow_slot, 4);
  EXPECT_EQ(frame.instances.size() % kFloatsPerInstance, 0u);
}

TEST(FramePlan, DenseGhostsGoThroughTheLayerAtItsResolution) {
  Scene s = pane(4);
  FramePlan frame;
  std::vector<PanePass> sparse;
  plan_passes(s, ImageUse{}, frame, sparse);
  EXPECT_FALSE(sparse[0].layered);  // fewer ghost bones than ghost_layer_min_bones
  s.ghost_layer_min_bones = 10;
  s.ghost_resolution = 0.5f;
  std::vector<PanePass> dense;
  plan_passes(s, ImageUse{}, frame, dense);
  ASSERT_TRUE(dense[0].layered);
  EXPECT_EQ(dense[0].layer_width, 160);
  EXPECT_EQ(dense[0].layer_height, 120);
  s.ghost_resolution = 1.0f;  // full resolution: straight into the pane
  std::vector<PanePass> full;
  plan_passes(s, ImageUse{}, frame, full);
  EXPECT_FALSE(full[0].layered);
}

}  // namespace
}  // namespace inbetween::render
