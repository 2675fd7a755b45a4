// Building the panes' input from the app state, and the smoke test's layout file (frame.hpp).
#include "app/studio/window/frame.hpp"

#include "app/studio/state/project_file.hpp"
#include "app/studio/view/rig_view.hpp"
#include "core/data/motion_quality.hpp"
#include "core/io/json.hpp"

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
  in.feet = foot_joints(s.profile());
  in.fps = s.model()->info.fps;
  const bool current = app.result && app.result->revision == s.revision();
  if (app.result && app.result->transition.inter.rows() == s.keys().frames &&
      app.result->transition.inter.cols() == s.keys().first.size()) {
    auto gt = current ? s.ground_truth() : std::nullopt;
    if (gt && gt->rows() != app.result->transition.inter.rows()) gt.reset();
    in.tracks = method_tracks(gt, app.result->transition);
    in.has_ground_truth = gt.has_value();
    in.artn_plus_index = app.result->transition.index;
    // The same transition on the file's own skeleton, when the keys are still the clip's.
    // A rig the model cannot use has nothing else to show: its own skeleton, INTER and HERMITE.
    // While a newer result is being made for keys of the same clip, the last one stays on the
    // file's skeleton (marked "updating") instead of flashing the model's for a frame or two.
    const KeyState& k = s.keys();
    const bool same_clip = k.clip >= 0 && !k.edited && app.result->rig == s.clips()[k.clip].rig;
    const ClipTransition* own = app.result->own && (current || same_clip) ? &*app.result->own : nullptr;
    const bool partial = app.result->rig && !app.result->rig->retarget;
    if (own && app.own_view && (partial || (s.view.own_skeleton && own->has_model))) {
      const RigView& v = *app.own_view;
      const bool clip_keys = s.ground_truth_missing_reason().empty();
      in.parents = v.parents;
      in.first = v.first;
      in.last = v.last;
      in.tracks = method_tracks(clip_keys ? std::optional<JointPositions>(v.truth) : std::nullopt, v.transition);
      in.has_ground_truth = clip_keys;
      in.selected_joint = rig_joint_of(*app.result->rig, s.selection.joint);
      std::vector<int> feet;  // the file's joints that show the profile's feet
      for (int j : in.feet)
        if (const int r = rig_joint_of(*app.result->rig, j); r >= 0) feet.push_back(r);
      in.feet = feet;
      if (partial) in.empty_track_note = "needs a mapped rig";
    }
  }
  in.stale = !current;
  in.frame = std::clamp(s.playback.frame, 0, s.keys().frames - 1);
  if (app.reframe && current) {
    const auto panes = pane_viewports(in.area, in.layout, pane_count(in));
    app.camera = frame_camera(in, panes.front(), app.camera.yaw_deg, app.camera.pitch_deg);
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

namespace {

Json rect_json(float x, float y, float w, float h) {
  Json r = Json::object();
  r.set("x", x), r.set("y", y), r.set("width", w), r.set("height", h);
  return r;
}

Json panel_json(const PanelRect& r) { return rect_json(r.x, r.y, r.width, r.height); }

}  // namespace

Json state_report(const App& app, const std::vector<render::Scene>& panes, float display_w, float display_h, float scale) {
  const StudioState& s = app.state;
  Json j = Json::object();
  j.set("format", "inbetween-studio-state");
  j.set("frames_drawn", static_cast<double>(app.frames_drawn));
  j.set("display", rect_json(0, 0, display_w, display_h));
  j.set("document", project_to_json(project_of(s)));

  Json model = Json::object();
  model.set("file", s.model_path().filename().string());
  model.set("frames", s.model()->info.frames);
  model.set("artn_plus_index", s.model()->info.artn_plus_index);
  j.set("model", model);
  Json keys = Json::object();
  keys.set("clip", s.keys().clip >= 0 ? s.clips()[s.keys().clip].path.filename().string() : "");
  keys.set("start", s.keys().start), keys.set("end", s.keys().end), keys.set("frames", s.keys().frames);
  keys.set("edited", s.keys().edited);
  keys.set("end_follows_model", s.end_follows_model);
  keys.set("revision", static_cast<double>(s.revision()));
  j.set("keys", keys);
  Json clips = Json::array();
  for (const auto& c : s.clips()) clips.push_back(c.path.filename().string());
  j.set("clips", clips);
  Json result = Json::object();
  const bool up_to_date = app.result && app.result->revision == s.revision() && !app.worker.busy();
  result.set("up_to_date", up_to_date);
  result.set("frames", app.result ? static_cast<double>(app.result->transition.inter.rows()) : 0.0);
  result.set("artn_plus_index", app.result ? app.result->transition.index : 0);
  result.set("preview", app.result ? app.result->preview : false);
  j.set("result", result);
  Json undo = Json::object();
  undo.set("can_undo", s.history().can_undo());
  undo.set("can_redo", s.history().can_redo());
  undo.set("steps", static_cast<double>(s.history().undo_count()));
  undo.set("label", s.history().can_undo() ? s.history().undo_label() : "");
  j.set("undo", undo);
  j.set("selected_joint", s.selection.joint >= 0 ? s.profile().joint_names[s.selection.joint] : "");
  j.set("length_warning", s.length_warning());
  j.set("status", app.status);
  j.set("status_is_warning", app.status_is_warning);
  j.set("error_popup", app.error_popup);
  j.set("open_menu", app.open_menu);
  j.set("camera_moved_by_user", app.camera_moved_by_user);
  j.set("reframe_pending", app.reframe);
  j.set("project_path", app.project_path.string());
  j.set("last_screenshot", app.last_screenshot);
  Json browser = Json::object();
  browser.set("open", app.browser.purpose != BrowseFor::kNone);
  browser.set("folder", app.browser.folder.string());
  browser.set("title", app.browser.purpose != BrowseFor::kNone ? browser_title(app.browser.purpose) : "");
  j.set("browser", browser);

  Json layout = Json::object();
  layout.set("menu_bar", panel_json(app.layout.menu_bar));
  layout.set("inspector", panel_json(app.layout.inspector));
  layout.set("timeline", panel_json(app.layout.timeline));
  layout.set("errors", panel_json(app.layout.errors));
  layout.set("panes", panel_json(app.layout.panes));
  layout.set("status_bar", panel_json(app.layout.status_bar));
  j.set("layout", layout);
  Json controls = Json::object();
  for (const auto& [name, r] : app.controls) controls.set(name, rect_json(r.x, r.y, r.width, r.height));
  j.set("controls", controls);

  // Each pane, and the extent of the poses drawn live in it (the current frame of its track).
  Json pane_list = Json::array();
  for (const render::Scene& p : panes) {
    Json pj = rect_json(static_cast<float>(p.viewport.x) / scale, static_cast<float>(p.viewport.y) / scale,
                        static_cast<float>(p.viewport.width) / scale, static_cast<float>(p.viewport.height) / scale);
    pj.set("title", p.overlay.labels.empty() ? "" : p.overlay.labels.front().text);
    float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
    for (const render::SkeletonDraw& d : p.live)
      for (Eigen::Index r = 0; r < d.poses.rows(); ++r)
        for (Eigen::Index c = 0; c + 2 < d.poses.cols(); c += 3) {
          const glm::vec3 q = render::project_to_pixels(p.camera, p.viewport, {d.poses(r, c), d.poses(r, c + 1), d.poses(r, c + 2)});
          x0 = std::min(x0, q.x / scale), y0 = std::min(y0, q.y / scale);
          x1 = std::max(x1, q.x / scale), y1 = std::max(y1, q.y / scale);
        }
    if (x1 >= x0) pj.set("body", rect_json(x0, y0, x1 - x0, y1 - y0));
    pane_list.push_back(pj);
  }
  j.set("panes", pane_list);
  return j;
}

}  // namespace inbetween::studio
