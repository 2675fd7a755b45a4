// Project file reading and writing with per-field validation (see project_file.hpp).
#include "app/studio/state/project_file.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>
#include <system_error>

namespace inbetween::studio {

namespace fs = std::filesystem;

namespace {

Json numbers(const Eigen::Ref<const Eigen::RowVectorXf>& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(static_cast<double>(v[i]));
  return a;
}

const char* layout_key(Layout l) { return l == Layout::kOverlay ? "overlay" : "panes"; }

// Field access that remembers the first error, naming the field path.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  bool ok() const { return error_.empty(); }
  Error error() const { return Error{source_ + ": " + error_}; }
  void fail(const std::string& path, const std::string& why) {
    if (ok()) error_ = path + ": " + why;
  }
  const Json* member(const Json& obj, const char* name, Json::Type type, const std::string& path, bool required = true) {
    const Json* v = obj.find(name);
    if (!v) {
      if (required) fail(path, "missing");
      return nullptr;
    }
    if (v->type() != type) {
      fail(path, std::string("expected ") + json_type_name(type) + ", found " + json_type_name(v->type()));
      return nullptr;
    }
    return v;
  }
  double number(const Json& obj, const char* name, const std::string& path, double lo, double hi, double fallback,
                bool required = true) {
    const Json* v = member(obj, name, Json::Type::kNumber, path, required);
    if (!v) return fallback;
    const double x = v->as_number();
    if (!(x >= lo && x <= hi)) {
      std::ostringstream s;
      s << x << " is outside [" << lo << ", " << hi << "]";
      fail(path, s.str());
      return fallback;
    }
    return x;
  }
  int integer(const Json& obj, const char* name, const std::string& path, int lo, int hi, int fallback,
              bool required = true) {
    const double x = number(obj, name, path, lo, hi, fallback, required);
    if (x != std::floor(x)) fail(path, "expected a whole number");
    return static_cast<int>(x);
  }
  bool boolean(const Json& obj, const char* name, const std::string& path, bool fallback) {
    const Json* v = member(obj, name, Json::Type::kBool, path, false);
    return v ? v->as_bool() : fallback;
  }
  Eigen::RowVectorXf vector(const Json& obj, const char* name, const std::string& path, int expected_size = -1) {
    const Json* v = member(obj, name, Json::Type::kArray, path);
    if (!v) return {};
    const auto& a = v->as_array();
    if (expected_size >= 0 && static_cast<int>(a.size()) != expected_size) {
      fail(path, "expected " + std::to_string(expected_size) + " numbers, found " + std::to_string(a.size()));
      return {};
    }
    Eigen::RowVectorXf out(static_cast<Eigen::Index>(a.size()));
    for (size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_number() || !std::isfinite(a[i].as_number()) || std::abs(a[i].as_number()) > kMaxKeyCoordinateCm) {
        fail(path + "[" + std::to_string(i) + "]", "expected a finite number (cm)");
        return {};
      }
      out[static_cast<Eigen::Index>(i)] = static_cast<float>(a[i].as_number());
    }
    return out;
  }

 private:
  std::string source_;
  std::string error_;
};

}  // namespace

Project project_of(const StudioState& s) {
  Project p;
  p.model = s.model_path();
  for (const auto& c : s.clips()) {
    p.clips.push_back(c.path);
    p.mappings.push_back(c.user_mapping.joints);
  }
  p.keys = s.keys();
  p.key_velocity = s.key_velocity();
  p.clean_feet = s.clean_feet();
  p.selection = s.selection;
  p.playback = s.playback;
  p.view = s.view;
  return p;
}

Json project_to_json(const Project& p) {
  Json j = Json::object();
  j.set("format", kProjectFormat);
  j.set("version", kProjectVersion);
  j.set("model", p.model.string());
  Json clips = Json::array();
  for (const auto& c : p.clips) clips.push_back(c.string());
  j.set("clips", clips);
  if (std::any_of(p.mappings.begin(), p.mappings.end(), [](const auto& m) { return !m.empty(); })) {
    Json mappings = Json::array();
    for (const auto& m : p.mappings) {
      Json joints = Json::object();
      for (const auto& [profile_joint, file_joint] : m) {
        if (file_joint.empty()) joints.set(profile_joint, nullptr);
        else joints.set(profile_joint, file_joint);
      }
      mappings.push_back(joints);
    }
    j.set("mappings", mappings);
  }
  Json keys = Json::object();
  keys.set("frames", p.keys.frames);
  keys.set("first", numbers(p.keys.first));
  keys.set("last", numbers(p.keys.last));
  keys.set("root_velocity", numbers(p.keys.root_velocity.transpose()));
  keys.set("end_velocity", numbers(p.keys.end_velocity.transpose()));
  j.set("key_velocity", p.key_velocity);
  j.set("clean_feet", p.clean_feet);
  if (p.keys.clip >= 0) {
    Json src = Json::object();
    src.set("clip", p.keys.clip);
    src.set("start", p.keys.start);
    src.set("end", p.keys.end);
    keys.set("source", src);
  } else {
    keys.set("source", nullptr);
  }
  keys.set("edited", p.keys.edited);
  j.set("keys", keys);
  Json sel = Json::object();
  sel.set("key", p.selection.key == KeyId::kFirst ? "first" : "last");
  sel.set("joint", p.selection.joint);
  j.set("selection", sel);
  Json play = Json::object();
  play.set("frame", p.playback.frame);
  play.set("playing", p.playback.playing);
  play.set("loop", p.playback.loop);
  play.set("speed", p.playback.speed);
  j.set("playback", play);
  Json view = Json::object();
  view.set("layout", layout_key(p.view.layout));
  view.set("onion_skin", p.view.onion_skin);
  view.set("error_space", space_key(p.view.error_space));
  Json cam = Json::object();
  cam.set("set", p.view.camera_set);
  cam.set("yaw_deg", p.view.yaw_deg);
  cam.set("pitch_deg", p.view.pitch_deg);
  cam.set("distance_cm", p.view.distance_cm);
  cam.set("target_cm", numbers(p.view.target_cm.transpose()));
  view.set("camera", cam);
  j.set("view", view);
  return j;
}

Result<Project> project_from_json(const Json& j, const std::string& source) {
  Reader r(source);
  Project p;
  if (!j.is_object()) return Error{source + ": expected a JSON object"};
  const Json* format = r.member(j, "format", Json::Type::kString, "format");
  if (format && format->as_string() != kProjectFormat)
    r.fail("format", "'" + format->as_string() + "' is not " + kProjectFormat);
  const int version = r.integer(j, "version", "version", 1, 1000, 0);
  if (r.ok() && (version < 1 || version > kProjectVersion))
    r.fail("version", std::to_string(version) + " is not supported (this studio reads versions 1 to " +
                          std::to_string(kProjectVersion) + ")");
  p.version = version;
  p.key_velocity = r.boolean(j, "key_velocity", "key_velocity", true);
  p.clean_feet = r.boolean(j, "clean_feet", "clean_feet", true);
  if (const Json* m = r.member(j, "model", Json::Type::kString, "model")) p.model = m->as_string();
  if (const Json* clips = r.member(j, "clips", Json::Type::kArray, "clips")) {
    for (size_t i = 0; i < clips->as_array().size(); ++i) {
      const Json& c = clips->as_array()[i];
      if (!c.is_string()) r.fail("clips[" + std::to_string(i) + "]", "expected a string (a .bvh path)");
      else p.clips.emplace_back(c.as_string());
    }
  }
  p.mappings.assign(p.clips.size(), {});
  if (const Json* ms = r.member(j, "mappings", Json::Type::kArray, "mappings", false)) {
    if (ms->as_array().size() != p.clips.size())
      r.fail("mappings", std::to_string(ms->as_array().size()) + " entries for " + std::to_string(p.clips.size()) + " clips");
    for (size_t i = 0; i < ms->as_array().size() && i < p.clips.size(); ++i) {
      const Json& m = ms->as_array()[i];
      const std::string where = "mappings[" + std::to_string(i) + "]";
      if (!m.is_object()) {
        r.fail(where, "expected an object (profile joint → file joint)");
        continue;
      }
      for (const auto& [profile_joint, file_joint] : m.as_object()) {
        if (file_joint.is_null()) p.mappings[i].emplace_back(profile_joint, "");
        else if (file_joint.is_string() && !file_joint.as_string().empty()) p.mappings[i].emplace_back(profile_joint, file_joint.as_string());
        else r.fail(where + "." + profile_joint, "expected a joint name or null (virtual)");
      }
    }
  }
  if (const Json* k = r.member(j, "keys", Json::Type::kObject, "keys")) {
    p.keys.frames = r.integer(*k, "frames", "keys.frames", kMinFrames, kMaxFrames, 30);
    p.keys.first = r.vector(*k, "first", "keys.first");
    if (r.ok() && (p.keys.first.size() == 0 || p.keys.first.size() % 3 != 0))
      r.fail("keys.first", "expected 3 numbers per joint");
    p.keys.last = r.vector(*k, "last", "keys.last", static_cast<int>(p.keys.first.size()));
    const Eigen::RowVectorXf v = r.vector(*k, "root_velocity", "keys.root_velocity", 3);
    if (v.size() == 3) p.keys.root_velocity = v.transpose();
    if (k->find("end_velocity")) {  // absent in older files: zero, the body comes to rest
      const Eigen::RowVectorXf e = r.vector(*k, "end_velocity", "keys.end_velocity", 3);
      if (e.size() == 3) p.keys.end_velocity = e.transpose();
    }
    const Json* src = k->find("source");
    if (src && src->is_object()) {
      p.keys.clip = r.integer(*src, "clip", "keys.source.clip", 0, 1 << 20, -1);
      p.keys.start = r.integer(*src, "start", "keys.source.start", 0, 1 << 30, 0);
      p.keys.end = r.integer(*src, "end", "keys.source.end", 0, 1 << 30, 0);
      if (r.ok() && p.keys.clip >= static_cast<int>(p.clips.size()))
        r.fail("keys.source.clip", std::to_string(p.keys.clip) + " names no entry of clips");
    } else if (src && !src->is_null()) {
      r.fail("keys.source", "expected an object or null");
    }
    p.keys.edited = r.boolean(*k, "edited", "keys.edited", false);
  }
  if (const Json* s = r.member(j, "selection", Json::Type::kObject, "selection", false)) {
    if (const Json* key = r.member(*s, "key", Json::Type::kString, "selection.key", false)) {
      if (key->as_string() != "first" && key->as_string() != "last") r.fail("selection.key", "expected 'first' or 'last'");
      p.selection.key = key->as_string() == "first" ? KeyId::kFirst : KeyId::kLast;
    }
    p.selection.joint = r.integer(*s, "joint", "selection.joint", -1, 100000, -1, false);
  }
  if (const Json* pl = r.member(j, "playback", Json::Type::kObject, "playback", false)) {
    p.playback.frame = r.integer(*pl, "frame", "playback.frame", 0, kMaxFrames, 0, false);
    p.playback.playing = r.boolean(*pl, "playing", "playback.playing", true);
    p.playback.loop = r.boolean(*pl, "loop", "playback.loop", true);
    p.playback.speed = static_cast<float>(r.number(*pl, "speed", "playback.speed", 0.05, 4.0, 1.0, false));
  }
  if (const Json* v = r.member(j, "view", Json::Type::kObject, "view", false)) {
    if (const Json* l = r.member(*v, "layout", Json::Type::kString, "view.layout", false)) {
      if (l->as_string() == "panes") p.view.layout = Layout::kPanes;
      else if (l->as_string() == "overlay") p.view.layout = Layout::kOverlay;
      else r.fail("view.layout", "expected 'panes' or 'overlay'");
    }
    p.view.onion_skin = r.boolean(*v, "onion_skin", "view.onion_skin", false);
    if (const Json* e = r.member(*v, "error_space", Json::Type::kString, "view.error_space", false)) {
      bool found = false;
      for (ErrorSpace s : {ErrorSpace::kFeatures, ErrorSpace::kGlobal, ErrorSpace::kNormalized})
        if (e->as_string() == space_key(s)) p.view.error_space = s, found = true;
      if (!found) r.fail("view.error_space", "expected features, global or normalized");
    }
    if (const Json* c = r.member(*v, "camera", Json::Type::kObject, "view.camera", false)) {
      p.view.camera_set = r.boolean(*c, "set", "view.camera.set", false);
      p.view.yaw_deg = static_cast<float>(r.number(*c, "yaw_deg", "view.camera.yaw_deg", -1e6, 1e6, 30));
      p.view.pitch_deg = static_cast<float>(r.number(*c, "pitch_deg", "view.camera.pitch_deg", -89, 89, 12));
      p.view.distance_cm = static_cast<float>(r.number(*c, "distance_cm", "view.camera.distance_cm", 10, 1e4, 450));
      const Eigen::RowVectorXf t = r.vector(*c, "target_cm", "view.camera.target_cm", 3);
      if (t.size() == 3) p.view.target_cm = t.transpose();
    }
  }
  if (!r.ok()) return r.error();
  return p;
}

Status save_project(const fs::path& path, const Project& p) {
  return write_text_file_atomic(path, write_json_pretty(project_to_json(p)) + "\n");
}

Result<Project> read_project(const fs::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.error();
  auto json = parse_json(*text);
  if (!json) return Error{path.string() + ": " + json.message()};
  return project_from_json(*json, path.string());
}

Result<fs::path> set_aside_corrupt(const fs::path& path) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  std::error_code ec;
  for (int n = 0; n < 1000; ++n) {
    std::string suffix = ".corrupt-";
    suffix += stamp;
    if (n > 0) {
      suffix += '-';
      suffix += std::to_string(n);
    }
    fs::path aside = path;
    aside += suffix;
    if (fs::exists(aside, ec)) continue;
    fs::rename(path, aside, ec);
    if (ec) return Error{path.string() + ": cannot rename it to " + aside.filename().string() + " (" + ec.message() + ")"};
    return aside;
  }
  return Error{path.string() + ": no free .corrupt-" + stamp + " name"};
}

Result<Project> read_project_or_set_aside(const fs::path& path, fs::path* out_set_aside) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error{path.string() + ": no such file"};
  auto p = read_project(path);
  if (p) return p;
  auto aside = set_aside_corrupt(path);
  if (!aside) return Error{p.message() + "; " + aside.message() + ". Starting fresh."};
  if (out_set_aside) *out_set_aside = *aside;
  return Error{p.message() + ". The file was kept as " + aside->string() + "; starting fresh."};
}

Status restore_project_or_set_aside(StudioState& state, const fs::path& path, fs::path* out_set_aside) {
  auto p = read_project_or_set_aside(path, out_set_aside);
  if (!p) return Error{p.message()};
  const Status applied = apply_project(state, *p);
  if (applied) return applied;
  auto aside = set_aside_corrupt(path);
  if (!aside) return Error{path.string() + ": " + applied.message() + "; " + aside.message()};
  if (out_set_aside) *out_set_aside = *aside;
  return Error{path.string() + ": " + applied.message() + ". The file was kept as " + aside->string() + "; starting fresh."};
}

Status apply_project(StudioState& state, const Project& p) {
  if (!p.model.empty() && (state.model() == nullptr || p.model != state.model_path())) {
    if (Status s = state.load_model(p.model); !s) return Error{"model: " + s.message()};
  }
  if (!state.model()) return Error{"model: the project names no model"};
  std::vector<int> index_of(p.clips.size(), -1);
  for (size_t i = 0; i < p.clips.size(); ++i) {
    UserMapping user;
    user.source = "the project's mappings[" + std::to_string(i) + "]";
    if (i < p.mappings.size()) user.joints = p.mappings[i];
    auto loaded = state.load_clip(p.clips[i], &user);
    if (loaded) index_of[i] = *loaded;
    else state.report("clips[" + std::to_string(i) + "]: " + loaded.message());
  }
  KeyState keys = p.keys;
  bool follows = false;  // the end key followed the model's length
  if (keys.clip >= 0) {
    if (index_of[keys.clip] < 0) {
      state.report("keys.source: clip " + p.clips[keys.clip].string() + " could not be loaded; keeping the key poses without ground truth");
      keys.clip = -1, keys.edited = true;
    } else {
      keys.clip = index_of[keys.clip];
      const ClipEntry& c = state.clips()[keys.clip];
      if (p.version == 1) {
        // Version 1 counted the model's view at the model's rate (end = start + f − 1 when it
        // followed the model): the same moments in the file's own frames.
        follows = keys.end == keys.start + state.default_frames() - 1;
        const int start = clip_frame_of(*c.rig, keys.start, state.model()->info.fps);
        const int end = clip_frame_of(*c.rig, keys.end, state.model()->info.fps);
        keys.end = follows ? std::min(c.clip.frame_count() - 1, start + state.default_span(keys.clip) - 1) : end;
        keys.start = start;
      } else {
        follows = keys.end == keys.start + state.default_span(keys.clip) - 1;
      }
    }
  }
  if (Status s = state.restore_keys(keys); !s) return s;
  state.set_key_velocity(p.key_velocity);
  state.set_clean_feet(p.clean_feet);
  state.selection = p.selection;
  if (state.selection.joint >= state.profile().joint_count()) state.selection.joint = -1;
  state.playback = p.playback;
  state.playback.frame = std::min(state.playback.frame, state.keys().frames - 1);
  state.view = p.view;
  // A saved end frame other than start + the model's duration was the user's choice: keep it
  // when models change.
  state.end_follows_model = keys.clip < 0 || follows;
  // The opened work is where undo stops: undoing past it would swap in whatever was open before.
  state.clear_history();
  return Status::ok();
}

}  // namespace inbetween::studio
