// The window app's state outside the frame loop: the document (StudioState), the generation
// worker and its latest result, persistence (recent files, autosave), the file browser and the
// viewport's interaction state. Functions here are UI-independent steps the loop calls.
// Not for: drawing panels (panels.hpp) or viewport input (viewport.hpp).
#pragma once
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/state/config.hpp"
#include "app/studio/state/error_curves.hpp"
#include "app/studio/state/generation_worker.hpp"
#include "app/studio/state/options.hpp"
#include "app/studio/state/studio_state.hpp"
#include "render/camera.hpp"

namespace inbetween::studio {

enum class BrowseFor { kNone, kClip, kModel, kProjectOpen, kProjectSave };

struct FileBrowser {
  BrowseFor purpose = BrowseFor::kNone;
  std::filesystem::path folder;
  char file_name[256] = "project.json";  // for saving
};

struct ViewportDrag {
  enum class Kind { kNone, kOrbit, kPan, kGizmo, kVelocity } kind = Kind::kNone;
  int axis = 0;               // gizmo ring 0..2 (x, y, z)
  int pane = 0;               // the pane the drag started in
  Eigen::Vector3f grab_cm;    // gizmo: where the ray met the ring's plane at the last step
  float press_x = 0, press_y = 0;
  bool moved = false;
};

struct App {
  StudioOptions options;
  StudioState state;
  GenerationWorker worker;
  std::optional<GenerationResult> result;  // newest result shown
  std::uint64_t requested_revision = 0;
  bool requested_preview = false;  // the last request was an fp16 preview (a drag was open)
  std::optional<ErrorCurves> curves;       // of `result` against the ground truth
  std::uint64_t curves_revision = 0;
  ErrorSpace curves_space = ErrorSpace::kFeatures;

  RecentFiles recent;
  std::filesystem::path config_folder;
  std::string imgui_ini_path;
  std::string last_autosave_text;
  std::chrono::steady_clock::time_point last_autosave_check{};
  std::filesystem::path project_path;  // File > Save target

  FileBrowser browser;
  std::vector<std::string> dropped_paths;  // from the GLFW drop callback, handled in the loop
  // Key presses (and repeats) since the last frame, from the GLFW key callback: GLFW keys and
  // GLFW_MOD_* bits. ImGui 1.86 only samples key state once per frame, so a tap shorter than a
  // frame (common at llvmpipe frame rates) would be lost; shortcuts read this queue instead.
  struct KeyPress {
    int key = 0, mods = 0;
  };
  std::vector<KeyPress> key_presses;
  std::string error_popup;                 // shown as a modal until dismissed
  std::string status;                      // one line at the bottom
  bool want_screenshot = false;
  std::string screenshot_path;

  render::OrbitCamera camera;
  bool reframe = true;  // frame the motion on the next result
  ViewportDrag drag;
  render::Viewport pane_area;  // where the panes were laid out this frame (framebuffer px)
  render::Viewport error_plot;  // the error plot's rectangle this frame (logical px)
  float panel_left = 0;        // right edge of the inspector docked at the left (logical px)
  float panel_bottom = 1e9f;   // top of the panels docked at the bottom (logical px)
  // Pose sliders: rotation applied since the slider was grabbed (degrees about x, y, z).
  float rotate_deg[3] = {0, 0, 0};
  float root_move_cm[3] = {0, 0, 0};
  bool show_velocity_arrow = true;
  int copy_clip = 0, copy_frame = 0;
  bool end_follows_model = true;  // end key = start + f − 1
  double last_edit_time_s = -1;   // bench: when the newest edit happened
  double frame_ms = 0;            // smoothed frame time
};

// Flags → model, clips, keys; else the autosave; else the default model and the demo keys.
// Problems go to app.error_popup; the app always ends up with a model and keys when the default
// model loads (an error otherwise).
Status start_session(App& app);

// Sends the keys to the worker when their revision changed; takes any finished result.
void update_generation(App& app);

// Opens a file by its kind (.bvh clip, .safetensors model, .json project); errors → popup.
void open_path(App& app, const std::filesystem::path& path);
void save_project_to(App& app, const std::filesystem::path& path);

// Writes the autosave when the work changed (at most every second) or when `force`.
void autosave(App& app, bool force);

// The bundled models (assets/models/*.safetensors) plus recent ones.
std::vector<std::filesystem::path> model_choices(const App& app);

// Camera ↔ state.view.
void store_camera(App& app);

}  // namespace inbetween::studio
