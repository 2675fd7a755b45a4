// Datasets (paper §5, §6): windows at stride Δ, seeded splits, ×4 augmentation, resampling,
// loading errors, and the real-data counts against the frame counts of the data README.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "core/data/dataset.hpp"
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

}  // namespace
}  // namespace inbetween
