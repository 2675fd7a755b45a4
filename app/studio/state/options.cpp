// Command-line flags of inbetween-studio (see options.hpp), each declared once (app/flags).
#include "app/studio/state/options.hpp"

#include "app/flags/flag_set.hpp"

namespace inbetween::studio {

namespace {

const char* kAbout =
    "usage: inbetween-studio [--model M.safetensors] [--clip FILE.bvh]... [--start N] [--end N]\n"
    "                        [--project P.json] [--no-restore] [--layout panes|overlay]\n"
    "                        [--width W] [--height H]\n"
    "                        [--screenshot OUT.png] [--exit-after-frames N]\n"
    "                        [--edit-joint JOINT:AXIS:DEG] [--bench] [--report-state OUT.json]\n\n"
    "Opens the authoring studio: keys from a clip's own frames (x_1 = frame N, x_f = frame --end, by\n"
    "default N + the model's duration in the clip's frames) or posed by hand,\n"
    "INTER / HERMITE / ARTN / ARTN+ generated live, panes sharing one camera (ground truth and the\n"
    "four methods) and per-frame error curves.\n"
    "With no flags it restores the last session (autosave) or opens the demo keys on the bundled model.\n"
    "Without a display the studio says so and writes the side-by-side PNG offscreen instead.\n"
    "Config (imgui.ini, recent files, autosave) lives in $XDG_CONFIG_HOME/inbetween or ~/.config/inbetween.";

// The flags bound to `o`; --start, --end and --no-restore land in the extra fields first.
struct StudioFlags {
  StudioOptions o;
  int start = 0, end = 0;
  bool no_restore = false;
  std::string edit_joint;
  flags::FlagSet set{"inbetween-studio", kAbout};

  StudioFlags() {
    set.text("--model", o.model, "M", "model file")->default_str("assets/models/general.safetensors");
    set.repeated("--clip", o.clips, "FILE", "BVH clip to load (repeatable); the first one gives the keys");
    set.whole("--start", start, 0, 1 << 30, "clip frame of the start key (0-based)")->default_str("0");
    set.whole("--end", end, 0, 1 << 30, "clip frame of the end key")->default_str("start + the model's duration in the file's frames");
    set.text("--project", o.project, "P", "open this project file");
    set.toggle("--no-restore", no_restore, "start fresh, ignoring the autosave");
    set.choice("--layout", o.layout, {"panes", "overlay"}, "one pane per method, or all in one");
    set.whole("--width", o.width, 320, 8192, "window width in px");
    set.whole("--height", o.height, 320, 8192, "window height in px");
    set.text("--screenshot", o.screenshot, "OUT", "write the window to OUT (PNG) after --exit-after-frames frames");
    set.whole("--exit-after-frames", o.exit_after_frames, 1, 1 << 30, "quit after N frames (smoke tests)")
        ->default_str("10 with --screenshot, else never");
    set.text("--edit-joint", edit_joint, "J:A:D", "rotate joint J of the end key about axis A (x, y or z) by D degrees");
    set.toggle("--bench", o.bench, "measure frame time and edit-to-panes latency, print JSON, quit");
    set.text("--report-state", o.report_state, "OUT",
             "keep OUT.json up to date with the document and where each control is on screen (scripted GUI tests)");
  }
};

}  // namespace

std::string studio_help() { return StudioFlags().set.help(); }

Result<StudioOptions> parse_studio_options(const std::vector<std::string>& args) {
  StudioFlags flags;
  auto parsed = flags.set.parse(args);
  if (!parsed) return parsed.error();
  StudioOptions& o = flags.o;
  o.help = *parsed == flags::Parsed::kHelp;
  if (flags.set.given("--start")) o.start = flags.start;
  if (flags.set.given("--end")) o.end = flags.end;
  if (flags.set.given("--edit-joint")) o.edit_joint = flags.edit_joint;
  o.restore = !flags.no_restore;
  if ((o.start || o.end) && o.clips.empty()) return Error{"flag --start/--end: needs --clip"};
  if (!o.screenshot.empty() && o.exit_after_frames == 0) o.exit_after_frames = 10;
  if (!o.model.empty() || !o.clips.empty() || !o.project.empty()) o.restore = false;
  return o;
}

}  // namespace inbetween::studio
