// The studio's command line: what to open (--model, --clip, --start, --end), and the flags the
// smoke test and bench drive it with (--screenshot, --exit-after-frames, --edit-joint, --bench).
// Not for: persistence (config.hpp).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace inbetween::studio {

struct StudioOptions {
  std::string model;                  // empty = the bundled default model
  std::vector<std::string> clips;     // loaded in order; the first gives the keys
  std::optional<int> start, end;      // clip frames of x_1, x_f
  std::string project;                // a project file to open instead of the autosave
  bool restore = true;                // restore the autosave when nothing else is asked for
  std::string screenshot;             // PNG written after exit_after_frames frames
  int exit_after_frames = 0;          // > 0: quit after this many frames
  std::optional<std::string> edit_joint;  // "JOINT:AXIS:DEG" applied to the end key at start
  std::string layout = "panes";       // panes | overlay
  int width = 1280, height = 720;
  bool bench = false;                 // print frame-time and edit-latency numbers as JSON
  // Scripted GUI tests: after every drawn frame that changed it, the document and where each
  // panel and control is on screen as JSON (written atomically), so a test can click like a user.
  std::string report_state;
  bool help = false;
};

// The --help text, generated from the flags.
std::string studio_help();

// Errors name the flag.
Result<StudioOptions> parse_studio_options(const std::vector<std::string>& args);

}  // namespace inbetween::studio
