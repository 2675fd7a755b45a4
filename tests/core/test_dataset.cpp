// Datasets (paper §5, §6): windows at stride Δ, seeded splits, ×4 augmentation, resampling,
// loading errors, and the real-data counts against the frame counts of the data README.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "core/data/dataset.hpp"
#include "core/motion/bvh.hpp"
#include "core/motion/kinematics.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr float kExactTol = 1e-5f;

MotionClip ramp_clip(int frames, double fps = 120) {
  MotionClip c;
  c.source = "ramp";
  c.fps = fps;
  c.positions.resize(frames, 6);
  for (int t = 0; t < frames; ++t) c.positions.row(t) << t, 0, 0, t, 1, 0;
  return c;
}

TEST(Dataset, WindowsAtStrideByHand) {
  // 100 frames, f = 30, Δ = 15: starts 0, 15, 30, 45, 60 (75 + 30 > 100).
  const auto w = all_windows({ramp_clip(100)}, 30, 15);
  ASSERT_EQ(w.size(), 5u);
  EXPECT_EQ(w.back().start, 60);
  EXPECT_TRUE(all_windows({ramp_clip(29)}, 30, 15).empty());
}

TEST(Dataset, WindowSplitIsTenPercentDisjointAndSeeded) {
  DatasetOptions o;  // f 30, stride 15, window split
  std::vector<MotionClip> clips = {ramp_clip(1000), ramp_clip(800)};
  const Dataset d = make_dataset(clips, o);
  const int total = 65 + 52;  // (1000−30)/15+1 = 65, (800−30)/15+1 = 52
  EXPECT_EQ(d.window_count(), total);
  EXPECT_EQ(d.test.size(), 11u);  // floor(0.1 × 117)
  std::set<std::pair<int, int>> train, test;
  for (auto w : d.train) train.insert({w.clip, w.start});
  for (auto w : d.test) test.insert({w.clip, w.start});
  for (const auto& t : test) EXPECT_EQ(train.count(t), 0u);
  const Dataset same = make_dataset(clips, o);
  EXPECT_TRUE(std::equal(d.test.begin(), d.test.end(), same.test.begin(),
                         [](const Window& a, const Window& b) { return a.clip == b.clip && a.start == b.start; }));
  o.seed = 2;
  const Dataset other = make_dataset(clips, o);
  bool differs = false;
  for (size_t i = 0; i < d.test.size(); ++i)
    differs |= d.test[i].start != other.test[i].start || d.test[i].clip != other.test[i].clip;
  EXPECT_TRUE(differs);
}

TEST(Dataset, FileSplitSharesNoClip) {
  DatasetOptions o;
  o.split = SplitMode::kFile;
  std::vector<MotionClip> clips;
  for (int i = 0; i < 7; ++i) clips.push_back(ramp_clip(300 + 50 * i));
  const Dataset d = make_dataset(clips, o);
  ASSERT_FALSE(d.test.empty());
  std::set<int> train_clips, test_clips;
  for (auto w : d.train) train_clips.insert(w.clip);
  for (auto w : d.test) test_clips.insert(w.clip);
  for (int c : test_clips) EXPECT_EQ(train_clips.count(c), 0u) << c;
  EXPECT_GE(d.test.size(), static_cast<size_t>(0.1 * d.window_count()));
}

TEST(Dataset, AugmentationQuadruplesTrainingWindows) {
  const Dataset d = make_dataset({ramp_clip(1000)}, DatasetOptions{});
  EXPECT_EQ(d.augmented.size(), 4 * d.train.size());
  DatasetOptions no_aug;
  no_aug.augment = false;
  EXPECT_EQ(make_dataset({ramp_clip(1000)}, no_aug).augmented.size(), d.train.size());
}

TEST(Dataset, QuarterTurnsAboutVerticalByHand) {
  JointPositions p(1, 3);
  p << 1, 2, 3;
  // +90° about +Y: (x, y, z) -> (z, y, −x).
  EXPECT_TRUE(rotate_about_vertical(p, 1).isApprox((JointPositions(1, 3) << 3, 2, -1).finished(), kExactTol));
  EXPECT_TRUE(rotate_about_vertical(p, 2).isApprox((JointPositions(1, 3) << -1, 2, -3).finished(), kExactTol));
  EXPECT_TRUE(rotate_about_vertical(p, 3).isApprox((JointPositions(1, 3) << -3, 2, 1).finished(), kExactTol));
  EXPECT_TRUE(rotate_about_vertical(p, 4).isApprox(p, kExactTol));
}

TEST(Dataset, ResampleHalvesFramesOfLinearRamp) {
  const MotionClip r = resample(ramp_clip(121, 120), 60);
  ASSERT_EQ(r.frame_count(), 61);
  EXPECT_NEAR(r.positions(1, 0), 2.0f, kExactTol);
  EXPECT_NEAR(r.positions(60, 0), 120.0f, kExactTol);
  EXPECT_DOUBLE_EQ(r.fps, 60);
}

TEST(Dataset, InvalidOptionsAreNamed) {
  DatasetOptions o;
  o.frames = 2;
  auto s = validate(o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("--frames"), std::string::npos);
}

TEST(Dataset, LoadErrorsNameThePath) {
  auto missing = load_clips({"/nonexistent/clip.bvh"}, cmu_aclstm_22_names());
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.message().find("/nonexistent/clip.bvh"), std::string::npos);
  const auto dir = test::scratch_dir("dataset-empty");
  auto empty = load_clips({dir}, cmu_aclstm_22_names());
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.message().find("no .bvh"), std::string::npos);
  std::ofstream(dir / "bad.bvh") << "HIERARCHY\nROOT hip\n{\n";
  auto bad = load_clips({dir}, cmu_aclstm_22_names());
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("bad.bvh"), std::string::npos) << bad.message();
}

TEST(Dataset, RealCountsMatchFrameCountsOfTheDataReadme) {
  INBETWEEN_REQUIRE_DATA();
  // Frame counts from ../shared/data/cmu-aclstm/README.md.
  const std::vector<int> martial = {2750, 1317, 2461, 3262, 1473, 2151, 2002};
  auto clips = load_clips({test::data_dir() / "martial"}, cmu_aclstm_22_names());
  ASSERT_TRUE(clips) << clips.message();
  for (int f : {30, 60}) {
    int expected = 0;
    for (int n : martial) expected += (n - f) / 15 + 1;
    DatasetOptions o;
    o.frames = f;
    const Dataset d = make_dataset(*clips, o);
    EXPECT_EQ(d.window_count(), expected) << "f = " << f;
    EXPECT_EQ(static_cast<int>(d.test.size()), expected / 10);
    EXPECT_EQ(d.augmented.size(), 4 * d.train.size());
  }
}

// Datasets read clips as `generate` does (the rig mapping): the acLSTM rig's clips are the
// profile's joints of FK exactly as reading them by name gave (the shipped models' training
// data: the same positions bit for bit, the same windows and fingerprint), and another
// exporter's rig now loads, retargeted onto the model's bones.
TEST(Dataset, ClipsAreReadThroughTheRigMappingAndTheModelsOwnRigIsUnchanged) {
  INBETWEEN_REQUIRE_DATA();
  const std::vector<std::filesystem::path> folders = {test::data_dir() / "martial", test::data_dir() / "indian"};
  auto files = list_bvh_files(folders);
  ASSERT_TRUE(files) << files.message();
  for (const JointProfile& profile : {cmu_aclstm_22_names(), *profile_for_clips({test::data_dir() / "standard.bvh"}, cmu_aclstm_22_names())}) {
    auto clips = load_clips(folders, profile);
    ASSERT_TRUE(clips) << clips.message();
    ASSERT_EQ(clips->size(), files->size());
    std::vector<MotionClip> by_name;
    for (size_t i = 0; i < files->size(); ++i) {
      auto clip = read_bvh((*files)[i]);
      ASSERT_TRUE(clip) << clip.message();
      auto m = map_profile(clip->skeleton, profile, (*files)[i].string());
      ASSERT_TRUE(m) << m.message();
      by_name.push_back({(*files)[i].string(), clip->fps(), select_joints(forward_kinematics(*clip), *m)});
      EXPECT_EQ((*clips)[i].source, by_name[i].source);
      EXPECT_EQ((*clips)[i].fps, by_name[i].fps);
      EXPECT_TRUE((*clips)[i].positions == by_name[i].positions) << by_name[i].source;
    }
    DatasetOptions o;
    o.split = SplitMode::kFile;
    const Dataset a = make_dataset(*clips, o), b = make_dataset(by_name, o);
    EXPECT_EQ(fingerprint(a.clips, o), fingerprint(b.clips, o));
    ASSERT_EQ(a.train.size(), b.train.size());
    ASSERT_EQ(a.test.size(), b.test.size());
    for (size_t w = 0; w < a.test.size(); ++w) EXPECT_EQ(a.test[w].start, b.test[w].start);
  }
}

TEST(Dataset, AnotherExportersRigLoadsRetargetedAndAnUnusableOneIsNamed) {
  INBETWEEN_REQUIRE_DATA();
  INBETWEEN_REQUIRE_ZOO();
  auto profile = profile_for_clips({test::data_dir() / "standard.bvh"}, cmu_aclstm_22_names());
  ASSERT_TRUE(profile) << profile.message();
  const auto file = test::zoo_dir() / "momask_template22_m.bvh";
  auto clips = load_clips({file}, *profile);
  ASSERT_TRUE(clips) << clips.message();
  ASSERT_EQ(clips->size(), 1u);
  const MotionClip& c = clips->front();
  EXPECT_EQ(c.source, file.string());
  ASSERT_EQ(c.positions.cols(), profile->feature_dim());
  ASSERT_EQ(c.frame_count(), 720);
  constexpr float kBoneTol_cm = 1e-3f;  // retargeted bones take the model's lengths
  for (int k = 1; k < profile->joint_count(); ++k) {
    const int parent = profile->parents[k];
    const float bone = (c.positions.block<1, 3>(100, 3 * k) - c.positions.block<1, 3>(100, 3 * parent)).norm();
    EXPECT_NEAR(bone, profile->rest_offsets_cm.row(k).norm(), kBoneTol_cm) << profile->joint_names[k];
  }
  const auto dir = test::scratch_dir("dataset-upper-body");
  std::ofstream(dir / "upper.bvh") << "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
                                      "Zrotation Xrotation Yrotation\n  JOINT chest\n  {\n    OFFSET 0 30 0\n    CHANNELS 3 "
                                      "Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 20 0\n    }\n  }\n}\n"
                                      "MOTION\nFrames: 1\nFrame Time: 0.01\n0 90 0 0 0 0 0 0 0\n";
  auto bad = load_clips({dir / "upper.bvh"}, *profile);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("upper.bvh"), std::string::npos) << bad.message();
  EXPECT_NE(bad.message().find("no joint for neck, head, rCollar"), std::string::npos) << bad.message();
}

}  // namespace
}  // namespace inbetween
