// The studio on clips of any rig: the panes' own-skeleton view, the mapping panel's commands and
// their project file entries, and Export through the same code as `inbetween export` — on a real
// acLSTM clip with the shipped model and on a foreign rig of ../shared/data/bvh-zoo.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "app/studio/state/export.hpp"
#include "app/studio/state/generation_worker.hpp"
#include "app/studio/state/pose_edit.hpp"
#include "app/studio/state/project_file.hpp"
#include "app/studio/state/studio_state.hpp"
#include "app/studio/view/rig_view.hpp"
#include "core/clip_keys.hpp"
#include "core/clip_transition.hpp"
#include "core/motion/bvh.hpp"
#include "core/motion/kinematics.hpp"
#include "core/io/text_file.hpp"
#include "tests/test_support.hpp"

namespace fs = std::filesystem;
using namespace inbetween;
using namespace inbetween::studio;

namespace {

constexpr int kWorkerTimeoutMs = 60000;

fs::path shipped_model() { return fs::path(INBETWEEN_SOURCE_DIR) / "assets/models/martial-30.safetensors"; }

int profile_joint(const StudioState& s, const char* name) {
  const auto& n = s.profile().joint_names;
  return static_cast<int>(std::find(n.begin(), n.end(), name) - n.begin());
}

}  // namespace

TEST(StudioRig, ClipKeysComeBackOnEveryJointOfTheFile) {
  INBETWEEN_REQUIRE_DATA();
  StudioState s;
  ASSERT_TRUE(s.load_model(shipped_model()).is_ok());
  auto ci = s.load_clip(test::data_dir() / "martial/03.bvh");
  ASSERT_TRUE(ci.is_ok()) << ci.message();
  ASSERT_TRUE(s.set_keys_from_clip(*ci, 100).is_ok());
  const RigClip& rig = *s.clips()[*ci].rig;
  const int joints = static_cast<int>(rig.clip.skeleton.joints.size());
  ASSERT_GT(joints, s.profile().joint_count());  // fingers and End Sites beyond the profile's 22

  GenerationWorker worker;
  GenerationRequest r{s.revision(), s.shared_model(), s.transition_keys(), false};
  r.rig = s.clips()[*ci].rig;
  r.clip_start = s.keys().start;
  r.clip_end = s.keys().end;
  worker.request(r);
  auto result = worker.wait_for(s.revision(), kWorkerTimeoutMs);
  ASSERT_TRUE(result.has_value());
  ASSERT_TRUE(result->own.has_value()) << result->own_error;
  ASSERT_TRUE(result->own->has_model);
  const RigView v = rig_view(rig, *result->own, s.keys().frames);
  EXPECT_EQ(static_cast<int>(v.parents.size()), joints);
  for (const JointPositions* m : {&v.truth, &v.transition.inter, &v.transition.artn_plus}) {
    EXPECT_EQ(m->rows(), s.keys().frames);
    EXPECT_EQ(m->cols(), 3 * joints);
  }
  // The model's own rig at its own rate and size: the file's hip is the model's hip, frame by frame.
  const int hip = rig_joint_of(rig, 0);
  ASSERT_GE(hip, 0);
  for (int f = 0; f < s.keys().frames; ++f)
    EXPECT_LT((v.truth.block<1, 3>(f, 3 * hip) - s.clips()[*ci].clip.positions.block<1, 3>(100 + f, 0)).norm(), 1e-3f) << f;
  // ARTN+ reaches the end key on the file's skeleton too (the key rows are the clip's).
  EXPECT_LT((v.transition.artn_plus.bottomRows<1>() - v.truth.bottomRows<1>()).cwiseAbs().maxCoeff(), 1e-3f);
}

// The one route from file frames to the network (core/clip_keys.hpp): for the same clip and key
// frames the studio's keys (the profile panes), the worker's and Export's clip_transition and
// `render`'s clip_keys give the network the same numbers, bit for bit — on a 120 fps acLSTM clip
// and a 30 fps Bandai Namco take, each with the 120 fps fixed-length and the 30 fps general model.
TEST(StudioRig, EveryRouteGivesTheNetworkTheSameKeysBitForBit) {
  INBETWEEN_REQUIRE_DATA();
  const fs::path bandai = test::bandai_dir() / "dataset-2_walk_normal_001.bvh";
  if (!fs::exists(bandai)) {
    if (test::running_in_ci()) FAIL() << "CI=true but the unpacked Bandai Namco takes are missing: " << bandai;
    GTEST_SKIP() << bandai << " not found (tools/unpack_bandai unpacks the takes)";
  }
  const fs::path models = fs::path(INBETWEEN_SOURCE_DIR) / "assets/models";
  struct Case {
    fs::path clip, model;
    int start, end;  // file frames; end −1 = the default span
  };
  const Case cases[] = {
      {test::data_dir() / "martial/03.bvh", models / "martial-30.safetensors", 100, -1},
      {test::data_dir() / "martial/03.bvh", models / "general.safetensors", 101, -1},
      {test::data_dir() / "martial/03.bvh", models / "general.safetensors", 101, 150},
      {bandai, models / "martial-30.safetensors", 100, -1},
      {bandai, models / "martial-30.safetensors", 100, 121},
      {bandai, models / "general.safetensors", 100, 123},
  };
  GenerationWorker worker;
  for (const Case& c : cases) {
    const std::string name = c.clip.filename().string() + " with " + c.model.filename().string();
    StudioState s;
    ASSERT_TRUE(s.load_model(c.model).is_ok()) << name;
    auto ci = s.load_clip(c.clip);
    ASSERT_TRUE(ci.is_ok()) << name << ": " << ci.message();
    ASSERT_TRUE(s.set_keys_from_clip(*ci, c.start, c.end).is_ok()) << name;
    const KeyState& k = s.keys();
    ASSERT_EQ(k.start, c.start) << name;  // the file's own frames
    const RigClip& rig = *s.clips()[*ci].rig;
    ASSERT_TRUE(rig.retarget.has_value()) << name;
    const ModelInfo& info = s.model()->info;
    EXPECT_EQ(s.clips()[*ci].clip.frame_count(), rig.clip.frame_count()) << name;  // the clip table's count

    auto rendered = clip_keys(rig, info, k.start, k.end);  // what `render` hands the network
    ASSERT_TRUE(rendered.is_ok()) << name << ": " << rendered.message();
    TransitionGenerator gen(*s.model());
    auto exported = clip_transition(rig.clip, rig.positions, &*rig.retarget, &gen, &info, k.start, k.end);
    ASSERT_TRUE(exported.is_ok()) << name << ": " << exported.message();
    ASSERT_TRUE(exported->has_model) << name;
    GenerationRequest r{s.revision(), s.shared_model(), s.transition_keys(), false};
    r.rig = s.clips()[*ci].rig;
    r.clip_start = k.start, r.clip_end = k.end;
    worker.request(r);
    auto result = worker.wait_for(s.revision(), kWorkerTimeoutMs);
    ASSERT_TRUE(result.has_value() && result->own.has_value()) << name;

    const TransitionKeys studio = s.transition_keys();
    for (const TransitionKeys* other : {&rendered->keys, &exported->network_keys, &result->own->network_keys}) {
      EXPECT_EQ(studio.frames, other->frames) << name;
      EXPECT_TRUE(studio.first == other->first) << name;
      EXPECT_TRUE(studio.last == other->last) << name;
      EXPECT_TRUE(studio.root_velocity == other->root_velocity) << name;
    }
    ASSERT_TRUE(s.ground_truth().has_value()) << name;
    EXPECT_TRUE(*s.ground_truth() == rendered->window) << name;
  }
}

TEST(StudioRig, TheMappingPanelRemapsAJointAndTheProjectKeepsIt) {
  INBETWEEN_REQUIRE_ZOO();
  StudioState s;
  ASSERT_TRUE(s.load_model(shipped_model()).is_ok());
  const fs::path clip = test::zoo_dir() / "momask_smpl24_cm.bvh";
  auto ci = s.load_clip(clip);
  ASSERT_TRUE(ci.is_ok()) << ci.message();
  ASSERT_TRUE(s.set_keys_from_clip(*ci, 10).is_ok());
  const int collar = profile_joint(s, "rCollar"), head = profile_joint(s, "head");
  ASSERT_NE(s.clips()[*ci].rig->mapping.how[collar], MappedBy::kVirtual);
  const KeyPose before = s.keys().last;

  // A joint the panel may make virtual: the rig is retargeted again and the clip's keys follow.
  ASSERT_TRUE(s.set_clip_mapping(*ci, collar, -1).is_ok());
  EXPECT_EQ(s.clips()[*ci].rig->mapping.how[collar], MappedBy::kVirtual);
  EXPECT_FALSE(s.keys().edited);
  EXPECT_GT((s.keys().last - before).cwiseAbs().maxCoeff(), 1e-4f);
  // One that may not be virtual is refused, naming it, and nothing changes.
  auto refused = s.set_clip_mapping(*ci, head, -1);
  ASSERT_FALSE(refused.is_ok());
  EXPECT_NE(refused.message().find("head"), std::string::npos);
  EXPECT_EQ(s.clips()[*ci].user_mapping.joints.size(), 1u);

  // Saved with the project and applied when it opens.
  const fs::path dir = test::scratch_dir("studio-rig-mapping");
  ASSERT_TRUE(save_project(dir / "p.json", project_of(s)).is_ok());
  auto p = read_project(dir / "p.json");
  ASSERT_TRUE(p.is_ok()) << p.message();
  StudioState t;
  ASSERT_TRUE(t.load_model(shipped_model()).is_ok());
  ASSERT_TRUE(apply_project(t, *p).is_ok());
  ASSERT_EQ(t.clips().size(), 1u);
  EXPECT_EQ(t.clips()[0].rig->mapping.how[collar], MappedBy::kVirtual);
  EXPECT_TRUE(t.keys().last.isApprox(s.keys().last, 1e-5f));

  // Back to automatic.
  ASSERT_TRUE(s.reset_clip_mapping(*ci).is_ok());
  EXPECT_NE(s.clips()[*ci].rig->mapping.how[collar], MappedBy::kVirtual);
  EXPECT_TRUE(s.keys().last.isApprox(before, 1e-5f));
}

TEST(StudioRig, ExportWritesTheFilesOwnSkeletonWithTheKeysBitForBit) {
  INBETWEEN_REQUIRE_ZOO();
  StudioState s;
  ASSERT_TRUE(s.load_model(shipped_model()).is_ok());
  const fs::path clip = test::zoo_dir() / "rokoko_dance_100fps.bvh";
  auto ci = s.load_clip(clip);
  ASSERT_TRUE(ci.is_ok()) << ci.message();
  ASSERT_TRUE(s.set_keys_from_clip(*ci, 40).is_ok());
  const int start = s.keys().start, end = s.keys().end;
  const fs::path dir = test::scratch_dir("studio-rig-export");
  const Clip source = s.clips()[*ci].rig->clip;

  ExportChoice c;
  c.method = Method::kArtnPlus;
  c.splice = true;
  c.csv = true;
  const fs::path spliced = dir / export_file_name(s, c);
  auto summary = export_transition(s, c, spliced);
  ASSERT_TRUE(summary.is_ok()) << summary.message();
  EXPECT_EQ(summary->rfind("wrote " + spliced.string(), 0), 0u) << *summary;
  auto back = read_bvh(spliced);
  ASSERT_TRUE(back.is_ok()) << back.message();
  ASSERT_EQ(back->frame_count(), source.frame_count());
  ASSERT_EQ(back->skeleton.joints.size(), source.skeleton.joints.size());
  // Every frame outside the transition and both keys are the source's, bit for bit (as written
  // and read back by our BVH writer and reader, which round-trip the file's values).
  auto source_back = read_bvh(clip);
  ASSERT_TRUE(source_back.is_ok());
  for (int f = 0; f < source.frame_count(); ++f)
    if (f <= start || f >= end) {
      EXPECT_TRUE(back->channels.row(f) == source_back->channels.row(f)) << "frame " << f;
    }
  EXPECT_FALSE(back->channels.middleRows(start + 1, end - start - 1).isApprox(source_back->channels.middleRows(start + 1, end - start - 1)));
  auto csv = read_text_file(fs::path(spliced).replace_extension(".csv"));
  ASSERT_TRUE(csv.is_ok()) << csv.message();
  EXPECT_EQ(std::count(csv->begin(), csv->end(), '\n'), end - start + 2);  // header + the transition's frames

  // The transition alone: only the key span.
  c.splice = false;
  c.csv = false;
  ASSERT_TRUE(export_transition(s, c, dir / "alone.bvh").is_ok());
  auto alone = read_bvh(dir / "alone.bvh");
  ASSERT_TRUE(alone.is_ok()) << alone.message();
  EXPECT_EQ(alone->frame_count(), end - start + 1);

  // Posed keys have no file skeleton to write on: a message, no file.
  s.mirror(KeyId::kLast);
  auto refused = export_transition(s, c, dir / "posed.bvh");
  ASSERT_FALSE(refused.is_ok());
  EXPECT_NE(refused.message().find("posed"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "posed.bvh"));
  // A folder that does not exist: the error names the file.
  ASSERT_TRUE(s.undo());
  auto unwritable = export_transition(s, c, dir / "no-such-folder" / "x.bvh");
  ASSERT_FALSE(unwritable.is_ok());
  EXPECT_NE(unwritable.message().find("no-such-folder"), std::string::npos);
}

TEST(StudioRig, EveryZooFileLoadsAndPlaysOnItsOwnSkeleton) {
  INBETWEEN_REQUIRE_ZOO();
  StudioState s;
  ASSERT_TRUE(s.load_model(shipped_model()).is_ok());
  GenerationWorker worker;
  int files = 0, poses = 0;
  for (const auto& entry : fs::directory_iterator(test::zoo_dir())) {
    if (entry.path().extension() != ".bvh") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    auto ci = s.load_clip(entry.path());
    ASSERT_TRUE(ci.is_ok()) << name << ": " << ci.message();
    const ClipEntry& e = s.clips()[*ci];
    if (e.pose_only()) {
      // A one-frame T-pose: a pose to copy onto a key, drawn there on the model's skeleton.
      EXPECT_FALSE(s.set_keys_from_clip(*ci, 0, 0).is_ok()) << name;
      ASSERT_TRUE(e.model_can_use()) << name;
      ASSERT_TRUE(s.copy_pose_from_clip(KeyId::kFirst, *ci, 0).is_ok()) << name;
      const KeyPose& pose = s.keys().first;
      ASSERT_TRUE(pose.allFinite()) << name;
      // A T-pose stands: the head above the hip, both hands out at shoulder height, far apart.
      const auto at = [&](const char* j) { return joint_position(pose, profile_joint(s, j)); };
      EXPECT_GT(at("head").y() - at("hip").y(), 40.0f) << name;
      EXPECT_LT(std::abs(at("rHand").y() - at("rShldr").y()), 10.0f) << name;
      EXPECT_GT((at("rHand") - at("lHand")).norm(), 100.0f) << name;
      ++poses;
      continue;
    }
    const int n = e.clip.frame_count();
    ASSERT_TRUE(s.set_keys_from_clip(*ci, 0, std::min(n - 1, s.model()->info.frames - 1)).is_ok()) << name;
    GenerationRequest r(s.revision(), s.shared_model(), s.transition_keys());
    r.rig = e.rig;
    r.clip_start = s.keys().start;
    r.clip_end = s.keys().end;
    if (r.clip_end < r.clip_start + 2) continue;  // fewer than three file frames under the model's span
    worker.request(r);
    auto result = worker.wait_for(s.revision(), kWorkerTimeoutMs);
    ASSERT_TRUE(result.has_value()) << name;
    ASSERT_TRUE(result->own.has_value()) << name << ": " << result->own_error;
    EXPECT_EQ(result->own->has_model, e.model_can_use()) << name;
    const RigView v = rig_view(*e.rig, *result->own, s.keys().frames);
    EXPECT_EQ(v.parents.size(), e.rig->clip.skeleton.joints.size()) << name;
    EXPECT_EQ(v.transition.inter.rows(), s.keys().frames) << name;
    EXPECT_TRUE(v.transition.inter.allFinite() && v.truth.allFinite()) << name;
    if (e.model_can_use()) {
      EXPECT_TRUE(v.transition.artn_plus.allFinite() && v.transition.artn_plus.rows() == s.keys().frames) << name;
    }
  }
  EXPECT_GE(files, 13);
  EXPECT_GE(poses, 1);  // makehuman_tpose.bvh
}
