// Export of transitions (core/clip_export.hpp): the velocity matching at the keys by hand, and on
// a real foreign clip whose fast hands jump at the keys without it.
#include <gtest/gtest.h>

#include "core/clip_export.hpp"
#include "core/clip_transition.hpp"
#include "core/io/model_file.hpp"
#include "core/key_velocity.hpp"
#include "core/motion/rig_clip.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr float kTol = 1e-4f;  // cm, float arithmetic on values of about 10

// Positions (frames, 3) of one joint moving along x only.
JointPositions along_x(std::initializer_list<float> xs) {
  JointPositions p = JointPositions::Zero(static_cast<Eigen::Index>(xs.size()), 3);
  Eigen::Index k = 0;
  for (float x : xs) p(k++, 0) = x;
  return p;
}

TEST(KeyVelocity, MatchedVelocitiesContinueTheClipsStepsAtBothKeys) {
  // A transition from x = 0 to 10 over 11 frames (1 cm per frame); the clip moves 2 cm in the
  // frame before the start key (from −2) and 3 cm in the frame after the end key (to 13).
  const JointPositions q = along_x({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  KeyVelocities v;
  v.start = along_x({2}).row(0), v.end = along_x({3}).row(0);
  for (int window : {1, 3, 8, 100}) {  // 100: clamped to f − 3 = 8
    const JointPositions m = match_key_velocities(q, v, window);
    EXPECT_EQ(m(0, 0), 0.0f);  // the keys, bit for bit
    EXPECT_EQ(m(10, 0), 10.0f);
    EXPECT_NEAR(m(1, 0) - m(0, 0), 2.0f, kTol) << window;   // the step before the start key continues
    EXPECT_NEAR(m(10, 0) - m(9, 0), 3.0f, kTol) << window;  // and the step after the end key
    EXPECT_TRUE(m.col(1).isZero() && m.col(2).isZero());   // no change where the velocity already matched
    // So the spliced sequence has no change of velocity at either key.
    JointPositions spliced(13, 3);
    spliced << along_x({-2}), m, along_x({13});
    EXPECT_NEAR(velocity_change(spliced, 1), 0.0f, kTol) << window;
    EXPECT_NEAR(velocity_change(spliced, 11), 0.0f, kTol) << window;
  }
  // By hand, window 3 at the end: Δ = 1 − 3 = −2, o(k) = k·Δ·(1 − smoothstep((k − 1)/3)):
  // o(1) = −2, o(2) = 2·−2·(1 − 7/27) = −2.962963, o(3) = 3·−2·(1 − 20/27) = −1.555556, o(4) = 0.
  KeyVelocities end_only;
  end_only.end = v.end;
  const JointPositions e = match_key_velocities(q, end_only, 3);
  EXPECT_NEAR(e(9, 0), 9.0f - 2.0f, kTol);
  EXPECT_NEAR(e(8, 0), 8.0f - 2.962963f, kTol);
  EXPECT_NEAR(e(7, 0), 7.0f - 1.555556f, kTol);
  EXPECT_EQ(e(6, 0), 6.0f);  // beyond the window, and the start side untouched
  EXPECT_NEAR(e(1, 0) - e(0, 0), 1.0f, kTol);
  // One frame between the keys (0, 1, 2): the first step should grow by 2 − 1 = 1, the last
  // shrink by 1 − 3 = −2; the middle frame moves by the mean of the two wishes, (1 + (−2)) / 2.
  const JointPositions three = match_key_velocities(along_x({0, 1, 2}), v, 5);
  EXPECT_NEAR(three(1, 0), 1.0f + 0.5f * (1.0f - 2.0f), kTol);
  KeyVelocities start_side;  // one side known: exactly its step
  start_side.start = v.start;
  EXPECT_NEAR(match_key_velocities(along_x({0, 1, 2}), start_side, 5)(1, 0), 2.0f, kTol);
  // Velocities taken from a clip's rows: the steps into frame 2 and out of frame 5.
  const KeyVelocities c = clip_key_velocities(along_x({0, 1, 3, 6, 10, 15, 21}), 2, 5);
  EXPECT_NEAR(c.start(0), 2.0f, kTol);
  EXPECT_NEAR(c.end(0), 6.0f, kTol);
  EXPECT_EQ(clip_key_velocities(along_x({0, 1, 3}), 0, 2).any(), false);  // no frame outside either key
}

// The learned methods take the correction from kLearnedKeyVelocityMinS on (validation: worse at
// 5 frames, better at 10, at 30 fps); the classical ones always.
TEST(KeyVelocity, ShortTransitionsKeepTheNetworksOwnSteps) {
  EXPECT_FALSE(key_velocity_applies(Method::kArtnPlus, 4 / 30.0));
  EXPECT_FALSE(key_velocity_applies(Method::kArtn, 4 / 30.0));
  EXPECT_TRUE(key_velocity_applies(Method::kArtnPlus, 9 / 30.0));
  for (Method m : {Method::kInter, Method::kHermite, Method::kSlerp}) EXPECT_TRUE(key_velocity_applies(m, 1 / 30.0));
  EXPECT_EQ(key_velocity_window_frames(30, 60, 0.25), 8);   // round(7.5)
  EXPECT_EQ(key_velocity_window_frames(120, 10, 0.25), 7);  // f − 3
}

TEST(Export, AMatchedSpliceOfFastHandsDoesNotJumpAtTheKeys) {
  INBETWEEN_REQUIRE_ZOO();
  auto model = load_model(std::filesystem::path(INBETWEEN_SOURCE_DIR) / "assets/models/martial-30.safetensors");
  ASSERT_TRUE(model.is_ok()) << model.message();
  auto rig = read_rig_clip(test::zoo_dir() / "cmu_amc2bvh_jumping_jacks.bvh", model->info.profile);
  ASSERT_TRUE(rig.is_ok()) << rig.message();
  ASSERT_TRUE(rig->retarget.has_value());
  TransitionGenerator generator(*model);
  const int start = 40, end = start + model_span_frames(rig->clip.fps(), model->info);
  auto t = clip_transition(rig->clip, rig->positions, &*rig->retarget, &generator, &model->info, start, end);
  ASSERT_TRUE(t.is_ok()) << t.message();
  ClipTransitionOptions with_velocity;
  with_velocity.key_velocity = true;
  auto tv = clip_transition(rig->clip, rig->positions, &*rig->retarget, &generator, &model->info, start, end, with_velocity);
  ASSERT_TRUE(tv.is_ok()) << tv.message();
  EXPECT_FALSE(t->key_velocity_matched);
  EXPECT_TRUE(tv->key_velocity_matched);
  ExportOptions spliced;
  spliced.splice = true;
  for (Method m : {Method::kInter, Method::kHermite, Method::kSlerp, Method::kArtn, Method::kArtnPlus}) {
    auto a = export_clip(*rig, *t, m, spliced), b = export_clip(*rig, *tv, m, spliced);
    ASSERT_TRUE(a.is_ok() && b.is_ok());
    ASSERT_TRUE(a->jump_measured && b->jump_measured);
    // Unmatched, INTER's and ARTN+'s hands change velocity more at the keys than anywhere else in
    // the clip (HERMITE, SLERP and ARTN happen not to on this clip).
    if (m == Method::kInter || m == Method::kArtnPlus) {
      EXPECT_GT(a->jump_at_keys_cm, a->jump_elsewhere_cm) << method_name(m);
    }
    // Matched, no more than elsewhere: the spliced clip plays without a jump.
    EXPECT_LE(b->jump_at_keys_cm, b->jump_elsewhere_cm) << method_name(m);
    EXPECT_LT(b->jump_at_keys_cm, 0.5 * a->jump_at_keys_cm) << method_name(m);
    // The keys stay the clip's, bit for bit.
    EXPECT_TRUE(b->out.channels.row(start) == rig->clip.channels.row(start));
    EXPECT_TRUE(b->out.channels.row(end) == rig->clip.channels.row(end));
    EXPECT_TRUE(b->velocity_matched);
  }
}

}  // namespace
}  // namespace inbetween
