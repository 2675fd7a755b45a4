// StudioState's commands: model and clip loading, key setting, pose edits with undo (see
// studio_state.hpp).
#include "app/studio/state/studio_state.hpp"

#include "core/clip_keys.hpp"
#include "core/clip_transition.hpp"
#include "core/motion/retarget.hpp"
#include "core/motion/rig_clip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace inbetween::studio {

namespace {

int find_joint(const JointProfile& p, const char* name) {
  auto it = std::find(p.joint_names.begin(), p.joint_names.end(), name);
  return it == p.joint_names.end() ? -1 : static_cast<int>(it - p.joint_names.begin());
}

Eigen::Quaternionf turn_deg(const Eigen::Vector3f& axis, float degrees) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(degrees * 3.14159265f / 180.0f, axis.normalized()));
}

bool same_joints(const JointProfile& a, const JointProfile& b) {
  return a.joint_names == b.joint_names && a.parents == b.parents;
}

// The part of the keys that says where they are in time (not how they are posed).
bool same_source(const KeyState& a, const KeyState& b) {
  return a.clip == b.clip && a.start == b.start && a.end == b.end && a.frames == b.frames;
}

}  // namespace

const char* key_name(KeyId k) { return k == KeyId::kFirst ? "start key" : "end key"; }

KeyState demo_keys(const JointProfile& profile, int frames) {
  KeyState k;
  k.frames = std::clamp(frames, kMinFrames, kMaxFrames);
  KeyPose rest = rest_pose(profile, Eigen::Vector3f::Zero());
  float lowest = 0;
  for (int j = 0; j < profile.joint_count(); ++j) lowest = std::min(lowest, rest(3 * j + 1));
  translate_pose(rest, Eigen::Vector3f(0, -lowest, 0));  // feet on the floor y = 0
  const Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  const Eigen::Vector3f left = body_left(profile, rest);
  const Eigen::Vector3f forward = left.cross(up);
  auto turn = [&](KeyPose& pose, const char* joint, const Eigen::Vector3f& axis, float degrees) {
    const int j = find_joint(profile, joint);
    if (j >= 0) rotate_subtree(profile, pose, j, turn_deg(axis, degrees));
  };
  // Start: arms relaxed at the sides, a slight bend at the elbows.
  k.first = rest;
  turn(k.first, "rShldr", forward, 70), turn(k.first, "lShldr", forward, -70);
  turn(k.first, "rForeArm", left, -15), turn(k.first, "lForeArm", left, -15);
  // End: a step forward on the right leg, left arm raised, body turned a little.
  k.last = k.first;
  turn(k.last, "rThigh", left, -30), turn(k.last, "rShin", left, 25);
  turn(k.last, "lThigh", left, 12);
  turn(k.last, "lShldr", forward, 150), turn(k.last, "rShldr", left, -35);
  turn(k.last, "hip", up, 20);
  const float step_cm = 1.2f * static_cast<float>(k.frames);  // 1.2 cm per frame: a slow walk
  translate_pose(k.last, step_cm * forward);
  k.root_velocity = (joint_position(k.last, 0) - joint_position(k.first, 0)) / static_cast<float>(k.frames - 1);
  k.root_velocity.y() = 0;
  return k;
}

int StudioState::default_frames() const {
  // Posed keys count the model's frames: core's default span at the model's own rate.
  return default_span_frames(model_->info, model_->info.fps);
}

int StudioState::default_span(int clip) const {
  if (clip < 0 || clip >= static_cast<int>(clips_.size())) return default_frames();
  return default_span_frames(model_->info, clips_[clip].clip.fps);
}

Result<KeyState> carry_keys_over(const KeyState& keys, const JointProfile& from, const JointProfile& to) {
  const int d = from.feature_dim();
  if (keys.first.size() != d || keys.last.size() != d)
    return Error{"the keys have " + std::to_string(keys.first.size()) + " numbers, not the " + std::to_string(d) + " of " + from.name};
  // The previous skeleton as a rig: its joints with their rest offsets (cm), rotation channels at
  // zero (the rest pose, which map_rig reads left from right on) and the keys as its two frames.
  RigClip rig;
  rig.clip.source = "the posed keys (" + from.name + ")";
  int channel = 0;
  for (int j = 0; j < from.joint_count(); ++j) {
    Joint joint;
    joint.name = from.joint_names[j];
    joint.parent = from.parents[j];
    joint.offset_cm = from.rest_offsets_cm.row(j).transpose().cast<double>();
    if (j == 0) joint.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    joint.channels.insert(joint.channels.end(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
    joint.first_channel = channel;
    channel += static_cast<int>(joint.channels.size());
    rig.clip.skeleton.joints.push_back(std::move(joint));
  }
  rig.clip.channels = ChannelMatrix::Zero(2, channel);
  rig.positions.resize(2, d);
  rig.positions.row(0) = keys.first;
  rig.positions.row(1) = keys.last;
  RigClipOptions o;
  o.units = "cm", o.up = "Y";  // what KeyPose is
  auto mapped = remap_rig_clip(std::move(rig), to, o);
  if (!mapped) return mapped.error();
  if (!mapped->retarget) return Error{mapping_error(mapped->mapping, to, from.name)};
  const JointPositions moved = to_model(*mapped->retarget, mapped->positions);
  KeyState out = keys;
  out.first = moved.row(0);
  out.last = moved.row(1);
  out.root_velocity = keys.root_velocity * mapped->retarget->scale;
  out.edited = keys.clip >= 0 || keys.edited;
  return out;
}

void StudioState::adopt_model(std::shared_ptr<const Model> model, std::filesystem::path path) {
  const bool same = model_ && same_joints(model_->info.profile, model->info.profile);
  model_ = std::move(model);
  model_path_ = std::move(path);
  if (same) return;
  for (ClipEntry& c : clips_) {
    const bool was_usable = c.model_can_use();
    RigClipOptions o;
    o.user = c.user_mapping.joints.empty() ? nullptr : &c.user_mapping;
    auto rig = remap_rig_clip(*c.rig, profile(), o);
    if (!rig) {
      // Only the rig's space can fail here (nothing is read): kept unusable, with the reason.
      RigClip unusable = *c.rig;
      unusable.mapping = map_rig(unusable.clip, profile(), cmu_aclstm_22_aliases(), o.user);
      unusable.mapping.problems.push_back(rig.message());
      unusable.retarget.reset();
      rig = std::move(unusable);
    }
    const std::string name = c.path.filename().string();
    if (rig->retarget) {
      c.clip = model_view(*rig, 0);  // the file's frames
    } else {
      // As load_clip keeps a rig the model cannot use: the file's frames, nothing for the model.
      c.clip.source = c.path.string();
      c.clip.fps = rig->clip.fps();
      c.clip.positions = JointPositions(rig->clip.frame_count(), 0);
      if (was_usable)
        report(name + ": the model cannot use this rig: " + mapping_error(rig->mapping, profile(), name) +
               ". It stays loaded and plays on its own skeleton with INTER and HERMITE (Inspector > Mapping fixes it).");
    }
    c.rig = std::make_shared<const RigClip>(std::move(*rig));
  }
}

void StudioState::set_model(std::shared_ptr<const Model> model, std::filesystem::path path) {
  const bool had = model_ != nullptr;
  const bool same = had && same_joints(model_->info.profile, model->info.profile);
  const int old_frames = had ? default_frames() : 0;
  // One undo step: what changes below (keys taken again from the clip, carried over) is part of it.
  end_drag();
  if (had) begin_drag("switch model");
  const std::shared_ptr<const Model> old_model = model_;
  adopt_model(std::move(model), std::move(path));
  ++revision_, ++framing_revision_;
  if (same) {
    // The same skeleton with another f: keys that follow the model's length take the new one.
    const int f = default_frames();
    if (keys_.clip >= 0 && !keys_.edited) {
      // Clip keys at the same file frames (the end follows the model's duration when it does),
      // through the new model's route: its f and g_2 over one of its frames.
      const int n = clips_[keys_.clip].clip.frame_count();
      const int end = end_follows_model ? std::min(n - 1, keys_.start + default_span(keys_.clip) - 1) : keys_.end;
      if (auto k = clip_key_state(keys_.clip, keys_.start, end)) keys_ = *k;
    } else if (keys_.clip < 0 && keys_.frames == old_frames && f != old_frames) {
      keys_.frames = std::clamp(f, kMinFrames, kMaxFrames);
    }
  } else if (had && keys_.clip >= 0 && !keys_.edited) {
    // Another skeleton, keys from a clip: taken again from the same frames of the clip as the new
    // profile sees it (the rest pose when the new model cannot use the rig).
    const KeyState k = keys_;
    const int n = clips_[k.clip].clip.frame_count();
    const int end = std::min(n - 1, end_follows_model ? k.start + default_span(k.clip) - 1 : k.end);
    if (Status st = set_keys_from_clip(k.clip, k.start, end); !st) {
      report("The keys could not be taken again from " + clips_[k.clip].path.filename().string() + ": " + st.message() +
             ". The demo keys stand in; Edit > Undo brings back the previous model and its keys.");
      keys_ = demo_keys(profile(), default_frames());
    }
  } else if (had) {
    // Another skeleton, posed keys: retargeted onto it (the same pose on the new bones).
    auto carried = carry_keys_over(keys_, old_model->info.profile, profile());
    if (carried) {
      const bool followed = carried->clip < 0 && carried->frames == old_frames;
      keys_ = std::move(*carried);
      if (followed) keys_.frames = std::clamp(default_frames(), kMinFrames, kMaxFrames);
      if (keys_.clip >= 0 && !check_clip_range(keys_.clip, keys_.start, keys_.end)) keys_.clip = -1;
    } else {
      report("The posed keys could not be moved onto " + profile().name + ": " + carried.message() +
             ". The demo keys stand in; Edit > Undo brings back the previous model with your keys.");
      keys_ = demo_keys(profile(), default_frames());
    }
  } else {
    keys_ = demo_keys(profile(), default_frames());
  }
  end_drag();
}

Status StudioState::load_model(const std::filesystem::path& path) {
  auto m = inbetween::load_model(path);
  if (!m) return m.status();
  set_model(std::make_shared<const Model>(std::move(*m)), path);
  return Status::ok();
}

Result<int> StudioState::load_clip(const std::filesystem::path& path, const UserMapping* user) {
  if (!model_) return Error{"no model loaded: open a model before loading clips"};
  for (int i = 0; i < static_cast<int>(clips_.size()); ++i)
    if (clips_[i].path == path) return i;
  // Any rig: the model's own as read, another retargeted to the model's skeleton, at the file's
  // own frames (core/motion/rig_clip.hpp; the panes show the file's own skeleton; the network's
  // keys come from the file's frames through core/clip_keys.hpp).
  RigClipOptions o;
  o.user = user && !user->joints.empty() ? user : nullptr;
  auto rig = read_rig_clip(path, profile(), o);
  if (!rig) return rig.error();
  MotionClip view;
  if (rig->retarget) {
    view = model_view(*rig, 0);
  } else {
    // The file's frames, nothing the model could read: INTER and HERMITE on its own skeleton.
    view.source = path.string();
    view.fps = rig->clip.fps();
    view.positions = JointPositions(rig->clip.frame_count(), 0);
    report(mapping_error(rig->mapping, profile(), path.filename().string()) +
           ". It loads and plays on its own skeleton with INTER and HERMITE; ARTN and ARTN+ need the mapping "
           "(Inspector > Mapping, or a mapping file).");
  }
  if (view.frame_count() < 1) return Error{path.string() + ": the file has no frames (MOTION says 'Frames: 0')"};
  for (const std::string& w : rig->mapping.warnings) report(path.filename().string() + ": mapping warning: " + w);
  clips_.push_back({path, std::move(view), std::make_shared<const RigClip>(std::move(*rig)),
                    o.user ? *o.user : UserMapping{}});
  return static_cast<int>(clips_.size()) - 1;
}

bool ClipEntry::pose_only() const { return clip.frame_count() < kMinFrames; }

std::string pose_only_message(const ClipEntry& c) {
  const int n = c.clip.frame_count();
  return c.path.filename().string() + " has " + std::to_string(n) + (n == 1 ? " frame" : " frames") +
         ": a transition needs at least " + std::to_string(kMinFrames) +
         ". It is a pose: Inspector > Pose > Copy pose puts it on a key.";
}

Status StudioState::remap_clip(int clip, UserMapping user) {
  if (clip < 0 || clip >= static_cast<int>(clips_.size())) return Error{"clip " + std::to_string(clip) + " does not exist"};
  ClipEntry& e = clips_[clip];
  RigClipOptions o;
  o.user = user.joints.empty() ? nullptr : &user;
  auto rig = remap_rig_clip(*e.rig, profile(), o);
  if (!rig) return rig.error();
  const std::string name = e.path.filename().string();
  // A rig the model can use stays usable (a pick that breaks it is refused); one it cannot use
  // takes every pick, so it can be fixed joint by joint.
  if (!rig->retarget && e.model_can_use()) return Error{"the model could not use it any more: " + mapping_error(rig->mapping, profile(), name)};
  MotionClip view;
  if (rig->retarget) {
    view = model_view(*rig, 0);
  } else {
    view = e.clip;  // still the file's frames only
  }
  // Keys from this clip follow the new mapping at the same file frames.
  const int start = keys_.start, end = keys_.end;
  // All or nothing: the entry changes first (the keys are taken from its new view), and comes
  // back as it was when the keys cannot follow.
  ClipEntry before = e;
  e.clip = std::move(view);
  const bool usable = rig->retarget.has_value();
  e.rig = std::make_shared<const RigClip>(std::move(*rig));
  e.user_mapping = std::move(user);
  ++revision_;
  if (keys_.clip == clip && !keys_.edited) {
    // Part of the mapping change, which is no undo step (undo and redo take such keys again).
    auto k = clip_key_state(clip, start, end);
    if (!k) {
      clips_[clip] = std::move(before);
      return Error{"the keys cannot follow it: " + k.message()};
    }
    keys_ = std::move(*k);
  }
  if (!usable) report(mapping_error(clips_[clip].rig->mapping, profile(), name));
  return Status::ok();
}

Status StudioState::set_clip_mapping(int clip, int profile_joint, int file_joint) {
  if (clip < 0 || clip >= static_cast<int>(clips_.size())) return Error{"clip " + std::to_string(clip) + " does not exist"};
  const ClipEntry& e = clips_[clip];
  const JointProfile& p = profile();
  if (profile_joint < 0 || profile_joint >= p.joint_count())
    return Error{"profile joint " + std::to_string(profile_joint) + " does not exist"};
  const auto& joints = e.rig->clip.skeleton.joints;
  if (file_joint < -1 || file_joint >= static_cast<int>(joints.size()))
    return Error{"joint " + std::to_string(file_joint) + " is not in " + e.path.filename().string()};
  if (file_joint < 0 && !may_be_virtual(p, profile_joint))
    return Error{p.joint_names[profile_joint] + " cannot be virtual: only collars, buttocks and the neck may be"};
  UserMapping user = e.user_mapping;
  user.source = "the mapping panel";
  const std::string& name = p.joint_names[profile_joint];
  const std::string target = file_joint < 0 ? "" : joints[file_joint].name;
  auto it = std::find_if(user.joints.begin(), user.joints.end(), [&](const auto& j) { return j.first == name; });
  if (it != user.joints.end())
    it->second = target;
  else
    user.joints.emplace_back(name, target);
  if (Status s = remap_clip(clip, std::move(user)); !s)
    return Error{name + " → " + (target.empty() ? "virtual" : target) + " refused: " + s.message()};
  return Status::ok();
}

Status StudioState::reset_clip_mapping(int clip) { return remap_clip(clip, UserMapping{}); }

Status StudioState::check_clip_range(int clip, int start, int end) const {
  if (clip < 0 || clip >= static_cast<int>(clips_.size()))
    return Error{"clip " + std::to_string(clip) + " does not exist (" + std::to_string(clips_.size()) + " loaded)"};
  if (clips_[clip].pose_only()) return Error{pose_only_message(clips_[clip])};
  const int n = clips_[clip].clip.frame_count();
  const std::string name = clips_[clip].path.filename().string();
  if (start < 0 || start + 1 >= n)
    return Error{"start frame " + std::to_string(start) + " is outside " + name + " (frames 0.." +
                 std::to_string(n - 2) + " can start a transition)"};
  if (end < start + kMinFrames - 1)
    return Error{"end frame " + std::to_string(end) + " must be at least start + " + std::to_string(kMinFrames - 1)};
  if (end >= n) return Error{"end frame " + std::to_string(end) + " is past the last frame " + std::to_string(n - 1) + " of " + name};
  if (end - start + 1 > kMaxFrames) return Error{"a transition holds at most " + std::to_string(kMaxFrames) + " frames"};
  return Status::ok();
}

template <class Edit>
void StudioState::edit(const char* label, Edit&& apply) {
  KeyState before = keys_;
  apply(keys_);
  if (keys_ == before) return;
  ++revision_;
  if (!same_source(before, keys_)) ++framing_revision_;
  if (!drag_open_) history_.push({std::move(before), model_, model_path_}, label);
}

Result<KeyState> StudioState::clip_key_state(int clip, int start, int end) const {
  if (Status s = check_clip_range(clip, start, end); !s) return Error{s.message()};
  const ClipEntry& c = clips_[clip];
  KeyState k;
  k.clip = clip, k.start = start, k.end = end, k.edited = false;
  if (!c.model_can_use()) {
    // Nothing for the model: the keys stand on its rest pose for the network's length of the
    // span; the panes show the file's frames.
    k.first = k.last = rest_pose(profile(), Eigen::Vector3f::Zero());
    k.frames = model_length_for_span(model_->info, c.clip.fps, end - start + 1).frames;
    return k;
  }
  auto ck = clip_keys(*c.rig, model_->info, start, end);
  if (!ck) return ck.error();
  k.first = ck->keys.first;
  k.last = ck->keys.last;
  k.root_velocity = ck->keys.root_velocity;
  k.frames = ck->keys.frames;
  return k;
}

Status StudioState::set_keys_from_clip(int clip, int start, int end) {
  if (!model_) return Error{"no model loaded"};
  if (end < 0) end = start + default_span(clip) - 1;
  auto k = clip_key_state(clip, start, end);
  if (!k) return k.error();
  edit("keys from clip", [&](KeyState& keys) { keys = *k; });
  return Status::ok();
}

Status StudioState::set_end_frame(int end) {
  if (keys_.clip < 0) return Error{"the keys are not from a clip: pick a start frame first"};
  return set_keys_from_clip(keys_.clip, keys_.start, end);
}

void StudioState::set_demo_keys() {
  if (!model_) return;
  KeyState demo = demo_keys(profile(), default_frames());
  edit("demo keys", [&](KeyState& k) { k = demo; });
  ++framing_revision_;  // the demo pair stands elsewhere than clip keys of the same length
}

Status StudioState::copy_pose_from_clip(KeyId key, int clip, int frame) {
  if (clip < 0 || clip >= static_cast<int>(clips_.size())) return Error{"clip " + std::to_string(clip) + " does not exist"};
  if (!clips_[clip].model_can_use())
    return Error{clips_[clip].path.filename().string() + ": the model cannot use this rig, so its poses cannot be copied onto the model's skeleton"};
  const JointPositions& p = clips_[clip].clip.positions;
  if (frame < 0 || frame >= p.rows())
    return Error{"frame " + std::to_string(frame) + " is outside " + clips_[clip].path.filename().string()};
  edit("copy pose", [&](KeyState& k) {
    (key == KeyId::kFirst ? k.first : k.last) = p.row(frame);
    k.edited = true;
  });
  return Status::ok();
}

void StudioState::rotate_joint(KeyId key, int joint, const Eigen::Quaternionf& rotation) {
  if (joint < 0 || joint >= profile().joint_count()) return;
  edit("rotate joint", [&](KeyState& k) {
    rotate_subtree(profile(), key == KeyId::kFirst ? k.first : k.last, joint, rotation);
    k.edited = true;
  });
}

Status StudioState::set_joint_angles(KeyId key, int joint, const Eigen::Vector3f& zxy_deg) {
  if (joint < 0 || joint >= profile().joint_count()) return Error{"no joint selected"};
  if (!zxy_deg.allFinite()) return Error{"rotation: the angles must be numbers"};
  const std::string& name = profile().joint_names[joint];
  if (child_count(profile(), joint) == 0)
    return Error{name + " is an end of the model's skeleton: nothing the model sees hangs below it, so turning it "
                 "changes no joint. Turn its parent " + profile().joint_names[profile().parents[joint]] + " instead."};
  edit("rotate joint", [&](KeyState& k) {
    set_local_rotation(profile(), key == KeyId::kFirst ? k.first : k.last, joint, from_euler_zxy_deg(zxy_deg));
    k.edited = true;
  });
  return Status::ok();
}

void StudioState::move_root(KeyId key, const Eigen::Vector3f& delta_cm) {
  if (!delta_cm.allFinite()) return;
  KeyPose moved = pose(key);
  translate_pose(moved, delta_cm);
  if (!(moved.cwiseAbs().maxCoeff() <= kMaxKeyCoordinateCm)) return;  // the project file could not hold it
  edit("move root", [&](KeyState& k) {
    translate_pose(key == KeyId::kFirst ? k.first : k.last, delta_cm);
    k.edited = true;
  });
}

void StudioState::mirror(KeyId key) {
  edit("mirror", [&](KeyState& k) {
    mirror_pose(profile(), key == KeyId::kFirst ? k.first : k.last);
    k.edited = true;
  });
}

void StudioState::reset_to_rest(KeyId key) {
  edit("reset to rest", [&](KeyState& k) {
    KeyPose& pose = key == KeyId::kFirst ? k.first : k.last;
    KeyPose rest = rest_pose(profile(), joint_position(pose, 0));
    pose = rest;
    k.edited = true;
  });
}

void StudioState::set_root_velocity(const Eigen::Vector3f& velocity) {
  if (!velocity.allFinite() || !(velocity.cwiseAbs().maxCoeff() <= kMaxKeyCoordinateCm)) return;
  edit("root velocity", [&](KeyState& k) {
    k.root_velocity = velocity;
    k.edited = true;
  });
}

void StudioState::set_end_velocity(const Eigen::Vector3f& velocity) {
  if (!velocity.allFinite() || !(velocity.cwiseAbs().maxCoeff() <= kMaxKeyCoordinateCm)) return;
  edit("end velocity", [&](KeyState& k) {
    k.end_velocity = velocity;
    k.edited = true;
  });
}

void StudioState::set_clean_feet(bool on) {
  if (on == clean_feet_) return;
  clean_feet_ = on;
  ++revision_;
}

void StudioState::set_key_velocity(bool on) {
  if (on == key_velocity_) return;
  key_velocity_ = on;
  ++revision_;
}

Status StudioState::set_frames(int frames) {
  if (frames < kMinFrames || frames > kMaxFrames)
    return Error{"frames: " + std::to_string(frames) + " is outside " + std::to_string(kMinFrames) + ".." +
                 std::to_string(kMaxFrames)};
  if (keys_.clip >= 0 && !keys_.edited) return set_end_frame(keys_.start + frames - 1);  // file frames
  edit("transition length", [&](KeyState& k) { k.frames = frames; });
  return Status::ok();
}

Status StudioState::restore_keys(const KeyState& k) {
  if (!model_) return Error{"no model loaded"};
  const int d = profile().feature_dim();
  if (k.first.size() != d) return Error{"keys.first: " + std::to_string(k.first.size()) + " numbers, the model needs " + std::to_string(d)};
  if (k.last.size() != d) return Error{"keys.last: " + std::to_string(k.last.size()) + " numbers, the model needs " + std::to_string(d)};
  if (!k.first.allFinite() || !k.last.allFinite() || !k.root_velocity.allFinite() || !k.end_velocity.allFinite())
    return Error{"keys: a number is not finite"};
  if (k.frames < kMinFrames || k.frames > kMaxFrames) return Error{"keys.frames: " + std::to_string(k.frames) + " is out of range"};
  KeyState restored = k;
  if (k.clip >= 0) {
    if (Status s = check_clip_range(k.clip, k.start, k.end); !s) return Error{"keys.source: " + s.message()};
    // Unedited clip keys are the clip's frames: taken again through the one route, so they are
    // what the network gets from those frames today (whatever numbers the file holds).
    if (!k.edited) {
      auto from_clip = clip_key_state(k.clip, k.start, k.end);
      if (!from_clip) return Error{"keys.source: " + from_clip.message()};
      restored = *from_clip;
    }
  }
  edit("restore keys", [&](KeyState& s) { s = restored; });
  ++framing_revision_;
  return Status::ok();
}

void StudioState::begin_drag(std::string label) {
  if (drag_open_) return;
  drag_open_ = true;
  drag_before_ = edit_state();
  drag_label_ = std::move(label);
}

void StudioState::end_drag() {
  if (!drag_open_) return;
  drag_open_ = false;
  if (!(keys_ == drag_before_.keys) || model_ != drag_before_.model) history_.push(std::move(drag_before_), drag_label_);
  drag_before_ = {};  // does not keep a model alive
}

void StudioState::restore_edit_state(EditState state) {
  const KeyState before = keys_;
  if (state.model != model_) {
    adopt_model(std::move(state.model), std::move(state.model_path));
    ++framing_revision_;
  }
  keys_ = std::move(state.keys);
  // Unedited clip keys are the clip's frames as it is mapped now: a mapping pick made since the
  // snapshot is not undone, so they are taken again through the one route.
  if (keys_.clip >= 0 && !keys_.edited)
    if (auto k = clip_key_state(keys_.clip, keys_.start, keys_.end)) keys_ = std::move(*k);
  ++revision_;
  if (!same_source(before, keys_)) ++framing_revision_;
}

bool StudioState::undo() {
  end_drag();
  EditState state = edit_state();
  if (!history_.undo(state)) return false;
  restore_edit_state(std::move(state));
  return true;
}

bool StudioState::redo() {
  end_drag();
  EditState state = edit_state();
  if (!history_.redo(state)) return false;
  restore_edit_state(std::move(state));
  return true;
}

TransitionKeys StudioState::transition_keys() const {
  TransitionKeys t;
  t.first = keys_.first;
  t.last = keys_.last;
  t.root_velocity = keys_.root_velocity;
  t.frames = keys_.frames;
  if (!key_velocity_) return t;
  if (keys_.clip >= 0 && !keys_.edited) t.velocities = clip_velocities();
  else t.velocities.end = every_joint(keys_.end_velocity, profile().joint_count());
  return t;
}

KeyVelocities StudioState::clip_velocities() const {
  if (keys_.clip < 0 || keys_.edited || keys_.clip >= static_cast<int>(clips_.size())) return {};
  const ClipEntry& c = clips_[keys_.clip];  // the clip's frames outside the span, through the one route
  if (!c.model_can_use()) return {};
  auto ck = clip_keys(*c.rig, model_->info, keys_.start, keys_.end);
  return ck ? ck->keys.velocities : KeyVelocities{};
}

std::string StudioState::ground_truth_missing_reason() const {
  if (keys_.clip < 0) return "No ground truth: the keys are posed, not taken from a clip. Load a clip and pick a start frame.";
  if (keys_.edited) return "No ground truth: the keys were edited after they were taken from the clip.";
  return {};
}

std::optional<JointPositions> StudioState::ground_truth() const {
  if (!ground_truth_missing_reason().empty()) return std::nullopt;
  if (keys_.clip >= static_cast<int>(clips_.size())) return std::nullopt;
  const ClipEntry& c = clips_[keys_.clip];
  if (!c.model_can_use()) return std::nullopt;  // a rig the model cannot use: own skeleton only
  auto ck = clip_keys(*c.rig, model_->info, keys_.start, keys_.end);
  if (!ck) return std::nullopt;
  return std::move(ck->window);
}

int StudioState::clip_frame_at(int t) const {
  if (keys_.clip < 0 || keys_.frames < 2) return keys_.start + t;
  return keys_.start + static_cast<int>(std::lround(static_cast<double>(t) * (keys_.end - keys_.start) / (keys_.frames - 1)));
}

std::string StudioState::length_warning() const {
  if (!model_) return {};
  if (keys_.clip >= 0 && !keys_.edited && keys_.clip < static_cast<int>(clips_.size())) {
    // Clip keys: the span's own length, when the model has to stretch it in time.
    const double fps = clips_[keys_.clip].clip.fps;
    const int n = keys_.end - keys_.start + 1;
    const ModelLength l = model_length_for_span(model_->info, fps, n);
    if (std::abs(l.time_stretch - 1) < 1e-9) return {};
    char text[320];
    std::snprintf(text, sizeof text,
                  "The keys are %d file frames apart (%.2f s at %.0f fps); the model covers %.2f to %.2f s. ARTN "
                  "runs at its nearest length, f = %d, stretched in time %.2fx, and may be less reliable.",
                  n - 1, (n - 1) / fps, fps, (shortest_frames(model_->info) - 1) / model_->info.fps,
                  (model_->info.frames - 1) / model_->info.fps, l.frames, l.time_stretch);
    return text;
  }
  if (covers_length(model_->info, keys_.frames)) return {};
  if (model_->info.min_frames > 0)
    return "The transition has " + std::to_string(keys_.frames) + " frames; the model covers " +
           std::to_string(model_->info.min_frames) + " to " + std::to_string(model_->info.frames) +
           " frames. ARTN runs at the nearest length it covers, stretched in time, and may be less reliable.";
  return "The transition has " + std::to_string(keys_.frames) + " frames; the model was trained for f = " +
         std::to_string(model_->info.frames) + ". ARTN may be less reliable.";
}

}  // namespace inbetween::studio
