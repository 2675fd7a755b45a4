// The studio's document and its commands, apart from any window: the model, the loaded clips,
// the keys (two key poses as joint positions plus the root velocity), selection, playback and
// view settings. Every key edit and every model switch is undoable; every change bumps
// `revision()` so the generation worker and the panes know what is stale. Not for: drawing,
// input or threads (window/, worker).
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/state/history.hpp"
#include "app/studio/state/playback.hpp"
#include "app/studio/state/pose_edit.hpp"
#include "core/data/dataset.hpp"
#include "core/data/metrics.hpp"
#include "core/io/model_file.hpp"
#include "core/motion/rig_clip.hpp"
#include "core/transition.hpp"

namespace inbetween::studio {

enum class KeyId { kFirst = 0, kLast = 1 };
const char* key_name(KeyId k);  // "start key", "end key"

// The undoable part: what the generator needs plus where it came from.
struct KeyState {
  KeyPose first, last;                                      // x_1, x_f (3J) cm
  Eigen::Vector3f root_velocity = Eigen::Vector3f::Zero();  // g_2 (cm per model frame)
  // Posed (or edited) keys: the velocity every joint arrives at x_f with (cm per model frame), the
  // end key's handle; zero = the body comes to rest on x_f. Clip keys use the clip's instead.
  Eigen::Vector3f end_velocity = Eigen::Vector3f::Zero();
  int frames = 30;     // f, the network's transition length in the model's frames, ≥ 3
  int clip = -1;       // clip the keys came from (ground truth), or -1 (posed / demo)
  int start = 0;       // file frame of x_1 (0-based, the file's own frames and rate)
  int end = 0;         // file frame of x_f; clip keys: first, last, root_velocity and frames are
                       // clip_keys(start, end) (core/clip_keys.hpp), f = the span's model length
  bool edited = false; // posed since they came from the clip: the clip is no ground truth any more
  friend bool operator==(const KeyState& a, const KeyState& b) {
    return a.first.size() == b.first.size() && a.last.size() == b.last.size() && a.first == b.first &&
           a.last == b.last && a.root_velocity == b.root_velocity && a.end_velocity == b.end_velocity && a.frames == b.frames && a.clip == b.clip &&
           a.start == b.start && a.end == b.end && a.edited == b.edited;
  }
};

// One undo step's state: the keys and the model they were made for, so undoing a model switch
// brings back the previous model (clips are mapped onto its profile again) with its keys.
struct EditState {
  KeyState keys;
  std::shared_ptr<const Model> model;
  std::filesystem::path model_path;
};

struct ClipEntry {
  std::filesystem::path path;
  // What the model sees of each file frame: profile joints, model cm, Y up, at the file's own
  // frames and rate (one row per file frame; the network's keys come from clip_keys).
  MotionClip clip;
  // The file's own skeleton (every joint, End Sites included), its FK, mapping onto the profile,
  // units and retargeting (core/motion/rig_clip.hpp). Shared with the generation worker; never null.
  std::shared_ptr<const RigClip> rig;
  // The joints the user picked in the mapping panel (profile joint → file joint, "" = virtual);
  // saved with the project. Empty: the automatic mapping.
  UserMapping user_mapping;
  // The model can use the rig (its mapping is usable). A rig it cannot use (a partial skeleton)
  // still loads and plays on its own skeleton with INTER and HERMITE; `clip` then has the file's
  // frames and no columns, and keys taken from it stand on the model's rest pose.
  bool model_can_use() const { return rig && rig->retarget.has_value(); }
  // Fewer frames than a transition needs (a T-pose, a single held pose): a pose source only.
  // Keys cannot be taken from it; Pose > Copy pose puts one of its frames on a key.
  bool pose_only() const;
};

enum class Layout { kPanes = 0, kOverlay = 1 };

struct ViewSettings {
  Layout layout = Layout::kPanes;
  bool onion_skin = false;
  ErrorSpace error_space = ErrorSpace::kFeatures;
  // The shared orbit camera (render::OrbitCamera's fields, kept here without GLM).
  float yaw_deg = 30, pitch_deg = 12, distance_cm = 450;
  Eigen::Vector3f target_cm{0, 90, 0};
  bool camera_set = false;  // false = frame the motion automatically
  // Keys taken unedited from a clip: the panes draw the file's own skeleton (every joint, End
  // Sites included) instead of the model's 22 profile joints.
  bool own_skeleton = true;
};

struct Selection {
  KeyId key = KeyId::kLast;
  int joint = -1;  // profile joint, -1 = none
};

inline constexpr int kMinFrames = 3;
inline constexpr int kMaxFrames = 600;
// The largest |coordinate| a key holds (cm, also cm per frame for the root velocity): what the
// project file reads back (project_file.cpp), so every document the studio holds can be saved.
inline constexpr float kMaxKeyCoordinateCm = 1e7f;

// Why keys cannot come from a pose-only clip and what to do with it instead.
std::string pose_only_message(const ClipEntry& c);

class StudioState {
 public:
  // ---- model (a switch is one undo step) ----
  // Loads a model file. Keys that follow the model's length take the new model's f: clip keys
  // while `end_follows_model` (end = start + f − 1, clamped to the clip), posed keys whose length
  // was the old model's f. A model of another skeleton maps every clip onto its profile again;
  // a clip it cannot use stays loaded as unusable (ClipEntry::model_can_use), with a message.
  // Clip keys are taken again at the same file frames (the end at start + default_span − 1 while
  // `end_follows_model`) through the new model's route; posed keys are retargeted onto the new
  // skeleton (carry_keys_over) or, when that is not possible, replaced by the demo keys with a
  // message. Undo returns the previous model and its keys.
  Status load_model(const std::filesystem::path& path);
  // Takes an already loaded model (tests, the default model).
  void set_model(std::shared_ptr<const Model> model, std::filesystem::path path);
  const Model* model() const { return model_.get(); }
  std::shared_ptr<const Model> shared_model() const { return model_; }
  const std::filesystem::path& model_path() const { return model_path_; }
  const JointProfile& profile() const { return model_->info.profile; }
  // Posed keys' default length in the model's frames (keys included): a fixed-length model's f; a
  // variable-length model's 1 s at its rate, inside the lengths it covers (ModelInfo::min_frames).
  int default_frames() const;
  // Clip keys' default span in the file frames of clip `clip` (keys included): the same duration
  // at the file's rate (core's default_span_frames); default_frames() for no clip.
  int default_span(int clip) const;

  // ---- clips ----
  // Reads a BVH and maps it on the model's profile; a rig the model cannot use loads too (see
  // ClipEntry::model_can_use; state.messages names what is missing). Errors name the file (and
  // line). Loading the same path twice returns the existing index.
  // `user` (may be null): the user's mapping picks for this file (a project's).
  Result<int> load_clip(const std::filesystem::path& path, const UserMapping* user = nullptr);
  const std::vector<ClipEntry>& clips() const { return clips_; }
  // Maps profile joint `profile_joint` onto file joint `file_joint` of clip `clip` (−1: virtual,
  // for the joints that may be virtual) and retargets the clip again; keys taken from that clip
  // are taken again from the same frames. Not an undo step: undo and redo take unedited clip keys
  // again from the clip as it is mapped then. An error (the mapping stays as it was) names the
  // joint and why the model cannot use the result.
  Status set_clip_mapping(int clip, int profile_joint, int file_joint);
  // Back to the automatic mapping for clip `clip`.
  Status reset_clip_mapping(int clip);

  // ---- keys (undoable) ----
  // Keys from the file's frames `start` and `end` (0-based; −1 = start + default_span(clip) − 1)
  // through the one route (core/clip_keys.hpp): x_1, x_f, g_2 over one model frame, f.
  Status set_keys_from_clip(int clip, int start, int end = -1);
  Status set_end_frame(int end);
  // The demo pair posed on the model's own skeleton (no mocap).
  void set_demo_keys();
  Status copy_pose_from_clip(KeyId key, int clip, int frame);
  void rotate_joint(KeyId key, int joint, const Eigen::Quaternionf& rotation);
  // Sets `joint`'s local rotation (pose_edit.hpp: relative to its parent, Z X Y degrees) by
  // turning its subtree; an error for a leaf of the profile or angles that are not finite.
  Status set_joint_angles(KeyId key, int joint, const Eigen::Vector3f& zxy_deg);
  // Ignored unless finite and every joint stays within ±kMaxKeyCoordinateCm.
  void move_root(KeyId key, const Eigen::Vector3f& delta_cm);
  void mirror(KeyId key);
  void reset_to_rest(KeyId key);
  // Ignored unless finite and within ±kMaxKeyCoordinateCm.
  void set_root_velocity(const Eigen::Vector3f& velocity_cm_per_frame);
  // The end key's velocity handle (KeyState::end_velocity); the same checks. Makes clip keys posed.
  void set_end_velocity(const Eigen::Vector3f& velocity_cm_per_frame);
  // Every method leaves x_1 and arrives at x_f with the keys' velocities (core/key_velocity.hpp):
  // unedited clip keys the clip's (its frames outside the span), posed keys the end handle. On by
  // default; saved with the project; not an undo step (a setting, like the model's hand-over).
  bool key_velocity() const { return key_velocity_; }
  void set_key_velocity(bool on);
  // The foot-contact clean-up on every method with its default options (core/motion/foot_cleanup.hpp
  // foot_cleanup_default): the panes, the curves and the export. On by default; saved with the
  // project; not an undo step.
  bool clean_feet() const { return clean_feet_; }
  void set_clean_feet(bool on);
  // Posed keys: the transition length f; unedited clip keys: the span in file frames (end =
  // start + frames − 1).
  Status set_frames(int frames);
  // Replaces the whole key state (project restore); validated against the model and clips.
  Status restore_keys(const KeyState& keys);

  // A drag (gizmo, slider, arrow) is one undo step: edits between begin and end push once.
  void begin_drag(std::string label);
  void end_drag();
  bool dragging() const { return drag_open_; }

  bool undo();
  bool redo();
  const History<EditState>& history() const { return history_; }

  const KeyState& keys() const { return keys_; }
  const KeyPose& pose(KeyId k) const { return k == KeyId::kFirst ? keys_.first : keys_.last; }
  // The generator's keys: x_1, g_2, x_f, f and, with key_velocity(), the key velocities.
  TransitionKeys transition_keys() const;
  // Unedited clip keys: the clip's steps into x_1 and out of x_f on the profile (cm per model
  // frame, clip_keys), whatever key_velocity() is; else empty.
  KeyVelocities clip_velocities() const;
  // The clip as the network sees it when the keys come from a clip unedited ((f, 3J): clip_keys'
  // window, the file at the model's f frame times over start … end), else nothing.
  std::optional<JointPositions> ground_truth() const;
  // The file frame (nearest) shown at transition frame t (0-based, of f) of clip keys.
  int clip_frame_at(int t) const;
  // Why there is no ground truth ("keys are posed, not from a clip", ...); empty when there is.
  std::string ground_truth_missing_reason() const;
  // Non-empty when f differs from the length the model was trained for.
  std::string length_warning() const;

  // Bumped when what the keys show moves as a whole: another model, clip, start or end frame,
  // transition length, the demo keys or restored keys (not pose edits, so a drag never moves the
  // camera under the mouse). The window frames the camera again when it changes.
  std::uint64_t framing_revision() const { return framing_revision_; }

  // The opened or restored work is the bottom of the undo history.
  void clear_history() { history_.clear(); }

  // Bumped by every change of keys or model: results carry the revision they were made for.
  std::uint64_t revision() const { return revision_; }

  Selection selection;
  Playback playback;
  ViewSettings view;
  // Clip keys: the end key follows the start at start + default_span − 1 (the model's duration in
  // the file's frames), also when the model changes (the "End = start + …" box); false once the
  // user picks an end frame.
  bool end_follows_model = true;

  // Messages for the status bar / error popup (newest last).
  std::vector<std::string> messages;
  void report(std::string message) { messages.push_back(std::move(message)); }

 private:
  template <class Edit>
  void edit(const char* label, Edit&& apply);
  KeyPose& mutable_pose(KeyId k) { return k == KeyId::kFirst ? keys_.first : keys_.last; }
  Status check_clip_range(int clip, int start, int end) const;
  // Unedited keys at file frames start … end of `clip` (checked), not applied.
  Result<KeyState> clip_key_state(int clip, int start, int end) const;
  EditState edit_state() const { return {keys_, model_, model_path_}; }
  // Makes `model` the current one without touching the keys; another profile maps every clip
  // onto it again (unusable ones keep the file's frames).
  void adopt_model(std::shared_ptr<const Model> model, std::filesystem::path path);
  // Undo or redo: the model of `state` (when it differs) and its keys.
  void restore_edit_state(EditState state);

  std::shared_ptr<const Model> model_;
  std::filesystem::path model_path_;
  std::vector<ClipEntry> clips_;
  KeyState keys_;
  History<EditState> history_;
  bool drag_open_ = false;
  EditState drag_before_;
  Status remap_clip(int clip, UserMapping user);
  std::string drag_label_;
  std::uint64_t revision_ = 1;
  std::uint64_t framing_revision_ = 1;
  bool key_velocity_ = true;
  bool clean_feet_ = true;
};

// Posed keys moved onto another skeleton: both key poses as a two-frame clip of `from`'s joints,
// mapped onto `to` like any rig (names, aliases, structure; rig_mapping.hpp) and retargeted
// (retarget.hpp: `to`'s bone lengths along the posed directions, the root scaled by the bodies'
// heights); the root velocity scales with the heights too. Errors say why the mapping is not
// usable. The result is posed keys (clip −1, edited).
Result<KeyState> carry_keys_over(const KeyState& keys, const JointProfile& from, const JointProfile& to);

// The demo key pair on a profile: a relaxed stance and, `frames` − 1 frames later, a step forward
// with one arm raised; root velocity towards the end key.
KeyState demo_keys(const JointProfile& profile, int frames);

}  // namespace inbetween::studio
