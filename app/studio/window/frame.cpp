// Building the panes' input from the app state, and the smoke test's layout file (frame.hpp).
#include "app/studio/window/frame.hpp"

#include "app/studio/state/project_file.hpp"
#include "core/json.hpp"

namespace inbetween::studio {

ViewInput view_input(App& app) {
  StudioState& s = app.state;
  ViewInput in;
  in.parents = s.profile().parents;
  in.first = s.keys().first;
  in.last = s.keys().last;
  in.layout = s.view.layout;
  in.onion_skin = s.view.onion_skin;
  in.area = app.pane_area;
  in.selected_joint = s.selection.joint;
  in.selected_key = s.selection.key;
  in.ground_truth_note = s.ground_truth_missing_reason();
  const bool current = app.result && app.result->revision == s.revision();
  if (app.result && app.result->transition.inter.rows() == s.keys().frames &&
      app.result->transition.inter.cols() == s.keys().first.size()) {
    auto gt = current ? s.ground_truth() : std::nullopt;
    if (gt && gt->rows() != app.result->transition.inter.rows()) gt.reset();
    in.tracks = method_tracks(gt, app.result->transition);
    in.has_ground_truth = gt.has_value();
    in.artn_plus_index = app.result->transition.index;
  }
  in.stale = !current;
  in.frame = std::clamp(s.playback.frame, 0, s.keys().frames - 1);
  if (app.reframe && current) {
    const auto panes = pane_viewports(in.area, in.layout, pane_count(in));
    app.camera = frame_camera(in, panes.front().aspect(), app.camera.yaw_deg, app.camera.pitch_deg);
    app.reframe = false;
  }
  in.camera = app.camera;
  return in;
}

std::vector<render::Viewport> app_pane_viewports(const App& app) {
  // Tracks do not change the count (a result brings the same panes its placeholders held).
  ViewInput in;
  in.layout = app.state.view.layout;
  in.ground_truth_note = app.state.ground_truth_missing_reason();
  return pane_viewports(app.pane_area, in.layout, pane_count(in));
}

Status write_layout(const std::string& path, const std::vector<render::Scene>& panes, const std::vector<std::string>& titles,
                    const render::Viewport& plot) {
  auto rect = [](const render::Viewport& v) {
    Json r = Json::object();
    r.set("x", v.x), r.set("y", v.y), r.set("width", v.width), r.set("height", v.height);
    return r;
  };
  Json j = Json::object();
  Json a = Json::array();
  for (size_t i = 0; i < panes.size(); ++i) {
    Json p = rect(panes[i].viewport);
    p.set("title", i < titles.size() ? titles[i] : "");
    a.push_back(p);
  }
  j.set("panes", a);
  j.set("error_plot", rect(plot));
  return write_text_file_atomic(path, write_json_pretty(j) + "\n");
}

}  // namespace inbetween::studio
