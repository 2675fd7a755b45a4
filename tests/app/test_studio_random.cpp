// A seeded random sequence of user actions on the studio's document (StudioState) with the shipped
// models and real clips of many rigs, checking the document's invariants after every step. Meant
// for the sanitizer builds as much as for the release run. Not for: drawing, the generation
// worker or the quality of the keys (test_studio_state.cpp, test_studio_rig.cpp).
//
// INBETWEEN_RANDOM_STEPS and INBETWEEN_RANDOM_SEED override the step count and the seed (a long
// run, or replaying a failure: every failure prints its seed and the last actions);
// INBETWEEN_RANDOM_TRACE=1 prints every action as it runs (for a crash, which prints nothing else).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/studio/state/project_file.hpp"
#include "app/studio/state/studio_state.hpp"
#include "core/clip_keys.hpp"
#include "core/io/model_file.hpp"
#include "core/io/text_file.hpp"
#include "core/motion/bvh.hpp"
#include "core/motion/profile.hpp"
#include "tests/app/small_model.hpp"
#include "tests/test_support.hpp"

namespace fs = std::filesystem;
using namespace inbetween;
using namespace inbetween::studio;

namespace {

constexpr int kDefaultSteps = 2000;
constexpr std::uint32_t kDefaultSeed = 20261221;
constexpr std::size_t kActionsShown = 25;  // the last actions printed with a failure

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  return *end == '\0' ? static_cast<int>(x) : fallback;
}

struct ShippedModel {
  fs::path path;
  std::shared_ptr<const Model> model;
};

// A small untrained model on another skeleton: the acLSTM 22 joints without collars and buttocks
// (18), so a switch maps every clip again and carries posed keys over (the shipped models all
// share the 22-joint profile). Its path names no file.
std::optional<ShippedModel> other_skeleton_model(const Model& like) {
  auto standard = read_bvh(test::data_dir() / "standard.bvh");
  if (!standard) return std::nullopt;
  std::vector<std::string> names;
  for (const std::string& n : cmu_aclstm_22_names().joint_names)
    if (n.find("Collar") == std::string::npos && n.find("Buttock") == std::string::npos) names.push_back(n);
  auto profile = profile_from_skeleton(standard->skeleton, names, "cmu-aclstm-18");
  EXPECT_TRUE(profile.is_ok()) << profile.message();
  if (!profile) return std::nullopt;
  return ShippedModel{"cmu-aclstm-18 (test, no file)", test::small_model_on(like, *profile)};
}

// The shipped models, each read once for the whole run, and the one on another skeleton.
const std::vector<ShippedModel>& shipped_models() {
  static const std::vector<ShippedModel> models = [] {
    std::vector<ShippedModel> out;
    const fs::path dir = fs::path(INBETWEEN_SOURCE_DIR) / "assets/models";
    for (const char* name : {"general.safetensors", "martial-30.safetensors", "martial-60.safetensors",
                             "indian-30.safetensors", "indian-60.safetensors", "general-cmu.safetensors",
                             "general-martial.safetensors"}) {
      auto m = inbetween::load_model(dir / name);
      EXPECT_TRUE(m.is_ok()) << name << ": " << m.message();
      if (m) out.push_back({dir / name, std::make_shared<const Model>(std::move(*m))});
    }
    if (!out.empty())
      if (auto other = other_skeleton_model(*out[1].model)) out.push_back(std::move(*other));
    return out;
  }();
  return models;
}

// A small pool of real clips: acLSTM takes (120 fps, the models' own rig) and other exporters' rigs
// (other rates, units, up axes, partial skeletons, a one-frame T-pose). The ones absent are left out.
std::vector<fs::path> clip_pool() {
  std::vector<fs::path> pool;
  for (const char* name : {"martial/04.bvh", "indian/13.bvh"}) pool.push_back(test::data_dir() / name);
  for (const char* name : {"mocapbank_biovision_crlf.bvh", "cmu_amc2bvh_jumping_jacks.bvh", "momask_template22_m.bvh",
                           "sl_poser_walk_noindent.bvh", "xsens_mvn_tpose.bvh", "makehuman_tpose.bvh",
                           "video2bvh_zup_mm.bvh", "bvhio_rotonly_root_m.bvh", "animdrawings_dab_zup.bvh"})
    pool.push_back(test::zoo_dir() / name);
  std::erase_if(pool, [](const fs::path& p) { return !fs::exists(p); });
  return pool;
}

// What undo and redo swap: the keys and the model they were made for.
struct Document {
  KeyState keys;
  const Model* model = nullptr;
  fs::path model_path;
  bool operator==(const Document& o) const { return keys == o.keys && model == o.model && model_path == o.model_path; }
};

Document document(const StudioState& s) { return {s.keys(), s.model(), s.model_path()}; }

std::string describe(const KeyState& k) {
  std::ostringstream o;
  o << "{clip " << k.clip << ", start " << k.start << ", end " << k.end << ", frames " << k.frames
    << ", edited " << k.edited << ", " << k.first.size() << "/" << k.last.size() << " numbers}";
  return o.str();
}

std::string describe(const Document& d) { return describe(d.keys) + " with " + d.model_path.filename().string(); }

// Keys as the project file holds them: posed keys (clip −1) count no file frames, so their start
// and end mean nothing and are not written.
bool same_keys(KeyState a, KeyState b) {
  if (a.clip < 0) a.start = a.end = 0;
  if (b.clip < 0) b.start = b.end = 0;
  return a == b;
}

bool same_project(const Project& a, const Project& b) {
  return a.model == b.model && a.clips == b.clips && a.mappings == b.mappings && same_keys(a.keys, b.keys) &&
         a.selection.key == b.selection.key && a.selection.joint == b.selection.joint &&
         a.playback.frame == b.playback.frame && a.playback.playing == b.playback.playing &&
         a.playback.loop == b.playback.loop && a.playback.speed == b.playback.speed && a.view.layout == b.view.layout &&
         a.view.onion_skin == b.view.onion_skin && a.view.error_space == b.view.error_space &&
         a.view.yaw_deg == b.view.yaw_deg && a.view.pitch_deg == b.view.pitch_deg &&
         a.view.distance_cm == b.view.distance_cm && a.view.target_cm == b.view.target_cm &&
         a.view.camera_set == b.view.camera_set;
}

// The invariants of a document at rest; empty when all hold, else the first that does not.
std::string broken_invariant(const StudioState& s) {
  if (!s.model()) return "no model";
  const KeyState& k = s.keys();
  const int d = s.profile().feature_dim();
  if (k.first.size() != d || k.last.size() != d)
    return "keys " + describe(k) + " do not have the profile's " + std::to_string(d) + " numbers";
  if (!k.first.allFinite() || !k.last.allFinite() || !k.root_velocity.allFinite()) return "a key number is not finite";
  if (k.frames < kMinFrames || k.frames > kMaxFrames) return "frames " + std::to_string(k.frames) + " out of range";
  if (k.clip >= 0) {
    if (k.clip >= static_cast<int>(s.clips().size())) return "keys name clip " + std::to_string(k.clip) + " of " + std::to_string(s.clips().size());
    const int n = s.clips()[k.clip].clip.frame_count();
    if (k.start < 0 || k.end >= n || k.end < k.start + kMinFrames - 1)
      return "keys " + describe(k) + " are not inside the clip's " + std::to_string(n) + " frames";
    // Unedited clip keys are what the one route gives the network from those file frames today.
    const ClipEntry& c = s.clips()[k.clip];
    if (!k.edited && c.model_can_use()) {
      auto ck = clip_keys(*c.rig, s.model()->info, k.start, k.end);
      if (!ck) return "clip_keys of the keys' frames fails: " + ck.message();
      if (!(ck->keys.first == k.first) || !(ck->keys.last == k.last) || !(ck->keys.root_velocity == k.root_velocity) ||
          ck->keys.frames != k.frames)
        return "unedited clip keys " + describe(k) + " are not clip_keys of their frames";
    }
  }
  // The document round-trips through the project format.
  const Project p = project_of(s);
  auto back = project_from_json(project_to_json(p), "random.json");
  if (!back) return "project_from_json(project_to_json) fails: " + back.message();
  if (!same_project(p, *back)) return "the project read back differs from the one written: keys " + describe(back->keys);
  return {};
}

enum class Action {
  kLoadClip, kKeysFromClip, kEndFrame, kSetModel, kLoadModel, kRotate, kAngles, kMoveRoot, kMirror, kRest,
  kRootVelocity, kFrames, kMapping, kResetMapping, kUndo, kRedo, kBeginDrag, kEndDrag, kProject, kAutosave,
  kCopyPose, kDemo, kRestoreKeys, kView, kCount
};

// Relative weights of the actions (same order as Action).
constexpr int kWeights[] = {3, 10, 6, 4, 1, 8, 8, 4, 3, 2, 3, 5, 6, 2, 7, 5, 3, 3, 1, 1, 4, 1, 2, 3};
static_assert(sizeof kWeights / sizeof kWeights[0] == static_cast<int>(Action::kCount));

// Actions whose change of the document is one undo step (the others open work, walk the history
// or change a clip's mapping, which is no undo step).
bool undoable(Action a) {
  return a != Action::kLoadClip && a != Action::kUndo && a != Action::kRedo && a != Action::kProject &&
         a != Action::kAutosave && a != Action::kView && a != Action::kBeginDrag && a != Action::kMapping &&
         a != Action::kResetMapping;
}

class RandomSession {
 public:
  RandomSession(std::uint32_t seed, const std::vector<fs::path>& pool, fs::path dir) : rng_(seed), pool_(pool), dir_(std::move(dir)) {
    trace_ = env_int("INBETWEEN_RANDOM_TRACE", 0) != 0;
  }

  StudioState state;

  // Runs action `a` with random arguments; returns what it did (for the failure log).
  // out_failed_command: the command returned an error (then it must have changed nothing).
  std::string step(Action a, bool& out_failed_command) {
    StudioState& s = state;
    out_failed_command = false;
    const int clips = static_cast<int>(s.clips().size());
    const int joints = s.profile().joint_count();
    auto status = [&](const std::string& what, const Status& st) {
      out_failed_command = !st;
      return what + (st ? " ok" : " error: " + st.message());
    };
    switch (a) {
      case Action::kLoadClip: {
        if (pool_.empty()) return "load clip (none in the pool)";
        const fs::path& p = pool_[pick(0, static_cast<int>(pool_.size()) - 1)];
        auto r = s.load_clip(p);
        return "load_clip " + p.filename().string() + (r ? " → " + std::to_string(*r) : " error: " + r.message());
      }
      case Action::kKeysFromClip: {
        const int clip = chance(0.9) ? pick(0, std::max(0, clips - 1)) : pick(-1, clips + 1);
        const int n = clip >= 0 && clip < clips ? s.clips()[clip].clip.frame_count() : 100;
        const int start = chance(0.9) ? pick(0, std::max(0, n - 3)) : pick(-5, n + 5);
        const int end = chance(0.5) ? -1 : chance(0.8) ? start + pick(-3, 200) : pick(-10, n + 10);
        s.end_follows_model = end < 0;  // the start field with the box ticked, or a typed end
        return status("set_keys_from_clip(" + std::to_string(clip) + ", " + std::to_string(start) + ", " +
                          std::to_string(end) + ")",
                      s.set_keys_from_clip(clip, start, end));
      }
      case Action::kEndFrame: {
        const KeyState& k = s.keys();
        const int end = chance(0.8) ? k.start + pick(-3, 150) : pick(-10, 100000);
        s.end_follows_model = false;  // the end slider unticks the box
        return status("set_end_frame(" + std::to_string(end) + ")", s.set_end_frame(end));
      }
      case Action::kSetModel: {
        const auto& models = shipped_models();
        const ShippedModel& m = models[pick(0, static_cast<int>(models.size()) - 1)];
        s.set_model(m.model, m.path);
        return "set_model " + m.path.filename().string();
      }
      case Action::kLoadModel: {
        // A model file read again (another Model object), or one that is not there.
        if (chance(0.5)) return status("load_model (missing)", s.load_model(dir_ / "missing.safetensors"));
        const auto& models = shipped_models();
        const fs::path& p = models[pick(0, static_cast<int>(models.size()) - 1)].path;
        if (!fs::exists(p)) return "load_model (" + p.string() + " is not a file)";
        return status("load_model " + p.filename().string(), s.load_model(p));
      }
      case Action::kRotate: {
        const int j = pick(-1, joints);
        const Eigen::Quaternionf q = chance(0.1) ? Eigen::Quaternionf::Identity() : random_rotation();
        s.rotate_joint(key(), j, q);
        return "rotate_joint " + std::to_string(j);
      }
      case Action::kAngles: {
        const int j = pick(-1, joints);
        Eigen::Vector3f zxy(uniform(-180, 180), uniform(-90, 90), uniform(-180, 180));
        if (chance(0.15)) zxy[pick(0, 2)] = odd_number();
        std::ostringstream o;
        o << "set_joint_angles(" << j << ", " << zxy.transpose() << ")";
        return status(o.str(), s.set_joint_angles(key(), j, zxy));
      }
      case Action::kMoveRoot: {
        Eigen::Vector3f delta(uniform(-50, 50), uniform(-20, 20), uniform(-50, 50));
        if (chance(0.15)) delta[pick(0, 2)] = odd_number();
        s.move_root(key(), delta);
        return "move_root";
      }
      case Action::kMirror: s.mirror(key()); return "mirror";
      case Action::kRest: s.reset_to_rest(key()); return "reset_to_rest";
      case Action::kRootVelocity: {
        Eigen::Vector3f v(uniform(-5, 5), uniform(-1, 1), uniform(-5, 5));
        if (chance(0.15)) v[pick(0, 2)] = odd_number();
        s.set_root_velocity(v);
        return "set_root_velocity";
      }
      case Action::kFrames: {
        const int f = chance(0.85) ? pick(kMinFrames, 120) : pick(-5, kMaxFrames + 100);
        if (s.keys().clip >= 0 && !s.keys().edited) s.end_follows_model = false;  // the length slider
        return status("set_frames(" + std::to_string(f) + ")", s.set_frames(f));
      }
      case Action::kMapping: {
        const int clip = chance(0.9) ? pick(0, std::max(0, clips - 1)) : pick(-1, clips);
        const int file_joints =
            clip >= 0 && clip < clips ? static_cast<int>(s.clips()[clip].rig->clip.skeleton.joints.size()) : 30;
        const int pj = pick(-1, joints), fj = pick(-2, file_joints);
        return status("set_clip_mapping(" + std::to_string(clip) + ", " + std::to_string(pj) + ", " + std::to_string(fj) + ")",
                      s.set_clip_mapping(clip, pj, fj));
      }
      case Action::kResetMapping: {
        const int clip = pick(-1, clips);
        return status("reset_clip_mapping(" + std::to_string(clip) + ")", s.reset_clip_mapping(clip));
      }
      case Action::kUndo: return std::string("undo ") + (s.undo() ? "done" : "(nothing)");
      case Action::kRedo: return std::string("redo ") + (s.redo() ? "done" : "(nothing)");
      case Action::kBeginDrag: s.begin_drag("random drag"); return "begin_drag";
      case Action::kEndDrag: s.end_drag(); return "end_drag";
      case Action::kProject: return open_saved_project();
      case Action::kAutosave: return restore_autosave();
      case Action::kCopyPose: {
        const int clip = chance(0.9) ? pick(0, std::max(0, clips - 1)) : pick(-1, clips);
        const int n = clip >= 0 && clip < clips ? s.clips()[clip].clip.frame_count() : 10;
        const int frame = chance(0.9) ? pick(0, std::max(0, n - 1)) : pick(-3, n + 3);
        return status("copy_pose_from_clip(" + std::to_string(clip) + ", " + std::to_string(frame) + ")",
                      s.copy_pose_from_clip(key(), clip, frame));
      }
      case Action::kDemo: s.set_demo_keys(); return "set_demo_keys";
      case Action::kRestoreKeys: {
        // The keys as a project would hold them, sometimes wrong in one field.
        KeyState k = s.keys();
        switch (pick(0, 5)) {
          case 0: k.first.conservativeResize(std::max<Eigen::Index>(0, k.first.size() - 3)); break;
          case 1: k.last[0] = std::numeric_limits<float>::quiet_NaN(); break;
          case 2: k.frames = pick(-3, kMaxFrames + 3); break;
          case 3: k.clip = pick(-1, clips + 1), k.start = pick(-3, 500), k.end = k.start + pick(-3, 300); break;
          case 4: k.edited = !k.edited; break;
          default: break;
        }
        return status("restore_keys " + describe(k), s.restore_keys(k));
      }
      case Action::kView: {
        s.selection.key = key();
        s.selection.joint = pick(-1, joints - 1);
        s.playback.frame = pick(0, s.keys().frames - 1);
        s.playback.speed = uniform(0.05f, 4.0f);
        s.view.yaw_deg = uniform(-720, 720), s.view.pitch_deg = uniform(-89, 89);
        return "view settings";
      }
      case Action::kCount: break;
    }
    return "?";
  }

  Action random_action() {
    std::discrete_distribution<int> d(std::begin(kWeights), std::end(kWeights));
    return static_cast<Action>(d(rng_));
  }

  bool trace() const { return trace_; }
  std::string failure;  // set by the project steps when the reopened work differs

 private:
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, std::max(lo, hi))(rng_); }
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
  KeyId key() { return chance(0.5) ? KeyId::kFirst : KeyId::kLast; }
  float odd_number() {
    const float odd[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                         -std::numeric_limits<float>::infinity(), 1e30f};
    return odd[pick(0, 3)];
  }
  Eigen::Quaternionf random_rotation() {
    std::normal_distribution<float> n(0, 1);
    Eigen::Quaternionf q(n(rng_), n(rng_), n(rng_), n(rng_));
    if (q.norm() < 1e-3f) return Eigen::Quaternionf::Identity();
    q.normalize();
    return q;
  }

  // A fresh studio with the shipped models at hand (the current model set, as the studio has it
  // open when it reads a project).
  StudioState fresh_state() const {
    StudioState t;
    t.set_model(state.shared_model(), state.model_path());
    return t;
  }

  // The same work in a fresh state: keys, model, clips and their mappings.
  std::string reopened_differs(const StudioState& t) const {
    if (!same_keys(t.keys(), state.keys())) return "keys " + describe(t.keys()) + " instead of " + describe(state.keys());
    if (t.model_path() != state.model_path()) return "model " + t.model_path().string();
    if (t.clips().size() != state.clips().size()) return std::to_string(t.clips().size()) + " clips instead of " + std::to_string(state.clips().size());
    for (std::size_t i = 0; i < t.clips().size(); ++i)
      if (t.clips()[i].path != state.clips()[i].path || t.clips()[i].user_mapping.joints != state.clips()[i].user_mapping.joints)
        return "clip " + std::to_string(i) + " differs";
    return {};
  }

  // Records why the work did not survive a save or a restore (the step fails on it).
  std::string failed(std::string why, const char* what) {
    failure = std::move(why);
    return what;
  }

  std::string open_saved_project() {
    state.end_drag();  // saving closes nothing in the studio, but a drag cannot span a project open
    const fs::path path = dir_ / "random.inbetween.json";
    if (Status st = save_project(path, project_of(state)); !st) return failed("save_project: " + st.message(), "save");
    auto p = read_project(path);
    if (!p) return failed("read_project: " + p.message(), "open");
    StudioState t = fresh_state();
    if (Status st = apply_project(t, *p); !st) return failed("apply_project: " + st.message(), "open");
    if (std::string why = reopened_differs(t); !why.empty()) return failed("the reopened project has " + why, "open");
    state = std::move(t);
    return "save, open in a fresh studio";
  }

  std::string restore_autosave() {
    state.end_drag();
    const fs::path path = dir_ / "autosave.inbetween.json";
    std::string text = write_json_pretty(project_to_json(project_of(state))) + "\n";
    const int kind = pick(0, 2);
    if (kind == 1) text.resize(text.size() / 2);  // cut off mid-write
    if (kind == 2) text.replace(text.find("\"clips\""), 7, "\"clipz\"");  // a field missing
    if (Status st = write_text_file_atomic(path, text); !st) return failed("writing the autosave: " + st.message(), "autosave");
    StudioState t = fresh_state();
    fs::path aside;
    const Status st = restore_project_or_set_aside(t, path, &aside);
    if (kind == 0) {
      if (!st) return failed("a good autosave did not restore: " + st.message(), "autosave");
      if (std::string why = reopened_differs(t); !why.empty()) return failed("the restored autosave has " + why, "autosave");
      state = std::move(t);
      return "restore autosave";
    }
    if (st) return failed("a broken autosave restored", "autosave");
    if (aside.empty() || !fs::exists(aside) || fs::exists(path)) return failed("a broken autosave was not set aside", "autosave");
    fs::remove(aside);
    return "restore a broken autosave (set aside)";
  }

  std::mt19937 rng_;
  const std::vector<fs::path>& pool_;
  fs::path dir_;
  bool trace_ = false;
};

}  // namespace

TEST(StudioRandom, ThousandsOfUserActionsKeepTheDocumentConsistent) {
  // Without ../shared/data the run goes on with the clips that are there (none: posed keys only);
  // under CI=true missing data is a failure.
  if (test::running_in_ci()) {
    INBETWEEN_REQUIRE_DATA();
    INBETWEEN_REQUIRE_ZOO();
  }
  const std::vector<fs::path> pool = clip_pool();
  ASSERT_FALSE(shipped_models().empty());
  const int steps = env_int("INBETWEEN_RANDOM_STEPS", kDefaultSteps);
  const std::uint32_t seed = static_cast<std::uint32_t>(env_int("INBETWEEN_RANDOM_SEED", static_cast<int>(kDefaultSeed)));
  std::printf("studio random: seed %u, %d steps, %zu clips in the pool (INBETWEEN_RANDOM_SEED / _STEPS)\n", seed, steps,
              pool.size());
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();

  RandomSession run(seed, pool, test::scratch_dir("studio-random"));
  StudioState& s = run.state;
  s.set_model(shipped_models()[0].model, shipped_models()[0].path);
  std::deque<std::string> log;
  int failed_commands = 0, undo_checks = 0;
  Document drag_start;         // the document when the open drag began
  std::size_t drag_steps = 0;  // the undo steps then
  bool drag_clean = false;     // no mapping pick since (a pick is no undo step and moves the keys)
  auto fail = [&](int step, const std::string& why) {
    std::string actions;
    for (const std::string& a : log) actions += "  " + a + "\n";
    ADD_FAILURE() << "seed " << seed << ", step " << step << ": " << why << "\nlast actions:\n" << actions
                  << "replay: INBETWEEN_RANDOM_SEED=" << seed << " INBETWEEN_RANDOM_STEPS=" << step + 1
                  << " INBETWEEN_RANDOM_TRACE=1";
  };

  for (int step = 0; step < steps; ++step) {
    const Action a = run.random_action();
    const Document before = document(s);
    const bool drag_before = s.dragging();
    const std::uint64_t revision = s.revision();
    bool failed_command = false;
    const std::string what = run.step(a, failed_command);
    failed_commands += failed_command;
    log.push_back(std::to_string(step) + ": " + what + " → " + describe(document(s)));
    if (log.size() > kActionsShown) log.pop_front();
    if (run.trace()) std::printf("%s\n", log.back().c_str()), std::fflush(stdout);

    if (!run.failure.empty()) return fail(step, run.failure);
    if (std::string why = broken_invariant(s); !why.empty()) return fail(step, why);
    const Document after = document(s);
    if (a == Action::kBeginDrag && !drag_before && s.dragging())
      drag_start = before, drag_steps = s.history().undo_count(), drag_clean = true;
    // A drag is one undo step, however many edits it made.
    if (a == Action::kEndDrag && drag_before && drag_clean && !(after == drag_start) &&
        s.history().undo_count() != std::min(drag_steps + 1, History<EditState>::kMaxSteps))
      return fail(step, "the drag made " + std::to_string(s.history().undo_count() - drag_steps) + " undo steps, not one");
    if (a == Action::kMapping || a == Action::kResetMapping) drag_clean = false;
    // What undo must give right now: the document before an undoable edit made with no drag open,
    // or before the whole drag that just ended.
    std::optional<Document> undo_gives;
    if (undoable(a) && !drag_before && !(after == before)) undo_gives = before;
    if (a == Action::kEndDrag && drag_before && drag_clean && !(after == drag_start)) undo_gives = drag_start;
    if (failed_command && !(after == before)) return fail(step, "a command that failed changed the document");
    if (!(after == before) && s.revision() <= revision && a != Action::kProject && a != Action::kAutosave)
      return fail(step, "the document changed without a new revision");
    // Undo then redo gives the same document back.
    if (!s.dragging() && s.history().can_undo()) {
      ++undo_checks;
      if (!s.undo()) return fail(step, "can_undo() but undo() did nothing");
      if (std::string why = broken_invariant(s); !why.empty()) return fail(step, "after undo: " + why);
      if (undo_gives && !(document(s) == *undo_gives))
        return fail(step, "undo gives " + describe(document(s)) + ", not " + describe(*undo_gives) +
                              (a == Action::kEndDrag ? " from before the drag" : " from before the step"));
      if (!s.redo()) return fail(step, "redo() after undo() did nothing");
      if (!(document(s) == after)) return fail(step, "undo then redo gives " + describe(document(s)) + ", not " + describe(after));
      if (std::string why = broken_invariant(s); !why.empty()) return fail(step, "after undo and redo: " + why);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("studio random: %d steps in %.1f s (%d commands refused, %d undo/redo checks, %zu clips loaded)\n", steps,
              seconds, failed_commands, undo_checks, s.clips().size());
}
