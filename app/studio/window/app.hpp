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
#include "app/studio/state/export.hpp"
#include "app/studio/state/generation_worker.hpp"
#include "app/studio/state/options.hpp"
#include "app/studio/state/studio_state.hpp"
#include "app/studio/view/dock_layout.hpp"
#include "app/studio/view/rig_view.hpp"
#include "render/camera.hpp"

namespace inbetween::studio {

enum class BrowseFor { kNone, kClip, kModel, kProjectOpen, kProjectSave, kExport };
// The browser's window title: what it does ("Load clip", "Save project as", "Export transition").
const char* browser_title(BrowseFor purpose);

// Which files the browser lists besides folders.
enum class BrowseFilter { kForPurpose = 0, kAllSupported = 1, kEverything = 2 };

struct FileBrowser {
  BrowseFor purpose = BrowseFor::kNone;
  std::filesystem::path folder;
  // Where opening files (clips, models, projects) last was: the data folder at first. Saving
  // starts elsewhere (open_browser): a save must not land in the dataset by default.
  std::filesystem::path open_folder;
  char path_text[1024] = "";              // the path field: a folder to go to or a file to open
  std::filesystem::path path_shown;       // the folder path_text was last filled from
  char file_name[256] = "project.json";   // for saving
  char name_filter[64] = "";              // listed names contain this (case-insensitive)
  BrowseFilter filter = BrowseFilter::kForPurpose;
  int highlighted = -1;                   // keyboard selection in the listing (folders first)
  std::string problem;                    // why the last path typed did not open
};

struct ViewportDrag {
  enum class Kind { kNone, kOrbit, kPan, kGizmo, kVelocity } kind = Kind::kNone;
  int axis = 0;               // gizmo ring 0..2 (x, y, z)
  int pane = 0;               // the pane the drag started in
  Eigen::Vector3f grab_cm;    // gizmo: where the ray met the ring's plane at the last step
  float press_x = 0, press_y = 0;
  float arrow_frames = 0;     // velocity: the arrow's scale (frames of travel), fixed while dragging
  bool moved = false;
};

// A window-space rectangle of a control, for the state report (logical px, top-left origin).
struct ControlRect {
  float x = 0, y = 0, width = 0, height = 0;
};

// Joint angles the user typed, shown until the keys change by other means: angles read back from
// positions could differ by a twist about the bone, which positions do not show.
struct TypedAngles {
  std::uint64_t revision = 0;  // keys revision right after they were applied
  KeyId key = KeyId::kLast;
  int joint = -1;
  Eigen::Vector3f zxy_deg = Eigen::Vector3f::Zero();
};

struct App {
  StudioOptions options;
  StudioState state;
  GenerationWorker worker;
  std::optional<GenerationResult> result;  // newest result shown
  // `result`'s transition on the file's own skeleton as the panes draw it (made once per result,
  // not per frame); empty when the result has none.
  std::optional<RigView> own_view;
  // The keys' revision whose generation failed (the status bar says why); the panes keep
  // `result`, the last good one, marked as not of the current keys.
  std::uint64_t failed_revision = 0;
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
  std::string status;                      // the status bar along the window's foot
  bool status_is_warning = false;          // a field was wrong: the status line is drawn in amber
  bool want_screenshot = false;
  std::string last_screenshot;             // where F12 wrote last
  Settings settings;
  bool show_settings = false;
  bool show_shortcuts = false;  // Help > Keyboard shortcuts
  bool show_about = false;      // Help > About
  bool show_export = false;     // the Export window (method, spliced or alone, CSV)
  ExportChoice export_choice;
  std::string last_export_summary;  // every line export_transition printed, shown in the Export window
  std::string export_window_fitted;  // the summary the Export window's height was last fitted to
  float export_window_width = 480;   // px, as the user left it
  char settings_folder_text[1024] = "";

  render::OrbitCamera camera;
  bool reframe = true;  // frame the motion on the next result
  // The user orbited, panned or zoomed since the camera was last framed: new keys do not move it
  // (F, Home or View > Frame the motion frames it again and follows the keys from then on).
  bool camera_moved_by_user = false;
  std::uint64_t framed_revision = 0;  // state.framing_revision() the camera follows
  ViewportDrag drag;
  DockSizes dock;               // panel sizes the user dragged
  DockLayout layout;            // where the panels sit this frame (logical px)
  render::Viewport pane_area;   // where the panes were laid out this frame (framebuffer px)
  render::Viewport error_plot;  // the error plot's rectangle this frame (logical px)
  float root_move_cm[3] = {0, 0, 0};  // "Move root" fields: offset applied since they were grabbed
  TypedAngles typed_angles;
  char start_text[16] = "";             // the start-frame field while it is being typed in
  bool start_editing = false;           // the start-frame field has the keyboard
  bool show_velocity_arrow = true;
  int copy_clip = 0, copy_frame = 0;
  double last_edit_time_s = -1;   // bench: when the newest edit happened
  double frame_ms = 0;            // smoothed time to build and draw a frame (not the idle wait)

  // Scripted tests (--report-state): controls by name, and the menu open this frame.
  std::vector<std::pair<std::string, ControlRect>> controls;
  std::string open_menu;
  std::uint64_t frames_drawn = 0;
  std::uint64_t input_events = 0;  // GLFW input callbacks so far (the idle wait's wake-up reason)
};

// Records the last ImGui item's rectangle as control `name` when a state report is written.
void note_control(App& app, const std::string& name);

// Flags → model, clips, keys; else the autosave; else the default model and the demo keys.
// Problems go to app.error_popup; the app always ends up with a model and keys when the default
// model loads (an error otherwise).
Status start_session(App& app);

// Sends the keys to the worker when their revision changed; takes any finished result.
void update_generation(App& app);

// Opens a file by its kind (.bvh clip, .safetensors model, .json project); errors → popup.
void open_path(App& app, const std::filesystem::path& path);
void save_project_to(App& app, const std::filesystem::path& path);
// Exports the current transition with app.export_choice to `path` (.bvh); the status line says
// where it went, errors go to the popup.
void export_to(App& app, const std::filesystem::path& path);

// Writes the autosave when the work changed (at most every second) or when `force`.
void autosave(App& app, bool force);

// The bundled models (assets/models/*.safetensors) plus recent ones.
std::vector<std::filesystem::path> model_choices(const App& app);

// Camera ↔ state.view.
void store_camera(App& app);

// Frames the camera again on the next result and follows new keys from then on (F, Home, menu).
void frame_the_motion(App& app);

// Called once a frame: when the keys moved as a whole (another clip, start, model, ...) the camera
// frames them again, unless the user moved it since it was last framed (then the status says so).
void follow_keys(App& app);

// Screenshot file for F12: the settings' folder (else the pictures folder), created when missing,
// named by the time to the millisecond. Errors name the folder.
Result<std::filesystem::path> next_screenshot_path(const App& app);

}  // namespace inbetween::studio
