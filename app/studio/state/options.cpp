// Command-line flags of inbetween-studio (see options.hpp).
#include "app/studio/state/options.hpp"

#include <cstdlib>

namespace inbetween::studio {

const char* const kStudioHelp =
    "usage: inbetween-studio [--model M.safetensors] [--clip FILE.bvh]... [--start N] [--end N]\n"
    "                        [--project P.json] [--no-restore] [--layout panes|overlay]\n"
    "                        [--width W] [--height H]\n"
    "                        [--screenshot OUT.png] [--exit-after-frames N]\n"
    "                        [--edit-joint JOINT:AXIS:DEG] [--bench] [--report-state OUT.json]\n\n"
    "Opens the authoring studio: keys from a clip (x_1 = frame N, x_f = N + f - 1) or posed by hand,\n"
    "INTER / HERMITE / ARTN / ARTN+ generated live, panes sharing one camera (ground truth and the\n"
    "four methods) and per-frame error curves.\n"
    "With no flags it restores the last session (autosave) or opens the demo keys on the bundled model.\n"
    "  --model M            model file (default: assets/models/martial-30.safetensors)\n"
    "  --clip FILE          BVH clip to load (repeatable); the first one gives the keys\n"
    "  --start N, --end N   clip frames of the start and end keys (0-based; default end = N + f - 1)\n"
    "  --project P          open this project file\n"
    "  --no-restore         start fresh, ignoring the autosave\n"
    "  --screenshot OUT     write the window to OUT (PNG) after --exit-after-frames frames\n"
    "  --exit-after-frames N  quit after N frames (smoke tests)\n"
    "  --edit-joint J:A:D   rotate joint J of the end key about axis A (x, y or z) by D degrees\n"
    "  --bench              measure frame time and edit-to-panes latency, print JSON, quit\n"
    "  --report-state OUT   keep OUT.json up to date with the document and where each control is\n"
    "                       on screen (scripted GUI tests)\n"
    "Without a display the studio says so and writes the side-by-side PNG offscreen instead.\n"
    "Config (imgui.ini, recent files, autosave) lives in $XDG_CONFIG_HOME/inbetween or ~/.config/inbetween.\n";

namespace {

Result<int> to_int(const std::string& flag, const std::string& text, int lo, int hi) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') return Error{"flag " + flag + ": '" + text + "' is not a whole number"};
  if (v < lo || v > hi) return Error{"flag " + flag + ": " + text + " is outside " + std::to_string(lo) + ".." + std::to_string(hi)};
  return static_cast<int>(v);
}

}  // namespace

Result<StudioOptions> parse_studio_options(const std::vector<std::string>& args) {
  StudioOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> Result<std::string> {
      if (i + 1 >= args.size()) return Error{"flag " + a + " needs a value"};
      return args[++i];
    };
    auto number = [&](int lo, int hi) -> Result<int> {
      auto v = value();
      if (!v) return v.error();
      return to_int(a, *v, lo, hi);
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--model" || a == "--project" || a == "--screenshot" || a == "--clip" || a == "--layout" ||
               a == "--edit-joint" || a == "--report-state") {
      auto v = value();
      if (!v) return v.error();
      if (a == "--model") o.model = *v;
      else if (a == "--project") o.project = *v;
      else if (a == "--screenshot") o.screenshot = *v;
      else if (a == "--clip") o.clips.push_back(*v);
      else if (a == "--edit-joint") o.edit_joint = *v;
      else if (a == "--report-state") o.report_state = *v;
      else if (*v == "panes" || *v == "overlay") o.layout = *v;
      else return Error{"flag --layout: '" + *v + "' is not panes or overlay"};
    } else if (a == "--start" || a == "--end") {
      auto v = number(0, 1 << 30);
      if (!v) return v.error();
      (a == "--start" ? o.start : o.end) = *v;
    } else if (a == "--exit-after-frames") {
      auto v = number(1, 1 << 30);
      if (!v) return v.error();
      o.exit_after_frames = *v;
    } else if (a == "--width" || a == "--height") {
      auto v = number(320, 8192);
      if (!v) return v.error();
      (a == "--width" ? o.width : o.height) = *v;
    } else if (a == "--no-restore") {
      o.restore = false;
    } else if (a == "--bench") {
      o.bench = true;
    } else {
      return Error{"unknown argument '" + a + "' (see --help)"};
    }
  }
  if ((o.start || o.end) && o.clips.empty()) return Error{"flag --start/--end: needs --clip"};
  if (!o.screenshot.empty() && o.exit_after_frames == 0) o.exit_after_frames = 10;
  if (!o.model.empty() || !o.clips.empty() || !o.project.empty()) o.restore = false;
  return o;
}

}  // namespace inbetween::studio
