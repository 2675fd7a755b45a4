// The studio's document and commands without a window: keys from clips, pose editing as FK,
// mirror, undo/redo with drag coalescing, the generation worker, the error curves and the project file.
// Fixtures are built here (a synthetic skeleton written to a temporary BVH, a small random model).
#include <gtest/gtest.h>

#include <thread>

#include <atomic>
#include <condition_variable>
#include <mutex>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "app/studio/state/config.hpp"
#include "app/studio/state/error_curves.hpp"
#include "app/studio/state/generation_worker.hpp"
#include "app/studio/state/model_summary.hpp"
#include "core/nn/packed_gemm.hpp"
#include "app/studio/state/options.hpp"
#include "app/studio/state/picking.hpp"
#include "app/studio/state/project_file.hpp"
#include "app/studio/state/studio_state.hpp"
#include "tests/app/small_model.hpp"
#include "app/studio/state/export.hpp"
#include "core/clip_keys.hpp"
#include "core/data/motion_quality.hpp"
#include "core/inter.hpp"
#include "core/motion/body_frame.hpp"
#include "core/motion/bvh.hpp"
#include "core/data/dataset.hpp"
#include "core/motion/kinematics.hpp"
#include "core/motion/profile.hpp"
#include "core/motion/synthetic.hpp"

namespace fs = std::filesystem;
using namespace inbetween;
using namespace inbetween::studio;

namespace {

constexpr float kBoneToleranceCm = 1e-3f;   // FK edits keep every bone length to float precision
constexpr float kPositionToleranceCm = 1e-3f;
constexpr float kVelocityTolCm = 1e-3f;  // cm per frame: float arithmetic on positions of ~100 cm
constexpr int kWorkerTimeoutMs = 20000;
constexpr float kCarryToleranceCm = 0.05f;   // posed keys carried onto another skeleton
constexpr float kCarryToleranceDeg = 1.0f;

struct Fixture {
  fs::path dir;
  fs::path clip_path;
  std::shared_ptr<const Model> model;
};

// A temporary folder with a synthetic BVH and a small untrained model on its 22-joint profile.
const Fixture& fixture() {
  static Fixture f = [] {
    Fixture x;
    x.dir = fs::temp_directory_path() / ("studio-test-" + std::to_string(::getpid()));
    fs::create_directories(x.dir);
    x.clip_path = x.dir / "synthetic.bvh";
    EXPECT_TRUE(write_bvh(synthetic_clip(120), x.clip_path).is_ok());
    auto profile = profile_for_clips({x.clip_path}, cmu_aclstm_22_names());
    EXPECT_TRUE(profile.is_ok());
    auto m = std::make_shared<Model>();
    m->info.profile = *profile;
    m->info.frames = 30;
    const int d = profile->feature_dim();
    m->info.normalizer.mean = Eigen::RowVectorXf::Zero(d);
    m->info.normalizer.std = Eigen::RowVectorXf::Ones(d);
    nn::ArtnShape shape;
    shape.feature_dim = d;
    shape.hidden = 32, shape.encoder = 32, shape.dec1 = 16, shape.dec2 = 16;  // small: fast tests
    m->net = nn::Artn<float>(shape);
    m->net.init(1);
    x.model = m;
    return x;
  }();
  return f;
}

StudioState state_with_clip() {
  StudioState s;
  s.set_model(fixture().model, "test.safetensors");
  auto c = s.load_clip(fixture().clip_path);
  EXPECT_TRUE(c.is_ok()) << (c ? "" : c.message());
  return s;
}

float bone_length(const JointProfile& p, const KeyPose& pose, int j) {
  return (joint_position(pose, j) - joint_position(pose, p.parents[j])).norm();
}

int joint(const JointProfile& p, const char* name) {
  return static_cast<int>(std::find(p.joint_names.begin(), p.joint_names.end(), name) - p.joint_names.begin());
}

}  // namespace

TEST(StudioState, KeysFromClipUseStartPlusFAndFirstTwoFramesForVelocity) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 10).is_ok());
  const JointPositions& p = s.clips()[0].clip.positions;
  EXPECT_EQ(s.keys().frames, 30);
  EXPECT_EQ(s.keys().end, 39);
  EXPECT_TRUE(s.keys().first.isApprox(p.row(10)));
  EXPECT_TRUE(s.keys().last.isApprox(p.row(39)));
  const Eigen::Vector3f v = (p.row(11).segment<3>(0) - p.row(10).segment<3>(0)).transpose();
  EXPECT_TRUE(s.keys().root_velocity.isApprox(v));
  ASSERT_TRUE(s.ground_truth().has_value());
  EXPECT_EQ(s.ground_truth()->rows(), 30);
  EXPECT_TRUE(s.length_warning().empty());
}

// A span the fixed-length model does not cover runs at its f, stretched in time (the one route,
// core/clip_keys.hpp), with a warning saying so.
TEST(StudioState, OtherLengthWarnsAndBadRangesAreErrors) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 10, 49).is_ok());
  EXPECT_EQ(s.keys().end, 49);
  EXPECT_EQ(s.keys().frames, 30);
  EXPECT_NE(s.length_warning().find("f = 30, stretched in time 1.34x"), std::string::npos) << s.length_warning();
  EXPECT_FALSE(s.set_keys_from_clip(0, 100, 200).is_ok());  // past the last frame
  EXPECT_FALSE(s.set_keys_from_clip(0, 10, 11).is_ok());    // fewer than 3 frames
  EXPECT_FALSE(s.set_keys_from_clip(3, 0).is_ok());         // no such clip
  EXPECT_EQ(s.keys().end, 49);                              // failed commands change nothing
}

// A file at another rate than the model's: what the user reads and types counts the file's own
// frames (clip table, start and end, Export's names); the network's keys are clip_keys' of them.
TEST(StudioState, AFileAtAnotherRateKeepsItsOwnFrameNumbers) {
  StudioState s;
  s.set_model(fixture().model, "test.safetensors");  // 120 fps, f = 30
  const fs::path path = fixture().dir / "thirty-fps.bvh";
  ASSERT_TRUE(write_bvh(synthetic_clip(200, 30.0), path).is_ok());
  auto ci = s.load_clip(path);
  ASSERT_TRUE(ci.is_ok()) << ci.message();
  const ClipEntry& c = s.clips()[*ci];
  EXPECT_EQ(c.clip.frame_count(), 200);  // not the 797 frames of a view resampled to 120 fps
  EXPECT_NEAR(c.clip.fps, 30.0, 1e-6);
  EXPECT_EQ(s.default_span(*ci), 8);  // f = 30 at 120 fps: 29/120 s, 7 frames apart at 30 fps
  ASSERT_TRUE(s.set_keys_from_clip(*ci, 150).is_ok());
  EXPECT_EQ(s.keys().start, 150);
  EXPECT_EQ(s.keys().end, 157);
  EXPECT_EQ(s.keys().frames, 30);
  EXPECT_TRUE(s.length_warning().empty()) << s.length_warning();
  EXPECT_EQ(s.clip_frame_at(0), 150);
  EXPECT_EQ(s.clip_frame_at(29), 157);
  ExportChoice e;
  e.method = Method::kInter;
  EXPECT_EQ(export_file_name(s, e), "thirty-fps-inter-150-157.bvh");
  // The keys are the one route's of those file frames, bit for bit.
  auto ck = clip_keys(*c.rig, s.model()->info, 150, 157);
  ASSERT_TRUE(ck.is_ok()) << ck.message();
  EXPECT_TRUE(s.keys().first == ck->keys.first);
  EXPECT_TRUE(s.keys().last == ck->keys.last);
  EXPECT_TRUE(s.keys().root_velocity == ck->keys.root_velocity);
  ASSERT_TRUE(s.ground_truth().has_value());
  EXPECT_TRUE(*s.ground_truth() == ck->window);
  // The last start frame is the file's: frames 0 … 199.
  EXPECT_FALSE(s.set_keys_from_clip(*ci, 195).is_ok());
  EXPECT_TRUE(s.set_keys_from_clip(*ci, 190, 199).is_ok());
  // A project saved now holds file frames; it opens at them.
  const Json j = project_to_json(project_of(s));
  EXPECT_EQ(j.find("version")->as_number(), 2);
  EXPECT_EQ(j.find("keys")->find("source")->find("start")->as_number(), 190);
  auto p = project_from_json(j, "p.json");
  ASSERT_TRUE(p.is_ok()) << p.message();
  StudioState t;
  t.set_model(fixture().model, "test.safetensors");
  ASSERT_TRUE(apply_project(t, *p).is_ok());
  EXPECT_EQ(t.keys().start, 190);
  EXPECT_EQ(t.keys().end, 199);
  EXPECT_FALSE(t.end_follows_model);
}

// Version 1 project files counted the model's view of a file at the model's rate (a 30 fps file
// seen at 120 fps: 4 view frames a file frame): they open at the same moments in file frames, and
// an end that followed the model's length (start + f − 1 there) still follows it.
TEST(ProjectFile, AVersionOneProjectsModelViewFramesOpenAsFileFrames) {
  StudioState s;
  s.set_model(fixture().model, "test.safetensors");
  const fs::path path = fixture().dir / "thirty-fps-v1.bvh";
  ASSERT_TRUE(write_bvh(synthetic_clip(200, 30.0), path).is_ok());
  ASSERT_TRUE(s.load_clip(path).is_ok());
  ASSERT_TRUE(s.set_keys_from_clip(0, 150).is_ok());
  const KeyState now = s.keys();
  auto as_version_one = [&](int view_start, int view_end) {
    Json j = project_to_json(project_of(s));
    j.set("version", 1);
    Json keys = *j.find("keys");
    Json src = *keys.find("source");
    src.set("start", view_start);
    src.set("end", view_end);
    keys.set("source", src);
    keys.set("frames", view_end - view_start + 1);
    j.set("keys", keys);
    auto p = project_from_json(j, "old.json");
    EXPECT_TRUE(p.is_ok()) << p.message();
    EXPECT_EQ(p->version, 1);
    return *p;
  };
  StudioState t;
  t.set_model(fixture().model, "test.safetensors");
  ASSERT_TRUE(apply_project(t, as_version_one(600, 629)).is_ok());  // view 600 … 629 = f frames
  EXPECT_EQ(t.keys().start, 150);
  EXPECT_EQ(t.keys().end, 157);
  EXPECT_TRUE(t.end_follows_model);
  EXPECT_TRUE(t.keys() == now);  // the keys of the one route, bit for bit
  StudioState u;
  u.set_model(fixture().model, "test.safetensors");
  ASSERT_TRUE(apply_project(u, as_version_one(600, 642)).is_ok());  // an end the user chose
  EXPECT_EQ(u.keys().start, 150);
  EXPECT_EQ(u.keys().end, 161);  // 642 / 4 = 160.5, the nearest file frame
  EXPECT_FALSE(u.end_follows_model);
}

// A rig without legs (hips and a head only), `frames` frames walking 0.5 cm a frame along X: a
// rig the model cannot use. Written to the fixture folder as `name`.
fs::path write_upper_body_clip(const std::string& name, int frames) {
  const fs::path path = fixture().dir / name;
  std::ofstream o(path);
  o << "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
       " JOINT Head\n {\n  OFFSET 0 60 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 10 0\n  }\n }\n}\n"
       "MOTION\nFrames: " << frames << "\nFrame Time: 0.0083333\n";
  for (int t = 0; t < frames; ++t) o << t * 0.5 << " 90 0 0 0 0 0 0 0\n";
  return path;
}

// A rig without legs cannot be used by the model: a clear error naming what is missing.
TEST(StudioState, ARigTheModelCannotUseLoadsWithAMessageNamingWhatIsMissing) {
  StudioState s;
  s.set_model(fixture().model, "test.safetensors");
  const fs::path path = write_upper_body_clip("upper-body.bvh", 3);
  auto r = s.load_clip(path);
  ASSERT_TRUE(r.is_ok()) << r.message();
  ASSERT_FALSE(s.messages.empty());
  EXPECT_NE(s.messages.back().find("does not fit profile"), std::string::npos) << s.messages.back();
  EXPECT_NE(s.messages.back().find("lShldr"), std::string::npos) << s.messages.back();
  const ClipEntry& e = s.clips()[*r];
  EXPECT_FALSE(e.model_can_use());
  EXPECT_EQ(e.clip.frame_count(), 3);
  EXPECT_EQ(e.rig->clip.skeleton.joints.size(), 3u);  // Hips, Head, its End Site
  // Keys from it: the model gets nothing of it (no ground truth on the profile, no pose to copy).
  ASSERT_TRUE(s.set_keys_from_clip(*r, 0, 2).is_ok());
  EXPECT_FALSE(s.ground_truth().has_value());
  EXPECT_FALSE(s.copy_pose_from_clip(KeyId::kLast, *r, 1).is_ok());
  // INTER exports on its own skeleton; ARTN+ is refused, naming what is missing.
  ExportChoice c;
  c.method = Method::kInter;
  ASSERT_TRUE(export_transition(s, c, fixture().dir / "upper-inter.bvh").is_ok());
  c.method = Method::kArtnPlus;
  auto refused = export_transition(s, c, fixture().dir / "upper-artnplus.bvh");
  ASSERT_FALSE(refused.is_ok());
  EXPECT_NE(refused.message().find("needs the model"), std::string::npos) << refused.message();
  EXPECT_NE(refused.message().find("lShldr"), std::string::npos) << refused.message();
}

namespace {

// A small untrained model on `profile` (the fixture's shape).
std::shared_ptr<const Model> model_on(const JointProfile& profile) {
  return test::small_model_on(*fixture().model, profile);
}

// Another skeleton the synthetic clip maps onto: the 22 joints without collars and buttocks.
std::shared_ptr<const Model> model_without_collars() {
  std::vector<std::string> names;
  for (const std::string& n : cmu_aclstm_22_names().joint_names)
    if (n.find("Collar") == std::string::npos && n.find("Buttock") == std::string::npos) names.push_back(n);
  auto p = profile_from_skeleton(synthetic_skeleton(), names, "synthetic-18");
  EXPECT_TRUE(p.is_ok()) << (p ? "" : p.message());
  return model_on(*p);
}

// Another skeleton no clip of the fixture fits: the 22 joints and a tail, which they lack.
std::shared_ptr<const Model> model_with_tail() {
  Skeleton sk = synthetic_skeleton();
  Joint tail;
  tail.name = "tail";
  tail.parent = 0;
  tail.offset_cm = Eigen::Vector3d(0, -6, -14);
  tail.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  tail.first_channel = sk.channel_count();
  sk.joints.push_back(tail);
  std::vector<std::string> names = cmu_aclstm_22_names().joint_names;
  names.push_back("tail");
  auto p = profile_from_skeleton(sk, names, "synthetic-tail");
  EXPECT_TRUE(p.is_ok()) << (p ? "" : p.message());
  return model_on(*p);
}

bool keeps_bone_lengths_of(const JointProfile& p, const KeyPose& pose) {
  for (int j = 1; j < p.joint_count(); ++j)
    if (std::abs(bone_length(p, pose, j) - p.rest_offsets_cm.row(j).norm()) > 1e-2f) return false;
  return true;
}

}  // namespace

// Posed keys on a model of another skeleton: retargeted onto its bones (not replaced by the demo
// keys); the switch is one undo step that brings back the previous model and the keys exactly.
TEST(ModelSwitch, PosedKeysAreCarriedOverAndTheSwitchIsOneUndoStep) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 10).is_ok());
  s.move_root(KeyId::kLast, {15, 0, 0});
  const KeyState posed = s.keys();
  const std::size_t steps = s.history().undo_count();
  const auto other = model_without_collars();
  s.set_model(other, "other.safetensors");
  EXPECT_EQ(s.model(), other.get());
  EXPECT_EQ(s.history().undo_count(), steps + 1);  // one step, the history before it kept
  EXPECT_EQ(s.history().undo_label(), "switch model");
  const KeyState carried = s.keys();
  ASSERT_EQ(carried.first.size(), other->info.profile.feature_dim());
  EXPECT_TRUE(keeps_bone_lengths_of(s.profile(), carried.last));
  // The same pose on the new bones: the root scaled by the bodies' height ratio k (the same k
  // for both keys and the velocity, near 1 for one body), each bone both skeletons share turned
  // the same way.
  const JointProfile& a = fixture().model->info.profile;
  const float k = joint_position(carried.first, 0).norm() / joint_position(posed.first, 0).norm();
  EXPECT_NEAR(k, 1.0f, 0.1f);
  EXPECT_LT((joint_position(carried.last, 0) - k * joint_position(posed.last, 0)).norm(), kCarryToleranceCm);
  EXPECT_LT((carried.root_velocity - k * posed.root_velocity).norm(), kCarryToleranceCm);
  for (const auto& [child, parent] : {std::pair{"lHand", "lForeArm"}, {"rFoot", "rShin"}, {"head", "neck"}}) {
    const JointProfile& b = s.profile();
    const Eigen::Vector3f was = joint_position(posed.last, joint(a, child)) - joint_position(posed.last, joint(a, parent));
    const Eigen::Vector3f now = joint_position(carried.last, joint(b, child)) - joint_position(carried.last, joint(b, parent));
    EXPECT_GT(was.normalized().dot(now.normalized()), std::cos(kCarryToleranceDeg * 3.14159265f / 180)) << child;
  }
  EXPECT_TRUE(carried.edited);
  ASSERT_EQ(s.clips().size(), 1u);
  EXPECT_TRUE(s.clips()[0].model_can_use());
  EXPECT_EQ(s.clips()[0].clip.positions.cols(), other->info.profile.feature_dim());

  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.model(), fixture().model.get());
  EXPECT_EQ(s.model_path(), "test.safetensors");
  EXPECT_TRUE(s.keys() == posed);
  EXPECT_EQ(s.clips()[0].clip.positions.cols(), 66);
  ASSERT_TRUE(s.undo());  // the edit before the switch is still there
  EXPECT_FALSE(s.keys().edited);
  ASSERT_TRUE(s.redo());
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.model(), other.get());
  EXPECT_TRUE(s.keys() == carried);
}

// A model no loaded clip fits: the clips stay (unusable, as a partial rig), clip keys stand on
// the new rest pose, posed keys that cannot be carried over give way to the demo keys with a
// message; undo brings back the previous model, the usable clips and the keys.
TEST(ModelSwitch, ClipsTheNewModelCannotUseStayAndUndoBringsThemBack) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 20).is_ok());
  const KeyState from_clip = s.keys();
  const auto tail = model_with_tail();
  s.messages.clear();
  s.set_model(tail, "tail.safetensors");
  ASSERT_EQ(s.clips().size(), 1u);
  EXPECT_FALSE(s.clips()[0].model_can_use());
  EXPECT_EQ(s.clips()[0].clip.frame_count(), 120);  // the file's frames
  ASSERT_FALSE(s.messages.empty());
  EXPECT_NE(s.messages.front().find("synthetic.bvh"), std::string::npos) << s.messages.front();
  EXPECT_NE(s.messages.front().find("tail"), std::string::npos) << s.messages.front();
  EXPECT_EQ(s.keys().clip, 0);
  EXPECT_EQ(s.keys().first.size(), tail->info.profile.feature_dim());
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.model(), fixture().model.get());
  EXPECT_TRUE(s.clips()[0].model_can_use());
  EXPECT_TRUE(s.keys() == from_clip);
  EXPECT_TRUE(s.ground_truth().has_value());

  s.move_root(KeyId::kFirst, {0, 0, 5});
  const KeyState posed = s.keys();
  s.messages.clear();
  s.set_model(tail, "tail.safetensors");
  ASSERT_FALSE(s.messages.empty());
  EXPECT_NE(s.messages.back().find("posed keys could not be moved"), std::string::npos) << s.messages.back();
  EXPECT_NE(s.messages.back().find("Undo"), std::string::npos) << s.messages.back();
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.keys() == posed);
}

// A mapping pick that the keys cannot follow is refused as a whole: the mapping, the clip and
// the keys stay as they were. (A 240 fps rig the model cannot use counts its own frames; once
// usable it is seen at the model's 30 fps, where keys over 11 file frames span 2 frames, fewer
// than a transition's 3.)
// A mapping pick on a clip at another rate than the model's: the keys stay at the same file
// frames and the whole pick is taken (when the keys could not follow, remap_clip puts the entry
// back as it was: all or nothing). Before keys counted the file's own frames, this pick moved a
// 240 fps clip's keys 0 … 10 into a 30 fps view of 5 frames and was committed half-way.
TEST(Mapping, APickOnAClipAtAnotherRateKeepsTheKeysAtTheirFileFrames) {
  auto slow = std::make_shared<Model>(*fixture().model);
  slow->info.fps = 30;
  StudioState s;
  s.set_model(slow, "slow.safetensors");
  const fs::path path = fixture().dir / "synthetic-240.bvh";
  ASSERT_TRUE(write_bvh(synthetic_clip(40, 240.0), path).is_ok());
  // The user's mapping file names a joint the file does not have: the model cannot use the rig.
  UserMapping wrong;
  wrong.source = "wrong.json";
  wrong.joints = {{"lShldr", "nope"}};
  auto r = s.load_clip(path, &wrong);
  ASSERT_TRUE(r.is_ok()) << r.message();
  ASSERT_FALSE(s.clips()[*r].model_can_use()) << "the test needs a rig the model cannot use";
  ASSERT_TRUE(s.set_keys_from_clip(*r, 0, 10).is_ok());
  const int shoulder = s.clips()[*r].rig->clip.skeleton.find("lShldr");
  const Status st = s.set_clip_mapping(*r, joint(s.profile(), "lShldr"), shoulder);
  ASSERT_TRUE(st.is_ok()) << st.message();
  EXPECT_TRUE(s.clips()[*r].model_can_use());
  EXPECT_EQ(s.clips()[*r].clip.frame_count(), 40);  // the file's frames, whatever the model's rate
  EXPECT_EQ(s.keys().clip, *r);
  EXPECT_EQ(s.keys().start, 0);
  EXPECT_EQ(s.keys().end, 10);
}

// Keys taken from a rig the model cannot use, then a model of the same skeleton with another f:
// the end key moves with the length but stays a whole pose (the rest pose the keys stand on), so
// rotating, mirroring or saving it reads and writes 66 numbers.
TEST(StudioState, KeysOfAnUnusableRigStayWholePosesWhenTheModelsLengthChanges) {
  StudioState s;
  s.set_model(fixture().model, "test.safetensors");
  const fs::path path = write_upper_body_clip("upper-body-long.bvh", 100);
  auto r = s.load_clip(path);
  ASSERT_TRUE(r.is_ok()) << r.message();
  ASSERT_FALSE(s.clips()[*r].model_can_use());
  ASSERT_TRUE(s.set_keys_from_clip(*r, 0, 29).is_ok());
  auto longer = std::make_shared<Model>(*fixture().model);
  longer->info.frames = 60;
  longer->info.artn_plus_index = 0;
  s.set_model(longer, "test-60.safetensors");
  EXPECT_EQ(s.keys().end, 59);
  EXPECT_EQ(s.keys().frames, 60);
  EXPECT_EQ(s.keys().first.size(), s.profile().feature_dim());
  EXPECT_EQ(s.keys().last.size(), s.profile().feature_dim());
}

// Another rig (Mixamo-style names, no buttocks or abdomen names the model knows) is retargeted to
// the model's skeleton: it loads, with the profile's 22 joints and the hip where the file has it.
TEST(StudioState, AClipOfAnotherRigIsRetargetedToTheModelsSkeleton) {
  StudioState s;
  s.set_model(fixture().model, "test.safetensors");
  Clip c = synthetic_clip(60);
  const std::pair<const char*, const char*> names[] = {
      {"hip", "Hips"}, {"abdomen", "Spine"}, {"chest", "Spine2"}, {"neck", "Neck"}, {"head", "Head"},
      {"rCollar", "RightShoulder"}, {"rShldr", "RightArm"}, {"rForeArm", "RightForeArm"}, {"rHand", "RightHand"},
      {"lCollar", "LeftShoulder"}, {"lShldr", "LeftArm"}, {"lForeArm", "LeftForeArm"}, {"lHand", "LeftHand"},
      {"rButtock", "RightHipJoint"}, {"rThigh", "RightUpLeg"}, {"rShin", "RightLeg"}, {"rFoot", "RightFoot"},
      {"lButtock", "LeftHipJoint"}, {"lThigh", "LeftUpLeg"}, {"lShin", "LeftLeg"}, {"lFoot", "LeftFoot"}};
  for (auto& j : c.skeleton.joints)
    for (const auto& [from, to] : names)
      if (j.name == from) j.name = to;
  const fs::path path = fixture().dir / "mixamo-like.bvh";
  ASSERT_TRUE(write_bvh(c, path).is_ok());
  auto r = s.load_clip(path);
  ASSERT_TRUE(r.is_ok()) << r.message();
  const MotionClip& loaded = s.clips()[*r].clip;
  EXPECT_EQ(loaded.positions.cols(), 66);
  EXPECT_EQ(loaded.frame_count(), 60);
  const JointPositions all = forward_kinematics(c);
  for (int f = 0; f < 60; ++f) {  // the hip: scaled by the height ratio of the same body, ≈ 1
    const Eigen::RowVector3f hip = all.block<1, 3>(f, 0);
    const float off = (loaded.positions.block<1, 3>(f, 0) - hip).norm();
    EXPECT_LT(off, 0.02f * hip.norm() + 0.5f) << "frame " << f;
  }
}

// A clip with fewer frames than a transition (a T-pose, a held pose) loads as a pose source:
// keys cannot come from it (the message says what to do instead), Copy pose puts it on a key;
// a file with no frames at all is refused by name.
TEST(StudioState, AOneFrameClipLoadsAsAPoseToCopy) {
  StudioState s = state_with_clip();
  Clip c = synthetic_clip(30);
  const JointPositions all = forward_kinematics(c);
  c.channels.conservativeResize(1, Eigen::NoChange);
  const fs::path path = fixture().dir / "one-pose.bvh";
  ASSERT_TRUE(write_bvh(c, path).is_ok());
  auto r = s.load_clip(path);
  ASSERT_TRUE(r.is_ok()) << r.message();
  const ClipEntry& e = s.clips()[*r];
  EXPECT_TRUE(e.pose_only());
  EXPECT_FALSE(s.clips()[0].pose_only());
  EXPECT_EQ(e.clip.frame_count(), 1);
  const Status keys = s.set_keys_from_clip(*r, 0, 0);
  ASSERT_FALSE(keys.is_ok());
  EXPECT_NE(keys.message().find("one-pose.bvh has 1 frame: a transition needs at least 3"), std::string::npos) << keys.message();
  EXPECT_NE(keys.message().find("Copy pose"), std::string::npos) << keys.message();
  ASSERT_TRUE(s.copy_pose_from_clip(KeyId::kLast, *r, 0).is_ok());
  EXPECT_TRUE(s.keys().last.isApprox(e.clip.positions.row(0)));
  EXPECT_LT((s.keys().last.segment<3>(0) - all.block<1, 3>(0, 0)).norm(), 1e-3f);  // the file's hip
  EXPECT_FALSE(s.copy_pose_from_clip(KeyId::kFirst, *r, 1).is_ok());

  c.channels.resize(0, c.channels.cols());
  const fs::path empty = fixture().dir / "no-frames.bvh";
  ASSERT_TRUE(write_bvh(c, empty).is_ok());
  auto none = s.load_clip(empty);
  ASSERT_FALSE(none.is_ok());
  EXPECT_NE(none.message().find("no-frames.bvh"), std::string::npos) << none.message();
  EXPECT_NE(none.message().find("no frames"), std::string::npos) << none.message();
}

TEST(PoseEdit, RotatingAJointMovesOnlyItsSubtreeAndKeepsBoneLengths) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  const JointProfile& p = s.profile();
  const KeyPose before = s.keys().last;
  const int shoulder = joint(p, "rShldr"), hand = joint(p, "rHand"), head = joint(p, "head");
  s.rotate_joint(KeyId::kLast, shoulder, Eigen::Quaternionf(Eigen::AngleAxisf(0.8f, Eigen::Vector3f::UnitZ())));
  const KeyPose& after = s.keys().last;
  EXPECT_LT(max_bone_length_change_cm(p, after, before), kBoneToleranceCm);
  EXPECT_GT((joint_position(after, hand) - joint_position(before, hand)).norm(), 1.0f);
  EXPECT_LT((joint_position(after, shoulder) - joint_position(before, shoulder)).norm(), kPositionToleranceCm);
  EXPECT_LT((joint_position(after, head) - joint_position(before, head)).norm(), kPositionToleranceCm);
  EXPECT_TRUE(s.keys().first.isApprox(s.clips()[0].clip.positions.row(0)));  // the other key is untouched
  EXPECT_FALSE(s.ground_truth().has_value());
  EXPECT_FALSE(s.ground_truth_missing_reason().empty());
}

TEST(PoseEdit, MirrorSwapsLeftAndRightAndTwiceIsIdentity) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  const JointProfile& p = s.profile();
  s.rotate_joint(KeyId::kFirst, joint(p, "rShldr"), Eigen::Quaternionf(Eigen::AngleAxisf(1.0f, Eigen::Vector3f::UnitZ())));
  const KeyPose raised = s.keys().first;
  s.mirror(KeyId::kFirst);
  const KeyPose mirrored = s.keys().first;
  // The raised right hand is now the left hand, at the same height.
  EXPECT_NEAR(mirrored[3 * joint(p, "lHand") + 1], raised[3 * joint(p, "rHand") + 1], kPositionToleranceCm);
  EXPECT_LT(max_bone_length_change_cm(p, mirrored, raised), kBoneToleranceCm);
  s.mirror(KeyId::kFirst);
  EXPECT_TRUE(s.keys().first.isApprox(raised, 1e-5f));
}

// The studio's Mirror swaps the partners of core's one side table (the mirroring augmentation's)
// and reflects across the body's left as the model's facing turn sees it (the same across pairs).
TEST(PoseEdit, MirrorUsesTheSideTableAndAcrossPairsOfTheAugmentation) {
  const JointProfile& p = fixture().model->info.profile;
  ASSERT_EQ(p.name, "cmu-aclstm-22");
  auto map = mirror_map(p);
  ASSERT_TRUE(map) << map.message();
  EXPECT_EQ(mirror_partners(p), *map);
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  // The upper body twisted 40° against the hips: the buttocks alone no longer say where the
  // body faces.
  s.rotate_joint(KeyId::kFirst, joint(p, "chest"), Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitY())));
  const KeyPose pose = s.keys().first;
  // The facing turn puts the across vector on +X: so it puts the studio's body left there.
  const VerticalTurn face = facing_turn(pose, across_pairs(p));
  EXPECT_GT(face.apply(body_left(p, pose)).x(), 1 - 1e-5f);
}

TEST(PoseEdit, RestPoseIsFkOfRestOffsets) {
  const JointProfile& p = fixture().model->info.profile;
  const KeyPose rest = rest_pose(p, Eigen::Vector3f(1, 2, 3));
  EXPECT_TRUE(joint_position(rest, 0).isApprox(Eigen::Vector3f(1, 2, 3)));
  for (int j = 1; j < p.joint_count(); ++j)
    EXPECT_NEAR(bone_length(p, rest, j), p.rest_offsets_cm.row(j).norm(), kBoneToleranceCm) << p.joint_names[j];
}

TEST(History, EveryEditUndoesAndRedoesAndADragIsOneStep) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  const KeyState from_clip = s.keys();
  s.move_root(KeyId::kLast, {10, 0, 0});
  const KeyState moved = s.keys();
  s.begin_drag("gizmo");
  for (int i = 0; i < 5; ++i)
    s.rotate_joint(KeyId::kLast, 5, Eigen::Quaternionf(Eigen::AngleAxisf(0.1f, Eigen::Vector3f::UnitY())));
  s.end_drag();
  const KeyState rotated = s.keys();
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.keys() == moved);  // the whole drag in one step
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.keys() == from_clip);
  ASSERT_TRUE(s.redo());
  ASSERT_TRUE(s.redo());
  EXPECT_TRUE(s.keys() == rotated);
  EXPECT_FALSE(s.redo());
  const auto r = s.revision();
  s.undo();
  EXPECT_GT(s.revision(), r);  // undo is a change the worker must see
}

// Moves and velocities past what the project file reads back (±kMaxKeyCoordinateCm) are ignored
// like non-finite ones, so the autosave of any document the studio holds opens again (the
// randomized sequence test found a typed 1e30 cm move saving a project that could not be read).
TEST(PoseEdit, AMoveOrVelocityTheProjectFileCannotHoldIsIgnored) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 10).is_ok());
  const KeyState before = s.keys();
  s.move_root(KeyId::kLast, {1e30f, 0, 0});
  s.move_root(KeyId::kFirst, {0, 0, -2 * kMaxKeyCoordinateCm});
  s.set_root_velocity({0, 2 * kMaxKeyCoordinateCm, 0});
  EXPECT_TRUE(s.keys() == before);
  s.move_root(KeyId::kLast, {500, 0, 0});  // an ordinary move still moves
  EXPECT_FALSE(s.keys() == before);
  auto back = project_from_json(project_to_json(project_of(s)), "p.json");
  ASSERT_TRUE(back.is_ok()) << back.message();
  EXPECT_TRUE(back->keys == s.keys());
}

// A mapping pick is no undo step, and undo after one gives keys taken from the clip as it is mapped
// now: unedited clip keys are always the one route's keys of their frames (the randomized sequence
// test, test_studio_random.cpp, found undo bringing back keys of the mapping before the pick).
TEST(History, UndoAfterAMappingPickGivesTheClipsKeysAsMappedNow) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 10).is_ok());
  const KeyState automatic = s.keys();
  ASSERT_TRUE(s.set_keys_from_clip(0, 40).is_ok());
  const std::size_t steps = s.history().undo_count();
  const Status st = s.set_clip_mapping(0, joint(s.profile(), "rCollar"), -1);
  ASSERT_TRUE(st.is_ok()) << st.message();
  EXPECT_EQ(s.history().undo_count(), steps);  // the pick itself is not undone
  const KeyState picked = s.keys();
  auto keys_of = [&](int start, int end) {
    auto ck = clip_keys(*s.clips()[0].rig, s.model()->info, start, end);
    EXPECT_TRUE(ck.is_ok()) << ck.message();
    return ck->keys;
  };
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.keys().start, 10);  // straight to the edit before the pick
  const TransitionKeys now = keys_of(10, s.keys().end);
  EXPECT_TRUE(s.keys().first == now.first && s.keys().last == now.last && s.keys().root_velocity == now.root_velocity);
  EXPECT_FALSE(s.keys() == automatic) << "the virtual collar moves the keys; the test needs a pick that does";
  ASSERT_TRUE(s.redo());
  EXPECT_TRUE(s.keys() == picked);
}

// Model info says where the weights came from: a fine-tuned model that kept its starting
// weights names the file it started from instead of reading "0 epochs" as untrained.
TEST(ModelSummary, WeightsOriginNamesTheStartOfAFineTunedModel) {
  ModelInfo m;
  m.epochs = 50, m.best_epoch = 45;
  EXPECT_EQ(weights_origin(m), "50 epochs (weights of epoch 45)");
  m.training_config = "{\"epochs\":400,\"init_from\":\"both30.safetensors\",\"frames\":60}";
  EXPECT_EQ(fine_tuned_from(m), "both30.safetensors");
  m.epochs = 12, m.best_epoch = 9;
  EXPECT_EQ(weights_origin(m), "fine-tuned from both30.safetensors for 12 epochs (weights of epoch 9)");
  m.epochs = 0, m.best_epoch = 0;
  const std::string kept = weights_origin(m);
  EXPECT_NE(kept.find("the weights of both30.safetensors"), std::string::npos) << kept;
  EXPECT_EQ(kept.find("0 epochs"), std::string::npos) << kept;
  m.training_config = "{\"epochs\":400}";
  EXPECT_EQ(weights_origin(m), "untrained (0 epochs)");
  m.training_config = "not json";
  EXPECT_EQ(fine_tuned_from(m), "");
}

TEST(Picking, NearestJointOnTheRay) {
  KeyPose pose(6);
  pose << 0, 0, 0, 0, 0, -50;
  EXPECT_EQ(pick_joint(pose, {0, 0, 100}, {0, 0, -1}, 5), 0);  // the nearer one
  EXPECT_EQ(pick_joint(pose, {0, 4, 100}, {0, 0, -1}, 5), 0);
  EXPECT_EQ(pick_joint(pose, {0, 6, 100}, {0, 0, -1}, 5), -1);
  EXPECT_EQ(pick_joint(pose, {0, 0, -100}, {0, 0, 1}, 5), 1);
}

TEST(GenerationWorker, LatestRequestWinsAndResultsCarryTheirRevision) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  GenerationWorker w;
  for (std::uint64_t r = 1; r <= 5; ++r) w.request({r, s.shared_model(), s.transition_keys()});
  auto result = w.wait_for(5, kWorkerTimeoutMs);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->revision, 5u);
  EXPECT_EQ(result->transition.inter.rows(), 30);
  EXPECT_EQ(result->transition.artn.rows(), 30);
  EXPECT_TRUE(result->transition.inter.row(29).isApprox(s.keys().last));
  EXPECT_FALSE(w.poll().has_value());  // taken
  // Error curves of that result against the ground truth: INTER's ends are exact.
  const ErrorCurves c = error_curves(result->transition, *s.ground_truth(), ErrorSpace::kGlobal, s.model()->info.normalizer);
  ASSERT_EQ(c.per_frame[0].size(), 30);
  EXPECT_NEAR(c.per_frame[0][0], 0, kPositionToleranceCm);
  EXPECT_NEAR(c.per_frame[0][29], 0, kPositionToleranceCm);
}

// An exception inside a request (here std::bad_alloc: a transition of 2·10⁹ frames is 500 GB)
// is that request's result; the worker keeps running and serves the next request.
TEST(GenerationWorker, AnExceptionInARequestIsItsResultAndTheNextRequestIsServed) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  GenerationWorker w;
  TransitionKeys huge = s.transition_keys();
  huge.frames = 2'000'000'000;
  w.request({1, s.shared_model(), huge});
  auto failed = w.wait_for(1, kWorkerTimeoutMs);
  ASSERT_TRUE(failed.has_value());
  EXPECT_EQ(failed->revision, 1u);
  EXPECT_NE(failed->error.find("generation failed"), std::string::npos) << failed->error;
  EXPECT_EQ(failed->transition.inter.rows(), 0);
  w.request({2, s.shared_model(), s.transition_keys()});
  auto next = w.wait_for(2, kWorkerTimeoutMs);
  ASSERT_TRUE(next.has_value());
  EXPECT_TRUE(next->error.empty()) << next->error;
  EXPECT_EQ(next->transition.artn.rows(), 30);
}

// Requests made while one runs replace each other: only the newest of them is generated. The
// finished hook holds the worker after the first result until four more requests are in.
TEST(GenerationWorker, RequestsSupersededWhileOneRunsAreDropped) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  GenerationWorker w;
  std::mutex m;
  std::condition_variable cv;
  bool first_done = false, released = false;
  std::atomic<int> calls{0};
  w.set_on_finished([&] {
    std::unique_lock lock(m);
    if (++calls == 1) {
      first_done = true;
      cv.notify_all();
      cv.wait(lock, [&] { return released; });
    }
  });
  w.request({1, s.shared_model(), s.transition_keys()});
  {
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::milliseconds(kWorkerTimeoutMs), [&] { return first_done; }));
  }
  for (std::uint64_t r = 2; r <= 5; ++r) w.request({r, s.shared_model(), s.transition_keys()});
  {
    std::lock_guard lock(m);
    released = true;
  }
  cv.notify_all();
  auto last = w.wait_for(5, kWorkerTimeoutMs);
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->revision, 5u);
  for (int k = 0; k < 100 && w.busy(); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(calls.load(), 2);  // revisions 1 and 5; 2, 3 and 4 never ran
  w.set_on_finished({});
}

// The Errors panel's motion quality: linear interpolation has no velocity change at the switch and
// no jerk; the ground truth keeps its bones; with a profile and rate the figures are filled, and
// they are the core measures of the same frames (motion_quality.hpp, tested by hand there).
TEST(ErrorCurves, MotionQualityOfTheCurrentTransition) {
  StudioState s = state_with_clip();
  s.set_key_velocity(false);  // the paper's keys: INTER is linear
  ASSERT_TRUE(s.set_keys_from_clip(0, 10).is_ok());
  TransitionGenerator generator(*s.model());
  const Transition t = generator.generate(s.transition_keys());
  const JointPositions truth = *s.ground_truth();
  const ErrorCurves none = error_curves(t, truth, ErrorSpace::kGlobal, s.model()->info.normalizer);
  EXPECT_EQ(none.jerk[kArtnPlusCurve], 0.0f);  // no profile: not measured
  const ErrorCurves c = error_curves(t, truth, ErrorSpace::kGlobal, s.model()->info.normalizer, &s.profile(), s.model()->info.fps);
  EXPECT_LT(c.switch_dv[0], 1e-3f);  // INTER
  EXPECT_LT(c.jerk[0], 1e-3f);
  EXPECT_GT(c.jerk[kArtnPlusCurve], 0.0f);  // an untrained network jitters
  EXPECT_LT(c.bone_cm[kCurveMethods], 0.05f);  // the ground truth is a rigid skeleton
  EXPECT_GT(c.bone_cm[0], c.bone_cm[kCurveMethods]);  // INTER shortens bones that turn
  EXPECT_GE(c.skate_cm[0], 0.0f);
}

// With the clip's velocity at the keys (the default), every method leaves x_1 and arrives at x_f
// with the clip's steps there, so spliced into the clip at the model's rate it changes velocity at
// the keys no more than the clip itself does; off, INTER keeps its own steps. Posed keys arrive
// with the end key's handle; it is one undo step and the project keeps it.
TEST(KeyVelocityInStudio, ClipKeysArriveWithTheClipsVelocityAndPosedKeysWithTheHandle) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 10).is_ok());
  const TransitionKeys keys = s.transition_keys();
  ASSERT_EQ(keys.velocities.start.size(), keys.first.size());
  ASSERT_EQ(keys.velocities.end.size(), keys.first.size());
  TransitionGenerator generator(*s.model());
  const Transition t = generator.generate(keys);
  const int f = keys.frames;
  for (const JointPositions* m : {&t.inter, &t.hermite, &t.slerp, &t.artn, &t.artn_plus}) {
    SCOPED_TRACE(m == &t.inter ? "INTER" : m == &t.hermite ? "HERMITE" : m == &t.slerp ? "SLERP" : m == &t.artn ? "ARTN" : "ARTN+");
    JointPositions spliced(f + 2, m->cols());
    spliced << keys.first - keys.velocities.start, *m, keys.last + keys.velocities.end;
    EXPECT_LT(max_velocity_change_at(spliced, 1), kVelocityTolCm);
    EXPECT_LT(max_velocity_change_at(spliced, f), kVelocityTolCm);
    EXPECT_TRUE(m->row(0) == keys.first && m->row(f - 1) == keys.last);  // the keys, bit for bit
  }
  // Off: the paper's keys, INTER linear again.
  s.set_key_velocity(false);
  const TransitionKeys plain = s.transition_keys();
  EXPECT_FALSE(plain.velocities.any());
  const Transition p = generator.generate(plain);
  EXPECT_TRUE(p.inter.isApprox(interpolate_linear(plain.first, plain.last, f)));
  s.set_key_velocity(true);
  // Posed keys: the end handle (zero by default: the body comes to rest on x_f).
  s.set_demo_keys();
  EXPECT_FALSE(s.transition_keys().velocities.start.size());
  EXPECT_TRUE(s.transition_keys().velocities.end.isZero());
  s.set_end_velocity(Eigen::Vector3f(1, 0, 2));
  const TransitionKeys posed = s.transition_keys();
  EXPECT_EQ(posed.velocities.end.segment<3>(3 * 5), Eigen::RowVector3f(1, 0, 2));
  const Transition q = generator.generate(posed);
  EXPECT_NEAR((q.artn.row(posed.frames - 1) - q.artn.row(posed.frames - 2)).segment<3>(3 * 5).norm(),
              Eigen::Vector3f(1, 0, 2).norm(), kVelocityTolCm);
  s.set_end_velocity(Eigen::Vector3f(std::nanf(""), 0, 0));  // ignored
  EXPECT_EQ(s.keys().end_velocity, Eigen::Vector3f(1, 0, 2));
  const Project saved = project_of(s);
  auto read = project_from_json(project_to_json(saved), "test");
  ASSERT_TRUE(read.is_ok()) << read.message();
  EXPECT_EQ(read->keys.end_velocity, Eigen::Vector3f(1, 0, 2));
  EXPECT_TRUE(read->key_velocity);
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.keys().end_velocity.isZero());
}

TEST(ErrorCurves, OneCurvePerMethodAndHermiteEndsOnTheKeys) {
  StudioState s = state_with_clip();
  s.set_key_velocity(false);
  ASSERT_TRUE(s.set_keys_from_clip(0, 10).is_ok());
  TransitionGenerator generator(*s.model());
  const Transition t = generator.generate(s.transition_keys());
  const JointPositions truth = *s.ground_truth();
  EXPECT_EQ((std::vector<Method>(kCurveMethodIds.begin(), kCurveMethodIds.end())),
            (std::vector<Method>{Method::kInter, Method::kSlerp, Method::kHermite, Method::kArtn, Method::kArtnPlus}));
  for (ErrorSpace space : {ErrorSpace::kFeatures, ErrorSpace::kGlobal, ErrorSpace::kNormalized}) {
    SCOPED_TRACE(space_name(space));
    const ErrorCurves c = error_curves(t, truth, space, s.model()->info.normalizer);
    // Each curve is its own method's, in the requested space.
    const FeatureMatrix gt = in_space(truth, space, &s.model()->info.normalizer);
    const JointPositions* methods[] = {&t.inter, &t.slerp, &t.hermite, &t.artn, &t.artn_plus};
    for (int m = 0; m < kCurveMethods; ++m) {
      const FeatureMatrix p = in_space(*methods[m], space, &s.model()->info.normalizer);
      ASSERT_EQ(c.per_frame[m].size(), 30) << method_key(kCurveMethodIds[m]);
      EXPECT_TRUE(c.per_frame[m].isApprox(frame_errors(p, gt))) << method_key(kCurveMethodIds[m]);
      EXPECT_FLOAT_EQ(c.eq1[m], eq1_error(p, gt)) << method_key(kCurveMethodIds[m]);
    }
    // HERMITE is not INTER (it starts with the root's velocity g_2), nor is SLERP.
    EXPECT_GT((c.per_frame[2] - c.per_frame[0]).cwiseAbs().maxCoeff(), kPositionToleranceCm);
    EXPECT_GT((c.per_frame[1] - c.per_frame[0]).cwiseAbs().maxCoeff(), kPositionToleranceCm);
  }
  // In global positions HERMITE starts on x_1 and rests on x_f: no error at frame 1 nor at frame f.
  // (In feature spaces the root slot is a velocity, which the keys do not pin at x_f.)
  const ErrorCurves c = error_curves(t, truth, ErrorSpace::kGlobal, s.model()->info.normalizer);
  EXPECT_NEAR(c.per_frame[2][0], 0, kPositionToleranceCm);
  EXPECT_NEAR(c.per_frame[2][29], 0, kPositionToleranceCm);
  EXPECT_GT(c.per_frame[2].segment(1, 28).maxCoeff(), kPositionToleranceCm);  // an error between the keys
  // SLERP passes through the keys too (core/slerp.hpp: the keys bit for bit).
  EXPECT_NEAR(c.per_frame[1][0], 0, kPositionToleranceCm);
  EXPECT_NEAR(c.per_frame[1][29], 0, kPositionToleranceCm);

  // By hand: every method is the truth but HERMITE, 3 cm off in one coordinate of frame 11, so its
  // curve alone sets the plot's scale.
  constexpr float kOffCm = 3.0f;
  Transition exact;
  exact.inter = exact.slerp = exact.hermite = exact.artn = exact.artn_plus = truth;
  exact.hermite(10, 4) += kOffCm;
  const ErrorCurves e = error_curves(exact, truth, ErrorSpace::kGlobal, s.model()->info.normalizer);
  EXPECT_NEAR(e.per_frame[2][10], kOffCm, kPositionToleranceCm);
  EXPECT_NEAR(e.eq1[2], kOffCm / 30, kPositionToleranceCm);
  EXPECT_NEAR(e.max_error, kOffCm, kPositionToleranceCm);
  for (int m : {0, 1, 3, 4}) EXPECT_NEAR(e.eq1[m], 0, kPositionToleranceCm) << method_key(kCurveMethodIds[m]);
}

// Each stored result calls the worker's on_finished hook (the window posts an empty event there, so
// its idle wait wakes and draws the exact result after a drag); a cleared hook is not called.
TEST(GenerationWorker, EachResultCallsTheFinishedHook) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  GenerationWorker w;
  std::atomic<int> calls{0};
  w.set_on_finished([&] { ++calls; });
  w.request({1, s.shared_model(), s.transition_keys()});
  ASSERT_TRUE(w.wait_for(1, kWorkerTimeoutMs).has_value());
  for (int k = 0; k < 200 && calls.load() < 1; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(calls.load(), 1);
  w.set_on_finished({});
  w.request({2, s.shared_model(), s.transition_keys()});
  ASSERT_TRUE(w.wait_for(2, kWorkerTimeoutMs).has_value());
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(calls.load(), 1);
}

// The worker's transitions have the skeleton's bone lengths (what the panes draw), every method.
TEST(GenerationWorker, PanesDrawTheSkeletonsBoneLengths) {
  StudioState s = state_with_clip();
  s.set_demo_keys();  // posed on the skeleton: the keys are rigid too
  GenerationWorker w;
  w.request({1, s.shared_model(), s.transition_keys()});
  auto r = w.wait_for(1, kWorkerTimeoutMs);
  ASSERT_TRUE(r.has_value());
  const Transition& t = r->transition;
  for (const JointPositions* m : {&t.inter, &t.hermite, &t.slerp, &t.artn, &t.artn_plus})
    EXPECT_LT(bone_length_deviation_cm(s.profile(), *m), kBoneToleranceCm);
  // Without the re-layout INTER would shorten the bones that turn between the keys.
  const Transition raw = TransitionGenerator(*s.model()).generate(s.transition_keys());
  EXPECT_GT(bone_length_deviation_cm(s.profile(), raw.inter), 10 * kBoneToleranceCm);
}

TEST(GenerationWorker, DragPreviewRunsWithHalfWeightsCloseToExact) {
  // A preview (drag open) runs ARTN with fp16 weights: not bit-identical to the exact result, but
  // within a fraction of a centimetre of it; the flag comes back with the result.
  constexpr float kPreviewToleranceCm = 0.5f;
  StudioState s = state_with_clip();
  s.set_key_velocity(false);  // ARTN's own frames (the key-velocity correction scales its last steps' drift)
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  GenerationWorker w;
  w.request({1, s.shared_model(), s.transition_keys(), /*preview=*/true});
  auto preview = w.wait_for(1, kWorkerTimeoutMs);
  w.request({2, s.shared_model(), s.transition_keys(), /*preview=*/false});
  auto exact = w.wait_for(2, kWorkerTimeoutMs);
  ASSERT_TRUE(preview.has_value() && exact.has_value());
  EXPECT_TRUE(preview->preview);
  EXPECT_FALSE(exact->preview);
  const float diff_cm = (preview->transition.artn - exact->transition.artn).cwiseAbs().maxCoeff();
  if (nn::packed::available()) {
    EXPECT_GT(diff_cm, 0.0f);  // fp16 panels need AVX-512; else exact
  }
  EXPECT_LT(diff_cm, kPreviewToleranceCm);
}

TEST(ProjectFile, RoundTripRestoresKeysEditsAndView) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 20).is_ok());
  s.rotate_joint(KeyId::kLast, 5, Eigen::Quaternionf(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitX())));
  s.view.layout = Layout::kOverlay;
  s.view.yaw_deg = 77;
  s.selection = {KeyId::kFirst, 3};
  const fs::path path = fixture().dir / "project.json";
  Project p = project_of(s);
  ASSERT_TRUE(save_project(path, p).is_ok());
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  auto read = read_project(path);
  ASSERT_TRUE(read.is_ok()) << read.message();
  StudioState t;
  t.set_model(fixture().model, "test.safetensors");
  ASSERT_TRUE(apply_project(t, *read).is_ok());
  EXPECT_TRUE(t.keys().last.isApprox(s.keys().last));
  EXPECT_TRUE(t.keys().edited);
  EXPECT_EQ(t.keys().start, 20);
  EXPECT_EQ(t.view.layout, Layout::kOverlay);
  EXPECT_FLOAT_EQ(t.view.yaw_deg, 77);
  EXPECT_EQ(t.selection.joint, 3);
}

TEST(ProjectFile, MalformedFieldsAreErrorsNamingTheField) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  const Json good = project_to_json(project_of(s));
  auto expect_error = [&](const char* text, const char* field) {
    auto j = parse_json(text);
    ASSERT_TRUE(j.is_ok()) << text;
    auto r = project_from_json(*j, "p.json");
    ASSERT_FALSE(r.is_ok()) << text;
    EXPECT_NE(r.message().find(field), std::string::npos) << r.message();
  };
  expect_error("[]", "expected a JSON object");
  expect_error(R"({"format":"other","version":1})", "format");
  Json j = good;
  j.set("version", 7);
  expect_error(write_json(j).c_str(), "version");
  j = good;
  Json keys = *j.find("keys");
  keys.set("frames", "thirty");
  j.set("keys", keys);
  expect_error(write_json(j).c_str(), "keys.frames");
  j = good;
  keys = *j.find("keys");
  Json first = *keys.find("first");
  first.as_array()[3] = "x";
  keys.set("first", first);
  j.set("keys", keys);
  expect_error(write_json(j).c_str(), "keys.first[3]");
  j = good;
  keys = *j.find("keys");
  keys.set("last", Json::array());
  j.set("keys", keys);
  expect_error(write_json(j).c_str(), "keys.last");
  j = good;
  Json view = *j.find("view");
  view.set("layout", "sideways");
  j.set("view", view);
  expect_error(write_json(j).c_str(), "view.layout");
  // Not JSON at all: the reader names the file.
  const fs::path bad = fixture().dir / "bad.json";
  std::ofstream(bad) << "{\"format\": ";
  auto r = read_project(bad);
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.message().find("bad.json"), std::string::npos);
}

TEST(Config, RecentFilesPersistNewestFirstWithoutDuplicates) {
  RecentFiles r;
  r.add_clip("/a.bvh"), r.add_clip("/b.bvh"), r.add_clip("/a.bvh");
  ASSERT_EQ(r.clips.size(), 2u);
  EXPECT_EQ(r.clips[0], "/a.bvh");
  const fs::path file = fixture().dir / "recent.json";
  ASSERT_TRUE(save_recent(file, r).is_ok());
  auto back = read_recent(file);
  ASSERT_TRUE(back.is_ok());
  EXPECT_EQ(back->clips, r.clips);
  std::ofstream(file) << R"({"clips": [1]})";
  EXPECT_FALSE(read_recent(file).is_ok());
  ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(config_dir(), fs::path("/tmp/xdg-test/inbetween"));
}

TEST(Options, FlagsParseAndErrorsNameTheFlag) {
  auto o = parse_studio_options({"--model", "m.safetensors", "--clip", "c.bvh", "--start", "12", "--screenshot", "s.png"});
  ASSERT_TRUE(o.is_ok());
  EXPECT_EQ(o->start, 12);
  EXPECT_EQ(o->exit_after_frames, 10);
  EXPECT_FALSE(o->restore);
  auto bad = parse_studio_options({"--start", "x"});
  ASSERT_FALSE(bad.is_ok());
  EXPECT_EQ(bad.message(), "flag --start: 'x' is not a whole number");
  auto two = parse_studio_options({"--clip", "a.bvh", "--clip", "b.bvh", "--layout", "overlay", "--width", "800"});
  ASSERT_TRUE(two.is_ok()) << two.message();
  EXPECT_EQ(two->clips, (std::vector<std::string>{"a.bvh", "b.bvh"}));
  EXPECT_EQ(two->layout, "overlay");
  EXPECT_EQ(two->width, 800);
  EXPECT_FALSE(two->start.has_value());
  EXPECT_FALSE(parse_studio_options({"--layout", "grid"}).is_ok());
  EXPECT_FALSE(parse_studio_options({"--width", "100"}).is_ok());  // below 320 px
  EXPECT_FALSE(parse_studio_options({"--start", "3"}).is_ok());  // needs --clip
  EXPECT_FALSE(parse_studio_options({"--bogus"}).is_ok());
}

TEST(DemoKeys, StandOnTheFloorAndKeepTheSkeleton) {
  const JointProfile& p = fixture().model->info.profile;
  const KeyState k = demo_keys(p, 30);
  const KeyPose rest = rest_pose(p, Eigen::Vector3f::Zero());
  EXPECT_LT(max_bone_length_change_cm(p, k.first, rest), kBoneToleranceCm);
  EXPECT_LT(max_bone_length_change_cm(p, k.last, rest), kBoneToleranceCm);
  float lowest = 1e9f;
  for (int j = 0; j < p.joint_count(); ++j) lowest = std::min(lowest, k.first[3 * j + 1]);
  EXPECT_NEAR(lowest, 0, 0.5f);
  EXPECT_GT(k.root_velocity.norm(), 0.1f);
}
