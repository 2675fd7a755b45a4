// The generalizing recipe: left/right mirroring, canonical facing, the three-part file split, the
// recipe in the model file, and generation with it (residual mode at zero decoder = INTER, and
// the same motion whatever the heading of the keys).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/motion/body_frame.hpp"
#include "core/data/dataset.hpp"
#include "core/data/features.hpp"
#include "core/inter.hpp"
#include "core/io/model_file.hpp"
#include "core/io/safetensors.hpp"
#include "core/motion/synthetic.hpp"
#include "core/transition.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr float kExactTol = 1e-5f;     // cm, arithmetic on values of a few hundred cm
constexpr float kHeadingTol = 2e-3f;   // cm, float turn there and back through the network

JointProfile synthetic_profile() {
  return *profile_from_skeleton(synthetic_skeleton(), cmu_aclstm_22_names().joint_names, "cmu-aclstm-22");
}

// Frames of the synthetic clip reduced to the 22 profile joints, (frames, 66) cm.
JointPositions synthetic_positions(int frames) {
  const Clip c = synthetic_clip(frames);
  const ProfileMapping m = *map_profile(c.skeleton, synthetic_profile(), "synthetic");
  return select_joints(forward_kinematics(c), m);
}

TEST(Mirror, PartnersByName) {
  const JointProfile p = cmu_aclstm_22_names();
  auto m = mirror_map(p);
  ASSERT_TRUE(m) << m.message();
  auto at = [&](const std::string& n) {
    for (int j = 0; j < p.joint_count(); ++j)
      if (p.joint_names[j] == n) return j;
    return -1;
  };
  EXPECT_EQ((*m)[at("rHand")], at("lHand"));
  EXPECT_EQ((*m)[at("lFoot_end")], at("rFoot_end"));
  EXPECT_EQ((*m)[at("hip")], at("hip"));
  EXPECT_EQ((*m)[at("head")], at("head"));
  JointProfile broken = p;
  broken.joint_names[at("lHand")] = "lPalm";
  auto bad = mirror_map(broken);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("rHand"), std::string::npos) << bad.message();
}

TEST(Mirror, NegatesXSwapsSidesAndTwiceIsIdentity) {
  JointPositions p(1, 9);  // joints: centre, right, left
  p << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  const std::vector<int> map = {0, 2, 1};
  const JointPositions m = mirror_positions(p, map);
  JointPositions expected(1, 9);
  expected << -1, 2, 3, -7, 8, 9, -4, 5, 6;
  EXPECT_EQ(m, expected);
  EXPECT_EQ(mirror_positions(m, map), p);
  const JointPositions real = synthetic_positions(20);
  const std::vector<int> real_map = *mirror_map(synthetic_profile());
  EXPECT_EQ(mirror_positions(mirror_positions(real, real_map), real_map), real);
}

TEST(Facing, TurnsAcrossOntoXAndBack) {
  const JointPositions pose = synthetic_positions(1);
  const AcrossPairs pairs = across_pairs(synthetic_profile());
  ASSERT_EQ(pairs.right_left.size(), 2u);  // thighs and shoulders
  for (float deg : {0.0f, 37.0f, 90.0f, 181.0f, -120.0f}) {
    const float a = deg * 3.14159265f / 180.0f;
    const JointPositions turned = turn(pose, {std::cos(a), std::sin(a)});
    const VerticalTurn r = facing_turn(turned.row(0), pairs);
    const JointPositions canonical = turn(turned, r);
    // Across vector on +X (z component 0, x positive), the same canonical pose from every heading.
    double ax = 0, az = 0;
    for (auto [rj, lj] : pairs.right_left) {
      ax += canonical(0, 3 * lj) - canonical(0, 3 * rj);
      az += canonical(0, 3 * lj + 2) - canonical(0, 3 * rj + 2);
    }
    EXPECT_GT(ax, 0) << deg;
    EXPECT_NEAR(az, 0, kExactTol) << deg;
    const JointPositions reference = turn(pose, facing_turn(pose.row(0), pairs));
    EXPECT_TRUE(canonical.isApprox(reference, 1e-5f)) << deg;
    EXPECT_TRUE(turn(canonical, r.inverse()).isApprox(turned, 1e-5f)) << deg;
  }
  // No across vector: identity.
  const VerticalTurn none = facing_turn(Eigen::RowVectorXf::Zero(66), pairs);
  EXPECT_EQ(none.c, 1.0f);
  EXPECT_EQ(none.s, 0.0f);
}

MotionClip ramp_clip(int frames) {
  MotionClip c;
  c.source = "ramp" + std::to_string(frames) + ".bvh";
  c.positions.resize(frames, 6);
  for (int t = 0; t < frames; ++t) c.positions.row(t) << t, 0, 0, t, 1, 0;
  return c;
}

TEST(Dataset, ThreePartFileSplitSharesNoClip) {
  DatasetOptions o;
  o.split = SplitMode::kFile;
  o.validation_clips = 1;
  std::vector<MotionClip> clips;
  for (int i = 0; i < 7; ++i) clips.push_back(ramp_clip(300 + 50 * i));
  const Dataset d = make_dataset(clips, o);
  ASSERT_FALSE(d.test.empty());
  ASSERT_FALSE(d.validation.empty());
  std::set<int> train, validation, test;
  for (auto w : d.train) train.insert(w.clip);
  for (auto w : d.validation) validation.insert(w.clip);
  for (auto w : d.test) test.insert(w.clip);
  EXPECT_EQ(validation.size(), 1u);
  for (int c : validation) EXPECT_EQ(train.count(c) + test.count(c), 0u) << c;
  EXPECT_EQ(train.size() + validation.size() + test.size(), clips.size());
  // The test clips are those of the two-part split: adding validation does not move them.
  o.validation_clips = 0;
  const Dataset two = make_dataset(clips, o);
  EXPECT_EQ(clip_names(two, two.test), clip_names(d, d.test));
  EXPECT_TRUE(two.validation.empty());
  EXPECT_EQ(&two.validation_or_test(), &two.test);
  // Needs a file split.
  DatasetOptions window;
  window.validation_clips = 1;
  EXPECT_FALSE(validate(window));
}

TEST(Dataset, NamedClipsByFileOrFolderAndFile) {
  MotionClip a = ramp_clip(300), b = ramp_clip(300), c = ramp_clip(400), e = ramp_clip(500);
  a.source = "data/martial/04.bvh";
  b.source = "data/indian/04.bvh";
  c.source = "data/indian/06.bvh";
  e.source = "data/indian/07.bvh";
  EXPECT_TRUE(clip_is_named(a, "04.bvh"));
  EXPECT_TRUE(clip_is_named(a, "martial/04.bvh"));
  EXPECT_FALSE(clip_is_named(a, "indian/04.bvh"));
  EXPECT_FALSE(clip_is_named(a, "4.bvh"));
  DatasetOptions o;
  o.split = SplitMode::kFile;
  o.test_clip = "04.bvh";
  auto ambiguous = check_named_clips({a, b, c, e}, o);
  ASSERT_FALSE(ambiguous);
  EXPECT_NE(ambiguous.message().find("indian/04.bvh"), std::string::npos) << ambiguous.message();
  o.test_clip = "indian/04.bvh";
  o.validation_clip = "06.bvh";
  ASSERT_TRUE(check_named_clips({a, b, c, e}, o));
  const Dataset d = make_dataset({a, b, c, e}, o);
  for (const Window& w : d.test) EXPECT_EQ(w.clip, 1);
  for (const Window& w : d.validation) EXPECT_EQ(w.clip, 2);
  for (const Window& w : d.train) EXPECT_TRUE(w.clip == 0 || w.clip == 3);
  // A named test clip with a drawn validation clip: validation is another clip, never the test one.
  DatasetOptions drawn;
  drawn.split = SplitMode::kFile;
  drawn.test_clip = "indian/04.bvh";
  drawn.validation_clips = 1;
  const Dataset dv = make_dataset({a, b, c, e}, drawn);
  ASSERT_FALSE(dv.validation.empty());
  for (const Window& w : dv.validation) EXPECT_NE(w.clip, 1);
  for (const Window& w : dv.test) EXPECT_EQ(w.clip, 1);
  o.validation_clip = "indian/04.bvh";
  EXPECT_FALSE(check_named_clips({a, b, c, e}, o));
}

TEST(Dataset, MirroringDoublesTrainingWindowsOnly) {
  DatasetOptions o;
  o.split = SplitMode::kFile;
  o.validation_clips = 1;
  o.augment = false;
  o.mirror_map = {1, 0};
  std::vector<MotionClip> clips;
  for (int i = 0; i < 5; ++i) clips.push_back(ramp_clip(300 + 50 * i));
  const Dataset d = make_dataset(clips, o);
  ASSERT_EQ(d.augmented.size(), 2 * d.train.size());
  int mirrored = 0;
  for (auto w : d.augmented) mirrored += w.mirrored;
  EXPECT_EQ(mirrored, static_cast<int>(d.train.size()));
  for (auto w : d.test) EXPECT_FALSE(w.mirrored);
  for (auto w : d.validation) EXPECT_FALSE(w.mirrored);
  // A mirrored window: joints swapped, x negated.
  Window w = d.train.back();  // starts past frame 0, so x ≠ 0
  w.mirrored = true;
  const JointPositions p = window_positions(d, w), q = window_positions(d, d.train.back());
  ASSERT_NE(q(0, 3), 0.0f);
  EXPECT_EQ(p(0, 0), -q(0, 3));
  EXPECT_EQ(p(0, 4), q(0, 1));
}

TEST(Dataset, TimeWarpAddsWarpedTrainingClipsOnly) {
  // A 101-frame ramp (x = frame) played 1.25× as fast: floor(100 / 1.25) + 1 = 81 frames, frame
  // k at source frame 1.25 k; 0.8× as fast: floor(100 / 0.8) + 1 = 126 frames, frame k at 0.8 k.
  MotionClip ramp = ramp_clip(101);
  ramp.fps = 120;
  const MotionClip fast = time_warped(ramp, 1.25), slow = time_warped(ramp, 0.8);
  ASSERT_EQ(fast.frame_count(), 81);
  ASSERT_EQ(slow.frame_count(), 126);
  EXPECT_NEAR(fast.positions(4, 0), 5.0f, 1e-5f);
  EXPECT_NEAR(slow.positions(5, 0), 4.0f, 1e-5f);
  EXPECT_NEAR(slow.positions(3, 0), 2.4f, 1e-5f);
  EXPECT_DOUBLE_EQ(fast.fps, 120);
  EXPECT_EQ(fast.source, "ramp101.bvh@1.25x");

  DatasetOptions o;
  o.split = SplitMode::kFile;
  o.validation_clips = 1;
  o.augment = false;
  std::vector<MotionClip> clips;
  for (int i = 0; i < 5; ++i) clips.push_back(ramp_clip(300 + 50 * i));
  const Dataset plain = make_dataset(clips, o);
  o.time_warps = {0.8, 1.25};
  const Dataset d = make_dataset(clips, o);
  EXPECT_EQ(d.validation.size(), plain.validation.size());
  EXPECT_EQ(d.test.size(), plain.test.size());
  std::set<int> train_clips;
  for (auto w : plain.train) train_clips.insert(w.clip);
  // Each training clip comes twice more; its warped windows are counted by hand from its length.
  ASSERT_EQ(d.clips.size(), clips.size() + 2 * train_clips.size());
  size_t expected = plain.train.size();
  for (double speed : {0.8, 1.25})
    for (int c : train_clips) expected += all_windows({time_warped(clips[c], speed)}, o.frames, o.stride).size();
  EXPECT_EQ(d.train.size(), expected);
  EXPECT_EQ(d.augmented.size(), d.train.size());
  for (auto w : d.validation) EXPECT_LT(w.clip, static_cast<int>(clips.size()));
  for (auto w : d.test) EXPECT_LT(w.clip, static_cast<int>(clips.size()));
  EXPECT_NE(fingerprint(d.clips, o), fingerprint(plain.clips, plain.options));

  o.time_warps = {1.0};
  EXPECT_FALSE(validate(o));
  o.time_warps = {5.0};
  EXPECT_FALSE(validate(o));
}

TEST(Recipe, JsonRoundTripAndErrorsNameTheField) {
  const Recipe r = Recipe::generalizing();
  auto back = recipe_from_json(recipe_json(r), "r");
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(*back, r);
  EXPECT_EQ(*recipe_from_json(Json::object(), "r"), Recipe::paper());
  Json bad = recipe_json(r);
  bad.set("loss", "cm");
  auto e = recipe_from_json(bad, "where");
  ASSERT_FALSE(e);
  EXPECT_NE(e.message().find("where"), std::string::npos);
  EXPECT_NE(e.message().find("cm"), std::string::npos);
  Json bad_wd = recipe_json(r);
  bad_wd.set("weight_decay", -1);
  EXPECT_FALSE(recipe_from_json(bad_wd, "w"));
  Json bad_bool = recipe_json(r);
  bad_bool.set("mirror", 1);
  auto eb = recipe_from_json(bad_bool, "w");
  ASSERT_FALSE(eb);
  EXPECT_NE(eb.message().find("mirror"), std::string::npos);
  Recipe warped = r;
  warped.time_warp = {0.8, 1.25};
  auto wb = recipe_from_json(recipe_json(warped), "r");
  ASSERT_TRUE(wb) << wb.message();
  EXPECT_EQ(wb->time_warp, warped.time_warp);
  EXPECT_FALSE(recipe_json(r).find("time_warp"));  // files without it read as before
  EXPECT_TRUE(r.pin_root);
  EXPECT_TRUE(recipe_json(r).find("pin_root"));
  EXPECT_FALSE(recipe_json(Recipe::paper()).find("pin_root"));
  Recipe unpinned = r;
  unpinned.pin_root = false;
  EXPECT_EQ(*recipe_from_json(recipe_json(unpinned), "r"), unpinned);
  Json bad_pin = recipe_json(r);
  bad_pin.set("pin_root", "yes");
  auto ep = recipe_from_json(bad_pin, "w");
  ASSERT_FALSE(ep);
  EXPECT_NE(ep.message().find("pin_root"), std::string::npos);
  Json bad_warp = recipe_json(warped);
  Json one = Json::array();
  one.push_back(1.0);
  bad_warp.set("time_warp", one);
  auto ew = recipe_from_json(bad_warp, "w");
  ASSERT_FALSE(ew);
  EXPECT_NE(ew.message().find("time_warp"), std::string::npos);
}

Model small_model(const Recipe& recipe, int frames = 12) {
  ModelInfo info;
  info.style = "test";
  info.frames = frames;
  info.profile = synthetic_profile();
  info.normalizer.mean = Eigen::RowVectorXf::Zero(66);
  info.normalizer.std = Eigen::RowVectorXf::LinSpaced(66, 2.0f, 12.0f);
  info.recipe = recipe;
  Model m{info, nn::Artn<float>(nn::ArtnShape{66, 16, 16, 12, 8})};
  m.net.init(7);
  return m;
}

TEST(ModelFile, RecipeIsReadBackAndOldFilesArePaper) {
  const Model m = small_model(Recipe::generalizing());
  const auto dir = test::scratch_dir("recipe-model");
  ASSERT_TRUE(save_model(dir / "m.safetensors", m));
  auto back = load_model(dir / "m.safetensors");
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back->info.recipe, Recipe::generalizing());
  // A file written before the recipe existed reads as the paper's recipe.
  auto tensors = model_to_tensors(m);
  ASSERT_TRUE(tensors);
  tensors->metadata.erase("recipe");
  auto old = model_from_tensors(*tensors, "old.safetensors");
  ASSERT_TRUE(old) << old.message();
  EXPECT_EQ(old->info.recipe, Recipe::paper());
  // A malformed recipe names the file and the field.
  tensors->metadata["recipe"] = "{\"residual\": \"yes\"}";
  auto bad = model_from_tensors(*tensors, "bad.safetensors");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("bad.safetensors"), std::string::npos) << bad.message();
  EXPECT_NE(bad.message().find("residual"), std::string::npos) << bad.message();
  tensors->metadata["recipe"] = "{not json";
  EXPECT_FALSE(model_from_tensors(*tensors, "bad.safetensors"));
}

// Features of positions without the root velocity of frame 1 (the one frame a residual network
// does not take from INTER: its velocity is the given g_2).
FeatureMatrix features_after_first(const JointPositions& p) { return to_features(p).bottomRows(p.rows() - 1); }

TEST(Generation, ResidualWithZeroDecoderIsInterExactly) {
  const JointPositions motion = synthetic_positions(40);
  for (bool canonical : {false, true}) {
    Recipe r = Recipe::generalizing();
    r.canonical_facing = canonical;
    // The network's own output: frame 2 follows g_2, so with the root pinned to x_f the later
    // velocities differ from INTER's (tested below).
    r.pin_root = false;
    Model m = small_model(r);
    m.net.params().matrix(m.net.ids().d1_2_w).setZero();
    m.net.params().vector(m.net.ids().d1_2_b).setZero();
    TransitionGenerator gen(m);
    const TransitionKeys k = keys_of(motion.middleRows(5, 12));
    const Transition t = gen.generate(k);
    const FeatureMatrix artn = features_after_first(t.artn), inter = features_after_first(t.inter);
    EXPECT_LT((artn - inter).cwiseAbs().maxCoeff(), kHeadingTol) << "canonical " << canonical;
    // Frame 2 follows the given g_2.
    EXPECT_TRUE((t.artn.row(1).head<3>() - t.artn.row(0).head<3>()).transpose().isApprox(k.root_velocity, 1e-4f));
  }
}

TEST(Generation, PinRootPathEndsAtTheLastRootAndKeepsEachPose) {
  const JointPositions motion = synthetic_positions(30).middleRows(3, 20);
  Eigen::RowVectorXf last = motion.row(19);
  last.head<3>() += Eigen::RowVector3f(12.0f, -3.0f, 40.0f);  // the root's miss: 12, −3, 40 cm
  JointPositions pinned = motion;
  pin_root_path(pinned, last);
  EXPECT_LT((pinned.row(19).head<3>() - last.head<3>()).cwiseAbs().maxCoeff(), kExactTol);
  EXPECT_EQ(pinned.topRows(2), motion.topRows(2));  // x_1 and x_2 = x_1 + g_2 stay
  for (int t = 0; t < 20; ++t) {
    // Every joint moves with the root: the pose relative to it is the network's.
    const Eigen::RowVector3f shift = pinned.row(t).head<3>() - motion.row(t).head<3>();
    for (int j = 0; j < 66; j += 3)
      EXPECT_LT((pinned.row(t).segment<3>(j) - motion.row(t).segment<3>(j) - shift).cwiseAbs().maxCoeff(), kExactTol);
    // Linearly in time from frame 2 on: (t − 2)/(f − 2) of the miss at 1-based frame t = row + 1.
    const float share = std::max(0, t - 1) / 18.0f;
    EXPECT_LT((shift - Eigen::RowVector3f(12.0f, -3.0f, 40.0f) * share).cwiseAbs().maxCoeff(), kExactTol) << t;
  }
  // A path already ending at x_f's root is left as it is.
  JointPositions already = motion;
  pin_root_path(already, motion.row(19));
  EXPECT_EQ(already, motion);
}

TEST(Generation, PinnedRecipeEndsArtnAtTheLastRoot) {
  const TransitionKeys k = keys_of(synthetic_positions(40).middleRows(8, 12));
  Recipe free_path = Recipe::generalizing();
  free_path.pin_root = false;
  Model mf = small_model(free_path), mp = small_model(Recipe::generalizing());
  // A decoder bias that drifts the root (the residual network starts at INTER, which nearly ends there).
  for (Model* m : {&mf, &mp}) m->net.params().vector(m->net.ids().d1_2_b).setConstant(0.3f);
  const Transition tf = TransitionGenerator(mf).generate(k), tp = TransitionGenerator(mp).generate(k);
  // The free network misses x_f's root; pinned, ARTN ends on it, the same network otherwise.
  EXPECT_GT((tf.artn.row(11).head<3>() - k.last.head<3>()).norm(), 5.0f);
  EXPECT_LT((tp.artn.row(11).head<3>() - k.last.head<3>()).cwiseAbs().maxCoeff(), 1e-3f);
  JointPositions bent = tf.artn;
  pin_root_path(bent, k.last);
  EXPECT_LT((tp.artn - bent).cwiseAbs().maxCoeff(), 1e-3f);
  // Frame 2 still follows the given g_2.
  EXPECT_TRUE((tp.artn.row(1).head<3>() - tp.artn.row(0).head<3>()).transpose().isApprox(k.root_velocity, 1e-4f));
}

TEST(Generation, CanonicalFacingIgnoresTheHeadingOfTheKeys) {
  const Model m = small_model(Recipe::generalizing());
  TransitionGenerator gen(m);
  const TransitionKeys k = keys_of(synthetic_positions(40).middleRows(10, 12));
  const Transition base = gen.generate(k);
  const VerticalTurn r{std::cos(1.1f), std::sin(1.1f)};
  TransitionKeys turned = k;
  turned.first = turn(k.first, r);
  turned.last = turn(k.last, r);
  turned.root_velocity = r.apply(k.root_velocity);
  const Transition t = gen.generate(turned);
  EXPECT_LT((t.artn - turn(base.artn, r)).cwiseAbs().maxCoeff(), kHeadingTol);
  // Without canonical facing the same network does depend on the heading.
  Recipe given = Recipe::generalizing();
  given.canonical_facing = false;
  const Model mg = small_model(given);
  TransitionGenerator gg(mg);
  EXPECT_GT((gg.generate(turned).artn - turn(gg.generate(k).artn, r)).cwiseAbs().maxCoeff(), 10 * kHeadingTol);
}

}  // namespace
}  // namespace inbetween
