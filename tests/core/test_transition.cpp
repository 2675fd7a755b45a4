// Transitions: ARTN+ tail interpolation by hand, keys of a window, and a model file round trip
// that drives the generator (a freshly initialised network: shapes and plumbing, not quality).
#include <gtest/gtest.h>

#include "core/io/model_file.hpp"
#include "core/motion/synthetic.hpp"
#include "core/transition.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr float kExactTol = 1e-5f;

TEST(ArtnPlus, TailInterpolatesFromIndexFrameToTargetByHand) {
  JointPositions artn(5, 3);
  artn << 0, 0, 0, 1, 0, 0, 2, 0, 0, 9, 9, 9, 9, 9, 9;
  Eigen::RowVectorXf last(3);
  last << 4, 2, 0;
  const JointPositions plus = artn_plus_from_artn(artn, last, 3);  // keep frames 1..3
  EXPECT_TRUE(plus.topRows(3).isApprox(artn.topRows(3)));
  EXPECT_NEAR(plus(3, 0), 3.0f, kExactTol);  // halfway from (2,0,0) to (4,2,0)
  EXPECT_NEAR(plus(3, 1), 1.0f, kExactTol);
  EXPECT_EQ(plus.row(4), last);  // x_f reached exactly
  EXPECT_EQ(artn_plus_from_artn(artn, last, 5), artn);  // index = f: pure ARTN
}

// The blended hand-over by hand: ARTN moves +1 cm/frame along X through frame 5 (index), then
// the hard switch heads for x_f = (5, 0, 0) at 0 cm/frame — a velocity change of 1 cm/frame at
// the index. Blending over the whole tail (W = f − index = 4 frames): frame index + k is
// (1 − s) ARTN + s · linear with s = smoothstep(k / 4): k = 2 gives s = 0.5.
TEST(ArtnPlus, BlendedHandOverIsSmoothAndKeepsTheKeys) {
  constexpr int f = 9, index = 5;
  JointPositions artn(f, 3);
  for (int t = 0; t < f; ++t) artn.row(t) << static_cast<float>(t), 0, 0;  // 0 … 8 cm
  Eigen::RowVectorXf last(3);
  last << 4, 0, 0;  // the tail from ARTN's frame 5 (x = 4) stays at 4
  const JointPositions hard = artn_plus_from_artn(artn, last, index);
  const JointPositions blended = artn_plus_from_artn(artn, last, index, 1.0);
  EXPECT_EQ(artn_plus_from_artn(artn, last, index, 0.0), hard);  // blend 0 is the hard switch
  EXPECT_EQ(blended.topRows(index), artn.topRows(index));        // frames 1 … index are ARTN's
  EXPECT_EQ(blended.row(f - 1), last);                           // x_f exactly
  EXPECT_NEAR(blended(index - 1 + 2, 0), 0.5f * 6 + 0.5f * 4, kExactTol);  // s = 0.5 at k = 2
  // Velocity change at the index (row index − 1): hard |(4 − 4) − (4 − 3)| = 1; blended: the
  // next frame is (1 − s(1/4)) · 5 + s(1/4) · 4 = 5 − 0.15625, so |0.84375 − 1| = 0.15625.
  auto dv = [&](const JointPositions& p) { return std::abs((p(index, 0) - p(index - 1, 0)) - (p(index - 1, 0) - p(index - 2, 0))); };
  EXPECT_NEAR(dv(hard), 1.0f, kExactTol);
  EXPECT_NEAR(dv(blended), 0.15625f, kExactTol);
  // A window shorter than the tail: blend 0.5 reaches the linear frames after W = 2 frames.
  const JointPositions half = artn_plus_from_artn(artn, last, index, 0.5);
  EXPECT_EQ(half.row(index - 1 + 2), hard.row(index - 1 + 2));
  EXPECT_EQ(half.row(f - 1), last);
}

TEST(Transition, KeysOfWindow) {
  JointPositions w(3, 6);
  w << 0, 0, 0, 0, 1, 0, 2, 0, 1, 2, 1, 1, 5, 5, 5, 5, 6, 5;
  const TransitionKeys k = keys_of(w);
  EXPECT_EQ(k.frames, 3);
  EXPECT_TRUE(k.root_velocity.isApprox(Eigen::Vector3f(2, 0, 1)));
  EXPECT_EQ(k.last, w.row(2));
}

Model small_model() {
  const Skeleton s = synthetic_skeleton();
  ModelInfo info;
  info.style = "test";
  info.frames = 12;
  info.profile = *profile_from_skeleton(s, cmu_aclstm_22_names().joint_names, "cmu-aclstm-22");
  info.normalizer.mean = Eigen::RowVectorXf::Zero(66);
  info.normalizer.std = Eigen::RowVectorXf::Constant(66, 10.0f);
  info.artn_plus_index = 9;
  Model m{info, nn::Artn<float>(nn::ArtnShape{66, 16, 16, 12, 8})};
  m.net.init(7);
  return m;
}

TEST(ModelFile, RoundTripKeepsWeightsAndFields) {
  const Model m = small_model();
  const auto path = test::scratch_dir("model-file") / "m.safetensors";
  ASSERT_TRUE(save_model(path, m));
  auto back = load_model(path);
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back->info.artn_plus_index, 9);
  EXPECT_EQ(back->info.profile.parents, m.info.profile.parents);
  EXPECT_TRUE(back->info.profile.rest_offsets_cm.isApprox(m.info.profile.rest_offsets_cm));
  EXPECT_EQ(back->net.params().values(), m.net.params().values());
}

TEST(ModelFile, HalfPrecisionOutputsStayWithinTolerance) {
  // fp16 weights of this small random network drift a few 1e-3 (normalized) over 12 free-running
  // steps; shipped models are stored as fp16 only when `inbetween convert` measures ≤ 1e-3.
  constexpr float kHalfTolNormalized = 1e-2f;
  const Model m = small_model();
  const auto path = test::scratch_dir("model-fp16") / "m16.safetensors";
  ASSERT_TRUE(save_model(path, m, DType::kF16));
  // The file really holds fp16 weights (2 bytes each), fp32 only for the normalizer and profile.
  auto stored = read_safetensors(path);
  ASSERT_TRUE(stored) << stored.message();
  size_t half_tensors = 0;
  for (const auto& [name, tensor] : stored->tensors) {
    const bool network = name.rfind("norm.", 0) != 0 && name.rfind("profile.", 0) != 0;
    EXPECT_EQ(dtype_name(tensor.dtype), network ? "F16" : "F32") << name;
    half_tensors += network && tensor.dtype == DType::kF16;
  }
  EXPECT_EQ(half_tensors, m.net.params().tensors().size());
  EXPECT_EQ(stored->metadata.at("weights_dtype"), "F16");
  auto half = load_model(path);
  ASSERT_TRUE(half) << half.message();
  const Clip clip = synthetic_clip(40);
  auto map = map_profile(clip.skeleton, m.info.profile, "synthetic");
  const JointPositions w = select_joints(forward_kinematics(clip), *map).topRows(12);
  TransitionGenerator a(m), b(*half);
  const Transition ta = a.generate(keys_of(w)), tb = b.generate(keys_of(w));
  const Normalizer& z = m.info.normalizer;
  const float diff_normalized =
      (z.normalize(to_features(ta.artn)) - z.normalize(to_features(tb.artn))).cwiseAbs().maxCoeff();
  EXPECT_LT(diff_normalized, kHalfTolNormalized);
}

TEST(ModelFile, TruncatedAndInconsistentFilesAreErrors) {
  const Model m = small_model();
  const auto dir = test::scratch_dir("model-bad");
  ASSERT_TRUE(save_model(dir / "m.safetensors", m));
  auto d = read_safetensors(dir / "m.safetensors");
  ASSERT_TRUE(d);
  {
    TensorDict bad = *d;
    bad.metadata["frames"] = "two";
    auto r = model_from_tensors(bad, "bad.safetensors");
    ASSERT_FALSE(r);
    EXPECT_NE(r.message().find("frames"), std::string::npos) << r.message();
  }
  {
    TensorDict bad = *d;
    bad.tensors.erase("lstm.weight_hh");
    auto r = model_from_tensors(bad, "bad.safetensors");
    ASSERT_FALSE(r);
    EXPECT_NE(r.message().find("lstm.weight_hh"), std::string::npos) << r.message();
  }
  {
    TensorDict bad = *d;
    bad.metadata["artn_plus_index"] = "3";  // below f/2 = 6
    EXPECT_FALSE(model_from_tensors(bad, "bad.safetensors"));
  }
  std::filesystem::resize_file(dir / "m.safetensors", 100);
  auto r = load_model(dir / "m.safetensors");
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("m.safetensors"), std::string::npos) << r.message();
}

TEST(Transition, GeneratorKeepsKeysAndShapes) {
  const Model m = small_model();
  const Clip clip = synthetic_clip(40);
  auto map = map_profile(clip.skeleton, m.info.profile, "synthetic");
  const JointPositions w = select_joints(forward_kinematics(clip), *map).topRows(12);
  TransitionGenerator gen(m);
  const Transition t = gen.generate(keys_of(w));
  ASSERT_EQ(t.artn.rows(), 12);
  EXPECT_EQ(t.index, 9);
  EXPECT_LT((t.artn.row(0) - w.row(0)).cwiseAbs().maxCoeff(), 1e-3f);  // x_1 kept
  EXPECT_LT((t.artn_plus.row(11) - w.row(11)).cwiseAbs().maxCoeff(), 1e-4f);  // ARTN+ reaches x_f
  EXPECT_LT((t.inter.row(11) - w.row(11)).cwiseAbs().maxCoeff(), 1e-4f);
}

}  // namespace
}  // namespace inbetween
