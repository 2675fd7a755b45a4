// Session start, generation polling, file opening and autosave for the window app (app.hpp).
#include "app/studio/window/app.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "app/studio/state/project_file.hpp"
#include "app/studio/state/session.hpp"

namespace inbetween::studio {

namespace fs = std::filesystem;

namespace {

std::string extension_of(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

void show_error(App& app, const std::string& message) {
  app.state.report(message);
  app.error_popup = app.error_popup.empty() ? message : app.error_popup + "\n\n" + message;
}

// A project's camera: where the user left it, or framed anew when it followed the keys.
void restore_camera(App& app) {
  const ViewSettings& v = app.state.view;
  app.camera.yaw_deg = v.yaw_deg, app.camera.pitch_deg = v.pitch_deg, app.camera.distance_cm = v.distance_cm;
  app.camera.target_cm = {v.target_cm.x(), v.target_cm.y(), v.target_cm.z()};
  app.camera_moved_by_user = v.camera_set;
  app.reframe = !v.camera_set;
  app.framed_revision = app.state.framing_revision();
}

}  // namespace

Status start_session(App& app) {
  app.config_folder = config_dir();
  if (Status s = ensure_dir(app.config_folder); !s) {
    app.state.report("settings will not persist: " + s.message());
  } else {
    app.imgui_ini_path = (app.config_folder / "imgui.ini").string();
    auto recent = read_recent(app.config_folder / "recent.json");
    if (recent) app.recent = *recent;
    else show_error(app, "Recent files: " + recent.message());
    auto settings = read_settings(app.config_folder / "settings.json");
    if (settings) app.settings = *settings;
    else show_error(app, "Settings: " + settings.message() + "\nUsing the defaults.");
  }
  const fs::path model = app.options.model.empty() ? fs::path(INBETWEEN_STUDIO_DEFAULT_MODEL) : fs::path(app.options.model);
  if (Status s = app.state.load_model(model); !s) {
    if (app.options.model.empty()) return Error{"the default model: " + s.message()};
    show_error(app, "--model: " + s.message() + "\nOpened the default model instead.");
    if (Status d = app.state.load_model(INBETWEEN_STUDIO_DEFAULT_MODEL); !d) return Error{"the default model: " + d.message()};
  } else {
    app.recent.add_model(model);
  }
  app.browser.folder = fs::exists(INBETWEEN_DEFAULT_DATA_DIR) ? fs::path(INBETWEEN_DEFAULT_DATA_DIR).lexically_normal() : fs::current_path();
  app.browser.open_folder = app.browser.folder;

  const fs::path autosave_file = app.config_folder / "autosave.json";
  std::error_code ec;
  if (!app.options.project.empty()) {
    open_path(app, app.options.project);
  } else if (app.options.restore && !app.config_folder.empty() && fs::exists(autosave_file, ec)) {
    // An autosave that cannot be read or applied is kept aside (renamed) so the next autosave does
    // not overwrite it.
    if (Status s = restore_project_or_set_aside(app.state, autosave_file); !s)
      show_error(app, "Could not restore the last session: " + s.message());
    else
      app.status = "Restored the last session";
    restore_camera(app);
  }
  if (Status s = apply_options(app.state, app.options); !s) show_error(app, s.message());
  for (const auto& c : app.options.clips) app.recent.add_clip(c);
  // What the flags or the autosave opened is where undo stops.
  app.state.clear_history();
  if (!app.options.clips.empty() || app.status.empty()) {
    // Fresh work (flags or no autosave): the camera frames it.
    app.camera_moved_by_user = false;
    app.reframe = true;
  }
  app.framed_revision = app.state.framing_revision();
  app.state.playback.frame = std::min(app.state.playback.frame, app.state.keys().frames - 1);
  return Status::ok();
}

void frame_the_motion(App& app) {
  app.reframe = true;
  app.camera_moved_by_user = false;
  app.framed_revision = app.state.framing_revision();
}

void follow_keys(App& app) {
  if (app.state.framing_revision() == app.framed_revision) return;
  app.framed_revision = app.state.framing_revision();
  if (!app.camera_moved_by_user) app.reframe = true;
  else app.status = "The camera stays where you moved it: press F (or Home) to frame the new keys.";
}

Result<fs::path> next_screenshot_path(const App& app) {
  const fs::path folder = screenshot_folder(app.settings);
  if (Status s = ensure_dir(folder); !s) return Error{"screenshot folder " + s.message()};
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  char text[80];
  std::tm local{};
  localtime_r(&t, &local);
  const size_t n = std::strftime(text, sizeof text, "inbetween-studio-%Y%m%d-%H%M%S", &local);
  std::snprintf(text + n, sizeof text - n, "-%03d.png", ms);
  return folder / text;
}

void update_generation(App& app) {
  StudioState& s = app.state;
  // While a drag is open the worker previews with fp16 weights; when it closes, the same keys are
  // generated once more exactly.
  if (s.revision() != app.requested_revision || (app.requested_preview && !s.dragging())) {
    GenerationRequest r{s.revision(), s.shared_model(), s.transition_keys(), s.dragging()};
    r.clean_feet = s.clean_feet();
    // Clip keys: also on the clip's own skeleton (the panes draw every joint of the file).
    if (s.keys().clip >= 0 && !s.keys().edited && !s.dragging()) {
      r.rig = s.clips()[s.keys().clip].rig;
      r.clip_start = s.keys().start;
      r.clip_end = s.keys().end;
      r.key_velocity = s.key_velocity();
    }
    app.worker.request(std::move(r));
    app.requested_revision = s.revision();
    app.requested_preview = s.dragging();
  }
  if (auto r = app.worker.poll(); r && !r->error.empty()) {
    // Nothing to show for these keys: say why, keep the last good result on screen.
    app.failed_revision = r->revision;
    app.status = "Could not generate this transition (" + std::to_string(s.keys().frames) + " frames): " + r->error +
                 ". The panes keep the last result.";
    app.status_is_warning = true;
  } else if (r) {
    // A good result after a failure: the failure's message no longer describes the panes.
    if (app.failed_revision != 0 && app.status.rfind("Could not generate", 0) == 0) app.status.clear(), app.status_is_warning = false;
    app.failed_revision = 0;
    app.result = std::move(*r);
    app.own_view.reset();
    if (app.result->own && app.result->rig)
      app.own_view = rig_view(*app.result->rig, *app.result->own, static_cast<int>(app.result->transition.inter.rows()));
  }
  // Error curves follow the shown result (only when it matches the current keys' ground truth).
  if (app.result && (app.curves_revision != app.result->revision || app.curves_space != s.view.error_space)) {
    app.curves.reset();
    app.curves_revision = app.result->revision;
    app.curves_space = s.view.error_space;
    auto gt = s.ground_truth();
    if (gt && app.result->revision == s.revision() && gt->rows() == app.result->transition.inter.rows()) {
      const KeyVelocities around = s.clip_velocities();
      app.curves = error_curves(app.result->transition, *gt, s.view.error_space, s.model()->info.normalizer, &s.profile(),
                                s.model()->info.fps, &around);
    }
  }
}

void open_path(App& app, const fs::path& path) {
  const std::string ext = extension_of(path);
  if (ext == ".bvh") {
    auto index = app.state.load_clip(path);
    if (!index) return show_error(app, "Could not load the clip:\n" + index.message());
    app.recent.add_clip(path);
    const ClipEntry& e = app.state.clips()[*index];
    const MotionClip& c = e.clip;
    if (e.pose_only()) {
      // A pose, not a motion: offered in Pose > Copy pose rather than as keys.
      app.copy_clip = *index, app.copy_frame = 0;
      app.status = "Loaded " + pose_only_message(e);
      return;
    }
    // The loaded clip is the active one: the keys come from its first frames (one undo step).
    const std::string loaded = "Loaded " + path.filename().string() + " (" + std::to_string(c.frame_count()) + " frames)";
    if (Status st = app.state.set_keys_from_clip(*index, 0, std::min(c.frame_count() - 1, app.state.default_span(*index) - 1)); !st) {
      app.status = loaded + "; its keys could not be set: " + st.message();
      app.status_is_warning = true;
      return;
    }
    app.status = loaded;
    app.status_is_warning = false;
  } else if (ext == ".safetensors") {
    const std::string previous = app.state.model_path().filename().string();
    if (Status s = app.state.load_model(path); !s) return show_error(app, "Could not load the model:\n" + s.message());
    app.recent.add_model(path);
    app.status = "Model " + path.filename().string() + " (Ctrl+Z returns to " + previous + " and its keys)";
    app.status_is_warning = false;
  } else if (ext == ".json") {
    auto p = read_project(path);
    if (!p) return show_error(app, "Could not open the project:\n" + p.message());
    if (Status s = apply_project(app.state, *p); !s) return show_error(app, "Could not open the project:\n" + s.message());
    app.recent.add_project(path);
    app.project_path = path;
    restore_camera(app);
    app.status = "Opened " + path.filename().string();
  } else {
    show_error(app, path.string() + ": not a .bvh clip, .safetensors model or .json project");
  }
}

void save_project_to(App& app, const fs::path& path) {
  store_camera(app);
  if (Status s = save_project(path, project_of(app.state)); !s) return show_error(app, "Could not save the project:\n" + s.message());
  app.project_path = path;
  app.recent.add_project(path);
  app.status = "Saved " + path.string();
}

void export_to(App& app, const fs::path& path) {
  auto summary = export_transition(app.state, app.export_choice, path);
  if (!summary) return show_error(app, "Could not export:\n" + summary.message());
  // The first line says where the file went; a jump at the keys larger than anywhere else in the
  // clip is a warning worth the status line's colour.
  const std::string& text = *summary;
  app.status = text.substr(0, text.find('\n'));
  app.status_is_warning = text.find("[larger at the keys]") != std::string::npos;
  if (app.status_is_warning) app.status += " (velocity jumps at the keys: see Export)";
  app.last_export_summary = text;
}

void store_camera(App& app) {
  ViewSettings& v = app.state.view;
  v.yaw_deg = app.camera.yaw_deg, v.pitch_deg = app.camera.pitch_deg, v.distance_cm = app.camera.distance_cm;
  v.target_cm = {app.camera.target_cm.x, app.camera.target_cm.y, app.camera.target_cm.z};
  v.camera_set = app.camera_moved_by_user;
}

void autosave(App& app, bool force) {
  if (app.config_folder.empty()) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - app.last_autosave_check < std::chrono::seconds(1)) return;
  app.last_autosave_check = now;
  store_camera(app);
  const std::string text = write_json_pretty(project_to_json(project_of(app.state))) + "\n";
  if (text == app.last_autosave_text) return;
  if (Status s = write_text_file_atomic(app.config_folder / "autosave.json", text); !s) {
    app.status = "Autosave failed: " + s.message();
    return;
  }
  app.last_autosave_text = text;
  if (Status s = save_recent(app.config_folder / "recent.json", app.recent); !s) app.status = "Recent files: " + s.message();
}

std::vector<fs::path> model_choices(const App& app) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(INBETWEEN_STUDIO_MODELS_DIR, ec))
    if (e.path().extension() == ".safetensors") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  for (const auto& m : app.recent.models)
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  if (std::find(out.begin(), out.end(), app.state.model_path()) == out.end()) out.push_back(app.state.model_path());
  return out;
}

}  // namespace inbetween::studio
