// Folding coincident ghost bones (render/ghost_merge.hpp): which instances are folded, how their
// opacity adds up, and that a dense onion skin drawn with folding looks like the one without.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/ghost_merge.hpp"
#include "render/onion_skin.hpp"
#include "render/pane_instances.hpp"
#include "render_fixtures.hpp"

namespace inbetween::render {
namespace {

// With the identity view-projection a point (x, y) in [-1, 1]^2 lands on pixel
// ((x + 1) / 2 * width, (y + 1) / 2 * height); the tests use a 100 x 100 target, so 0.02 = 1 px.
constexpr int kSide = 100;
constexpr float kPx = 2.0f / kSide;

std::vector<float> bone(float x, float y, float opacity) {
  std::vector<float> inst(kFloatsPerInstance, 0.0f);
  inst[0] = x, inst[1] = y, inst[3] = 1.0f;
  inst[4] = x + 0.3f, inst[5] = y + 0.1f;
  inst[8] = inst[9] = inst[10] = 0.5f;
  inst[11] = opacity;
  return inst;
}

struct Ghosts {
  std::vector<float> floats;
  std::vector<int> ids;
  void add(const std::vector<float>& inst, int id) {
    floats.insert(floats.end(), inst.begin(), inst.end());
    ids.push_back(id);
  }
  int merge(float max_px, int id_count = 4, const glm::mat4& vp = glm::mat4(1.0f)) {
    return merge_coincident_ghosts(floats.data(), static_cast<int>(ids.size()), kFloatsPerInstance, ids.data(),
                                   id_count, vp, kSide, kSide, max_px);
  }
  float opacity(int i) const { return floats[static_cast<size_t>(i) * kFloatsPerInstance + 11]; }
  float x(int i) const { return floats[static_cast<size_t>(i) * kFloatsPerInstance]; }
};

TEST(GhostMerge, CoincidentCopiesOfOneBoneFoldIntoTheFirst) {
  Ghosts g;
  g.add(bone(0, 0, 0.3f), 1);
  g.add(bone(0.2f * kPx, 0, 0.2f), 1);  // 0.2 px away
  g.add(bone(0.4f * kPx, 0, 0.5f), 1);  // 0.4 px from the kept copy
  ASSERT_EQ(g.merge(0.5f), 1);
  EXPECT_NEAR(g.opacity(0), 1.0f - 0.7f * 0.8f * 0.5f, 1e-6f);
  EXPECT_FLOAT_EQ(g.x(0), 0.0f);  // the kept copy stays where it was
}

TEST(GhostMerge, DriftIsMeasuredFromTheKeptCopy) {
  Ghosts g;
  for (int k = 0; k < 5; ++k) g.add(bone(0.3f * kPx * static_cast<float>(k), 0, 0.1f), 0);  // 0.3 px steps
  // Kept: 0 (then 0.3 folds), 0.6 (then 0.9 folds), 1.2.
  ASSERT_EQ(g.merge(0.5f), 3);
  EXPECT_NEAR(g.x(1), 0.6f * kPx, 1e-6f);
  EXPECT_NEAR(g.x(2), 1.2f * kPx, 1e-6f);
}

TEST(GhostMerge, OtherBonesFarCopiesAndOffKeepEverything) {
  Ghosts other;
  other.add(bone(0, 0, 0.3f), 0);
  other.add(bone(0, 0, 0.3f), 1);  // same place, another bone
  EXPECT_EQ(other.merge(0.5f), 2);
  Ghosts far;
  far.add(bone(0, 0, 0.3f), 2);
  far.add(bone(0.6f * kPx, 0, 0.3f), 2);
  EXPECT_EQ(far.merge(0.5f), 2);
  Ghosts off;
  off.add(bone(0, 0, 0.3f), 3);
  off.add(bone(0, 0, 0.3f), 3);
  EXPECT_EQ(off.merge(0.0f), 2);
  EXPECT_FLOAT_EQ(off.opacity(0), 0.3f);
}

TEST(GhostMerge, BonesBehindTheEyeAreKept) {
  glm::mat4 vp(1.0f);
  vp[3][3] = 0.0f;  // clip w = 0 for every point: nothing projects
  Ghosts g;
  g.add(bone(0, 0, 0.3f), 0);
  g.add(bone(0, 0, 0.3f), 0);
  EXPECT_EQ(g.merge(0.5f, 4, vp), 2);
}

// A slow dense onion skin (every frame, ~0.5 cm per frame) in one layered pane.
Scene slow_onion_scene(float merge_px) {
  Scene s;
  s.viewport = {0, 0, 320, 240};
  s.camera.target_cm = {0, 85, 0};
  s.camera.yaw_deg = 40;
  s.camera.pitch_deg = 12;
  s.camera.distance_cm = 380;
  s.ghost_resolution = 0.4f;
  s.ghost_layer_min_bones = 0;
  s.ghost_merge_px = merge_px;
  JointPositions frames(60, 66);
  for (int t = 0; t < 60; ++t) {
    JointPositions pose = test::figure_pose(0.0f, 0.5f * static_cast<float>(t));
    const float swing = 25.0f * std::sin(0.05f * static_cast<float>(t));
    for (int j : {15, 16, 17}) pose(0, 3 * j + 2) += swing;
    for (int j : {8, 9}) pose(0, 3 * j + 2) -= swing;
    frames.row(t) = pose.row(0);
  }
  OnionSkinStyle style;
  style.every = 1;
  s.skeletons.push_back(onion_skin(frames, test::figure_parents(), {0.2f, 0.4f, 0.9f, 1.0f}, style));
  return s;
}

TEST(GhostMerge, FoldedOnionSkinLooksLikeTheFullOne) {
  auto rig = test::OffscreenRig::make(320, 240);
  ASSERT_TRUE(rig.ok());
  const Image full = rig.render({slow_onion_scene(0.0f)});
  const long all = rig.renderer->stats().instances;
  const Image folded = rig.render({slow_onion_scene(0.5f)});
  const long kept = rig.renderer->stats().instances;
  const double differing = test::fraction_differing(full, folded, 16);
  std::printf("instances: %ld of %ld drawn; %.3f %% of pixels differ by more than 16\n", kept, all, 100 * differing);
  EXPECT_LT(kept, all * 3 / 4);  // folding does remove a good part of the ghosts here
  EXPECT_LE(differing, 0.005);   // and the picture stays the same but for sub-pixel edges
}

}  // namespace
}  // namespace inbetween::render
