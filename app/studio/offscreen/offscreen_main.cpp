// inbetween-studio-offscreen: the studio's no-display fallback. Opens the same work as the
// window would (flags, or the autosaved session), generates INTER / HERMITE / ARTN / ARTN+ and
// writes the window's panes (3 + 2 with ground truth, else 2×2, or the overlay) to a PNG through
// OSMesa, printing its path. Not for: interaction.
#include <cstdio>
#include <filesystem>

#include "app/studio/state/config.hpp"
#include "app/studio/state/project_file.hpp"
#include "app/studio/state/session.hpp"
#include "app/studio/view/panes.hpp"
#include "render/offscreen/osmesa_context.hpp"
#include "render/renderer.hpp"

using namespace inbetween;
using namespace inbetween::studio;
namespace fs = std::filesystem;

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "inbetween-studio: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  auto parsed = parse_studio_options(std::vector<std::string>(argv + 1, argv + argc));
  if (!parsed) return fail(parsed.message());
  StudioOptions o = *parsed;
  if (o.help) return std::fputs(studio_help().c_str(), stdout), 0;
  if (o.screenshot.empty()) o.screenshot = default_picture_path("inbetween-studio.png").string();

  StudioState state;
  const fs::path model = o.model.empty() ? fs::path(INBETWEEN_STUDIO_DEFAULT_MODEL) : fs::path(o.model);
  if (Status s = state.load_model(model); !s) return fail(s.message());
  std::error_code ec;
  const fs::path autosave = config_dir() / "autosave.json";
  const fs::path project = !o.project.empty() ? fs::path(o.project) : o.restore ? autosave : fs::path();
  if (!project.empty() && fs::exists(project, ec)) {
    auto p = read_project(project);
    if (!p) std::fprintf(stderr, "inbetween-studio: %s (showing the demo keys)\n", p.message().c_str());
    else if (Status s = apply_project(state, *p); !s) std::fprintf(stderr, "inbetween-studio: %s\n", s.message().c_str());
  }
  if (Status s = apply_options(state, o); !s) return fail(s.message());
  for (const auto& m : state.messages) std::fprintf(stderr, "inbetween-studio: %s\n", m.c_str());

  TransitionGenerator generator(*state.model());
  const Transition t = generator.generate(state.transition_keys());

  auto context = render::OffscreenContext::create(o.width, o.height);
  if (!context) return fail(context.message());
  auto renderer = render::Renderer::create();
  if (!renderer) return fail(renderer.message());

  ViewInput in;
  in.parents = state.profile().parents;
  in.first = state.keys().first, in.last = state.keys().last;
  const auto gt = state.ground_truth();
  in.tracks = method_tracks(gt, t);
  in.has_ground_truth = gt.has_value();
  in.ground_truth_note = state.ground_truth_missing_reason();
  in.artn_plus_index = t.index;
  in.layout = state.view.layout;
  in.onion_skin = true;  // a still picture: show the whole motion
  in.frame = state.keys().frames / 2;
  in.area = {0, 0, o.width, o.height};
  const auto panes = pane_viewports(in.area, in.layout, pane_count(in));
  in.camera = frame_camera(in, panes.front(), 30, 12);

  if (Status s = renderer->begin_frame(o.width, o.height, {0.93f, 0.93f, 0.92f}); !s) return fail(s.message());
  for (const auto& pane : build_panes(in)) renderer->draw(pane);
  renderer->end_frame();
  if (Status s = render::write_png(context->read_pixels(), o.screenshot); !s) return fail(s.message());
  std::printf("%s\n", o.screenshot.c_str());
  return 0;
}
