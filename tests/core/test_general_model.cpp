// The general model's pieces (README "The general model"): the take split, variable-length cuts
// and their inputs, the model file's new fields (and their absence in older files), Algorithm 1's
// index per length, variable-length training that resumes exactly, and any-rig datasets that see
// what `generate` sees.
#include <gtest/gtest.h>

#include <limits>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>

#include "core/data/any_rig_clips.hpp"
#include "core/motion/bvh.hpp"
#include "core/transition.hpp"
#include "core/slerp.hpp"
#include "core/clip_transition.hpp"
#include "core/data/dataset.hpp"
#include "core/motion/synthetic.hpp"
#include "core/train/sampled_sequences.hpp"
#include "core/train/sequence_set.hpp"
#include "core/train/trainer.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

MotionClip named_clip(const std::string& source, int frames) {
  MotionClip c;
  c.source = source;
  c.fps = 30;
  c.positions.resize(frames, 6);
  for (int t = 0; t < frames; ++t) c.positions.row(t) << t, 0, 0, t, 1, 0;
  return c;
}

// The synthetic walk of core/motion/synthetic.hpp as the profile's clip at 120 fps, and the
// profile with its rest offsets.
std::pair<MotionClip, JointProfile> synthetic_profile_clip(int frames) {
  const Clip clip = synthetic_clip(frames);
  JointProfile profile = *profile_from_skeleton(clip.skeleton, cmu_aclstm_22_names().joint_names, "cmu-aclstm-22");
  MotionClip mc;
  mc.source = "synthetic";
  mc.fps = 120;
  mc.positions = select_joints(forward_kinematics(clip), *map_profile(clip.skeleton, profile, "synthetic"));
  return {mc, profile};
}

TEST(TakeSplit, GroupsAreNamesWithoutTheirTakeNumberElseTheFolder) {
  EXPECT_EQ(take_group("/d/bandai/dataset-2_walk_active_001.bvh"), "bandai/dataset-2_walk_active");
  EXPECT_EQ(take_group("/d/bandai/dataset-2_walk-turn-left_normal_17.bvh"), "bandai/dataset-2_walk-turn-left_normal");
  EXPECT_EQ(take_group("../cmu/martial/08.bvh"), "martial");
  EXPECT_EQ(take_group("x/walk_.bvh"), "x");    // nothing after the underscore
  EXPECT_EQ(take_group("x/walk_a1.bvh"), "x");  // not a take number
  EXPECT_EQ(clip_name_list("a,b,,c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(clip_name_list("").empty());
}

TEST(TakeSplit, OneTestAndOneValidationTakePerGroupNamedClipsFirst) {
  std::vector<MotionClip> clips;
  for (int k = 1; k <= 5; ++k) clips.push_back(named_clip("b/walk_normal_00" + std::to_string(k) + ".bvh", 40));
  for (int k = 1; k <= 4; ++k) clips.push_back(named_clip("b/run_normal_00" + std::to_string(k) + ".bvh", 40));
  clips.push_back(named_clip("b/wave_normal_001.bvh", 40));  // a group of one: training only
  clips.push_back(named_clip("b/wave_normal_002.bvh", 40));
  for (int k = 3; k <= 9; ++k) clips.push_back(named_clip("m/0" + std::to_string(k) + ".bvh", 40));
  DatasetOptions o;
  o.frames = 10;
  o.stride = 10;
  o.split = SplitMode::kTake;
  o.test_clip = "m/08.bvh";
  o.validation_clip = "m/09.bvh";
  ASSERT_TRUE(validate(o));
  ASSERT_TRUE(check_named_clips(clips, o));
  const Dataset d = make_dataset(clips, o);
  std::map<std::string, std::set<int>> test_of, val_of;
  std::set<int> train_clips;
  for (const Window& w : d.test) test_of[take_group(d.clips[w.clip].source)].insert(w.clip);
  for (const Window& w : d.validation) val_of[take_group(d.clips[w.clip].source)].insert(w.clip);
  for (const Window& w : d.train) train_clips.insert(w.clip);
  for (const std::string g : {"b/walk_normal", "b/run_normal", "m"}) {
    EXPECT_EQ(test_of[g].size(), 1u) << g;
    EXPECT_EQ(val_of[g].size(), 1u) << g;
  }
  EXPECT_EQ(test_of.count("b/wave_normal"), 0u);
  EXPECT_EQ(val_of.count("b/wave_normal"), 0u);
  EXPECT_EQ(*test_of["m"].begin(), 16);  // m/08.bvh (clips 11 … 17 are m/03 … m/09), as named
  EXPECT_EQ(*val_of["m"].begin(), 17);   // m/09.bvh
  for (const auto& [g, s] : test_of) EXPECT_EQ(train_clips.count(*s.begin()), 0u) << g;
  for (const auto& [g, s] : val_of) {
    EXPECT_EQ(train_clips.count(*s.begin()), 0u) << g;
    EXPECT_NE(*s.begin(), *test_of[g].begin()) << g;
  }
  EXPECT_EQ(d.train.size() + d.validation.size() + d.test.size(), all_windows(clips, 10, 10).size());
  // The same seed draws the same takes; two names of one group are refused.
  const Dataset again = make_dataset(clips, o);
  EXPECT_EQ(again.test.size(), d.test.size());
  EXPECT_EQ(again.test.front().clip, d.test.front().clip);
  o.test_clip = "m/08.bvh,m/07.bvh";
  auto refused = check_named_clips(clips, o);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.message().find("take group m"), std::string::npos) << refused.message();
  o.split = SplitMode::kFile;
  EXPECT_FALSE(validate(o));  // lists need the take split
}

TEST(Cuts, DrawnLengthsAndOffsetsStayInsideTheWindowAndRepeat) {
  const int ids[4] = {3, 1, 4, 1};
  std::set<int> lengths;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const auto cuts = draw_cuts(seed, ids, 4, 5, 60, 60);
    ASSERT_EQ(cuts.size(), 4u);
    for (int b = 0; b < 4; ++b) {
      EXPECT_EQ(cuts[b].window, ids[b]);
      EXPECT_EQ(cuts[b].frames, cuts[0].frames);
      EXPECT_GE(cuts[b].offset, 0);
      EXPECT_LE(cuts[b].offset + cuts[b].frames, 60);
    }
    lengths.insert(cuts[0].frames);
    const auto again = draw_cuts(seed, ids, 4, 5, 60, 60);
    EXPECT_EQ(again[2].offset, cuts[2].offset);
    EXPECT_EQ(again[2].frames, cuts[2].frames);
  }
  EXPECT_EQ(*lengths.begin(), 5);
  EXPECT_EQ(*lengths.rbegin(), 60);
  EXPECT_GT(lengths.size(), 50u);  // nearly every length of 5 … 60 in 400 draws
  const auto val = validation_cuts(14, 5, 60);
  std::map<int, int> per_length;
  for (const Cut& c : val) ++per_length[c.frames];
  // Lengths 5, 15, 30, 45, 60 in turn over 14 windows: k mod 5 = 0 … 4 three times, then 0 … 3.
  EXPECT_EQ(per_length, (std::map<int, int>{{5, 3}, {15, 3}, {30, 3}, {45, 3}, {60, 2}}));
  EXPECT_EQ(validation_cuts(3, 8, 20).back().frames, 20);  // lo, 15 and hi when 30 … 60 are outside
  EXPECT_TRUE(std::is_sorted(val.begin(), val.end(), [](const Cut& a, const Cut& b) { return a.frames < b.frames; }));
}

// A cut of the whole window is the fixed-length sequence bit for bit (truth, c and INTER's
// frames), so a time-to-arrival model at one length sees the fixed-length network's inputs.
TEST(Cuts, AWholeWindowCutIsTheFixedLengthSequence) {
  const auto [mc, profile] = synthetic_profile_clip(400);
  DatasetOptions o;
  o.frames = 20;
  o.stride = 30;
  o.augment = false;
  const Dataset d = make_dataset({mc}, o);
  Recipe r = Recipe::generalizing();
  const InputPrep prep = input_prep(r, profile);
  const Normalizer z = fit_normalizer(d, d.train, prep);
  const SequenceSet fixed(d, d.train, z, prep);
  const SampledSequences sampled(d, d.train, z, prep);
  nn::SequenceBatch<float> a, b;
  const int ids[3] = {0, 2, 5};
  fixed.gather(ids, 3, a);
  const Cut cuts[3] = {{0, 0, 20}, {2, 0, 20}, {5, 0, 20}};
  sampled.gather(cuts, 3, b);
  EXPECT_EQ(a.truth, b.truth);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(a.base, b.base);
  // A shorter cut from an offset is the fixed-length sequence of a window starting there.
  DatasetOptions o8 = o;
  o8.frames = 8;
  o8.stride = 1;
  o8.test_fraction = 0;  // every window trains: window k starts at frame k
  const Dataset d8 = make_dataset({mc}, o8);
  const SequenceSet fixed8(d8, d8.train, z, prep);
  const int id8 = d.train[2].start + 7;
  fixed8.gather(&id8, 1, a);
  const Cut cut8{2, 7, 8};
  sampled.gather(&cut8, 1, b);
  EXPECT_EQ(a.truth, b.truth);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(a.base, b.base);
}

TEST(ModelFile, GeneralFieldsReadBackAndIndexFollowsTheLength) {
  ModelInfo info;
  info.frames = 60;
  info.artn_plus_index = 0;
  EXPECT_EQ(artn_plus_index_for(info, 30), 0);  // nothing selected
  info.artn_plus_index = 50;
  EXPECT_EQ(artn_plus_index_for(info, 60), 50);
  info.min_frames = 5;
  info.artn_plus_indices = {{5, 5}, {15, 11}, {30, 16}, {60, 59}};
  EXPECT_EQ(artn_plus_index_for(info, 15), 11);
  EXPECT_EQ(artn_plus_index_for(info, 60), 59);
  // f = 45: halfway between 30 (share 15/29 = 0.5172) and 60 (share 58/59 = 0.9831): share
  // 0.7501, index 1 + 44 · 0.7501 = 34.0 → 34.
  EXPECT_EQ(artn_plus_index_for(info, 45), 34);
  // Below the table: the first entry's share (4/4 = 1) → f.
  EXPECT_EQ(artn_plus_index_for(info, 4), 4);

  Model m{info, nn::Artn<float>(nn::ArtnShape{66, 16, 16, 12, 8, 59})};
  m.info.profile = *profile_from_skeleton(synthetic_clip(2).skeleton, cmu_aclstm_22_names().joint_names, "cmu-aclstm-22");
  m.info.normalizer.mean = Eigen::RowVectorXf::Zero(66);
  m.info.normalizer.std = Eigen::RowVectorXf::Ones(66);
  m.info.training_data = "Bandai Namco Research Motion Dataset 2";
  m.info.licence = "CC BY-NC 4.0";
  m.info.artn_plus_blend = 0.75;
  m.net.init(3);
  m.net.params().matrix(m.net.ids().lstm_tta).setConstant(0.25f);
  const auto path = test::scratch_dir("general-model-file") / "m.safetensors";
  ASSERT_TRUE(save_model(path, m));
  auto back = load_model(path);
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back->info.min_frames, 5);
  EXPECT_EQ(back->info.artn_plus_indices, m.info.artn_plus_indices);
  EXPECT_EQ(back->info.training_data, m.info.training_data);
  EXPECT_EQ(back->info.licence, m.info.licence);
  EXPECT_EQ(back->info.artn_plus_blend, 0.75);
  EXPECT_EQ(back->net.shape().tta, 59);
  EXPECT_EQ(back->net.params().values(), m.net.params().values());
  // What runs without the network reads the info alone: a file whose weights are damaged (a
  // non-finite weight) is refused whole but still gives its profile, rate and lengths.
  {
    Model damaged = m;
    damaged.net.params().data()[7] = std::numeric_limits<float>::quiet_NaN();
    const auto bad_path = test::scratch_dir("general-model-file") / "damaged.safetensors";
    ASSERT_TRUE(save_model(bad_path, damaged));
    auto whole = load_model(bad_path);
    ASSERT_FALSE(whole);
    EXPECT_NE(whole.message().find("non-finite weight"), std::string::npos) << whole.message();
    auto info = load_model(bad_path, ModelPart::kInfoOnly);
    ASSERT_TRUE(info) << info.message();
    EXPECT_EQ(info->info.min_frames, 5);
    EXPECT_EQ(info->info.profile.joint_names, m.info.profile.joint_names);
    EXPECT_EQ(info->info.profile.rest_offsets_cm, m.info.profile.rest_offsets_cm);
    EXPECT_EQ(info->info.licence, m.info.licence);
  }
  // A variable-length model needs its table; indices must fit their lengths.
  Model short_table{m.info, nn::Artn<float>(nn::ArtnShape{66, 16, 16, 12, 8, 30})};
  EXPECT_FALSE(validate(short_table.info, short_table.net.shape(), "m"));
  ModelInfo bad = m.info;
  bad.artn_plus_indices = {{15, 3}};
  EXPECT_FALSE(validate(bad, m.net.shape(), "m"));
}

TEST(ModelFile, OlderFilesHaveNoGeneralFields) {
  auto m = load_model(std::filesystem::path(INBETWEEN_SOURCE_DIR) / "assets/models/martial-30.safetensors");
  ASSERT_TRUE(m) << m.message();
  EXPECT_EQ(m->info.min_frames, 0);
  EXPECT_EQ(m->net.shape().tta, 0);
  EXPECT_TRUE(m->info.artn_plus_indices.empty());
  EXPECT_EQ(artn_plus_index_for(m->info, 30), m->info.artn_plus_index);
  auto d = model_to_tensors(*m);
  ASSERT_TRUE(d);
  EXPECT_EQ(m->info.artn_plus_blend, 0.0);  // the paper's hard switch
  for (const char* key : {"min_frames", "artn_plus_indices", "artn_plus_blend", "training_data", "licence"})
    EXPECT_EQ(d->metadata.count(key), 0u) << key;
  EXPECT_EQ(d->metadata.at("shape").find("tta"), std::string::npos);
}

// Variable-length training: every minibatch has one drawn length, the network stores a
// time-to-arrival table that training moves, and an interrupted run resumes bit for bit.
TEST(TrainVariableLength, ResumesExactlyAndLearnsTheTable) {
  auto fixture = [](const std::string& name) {
    auto [mc, profile] = synthetic_profile_clip(900);
    DatasetOptions d;
    d.frames = 16;
    d.min_frames = 5;
    d.stride = 10;
    d.augment = false;
    TrainOptions o;
    o.epochs = 3;
    o.batch = 8;
    o.learning_rate = 1e-3;
    o.shape = {66, 16, 16, 12, 8};
    o.recipe = Recipe::generalizing();
    const auto dir = test::scratch_dir(name);
    o.out = dir / "model.safetensors";
    o.checkpoint = dir / "model.ckpt";
    o.log_csv = dir / "log.csv";
    return std::tuple{make_dataset({mc}, d), profile, o};
  };
  auto [d1, p1, o1] = fixture("train-variable-straight");
  std::set<int> lengths;
  TrainCallbacks cb;
  ASSERT_TRUE(train(d1, p1, o1, {}, nullptr));
  auto straight = load_model(o1.checkpoint);
  ASSERT_TRUE(straight) << straight.message();
  EXPECT_EQ(straight->info.min_frames, 5);
  EXPECT_EQ(straight->info.frames, 16);
  EXPECT_EQ(straight->net.shape().tta, 15);
  EXPECT_GT(straight->net.params().matrix(straight->net.ids().lstm_tta).cwiseAbs().maxCoeff(), 0.0f);

  auto [d2, p2, o2] = fixture("train-variable-split");
  std::atomic<bool> stop{false};
  cb.on_batch = [&](const BatchReport& r) {
    if (r.epoch == 2 && r.batch == 2) stop = true;
  };
  auto first = train(d2, p2, o2, cb, &stop);
  ASSERT_TRUE(first) << first.message();
  ASSERT_EQ(first->outcome, TrainOutcome::kInterrupted);
  o2.resume = true;
  ASSERT_TRUE(train(d2, p2, o2, {}, nullptr));
  auto resumed = load_model(o2.checkpoint);
  ASSERT_TRUE(resumed) << resumed.message();
  EXPECT_EQ(resumed->net.params().values(), straight->net.params().values());  // bit for bit
}

// Any-rig datasets see what `generate` sees: the model's own rig exactly as the name-only reader
// gives it, and another rig (Bandai Namco's) as read_rig_clip's model view.
TEST(AnyRigClips, SeeWhatGenerateSeesOnEveryRig) {
  INBETWEEN_REQUIRE_DATA();
  const auto own = test::data_dir() / "martial" / "03.bvh";
  auto profile = profile_for_inputs({own}, cmu_aclstm_22_names());
  ASSERT_TRUE(profile) << profile.message();
  auto any = load_any_rig_clips({own}, *profile);
  auto names_only = load_clips({own}, cmu_aclstm_22_names());
  ASSERT_TRUE(any && names_only);
  EXPECT_EQ((*any)[0].positions, (*names_only)[0].positions);

  const auto take = test::bandai_dir() / "dataset-2_walk_normal_001.bvh";
  if (!std::filesystem::exists(take)) {
    if (test::running_in_ci()) FAIL() << "CI=true but the unpacked Bandai Namco takes are missing: " << take;
    GTEST_SKIP() << take << " not found (tools/unpack_bandai unpacks the takes)";
  }
  auto other = load_any_rig_clips({take}, *profile);
  ASSERT_TRUE(other) << other.message();
  auto rig = read_rig_clip(take, *profile);
  ASSERT_TRUE(rig && rig->retarget);
  EXPECT_EQ((*other)[0].positions, model_view(*rig, 0).positions);
  EXPECT_EQ((*other)[0].positions.cols(), 66);
  // No input of the profile's own rig: the error says how to give one.
  auto none = profile_for_inputs({take}, cmu_aclstm_22_names());
  ASSERT_FALSE(none);
  EXPECT_NE(none.message().find("--profile-from"), std::string::npos) << none.message();
}

// A reference root standing still (Bandai Namco's joint_Root at the origin) is not a bone to the
// walking hips: they are drawn as a root; a root that moves keeps its bones.
TEST(DrawnParents, AStillReferenceRootIsNotABoneToTheTravellingBody) {
  Skeleton s;
  s.joints.resize(3);
  s.joints[0].name = "joint_Root";
  s.joints[1].name = "Hips", s.joints[1].parent = 0;
  s.joints[2].name = "Spine", s.joints[2].parent = 1;
  JointPositions p = JointPositions::Zero(4, 9);
  for (int t = 0; t < 4; ++t) {
    p.block<1, 3>(t, 3) << 30.0f * t, 90, 0;  // the hips walk 90 cm
    p.block<1, 3>(t, 6) << 30.0f * t, 105, 0;
  }
  EXPECT_EQ(drawn_parents(s, p), (std::vector<int>{-1, -1, 1}));
  EXPECT_EQ(drawn_parents(s, p, 0.1), (std::vector<int>{-1, 0, 1}));  // in mm: 9 cm of travel, a bone
  JointPositions moving = p;
  moving(2, 0) = 5;  // the root itself moves: an ordinary bone
  EXPECT_EQ(drawn_parents(s, moving), (std::vector<int>{-1, 0, 1}));
  JointPositions standing = p;
  for (int t = 0; t < 4; ++t) standing.block<1, 6>(t, 3) = p.block<1, 6>(0, 3);  // still hips: a bone
  EXPECT_EQ(drawn_parents(s, standing), (std::vector<int>{-1, 0, 1}));
}

// SLERP reaches every consumer as itself: the generator's and the clip transition's SLERP are
// core/slerp's, not another method's frames.
TEST(SlerpMethod, TransitionsCarrySlerpItself) {
  auto model = load_model(std::filesystem::path(INBETWEEN_SOURCE_DIR) / "assets/models/general.safetensors");
  ASSERT_TRUE(model) << model.message();
  INBETWEEN_REQUIRE_DATA();
  auto clips = load_any_rig_clips({test::data_dir() / "martial" / "03.bvh"}, model->info.profile);
  ASSERT_TRUE(clips) << clips.message();
  const MotionClip c = resample((*clips)[0], 30);
  TransitionGenerator gen(*model);
  const Transition t = gen.generate(keys_of(c.positions.middleRows(100, 31)));
  EXPECT_EQ(t.slerp, slerp_profile_positions(model->info.profile, c.positions.row(100), c.positions.row(130), 31));
  EXPECT_GT((t.slerp - t.artn_plus).cwiseAbs().maxCoeff(), 1.0f);

  auto clip = read_bvh(test::data_dir() / "martial" / "03.bvh");
  ASSERT_TRUE(clip);
  const JointPositions all = forward_kinematics(*clip);
  auto ct = clip_transition(*clip, all, nullptr, nullptr, nullptr, 200, 260);
  ASSERT_TRUE(ct) << ct.message();
  auto expected = slerp_positions(*clip, 200, 260);
  ASSERT_TRUE(expected);
  EXPECT_EQ(ct->slerp, *expected);
  EXPECT_EQ(ct->slerp.row(0), all.row(200));
  EXPECT_EQ(ct->slerp.row(60), all.row(260));
}

}  // namespace
}  // namespace inbetween
