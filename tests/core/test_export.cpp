// Export of transitions (core/clip_export.hpp): the velocity matching at the keys by hand, and on
// a real foreign clip whose fast hands jump at the keys without it.
#include <gtest/gtest.h>

#include "core/clip_export.hpp"
#include "core/clip_transition.hpp"
#include "core/io/model_file.hpp"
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

TEST(Export, MatchedVelocitiesContinueTheClipsStepsAtBothKeys) {
  // A transition from x = 0 to 10 over 11 frames (1 cm per frame); the clip moves 2 cm in the
  // frame before the start key (from −2) and 3 cm in the frame after the end key (to 13).
  const JointPositions q = along_x({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  const JointPositions before = along_x({-2}), after = along_x({13});
  const JointPositions m = match_key_velocities(q, before.row(0), after.row(0));
  EXPECT_EQ(m(0, 0), 0.0f);   // the keys, unchanged
  EXPECT_EQ(m(10, 0), 10.0f);
  EXPECT_NEAR(m(1, 0) - m(0, 0), 2.0f, kTol);   // the step before the start key continues
  EXPECT_NEAR(m(10, 0) - m(9, 0), 3.0f, kTol);  // and the step after the end key
  EXPECT_TRUE(m.col(1).isZero() && m.col(2).isZero());  // no change where the velocity already matched
  // So the spliced sequence has no change of velocity at either key.
  JointPositions spliced(13, 3);
  spliced << before, m, after;
  EXPECT_NEAR(velocity_change(spliced, 1), 0.0f, kTol);
  EXPECT_NEAR(velocity_change(spliced, 11), 0.0f, kTol);
  // Without a frame on a side, that side is left as it was.
  const JointPositions start_only = match_key_velocities(q, before.row(0), Eigen::RowVectorXf());
  EXPECT_NEAR(start_only(1, 0) - start_only(0, 0), 2.0f, kTol);
  EXPECT_NEAR(start_only(10, 0) - start_only(9, 0), 1.0f, kTol);
  // One frame between the keys (0, 1, 2): the first step should grow by d0 = 2 − 1 = 1, the last
  // by d1 = (13 − 2) − 1 = 10; the middle frame moves by the mean of +d0 and −d1.
  const JointPositions three = match_key_velocities(along_x({0, 1, 2}), before.row(0), after.row(0));
  EXPECT_NEAR(three(1, 0), 1.0f + 0.5f * (1.0f - 10.0f), kTol);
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
  ExportOptions plain;
  plain.splice = true;
  ExportOptions matched = plain;
  matched.match_velocity = true;
  for (Method m : {Method::kInter, Method::kArtnPlus}) {
    auto a = export_clip(*rig, *t, m, plain), b = export_clip(*rig, *t, m, matched);
    ASSERT_TRUE(a.is_ok() && b.is_ok());
    ASSERT_TRUE(a->jump_measured && b->jump_measured);
    // Unmatched, the hands' velocity changes more at the keys than anywhere else in the clip.
    EXPECT_GT(a->jump_at_keys_cm, a->jump_elsewhere_cm) << method_name(m);
    // Matched, no more than elsewhere: the spliced clip plays without a jump.
    EXPECT_LE(b->jump_at_keys_cm, b->jump_elsewhere_cm) << method_name(m);
    EXPECT_LT(b->jump_at_keys_cm, 0.5 * a->jump_at_keys_cm) << method_name(m);
    // The keys stay the clip's, bit for bit.
    EXPECT_TRUE(b->out.channels.row(start) == rig->clip.channels.row(start));
    EXPECT_TRUE(b->out.channels.row(end) == rig->clip.channels.row(end));
    EXPECT_GT(b->match_offset_cm, 0.0);
  }
}

}  // namespace
}  // namespace inbetween
