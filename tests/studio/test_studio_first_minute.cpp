// What a new user meets in the studio's first minute, checked without a window: a model with
// another f moves the end key, the camera is told to frame keys that moved (and not pose edits),
// the opened work is the bottom of undo, joint angles are absolute, the docked layout follows the
// window and keeps the menu bar free, F12's folder follows XDG, and why INTER's error in features
// is not zero at the keys. Fixtures: a synthetic BVH and two small untrained models (f = 30, 60).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "app/studio/state/config.hpp"
#include "app/studio/state/error_curves.hpp"
#include "app/studio/state/project_file.hpp"
#include "app/studio/state/studio_state.hpp"
#include "app/studio/view/dock_layout.hpp"
#include "core/motion/bvh.hpp"
#include "core/data/dataset.hpp"
#include "core/motion/profile.hpp"
#include "core/motion/synthetic.hpp"

namespace fs = std::filesystem;
using namespace inbetween;
using namespace inbetween::studio;

namespace {

constexpr float kAngleToleranceDeg = 0.05f;  // float round trips of rotations
constexpr float kPositionToleranceCm = 1e-3f;
constexpr float kLayoutTolerancePx = 0.5f;
constexpr int kClipFrames = 200;

struct Fixture {
  fs::path dir, clip_path;
  std::shared_ptr<const Model> model_30, model_60;
};

std::shared_ptr<const Model> small_model(const JointProfile& profile, int frames, int artn_plus_index) {
  auto m = std::make_shared<Model>();
  m->info.profile = profile;
  m->info.frames = frames;
  m->info.artn_plus_index = artn_plus_index;
  const int d = profile.feature_dim();
  m->info.normalizer.mean = Eigen::RowVectorXf::Zero(d);
  m->info.normalizer.std = Eigen::RowVectorXf::Constant(d, 0.5f);
  nn::ArtnShape shape;
  shape.feature_dim = d;
  shape.hidden = 16, shape.encoder = 16, shape.dec1 = 8, shape.dec2 = 8;  // small: fast tests
  m->net = nn::Artn<float>(shape);
  m->net.init(2);
  return m;
}

const Fixture& fixture() {
  static Fixture f = [] {
    Fixture x;
    x.dir = fs::temp_directory_path() / ("studio-first-minute-" + std::to_string(::getpid()));
    fs::create_directories(x.dir);
    x.clip_path = x.dir / "walk.bvh";
    EXPECT_TRUE(write_bvh(synthetic_clip(kClipFrames), x.clip_path).is_ok());
    auto profile = profile_for_clips({x.clip_path}, cmu_aclstm_22_names());
    EXPECT_TRUE(profile.is_ok());
    x.model_30 = small_model(*profile, 30, 20);
    x.model_60 = small_model(*profile, 60, 46);
    return x;
  }();
  return f;
}

StudioState state_with_clip() {
  StudioState s;
  s.set_model(fixture().model_30, "m30.safetensors");
  auto c = s.load_clip(fixture().clip_path);
  EXPECT_TRUE(c.is_ok()) << (c ? "" : c.message());
  return s;
}

int joint(const JointProfile& p, const char* name) {
  return static_cast<int>(std::find(p.joint_names.begin(), p.joint_names.end(), name) - p.joint_names.begin());
}

}  // namespace

TEST(ModelSwitch, AnotherFMovesTheEndKeyWhileItFollowsTheStart) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 100).is_ok());
  ASSERT_EQ(s.keys().end, 129);
  s.set_model(fixture().model_60, "m60.safetensors");
  EXPECT_EQ(s.keys().start, 100);
  EXPECT_EQ(s.keys().end, 159);
  EXPECT_EQ(s.keys().frames, 60);
  EXPECT_TRUE(s.keys().last.isApprox(s.clips()[0].clip.positions.row(159)));
  EXPECT_TRUE(s.length_warning().empty()) << s.length_warning();
  EXPECT_TRUE(s.ground_truth().has_value());
  s.set_model(fixture().model_30, "m30.safetensors");
  EXPECT_EQ(s.keys().end, 129);
  EXPECT_EQ(s.keys().frames, 30);
  // Each switch is one undo step: undo brings back the 60-frame model and its end key.
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.model(), fixture().model_60.get());
  EXPECT_EQ(s.model_path(), "m60.safetensors");
  EXPECT_EQ(s.keys().end, 159);
  EXPECT_EQ(s.keys().frames, 60);
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.model(), fixture().model_30.get());
  EXPECT_EQ(s.keys().end, 129);
}

TEST(ModelSwitch, NearTheClipsEndTheEndKeyStopsAtTheLastFrame) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, kClipFrames - 40).is_ok());
  s.set_model(fixture().model_60, "m60.safetensors");
  EXPECT_EQ(s.keys().end, kClipFrames - 1);
  EXPECT_EQ(s.keys().frames, 60);  // the one route: the fixed model's f over the 40-frame span, stretched
  EXPECT_FALSE(s.length_warning().empty());  // 40 frames on a model for 60: said, not hidden
}

TEST(ModelSwitch, AChosenEndFrameStaysAndPosedKeysTakeTheNewLength) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 10, 49).is_ok());
  s.end_follows_model = false;
  s.set_model(fixture().model_60, "m60.safetensors");
  EXPECT_EQ(s.keys().end, 49);
  EXPECT_EQ(s.keys().frames, 60);  // the new model's f over file frames 10 … 49

  StudioState posed;
  posed.set_model(fixture().model_30, "m30.safetensors");
  ASSERT_EQ(posed.keys().frames, 30);
  posed.set_model(fixture().model_60, "m60.safetensors");
  EXPECT_EQ(posed.keys().frames, 60);
  ASSERT_TRUE(posed.set_frames(45).is_ok());
  posed.set_model(fixture().model_30, "m30.safetensors");
  EXPECT_EQ(posed.keys().frames, 45);  // a length the user chose is kept
}

TEST(Framing, KeysThatMoveAsAWholeAskForFramingPoseEditsDoNot) {
  StudioState s = state_with_clip();
  auto framing = s.framing_revision();
  ASSERT_TRUE(s.set_keys_from_clip(0, 50).is_ok());
  EXPECT_GT(s.framing_revision(), framing);
  framing = s.framing_revision();
  s.rotate_joint(KeyId::kLast, joint(s.profile(), "rShldr"), Eigen::Quaternionf(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ())));
  s.move_root(KeyId::kLast, {5, 0, 0});
  s.mirror(KeyId::kFirst);
  EXPECT_EQ(s.framing_revision(), framing);  // a drag never moves the camera under the mouse
  ASSERT_TRUE(s.set_keys_from_clip(0, 120).is_ok());
  framing = s.framing_revision();
  ASSERT_TRUE(s.undo());  // back to the edited keys at start 50
  EXPECT_GT(s.framing_revision(), framing);
  framing = s.framing_revision();
  s.set_model(fixture().model_60, "m60.safetensors");
  EXPECT_GT(s.framing_revision(), framing);
  framing = s.framing_revision();
  s.set_demo_keys();
  EXPECT_GT(s.framing_revision(), framing);
}

TEST(Undo, TheOpenedProjectIsTheBottomOfTheHistory) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 70).is_ok());
  s.move_root(KeyId::kLast, {12, 0, 0});
  Project p = project_of(s);
  p.model.clear();  // keep the in-memory model (the fixture's are not files)

  StudioState restored;
  restored.set_model(fixture().model_30, "m30.safetensors");
  restored.set_demo_keys();
  ASSERT_TRUE(apply_project(restored, p).is_ok());
  EXPECT_TRUE(restored.keys() == s.keys());
  EXPECT_FALSE(restored.history().can_undo());
  EXPECT_FALSE(restored.undo());
  EXPECT_TRUE(restored.keys() == s.keys());  // the demo keys do not come back
}

TEST(JointAngles, EulerZxyRoundTripsAndMatchesRzRxRy) {
  const Eigen::Vector3f zxy(30, -20, 75);
  const Eigen::Quaternionf q = from_euler_zxy_deg(zxy);
  const Eigen::Matrix3f expected = (Eigen::AngleAxisf(30 * 3.14159265f / 180, Eigen::Vector3f::UnitZ()) *
                                    Eigen::AngleAxisf(-20 * 3.14159265f / 180, Eigen::Vector3f::UnitX()) *
                                    Eigen::AngleAxisf(75 * 3.14159265f / 180, Eigen::Vector3f::UnitY()))
                                       .toRotationMatrix();
  EXPECT_TRUE(q.toRotationMatrix().isApprox(expected, 1e-5f));
  const Eigen::Vector3f back = euler_zxy_deg(q);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], zxy[i], kAngleToleranceDeg) << i;
  EXPECT_NEAR(euler_zxy_deg(Eigen::Quaternionf::Identity()).norm(), 0.0f, kAngleToleranceDeg);
}

TEST(JointAngles, TypedAnglesAreAbsoluteAndReadBackOnAJointWithSeveralChildren) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  const JointProfile& p = s.profile();
  const int chest = joint(p, "chest");
  ASSERT_GE(child_count(p, chest), 2);
  const Eigen::Vector3f target(10, 25, -40);
  ASSERT_TRUE(s.set_joint_angles(KeyId::kLast, chest, target).is_ok());
  const Eigen::Vector3f shown = euler_zxy_deg(local_rotation(p, s.keys().last, chest));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(shown[i], target[i], kAngleToleranceDeg) << i;
  // Setting the same absolute angles again changes nothing (they do not add up).
  const KeyPose once = s.keys().last;
  ASSERT_TRUE(s.set_joint_angles(KeyId::kLast, chest, target).is_ok());
  EXPECT_TRUE(s.keys().last.isApprox(once, 1e-5f));
  // Zero angles bring the chest's children back to their rest directions from the hip's frame.
  ASSERT_TRUE(s.set_joint_angles(KeyId::kLast, chest, Eigen::Vector3f::Zero()).is_ok());
  EXPECT_NEAR(euler_zxy_deg(local_rotation(p, s.keys().last, chest)).norm(), 0.0f, kAngleToleranceDeg);
}

TEST(JointAngles, OneChildJointTurnsItsBoneToTheTypedDirection) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 0).is_ok());
  const JointProfile& p = s.profile();
  const int elbow = joint(p, "rForeArm"), hand = joint(p, "rHand");
  ASSERT_EQ(child_count(p, elbow), 1);
  const Eigen::Vector3f target(0, 0, 50);  // a turn about the bone's own axis would not show
  ASSERT_TRUE(s.set_joint_angles(KeyId::kLast, elbow, target).is_ok());
  const KeyPose& pose = s.keys().last;
  const Eigen::Vector3f bone = (joint_position(pose, hand) - joint_position(pose, elbow)).normalized();
  const Eigen::Quaternionf parent = rotation_from_rest(p, pose, p.parents[elbow]);
  const Eigen::Vector3f expected = (parent * from_euler_zxy_deg(target) * Eigen::Vector3f(p.rest_offsets_cm.row(hand))).normalized();
  EXPECT_LT((bone - expected).norm(), 1e-3f);
}

TEST(JointAngles, ALeafOfTheProfileSaysWhyItCannotTurn) {
  StudioState s = state_with_clip();
  const int hand = joint(s.profile(), "rHand");
  ASSERT_EQ(child_count(s.profile(), hand), 0);
  const KeyState before = s.keys();
  Status st = s.set_joint_angles(KeyId::kLast, hand, {0, 0, 30});
  ASSERT_FALSE(st.is_ok());
  EXPECT_NE(st.message().find("rForeArm"), std::string::npos) << st.message();
  EXPECT_TRUE(s.keys() == before);
  EXPECT_FALSE(s.set_joint_angles(KeyId::kLast, joint(s.profile(), "chest"), {NAN, 0, 0}).is_ok());
}

TEST(DockLayout, PanelsFollowTheWindowAndNeverCoverTheMenuBar) {
  for (auto [w, h] : {std::pair{1280.0f, 720.0f}, {1600.0f, 900.0f}, {900.0f, 600.0f}}) {
    constexpr float kStatusBarPx = 19;
    const DockLayout d = dock_layout(w, h, 19, DockSizes{}, kStatusBarPx);
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    // The status bar spans the window's foot; every panel ends above it.
    EXPECT_NEAR(d.status_bar.x, 0, kLayoutTolerancePx);
    EXPECT_NEAR(d.status_bar.width, w, kLayoutTolerancePx);
    EXPECT_NEAR(d.status_bar.bottom(), h, kLayoutTolerancePx);
    EXPECT_NEAR(d.status_bar.height, kStatusBarPx, kLayoutTolerancePx);
    EXPECT_NEAR(d.inspector.y, 19, kLayoutTolerancePx);
    EXPECT_NEAR(d.inspector.bottom(), d.status_bar.y, kLayoutTolerancePx);
    EXPECT_NEAR(d.timeline.x, d.inspector.right(), kLayoutTolerancePx);
    EXPECT_NEAR(d.timeline.right(), w, kLayoutTolerancePx);
    EXPECT_NEAR(d.errors.right(), w, kLayoutTolerancePx);
    EXPECT_NEAR(d.errors.bottom(), d.status_bar.y, kLayoutTolerancePx);
    EXPECT_NEAR(d.timeline.bottom(), d.errors.y, kLayoutTolerancePx);
    EXPECT_NEAR(d.panes.y, 19, kLayoutTolerancePx);
    EXPECT_NEAR(d.panes.bottom(), d.timeline.y, kLayoutTolerancePx);
    EXPECT_NEAR(d.panes.right(), w, kLayoutTolerancePx);
    EXPECT_GE(d.panes.width, kMinPaneAreaPx);
    EXPECT_GE(d.panes.height, kMinPaneAreaPx);
  }
  // A dragged size is kept, within limits.
  DockSizes wide;
  wide.inspector_width = 5000, wide.errors_height = 5000;
  const DockLayout d = dock_layout(1280, 720, 19, wide);
  EXPECT_GE(d.panes.width, kMinPaneAreaPx);
  EXPECT_GE(d.panes.height, kMinPaneAreaPx);
}

TEST(Screenshots, PicturesFolderFollowsXdg) {
  const std::string text = "# written by xdg-user-dirs-update\nXDG_DESKTOP_DIR=\"$HOME/Desktop\"\n  XDG_PICTURES_DIR=\"$HOME/Bilder\"\n";
  EXPECT_EQ(user_dir_from(text, "XDG_PICTURES_DIR", "/home/u"), fs::path("/home/u/Bilder"));
  EXPECT_EQ(user_dir_from(text, "XDG_MUSIC_DIR", "/home/u"), fs::path());
  EXPECT_EQ(user_dir_from("XDG_PICTURES_DIR=\"relative/p\"\n", "XDG_PICTURES_DIR", "/home/u"), fs::path());
  Settings chosen;
  chosen.screenshot_folder = "/tmp/shots";
  EXPECT_EQ(screenshot_folder(chosen), fs::path("/tmp/shots"));
  const fs::path home = fixture().dir / "home";
  fs::create_directories(home / ".config");
  ::setenv("HOME", home.c_str(), 1);
  ::unsetenv("XDG_CONFIG_HOME");
  ::unsetenv("XDG_PICTURES_DIR");
  EXPECT_EQ(pictures_dir(), home / "Pictures");
  ASSERT_TRUE(write_text_file_atomic(home / ".config" / "user-dirs.dirs", "XDG_PICTURES_DIR=\"$HOME/Shots\"\n").is_ok());
  EXPECT_EQ(pictures_dir(), home / "Shots");
  EXPECT_EQ(screenshot_folder(Settings{}), home / "Shots");
  ASSERT_TRUE(save_settings(fixture().dir / "settings.json", chosen).is_ok());
  auto back = read_settings(fixture().dir / "settings.json");
  ASSERT_TRUE(back.is_ok());
  EXPECT_EQ(back->screenshot_folder, chosen.screenshot_folder);
  ASSERT_TRUE(write_text_file_atomic(fixture().dir / "bad.json", "{\"screenshot_folder\": 3}").is_ok());
  auto bad = read_settings(fixture().dir / "bad.json");
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.message().find("screenshot_folder"), std::string::npos);
}

// Saves start in the documents folder, never the data folder: ~/Documents when it exists, else
// HOME; the last export and project folders persist in settings.json.
TEST(SaveFolders, DocumentsOrHomeAndTheLastFoldersPersist) {
  const fs::path home = fixture().dir / "home-docs";
  fs::create_directories(home / ".config");
  ::setenv("HOME", home.c_str(), 1);
  ::unsetenv("XDG_CONFIG_HOME");
  EXPECT_EQ(documents_dir(), home);
  fs::create_directories(home / "Documents");
  EXPECT_EQ(documents_dir(), home / "Documents");
  Settings chosen;
  chosen.export_folder = "/tmp/exports";
  chosen.project_folder = "/tmp/projects";
  ASSERT_TRUE(save_settings(fixture().dir / "settings-folders.json", chosen).is_ok());
  auto back = read_settings(fixture().dir / "settings-folders.json");
  ASSERT_TRUE(back.is_ok()) << back.message();
  EXPECT_EQ(back->export_folder, chosen.export_folder);
  EXPECT_EQ(back->project_folder, chosen.project_folder);
  ASSERT_TRUE(write_text_file_atomic(fixture().dir / "bad-folder.json", "{\"export_folder\": 3}").is_ok());
  auto bad = read_settings(fixture().dir / "bad-folder.json");
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.message().find("export_folder"), std::string::npos) << bad.message();
}

// INTER matches the keys' positions, so its error is 0 at frames 1 and f in global positions; the
// features also hold the root velocity g_t, where INTER's straight line differs from the clip:
// that difference, and only it, is INTER's feature error at frame 1 (what the error panel says).
TEST(ErrorCurves, InterAtTheKeysDiffersOnlyInTheRootVelocity) {
  StudioState s = state_with_clip();
  ASSERT_TRUE(s.set_keys_from_clip(0, 20).is_ok());
  TransitionGenerator generator(*s.model());
  const Transition t = generator.generate(s.transition_keys());
  const JointPositions truth = *s.ground_truth();
  const ErrorCurves global = error_curves(t, truth, ErrorSpace::kGlobal, s.model()->info.normalizer);
  EXPECT_NEAR(global.per_frame[0][0], 0.0f, kPositionToleranceCm);
  EXPECT_NEAR(global.per_frame[0][29], 0.0f, kPositionToleranceCm);
  const ErrorCurves features = error_curves(t, truth, ErrorSpace::kFeatures, s.model()->info.normalizer);
  const Eigen::Vector3f g_inter = (t.inter.row(1).head<3>() - t.inter.row(0).head<3>()).transpose();
  const Eigen::Vector3f g_truth = (truth.row(1).head<3>() - truth.row(0).head<3>()).transpose();
  EXPECT_NEAR(features.per_frame[0][0], (g_inter - g_truth).norm(), kPositionToleranceCm);
  EXPECT_GT(features.per_frame[0][0], 0.0f);
  // z-scores divide that by σ of the velocity (0.5 cm here): twice the cm value.
  const ErrorCurves normalized = error_curves(t, truth, ErrorSpace::kNormalized, s.model()->info.normalizer);
  EXPECT_NEAR(normalized.per_frame[0][0], 2 * features.per_frame[0][0], 1e-3f);
}
