// The studio's ImGui panels (see panels.hpp).
#include "app/studio/window/panels.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/view/panes.hpp"
#include "render/methods.hpp"

namespace inbetween::studio {

namespace fs = std::filesystem;

namespace {

constexpr const char* kInspector = "Inspector";
constexpr const char* kTimeline = "Timeline";
constexpr const char* kErrors = "Errors";

ImVec4 colour_of(const char* id) {
  const glm::vec4 c = render::find_method_style(id)->colour;
  return {c.r, c.g, c.b, c.a};
}

const ImVec4 kWarning{0.85f, 0.45f, 0.0f, 1.0f};

void browse(App& app, BrowseFor purpose) {
  app.browser.purpose = purpose;
  ImGui::SetWindowFocus("Open file");
}

void undoable_item(StudioState& s, const char* label) {
  if (ImGui::IsItemActivated()) s.begin_drag(label);
  if (ImGui::IsItemDeactivated()) s.end_drag();
}

void model_section(App& app) {
  StudioState& s = app.state;
  const ModelInfo& m = s.model()->info;
  const std::string current = s.model_path().filename().string();
  if (ImGui::BeginCombo("Model", current.c_str())) {
    for (const fs::path& p : model_choices(app)) {
      if (ImGui::Selectable(p.filename().string().c_str(), p == s.model_path())) open_path(app, p);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.string().c_str());
    }
    if (ImGui::Selectable("Open a model file...")) browse(app, BrowseFor::kModel);
    ImGui::EndCombo();
  }
  ImGui::TextWrapped("Style %s, f = %d frames at %.0f fps, %d epochs (weights of epoch %d), ARTN+ index %d%s",
                     m.style.c_str(), m.frames, m.fps, m.epochs, m.best_epoch,
                     m.artn_plus_index > 0 ? m.artn_plus_index : m.frames, m.artn_plus_index > 0 ? "" : " (not selected)");
  ImGui::TextDisabled("%d joints (%s)", m.profile.joint_count(), m.profile.name.c_str());
}

void clips_section(App& app) {
  StudioState& s = app.state;
  if (ImGui::Button("Load clip...")) browse(app, BrowseFor::kClip);
  ImGui::SameLine();
  ImGui::TextDisabled("or drop .bvh files here");
  if (ImGui::BeginTable("clips", 4, ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY,
                        ImVec2(0, 84))) {
    ImGui::TableSetupColumn("clip");
    ImGui::TableSetupColumn("frames", ImGuiTableColumnFlags_WidthFixed, 48);
    ImGui::TableSetupColumn("fps", ImGuiTableColumnFlags_WidthFixed, 30);
    ImGui::TableSetupColumn("joints", ImGuiTableColumnFlags_WidthFixed, 40);
    ImGui::TableHeadersRow();
    for (int i = 0; i < static_cast<int>(s.clips().size()); ++i) {
      const ClipEntry& c = s.clips()[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const bool selected = s.keys().clip == i;
      if (ImGui::Selectable(c.path.filename().string().c_str(), selected, ImGuiSelectableFlags_SpanAllColumns)) {
        const int start = selected ? s.keys().start : 0;
        if (Status st = s.set_keys_from_clip(i, std::min(start, c.clip.frame_count() - 3),
                                             std::min(c.clip.frame_count() - 1, start + s.model()->info.frames - 1));
            !st)
          app.error_popup = st.message();
        app.reframe = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.path.string().c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%d", c.clip.frame_count());
      ImGui::TableNextColumn();
      ImGui::Text("%.0f", c.clip.fps);
      ImGui::TableNextColumn();
      ImGui::Text("%d", static_cast<int>(c.clip.positions.cols() / 3));
    }
    ImGui::EndTable();
  }
  if (!app.recent.clips.empty() && ImGui::BeginCombo("Recent", "recent clips")) {
    for (const auto& p : app.recent.clips)
      if (ImGui::Selectable(p.string().c_str())) open_path(app, p);
    ImGui::EndCombo();
  }
}

void keys_section(App& app) {
  StudioState& s = app.state;
  const KeyState& k = s.keys();
  const int f = s.model()->info.frames;
  if (k.clip >= 0) {
    const ClipEntry& c = s.clips()[k.clip];
    const int n = c.clip.frame_count();
    ImGui::Text("Keys from %s%s", c.path.filename().string().c_str(), k.edited ? " (edited)" : "");
    int start = k.start;
    if (ImGui::SliderInt("Start frame", &start, 0, std::max(0, n - 3))) {
      int end = app.end_follows_model ? start + f - 1 : std::max(k.end, start + 2);
      end = std::min(end, n - 1);
      if (Status st = s.set_keys_from_clip(k.clip, start, end); !st) app.status = st.message();
    }
    undoable_item(s, "start frame");
    if (ImGui::Checkbox("End = start + f - 1", &app.end_follows_model) && app.end_follows_model)
      if (Status st = s.set_keys_from_clip(k.clip, k.start, std::min(n - 1, k.start + f - 1)); !st) app.status = st.message();
    if (!app.end_follows_model) {
      int end = k.end;
      if (ImGui::SliderInt("End frame", &end, k.start + 2, n - 1))
        if (Status st = s.set_end_frame(end); !st) app.status = st.message();
      undoable_item(s, "end frame");
    } else {
      ImGui::TextDisabled("End frame %d (f = %d)", k.end, f);
    }
  } else {
    ImGui::TextWrapped("Keys posed by hand (%d frames). Load a clip and pick a start frame for ground truth.", k.frames);
    int frames = k.frames;
    if (ImGui::SliderInt("Frames f", &frames, kMinFrames, 4 * f)) (void)s.set_frames(frames);
    undoable_item(s, "transition length");
  }
  if (const std::string w = s.length_warning(); !w.empty()) ImGui::TextColored(kWarning, "%s", w.c_str());
  if (ImGui::Button("Demo keys")) s.set_demo_keys(), app.reframe = true;
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.history().can_undo());
  if (ImGui::Button("Undo")) s.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.history().can_redo());
  if (ImGui::Button("Redo")) s.redo();
  ImGui::EndDisabled();
  if (s.history().can_undo()) {
    ImGui::SameLine();
    ImGui::TextDisabled("(%s)", s.history().undo_label().c_str());
  }
}

void pose_section(App& app) {
  StudioState& s = app.state;
  Selection& sel = s.selection;
  const JointProfile& p = s.profile();
  int key = static_cast<int>(sel.key);
  ImGui::RadioButton("Start key", &key, 0);
  ImGui::SameLine();
  ImGui::RadioButton("End key", &key, 1);
  if (key != static_cast<int>(sel.key)) {
    sel.key = static_cast<KeyId>(key);
    s.playback.playing = false;
    s.playback.frame = sel.key == KeyId::kFirst ? 0 : s.keys().frames - 1;
  }
  const char* joint_label = sel.joint >= 0 ? p.joint_names[sel.joint].c_str() : "(click a joint)";
  if (ImGui::BeginCombo("Joint", joint_label)) {
    for (int j = 0; j < p.joint_count(); ++j)
      if (ImGui::Selectable(p.joint_names[j].c_str(), j == sel.joint)) sel.joint = j;
    ImGui::EndCombo();
  }
  ImGui::BeginDisabled(sel.joint < 0);
  // Rotation about the world axes since the slider was grabbed; applied as the difference to the
  // previous value, so the subtree ends exactly at R(slider) · (pose at grab).
  float before[3] = {app.rotate_deg[0], app.rotate_deg[1], app.rotate_deg[2]};
  if (ImGui::DragFloat3("Rotate (deg)", app.rotate_deg, 0.5f, -180, 180, "%.0f") && sel.joint >= 0) {
    auto rot = [](const float* d) {
      const float r = 3.14159265f / 180;
      return Eigen::Quaternionf(Eigen::AngleAxisf(d[2] * r, Eigen::Vector3f::UnitZ()) *
                                Eigen::AngleAxisf(d[1] * r, Eigen::Vector3f::UnitY()) *
                                Eigen::AngleAxisf(d[0] * r, Eigen::Vector3f::UnitX()));
    };
    s.rotate_joint(sel.key, sel.joint, rot(app.rotate_deg) * rot(before).inverse());
    app.last_edit_time_s = ImGui::GetTime();
  }
  if (ImGui::IsItemActivated()) s.begin_drag("rotate joint");
  if (ImGui::IsItemDeactivated()) s.end_drag(), app.rotate_deg[0] = app.rotate_deg[1] = app.rotate_deg[2] = 0;
  ImGui::EndDisabled();
  float move_before[3] = {app.root_move_cm[0], app.root_move_cm[1], app.root_move_cm[2]};
  if (ImGui::DragFloat3("Move root (cm)", app.root_move_cm, 0.5f, -500, 500, "%.0f")) {
    s.move_root(sel.key, Eigen::Vector3f(app.root_move_cm[0] - move_before[0], app.root_move_cm[1] - move_before[1],
                                         app.root_move_cm[2] - move_before[2]));
    app.last_edit_time_s = ImGui::GetTime();
  }
  if (ImGui::IsItemActivated()) s.begin_drag("move root");
  if (ImGui::IsItemDeactivated()) s.end_drag(), app.root_move_cm[0] = app.root_move_cm[1] = app.root_move_cm[2] = 0;
  if (ImGui::Button("Mirror L/R")) s.mirror(sel.key);
  ImGui::SameLine();
  if (ImGui::Button("Reset to rest")) s.reset_to_rest(sel.key);
  if (!s.clips().empty()) {
    app.copy_clip = std::clamp(app.copy_clip, 0, static_cast<int>(s.clips().size()) - 1);
    const ClipEntry& c = s.clips()[app.copy_clip];
    ImGui::SetNextItemWidth(110);
    if (ImGui::BeginCombo("##copyclip", c.path.filename().string().c_str())) {
      for (int i = 0; i < static_cast<int>(s.clips().size()); ++i)
        if (ImGui::Selectable(s.clips()[i].path.filename().string().c_str(), i == app.copy_clip)) app.copy_clip = i;
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    ImGui::DragInt("##copyframe", &app.copy_frame, 1, 0, c.clip.frame_count() - 1);
    ImGui::SameLine();
    if (ImGui::Button("Copy pose"))
      if (Status st = s.copy_pose_from_clip(sel.key, app.copy_clip, app.copy_frame); !st) app.error_popup = st.message();
  }
  Eigen::Vector3f v = s.keys().root_velocity;
  if (ImGui::DragFloat3("Root velocity", v.data(), 0.05f, -50, 50, "%.2f")) s.set_root_velocity(v);
  undoable_item(s, "root velocity");
  ImGui::Checkbox("Velocity arrow (drag its tip)", &app.show_velocity_arrow);
}

}  // namespace

bool draw_menu_bar(App& app) {
  bool keep_running = true;
  if (!ImGui::BeginMainMenuBar()) return true;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Load clip...")) browse(app, BrowseFor::kClip);
    if (ImGui::MenuItem("Open model...")) browse(app, BrowseFor::kModel);
    ImGui::Separator();
    if (ImGui::MenuItem("Open project...")) browse(app, BrowseFor::kProjectOpen);
    if (ImGui::MenuItem("Save project", "Ctrl+S")) {
      if (app.project_path.empty()) browse(app, BrowseFor::kProjectSave);
      else save_project_to(app, app.project_path);
    }
    if (ImGui::MenuItem("Save project as...")) browse(app, BrowseFor::kProjectSave);
    if (ImGui::BeginMenu("Recent", !app.recent.clips.empty() || !app.recent.projects.empty())) {
      for (const auto& p : app.recent.projects)
        if (ImGui::MenuItem(p.string().c_str())) open_path(app, p);
      for (const auto& p : app.recent.clips)
        if (ImGui::MenuItem(p.string().c_str())) open_path(app, p);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) app.want_screenshot = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) keep_running = false;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, app.state.history().can_undo())) app.state.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, app.state.history().can_redo())) app.state.redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ViewSettings& v = app.state.view;
    if (ImGui::MenuItem("Panes", nullptr, v.layout == Layout::kPanes)) v.layout = Layout::kPanes;
    if (ImGui::MenuItem("Overlay", nullptr, v.layout == Layout::kOverlay)) v.layout = Layout::kOverlay;
    ImGui::MenuItem("Onion skin", nullptr, &v.onion_skin);
    if (ImGui::MenuItem("Frame the motion")) app.reframe = true;
    ImGui::EndMenu();
  }
  const bool stale = app.worker.busy() || !app.result || app.result->revision != app.state.revision();
  ImGui::SameLine(ImGui::GetWindowWidth() - 330);
  if (app.result)
    ImGui::TextDisabled("%s  generate %.1f ms%s  frame %.1f ms", stale ? "generating..." : "up to date",
                        app.result->generate_ms, app.result->preview ? " (fp16 preview)" : "", app.frame_ms);
  ImGui::EndMainMenuBar();
  return keep_running;
}

void draw_inspector(App& app) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos({vp->WorkPos.x, vp->WorkPos.y}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({kInspectorWidth, vp->WorkSize.y}, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin(kInspector)) return ImGui::End();
  if (ImGui::GetWindowPos().x < 20 && ImGui::GetWindowSize().y > vp->WorkSize.y * 0.5f)
    app.panel_left = ImGui::GetWindowPos().x + ImGui::GetWindowSize().x;
  if (ImGui::CollapsingHeader("Model", ImGuiTreeNodeFlags_DefaultOpen)) model_section(app);
  if (ImGui::CollapsingHeader("Clips", ImGuiTreeNodeFlags_DefaultOpen)) clips_section(app);
  if (ImGui::CollapsingHeader("Keys", ImGuiTreeNodeFlags_DefaultOpen)) keys_section(app);
  if (ImGui::CollapsingHeader("Pose", ImGuiTreeNodeFlags_DefaultOpen)) pose_section(app);
  ImGui::Separator();
  ImGui::TextWrapped("%s", app.status.c_str());
  ImGui::End();
}

void draw_timeline(App& app) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  StudioState& s = app.state;
  Playback& pb = s.playback;
  const int frames = s.keys().frames;
  ImGui::SetNextWindowPos({vp->WorkPos.x + kInspectorWidth, vp->WorkPos.y + vp->WorkSize.y - kErrorPanelHeight - kTimelineHeight},
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({vp->WorkSize.x - kInspectorWidth, kTimelineHeight}, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin(kTimeline, nullptr, ImGuiWindowFlags_NoScrollbar)) return ImGui::End();
  if (ImGui::GetWindowPos().y > vp->WorkPos.y + vp->WorkSize.y * 0.4f && ImGui::GetWindowSize().x > vp->WorkSize.x * 0.3f)
    app.panel_bottom = std::min(app.panel_bottom, ImGui::GetWindowPos().y);
  if (ImGui::Button(pb.playing ? "Pause" : "Play", {52, 0})) pb.toggle(frames);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##back", ImGuiDir_Left)) pb.step(-1, frames);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##fwd", ImGuiDir_Right)) pb.step(+1, frames);
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &pb.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::SliderFloat("Speed", &pb.speed, 0.1f, 2.0f, "%.2fx");
  ImGui::SameLine();
  ImGui::Checkbox("Onion", &s.view.onion_skin);
  ImGui::SameLine();
  bool overlay = s.view.layout == Layout::kOverlay;
  if (ImGui::Checkbox("Overlay", &overlay)) s.view.layout = overlay ? Layout::kOverlay : Layout::kPanes;
  ImGui::SameLine();
  // The scrub bar, with the keys marked at both ends and the ARTN+ index.
  ImGui::SetNextItemWidth(-1);
  int shown = pb.frame + 1;
  const ImVec2 bar_min = ImGui::GetCursorScreenPos();
  const float bar_w = ImGui::GetContentRegionAvail().x;
  char fmt[64];
  if (s.keys().clip >= 0) std::snprintf(fmt, sizeof fmt, "frame %%d / %d  (clip %d)", frames, s.keys().start + pb.frame);
  else std::snprintf(fmt, sizeof fmt, "frame %%d / %d", frames);
  if (ImGui::SliderInt("##frame", &shown, 1, frames, fmt)) pb.frame = shown - 1, pb.playing = false;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float h = ImGui::GetFrameHeight();
  auto mark = [&](float t, ImU32 c) {
    const float x = bar_min.x + 6 + t * (bar_w - 12);
    dl->AddTriangleFilled({x, bar_min.y + h}, {x - 5, bar_min.y + h + 7}, {x + 5, bar_min.y + h + 7}, c);
  };
  mark(0, IM_COL32(240, 180, 0, 255));
  mark(1, IM_COL32(240, 180, 0, 255));
  if (app.result && app.result->transition.index > 0 && frames > 1)
    mark(static_cast<float>(app.result->transition.index - 1) / static_cast<float>(frames - 1), IM_COL32(40, 100, 230, 255));
  ImGui::End();
}

void draw_error_panel(App& app) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  StudioState& s = app.state;
  ImGui::SetNextWindowPos({vp->WorkPos.x + kInspectorWidth, vp->WorkPos.y + vp->WorkSize.y - kErrorPanelHeight},
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({vp->WorkSize.x - kInspectorWidth, kErrorPanelHeight}, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin(kErrors, nullptr, ImGuiWindowFlags_NoScrollbar)) return ImGui::End();
  if (ImGui::GetWindowPos().y > vp->WorkPos.y + vp->WorkSize.y * 0.4f && ImGui::GetWindowSize().x > vp->WorkSize.x * 0.3f)
    app.panel_bottom = std::min(app.panel_bottom, ImGui::GetWindowPos().y);
  // Left column: the space and each method's Eq. 1 total.
  ImGui::BeginGroup();
  ImGui::SetNextItemWidth(200);
  int space = static_cast<int>(s.view.error_space);
  const char* spaces[] = {space_name(ErrorSpace::kFeatures), space_name(ErrorSpace::kGlobal), space_name(ErrorSpace::kNormalized)};
  if (ImGui::Combo("##space", &space, spaces, 3)) s.view.error_space = static_cast<ErrorSpace>(space);
  ImGui::Text("Eq. 1 error, %s", space_name(s.view.error_space));
  for (int m = 0; m < kCurveMethods; ++m) {
    const char* id = kCurveMethodIds[m];
    const std::string name(render::find_method_style(id)->label);
    if (app.curves) ImGui::TextColored(colour_of(id), "%-7s %8.3f", name.c_str(), app.curves->eq1[m]);
    else ImGui::TextColored(colour_of(id), "%-7s        -", name.c_str());
  }
  if (app.curves) ImGui::TextDisabled("ARTN+ index %d (dashed)", app.curves->index);
  ImGui::EndGroup();
  ImGui::SameLine();
  // The plot: click or drag to scrub.
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  ImGui::InvisibleButton("plot", {std::max(size.x, 50.0f), std::max(size.y, 40.0f)});
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p1{p0.x + std::max(size.x, 50.0f), p0.y + std::max(size.y, 40.0f)};
  app.error_plot = {static_cast<int>(p0.x), static_cast<int>(p0.y), static_cast<int>(p1.x - p0.x), static_cast<int>(p1.y - p0.y)};
  dl->AddRectFilled(p0, p1, IM_COL32(250, 250, 248, 255));
  dl->AddRect(p0, p1, IM_COL32(160, 160, 160, 255));
  const int frames = s.keys().frames;
  const float left = p0.x + 44, right = p1.x - 8, top = p0.y + 8, bottom = p1.y - 18;
  auto x_of = [&](float t) { return left + (right - left) * t / static_cast<float>(std::max(1, frames - 1)); };
  if (!app.curves) {
    const std::string why = s.ground_truth_missing_reason().empty()
                                ? std::string(app.result ? "Comparing with the ground truth..." : "Generating...")
                                : s.ground_truth_missing_reason();
    dl->AddText({p0.x + 12, p0.y + 12}, IM_COL32(90, 90, 90, 255), why.c_str());
  } else {
    const ErrorCurves& c = *app.curves;
    const float ymax = c.max_error > 0 ? c.max_error * 1.1f : 1.0f;
    auto y_of = [&](float e) { return bottom - (bottom - top) * e / ymax; };
    char text[32];
    for (int g = 0; g <= 2; ++g) {
      const float e = ymax * static_cast<float>(g) / 2;
      dl->AddLine({left, y_of(e)}, {right, y_of(e)}, IM_COL32(220, 220, 220, 255));
      std::snprintf(text, sizeof text, "%.1f", e);
      dl->AddText({p0.x + 4, y_of(e) - 7}, IM_COL32(110, 110, 110, 255), text);
    }
    std::snprintf(text, sizeof text, "frame 1 .. %d", frames);
    dl->AddText({left, bottom + 2}, IM_COL32(110, 110, 110, 255), text);
    // ARTN+ index, dashed.
    const float xi = x_of(static_cast<float>(c.index - 1));
    for (float y = top; y < bottom; y += 8) dl->AddLine({xi, y}, {xi, std::min(y + 4, bottom)}, IM_COL32(40, 90, 220, 255), 1.5f);
    // ARTN+ is ARTN up to the index: drawn wide and light underneath so both stay visible.
    for (int m = kCurveMethods - 1; m >= 0; --m) {
      std::vector<ImVec2> pts;
      for (Eigen::Index t = 0; t < c.per_frame[m].size(); ++t) pts.push_back({x_of(static_cast<float>(t)), y_of(c.per_frame[m][t])});
      ImVec4 colour = colour_of(kCurveMethodIds[m]);
      if (m == kArtnPlusCurve) colour.w = 0.55f;
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), ImGui::GetColorU32(colour), 0, m == kArtnPlusCurve ? 5.0f : 2.0f);
    }
  }
  // Cursor at the timeline frame.
  const float xc = x_of(static_cast<float>(s.playback.frame));
  dl->AddLine({xc, top}, {xc, bottom}, IM_COL32(30, 30, 30, 200), 1.5f);
  if (ImGui::IsItemActive() && frames > 1) {
    const float t = (ImGui::GetIO().MousePos.x - left) / (right - left);
    s.playback.frame = std::clamp(static_cast<int>(std::lround(t * static_cast<float>(frames - 1))), 0, frames - 1);
    s.playback.playing = false;
  }
  ImGui::End();
}

void draw_file_browser(App& app) {
  FileBrowser& b = app.browser;
  if (b.purpose == BrowseFor::kNone) return;
  const char* title = b.purpose == BrowseFor::kClip          ? "Load a BVH clip"
                      : b.purpose == BrowseFor::kModel       ? "Open a model (.safetensors)"
                      : b.purpose == BrowseFor::kProjectOpen ? "Open a project (.json)"
                                                             : "Save the project as";
  const char* ext = b.purpose == BrowseFor::kClip ? ".bvh" : b.purpose == BrowseFor::kModel ? ".safetensors" : ".json";
  ImGui::SetNextWindowSize({520, 420}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_FirstUseEver, {0.5f, 0.5f});
  bool open = true;
  if (!ImGui::Begin("Open file", &open)) {
    ImGui::End();
    if (!open) b.purpose = BrowseFor::kNone;
    return;
  }
  ImGui::TextUnformatted(title);
  ImGui::TextDisabled("%s", b.folder.string().c_str());
  if (ImGui::Button("Up")) b.folder = b.folder.parent_path();
  ImGui::SameLine();
  if (ImGui::Button("Data folder") && fs::exists(INBETWEEN_DEFAULT_DATA_DIR)) b.folder = INBETWEEN_DEFAULT_DATA_DIR;
  ImGui::SameLine();
  if (ImGui::Button("Models")) b.folder = INBETWEEN_STUDIO_MODELS_DIR;
  std::vector<fs::directory_entry> dirs, files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(b.folder, fs::directory_options::skip_permission_denied, ec)) {
    std::error_code ec2;
    if (e.is_directory(ec2)) dirs.push_back(e);
    else if (e.path().extension() == ext) files.push_back(e);
  }
  if (ec) ImGui::TextColored(kWarning, "Cannot list this folder: %s", ec.message().c_str());
  auto by_name = [](const auto& a, const auto& c) { return a.path().filename() < c.path().filename(); };
  std::sort(dirs.begin(), dirs.end(), by_name), std::sort(files.begin(), files.end(), by_name);
  const float footer = b.purpose == BrowseFor::kProjectSave ? 60 : 10;
  ImGui::BeginChild("entries", {0, -footer}, true);
  std::optional<fs::path> enter, chosen;
  for (const auto& d : dirs)
    if (ImGui::Selectable((d.path().filename().string() + "/").c_str())) enter = d.path();
  for (const auto& f : files)
    if (ImGui::Selectable(f.path().filename().string().c_str())) chosen = f.path();
  ImGui::EndChild();
  if (b.purpose == BrowseFor::kProjectSave) {
    ImGui::InputText("File name", b.file_name, sizeof b.file_name);
    if (ImGui::Button("Save")) chosen = b.folder / b.file_name;
  }
  ImGui::End();
  if (enter) b.folder = *enter;
  if (chosen) {
    if (b.purpose == BrowseFor::kProjectSave) save_project_to(app, *chosen);
    else open_path(app, *chosen);
    b.purpose = BrowseFor::kNone;
  }
  if (!open) b.purpose = BrowseFor::kNone;
}

void draw_messages(App& app) {
  if (!app.error_popup.empty() && !ImGui::IsPopupOpen("Problem")) ImGui::OpenPopup("Problem");
  ImGui::SetNextWindowSize({520, 0}, ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal("Problem", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(500);
    ImGui::TextUnformatted(app.error_popup.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK", {120, 0})) {
      app.error_popup.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void handle_shortcuts(App& app) {
  const ImGuiIO& io = ImGui::GetIO();
  for (const App::KeyPress& k : app.key_presses) {
    if (k.key == GLFW_KEY_F12) app.want_screenshot = true;
    if (io.WantCaptureKeyboard || !(k.mods & GLFW_MOD_CONTROL)) continue;
    if (k.key == GLFW_KEY_Z) {
      if (k.mods & GLFW_MOD_SHIFT) app.state.redo();
      else app.state.undo();
    }
    if (k.key == GLFW_KEY_S) {
      if (app.project_path.empty()) app.browser.purpose = BrowseFor::kProjectSave;
      else save_project_to(app, app.project_path);
    }
  }
}

render::Viewport pane_area_from_panels(const App& app, float display_w, float display_h, float scale) {
  const float top = ImGui::GetFrameHeight();  // below the menu bar
  const float left = app.panel_left, bottom = app.panel_bottom > top + 100 ? app.panel_bottom : display_h;
  return {static_cast<int>(left * scale), static_cast<int>(top * scale), static_cast<int>((display_w - left) * scale),
          static_cast<int>((bottom - top) * scale)};
}

}  // namespace inbetween::studio
