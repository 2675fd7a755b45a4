// The one route from a clip's key frames to the network's keys (core/clip_keys.hpp), on
// hand-built synthetic clips: at the model's rate the keys are the clip's rows; at another rate
// the model's frame times fall between the clip's frames; a span the model does not cover is
// stretched; wrong frames and a rig the model cannot use are errors.
#include <gtest/gtest.h>

#include "core/clip_keys.hpp"
#include "core/motion/profile.hpp"
#include "core/motion/synthetic.hpp"

namespace inbetween {
namespace {

// A synthetic clip at `fps` on its own 22-joint profile (the model's own rig: to_model selects joints).
RigClip synthetic_rig(int frames, double fps) {
  RigClip rig;
  rig.clip = synthetic_clip(frames, fps);
  rig.positions = forward_kinematics(rig.clip);
  auto profile = profile_from_skeleton(rig.clip.skeleton, cmu_aclstm_22_names().joint_names, "synthetic");
  EXPECT_TRUE(profile.is_ok()) << profile.message();
  auto mapped = remap_rig_clip(std::move(rig), *profile);
  EXPECT_TRUE(mapped.is_ok() && mapped->retarget) << mapped.message();
  return std::move(*mapped);
}

ModelInfo fixed_model(const RigClip& rig, int frames, double fps) {
  ModelInfo m;
  m.profile = rig.retarget->profile;
  m.frames = frames;
  m.fps = fps;
  return m;
}

TEST(ClipKeys, AtTheModelsRateTheKeysAreTheClipsRows) {
  const RigClip rig = synthetic_rig(60, 120);
  const ModelInfo m = fixed_model(rig, 30, 120);
  auto k = clip_keys(rig, m, 10, 39);
  ASSERT_TRUE(k.is_ok()) << k.message();
  EXPECT_EQ(k->length.frames, 30);
  EXPECT_EQ(k->length.time_stretch, 1.0);
  const JointPositions rows = to_model(*rig.retarget, rig.positions.middleRows(10, 30));
  EXPECT_TRUE(k->window == rows);
  EXPECT_EQ(k->keys.frames, 30);
  EXPECT_TRUE(k->keys.first == rows.row(0));
  EXPECT_TRUE(k->keys.last == rows.row(29));
  EXPECT_TRUE(k->keys.root_velocity == (rows.block<1, 3>(1, 0) - rows.block<1, 3>(0, 0)).transpose());
}

TEST(ClipKeys, AtAnotherRateTheModelsFramesFallBetweenTheClips) {
  // 30 fps clip, 120 fps model of f = 30: 29/120 s spans 7.25 clip frames, so keys 7 frames apart
  // take f = 30 at 1×; model frame k sits at clip frame start + 7k/29.
  const RigClip rig = synthetic_rig(60, 30);
  const ModelInfo m = fixed_model(rig, 30, 120);
  auto k = clip_keys(rig, m, 10, 17);
  ASSERT_TRUE(k.is_ok()) << k.message();
  EXPECT_EQ(k->length.frames, 30);
  EXPECT_EQ(k->length.time_stretch, 1.0);
  ASSERT_EQ(k->window.rows(), 30);
  const double row = 10 + 1 * (7.0 / 29);
  const float w = static_cast<float>(row - 10);
  JointPositions between(1, rig.positions.cols());
  between.row(0) = (1 - w) * rig.positions.row(10) + w * rig.positions.row(11);
  const JointPositions second = to_model(*rig.retarget, between);
  EXPECT_TRUE(k->window.row(1) == second.row(0));
  EXPECT_TRUE(k->keys.first == to_model(*rig.retarget, rig.positions.middleRows(10, 1)).row(0));
  EXPECT_TRUE(k->keys.last == to_model(*rig.retarget, rig.positions.middleRows(17, 1)).row(0));
  EXPECT_TRUE(k->keys.root_velocity == (second.block<1, 3>(0, 0) - k->keys.first.head<3>()).transpose());
}

TEST(ClipKeys, AVariableModelTakesTheSpansLengthAndStretchesOnlyOutsideItsRange) {
  const RigClip rig = synthetic_rig(400, 120);
  ModelInfo m = fixed_model(rig, 60, 30);
  m.min_frames = 5;
  auto second = clip_keys(rig, m, 0, 120);  // 1 s: f = 31 at 30 fps, every 4th clip frame
  ASSERT_TRUE(second.is_ok()) << second.message();
  EXPECT_EQ(second->length.frames, 31);
  EXPECT_EQ(second->length.time_stretch, 1.0);
  for (int t = 0; t < 31; ++t)
    EXPECT_TRUE(second->window.row(t) == to_model(*rig.retarget, rig.positions.middleRows(4 * t, 1)).row(0)) << t;
  auto longer = clip_keys(rig, m, 0, 299);  // 299/120 s = 74.75 model frames: the longest, 60
  ASSERT_TRUE(longer.is_ok()) << longer.message();
  EXPECT_EQ(longer->length.frames, 60);
  EXPECT_DOUBLE_EQ(longer->length.time_stretch, 299.0 / 236);
  EXPECT_TRUE(longer->keys.last == to_model(*rig.retarget, rig.positions.middleRows(299, 1)).row(0));
}

TEST(ClipKeys, WrongFramesAndARigTheModelCannotUseAreErrors) {
  const RigClip rig = synthetic_rig(60, 120);
  const ModelInfo m = fixed_model(rig, 30, 120);
  for (auto [start, end] : {std::pair{10, 11}, std::pair{-1, 20}, std::pair{40, 60}}) {
    auto k = clip_keys(rig, m, start, end);
    ASSERT_FALSE(k.is_ok()) << start << " " << end;
    EXPECT_NE(k.message().find("synthetic: keys at frames " + std::to_string(start)), std::string::npos) << k.message();
  }
  RigClip unusable = rig;
  unusable.retarget.reset();
  auto k = clip_keys(unusable, m, 10, 39);
  ASSERT_FALSE(k.is_ok());
  EXPECT_NE(k.message().find("cannot use this rig"), std::string::npos) << k.message();
}

}  // namespace
}  // namespace inbetween
