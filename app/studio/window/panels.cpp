// The studio's ImGui panels (see panels.hpp).
#include "app/studio/window/panels.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <functional>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "app/studio/state/model_summary.hpp"
#include "app/studio/view/panes.hpp"
#include "app/studio/window/panel_parts.hpp"
#include "render/methods.hpp"

namespace inbetween::studio {

namespace fs = std::filesystem;

namespace {

// A velocity of the keys (cm per frame, x y z), one undo step per drag; a value that is not a
// number is refused with a status message naming the field.
void velocity_field(App& app, const char* label, const char* undo_label, Eigen::Vector3f value,
                    const std::function<void(const Eigen::Vector3f&)>& set) {
  ImGui::SetNextItemWidth(-110);
  if (ImGui::DragFloat3(label, value.data(), 0.01f, -50, 50, "%.2f")) {
    if (value.allFinite()) set(value);
    else set_status(app, std::string(label) + ": the components must be numbers (cm per frame)", true);
  }
  undoable_item(app.state, undo_label);
}

void model_section(App& app) {
  StudioState& s = app.state;
  const ModelInfo& m = s.model()->info;
  const std::string current = s.model_path().filename().string();
  // "##model-file": the header above is labelled "Model" too, and two items with one label in a
  // window share an ID, so the drop-down would never open.
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##model-file", current.c_str())) {
    app.open_menu = "model";
    for (const fs::path& p : model_choices(app)) {
      const std::string name = p.filename().string();
      if (ImGui::Selectable(name.c_str(), p == s.model_path())) open_path(app, p);
      note_control(app, "model." + name);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.string().c_str());
    }
    if (ImGui::Selectable("Open a model file...")) open_browser(app, BrowseFor::kModel);
    ImGui::EndCombo();
  }
  note_control(app, "inspector.model");
  const std::string origin = weights_origin(m);
  if (m.min_frames > 0)
    ImGui::TextWrapped("Style %s, any length of %d to %d frames at %.0f fps (%.2f to %.2f s), %s, ARTN+ index %d at f = %d%s",
                       m.style.c_str(), m.min_frames, m.frames, m.fps, (m.min_frames - 1) / m.fps, (m.frames - 1) / m.fps,
                       origin.c_str(), artn_plus_index_for(m, s.keys().frames), s.keys().frames,
                       m.artn_plus_indices.empty() ? " (not selected)" : "");
  else
    ImGui::TextWrapped("Style %s, f = %d frames at %.0f fps, %s, ARTN+ index %d%s", m.style.c_str(), m.frames, m.fps,
                       origin.c_str(), m.artn_plus_index > 0 ? m.artn_plus_index : m.frames,
                       m.artn_plus_index > 0 ? "" : " (not selected)");
  note_control(app, "inspector.model_info");
  if (!m.training_data.empty()) ImGui::TextWrapped("Trained on: %s", m.training_data.c_str());
  if (!m.licence.empty()) {
    const bool non_commercial = m.licence.find("NC") != std::string::npos;
    if (non_commercial) ImGui::PushStyleColor(ImGuiCol_Text, kWarning);
    ImGui::TextWrapped("Licence: %s", m.licence.c_str());
    if (non_commercial) ImGui::PopStyleColor();
  }
  ImGui::TextDisabled("%d joints (%s)", m.profile.joint_count(), m.profile.name.c_str());
}

void clips_section(App& app) {
  StudioState& s = app.state;
  if (ImGui::Button("Load clip...")) open_browser(app, BrowseFor::kClip);
  note_control(app, "inspector.load_clip");
  ImGui::SameLine();
  ImGui::TextDisabled("or drop .bvh files here");
  if (ImGui::BeginTable("clips", 4, ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY,
                        ImVec2(0, 84))) {
    ImGui::TableSetupScrollFreeze(0, 1);  // the header row stays while the rows scroll
    ImGui::TableSetupColumn("clip");
    ImGui::TableSetupColumn("frames", ImGuiTableColumnFlags_WidthFixed, 48);
    ImGui::TableSetupColumn("fps", ImGuiTableColumnFlags_WidthFixed, 30);
    ImGui::TableSetupColumn("joints", ImGuiTableColumnFlags_WidthFixed, 40);
    ImGui::TableHeadersRow();
    note_control(app, "clips.header");
    for (int i = 0; i < static_cast<int>(s.clips().size()); ++i) {
      const ClipEntry& c = s.clips()[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const bool selected = s.keys().clip == i;
      if (ImGui::Selectable(c.path.filename().string().c_str(), selected, ImGuiSelectableFlags_SpanAllColumns)) {
        if (c.pose_only()) {
          // A pose, not a motion: select it as the pose to copy (Pose section).
          app.copy_clip = i, app.copy_frame = 0;
          set_status(app, pose_only_message(c));
        } else {
          const int start = selected ? s.keys().start : 0;
          if (Status st = s.set_keys_from_clip(i, std::min(start, c.clip.frame_count() - kMinFrames),
                                               std::min(c.clip.frame_count() - 1, start + s.default_span(i) - 1));
              !st)
            app.error_popup = st.message();
        }
      }
      note_control(app, "clip." + c.path.filename().string());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s%s%s", c.path.string().c_str(), c.pose_only() ? "\n" : "", c.pose_only() ? pose_only_message(c).c_str() : "");
      ImGui::TableNextColumn();
      if (c.pose_only()) ImGui::Text("%d pose", c.clip.frame_count());
      else ImGui::Text("%d", c.clip.frame_count());
      ImGui::TableNextColumn();
      ImGui::Text("%.0f", c.clip.fps);
      ImGui::TableNextColumn();
      // The file's own joints (End Sites included); amber when the model cannot use the rig.
      if (c.model_can_use()) ImGui::Text("%zu", c.rig->clip.skeleton.joints.size());
      else ImGui::TextColored(kWarning, "%zu!", c.rig->clip.skeleton.joints.size());
      if (ImGui::IsItemHovered() && !c.model_can_use())
        ImGui::SetTooltip("%s", mapping_error(c.rig->mapping, s.profile(), c.path.filename().string()).c_str());
    }
    ImGui::EndTable();
    note_control(app, "clips.table");
  }
  if (s.keys().clip >= 0 && !s.clips()[s.keys().clip].model_can_use())
    text_warning("The model cannot use this rig: INTER and HERMITE only. " +
                 mapping_error(s.clips()[s.keys().clip].rig->mapping, s.profile(), s.clips()[s.keys().clip].path.filename().string()));
  if (!app.recent.clips.empty() && ImGui::BeginCombo("Recent", "recent clips")) {
    for (const auto& p : app.recent.clips)
      if (ImGui::Selectable(p.string().c_str())) open_path(app, p);
    ImGui::EndCombo();
  }
}

// The start frame typed into a field (applied on Enter or when the field is left) or dragged on
// a slider; a wrong value leaves the keys as they are and says why.
void start_frame_field(App& app, int clip_frames) {
  StudioState& s = app.state;
  const KeyState& k = s.keys();
  const int f = s.default_span(k.clip);  // file frames
  auto apply = [&](int start) {
    int end = s.end_follows_model ? start + f - 1 : std::max(k.end, start + kMinFrames - 1);
    if (s.end_follows_model) end = std::min(end, clip_frames - 1);
    if (Status st = s.set_keys_from_clip(k.clip, start, end); !st) set_status(app, "Start frame: " + st.message(), true);
    else if (app.status_is_warning) set_status(app, "");
  };
  if (!app.start_editing) std::snprintf(app.start_text, sizeof app.start_text, "%d", k.start);
  ImGui::SetNextItemWidth(90);
  const bool enter = ImGui::InputText("##start-text", app.start_text, sizeof app.start_text,
                                      ImGuiInputTextFlags_CharsDecimal | ImGuiInputTextFlags_EnterReturnsTrue |
                                          ImGuiInputTextFlags_AutoSelectAll);
  note_control(app, "keys.start");
  if (ImGui::IsItemActivated()) app.start_editing = true;
  const bool left = ImGui::IsItemDeactivated();
  if (enter || left) {
    app.start_editing = false;
    char* end = nullptr;
    const long v = std::strtol(app.start_text, &end, 10);
    if (app.start_text[0] == '\0' || *end != '\0') {
      set_status(app, std::string("Start frame: '") + app.start_text + "' is not a whole number", true);
    } else if (v != k.start) {
      apply(static_cast<int>(std::clamp<long>(v, -1, 1L << 30)));
    }
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  int start = k.start;
  if (ImGui::SliderInt("##start-slider", &start, 0, std::max(0, clip_frames - kMinFrames), "start frame %d")) apply(start);
  undoable_item(s, "start frame");
}

void keys_section(App& app) {
  StudioState& s = app.state;
  const KeyState& k = s.keys();
  const int f = s.default_frames();
  if (k.clip >= 0) {
    // Every number here counts the file's own frames at its own rate.
    const ClipEntry& c = s.clips()[k.clip];
    const int n = c.clip.frame_count();
    const int span = s.default_span(k.clip);
    fitted_text("Keys from " + c.path.filename().string() + (k.edited ? " (edited)" : "") + " (frames 0.." +
                std::to_string(n - 1) + ")");
    note_control(app, "keys.from");
    ImGui::TextUnformatted("Start frame");
    start_frame_field(app, n);
    const std::string follows = "End = start + " + std::to_string(span - 1) +
                                (s.model()->info.min_frames > 0 ? " (1 s)" : " (the model's duration)");
    if (ImGui::Checkbox(follows.c_str(), &s.end_follows_model) && s.end_follows_model)
      if (Status st = s.set_keys_from_clip(k.clip, k.start, std::min(n - 1, k.start + span - 1)); !st)
        set_status(app, st.message(), true);
    note_control(app, "keys.end_follows");
    if (!s.end_follows_model) {
      int end = k.end;
      ImGui::SetNextItemWidth(-1);
      if (ImGui::SliderInt("##end", &end, k.start + kMinFrames - 1, n - 1, "end frame %d"))
        if (Status st = s.set_end_frame(end); !st) set_status(app, st.message(), true);
      undoable_item(s, "end frame");
    } else {
      ImGui::TextDisabled("End frame %d", k.end);
    }
    // The span itself, typed or dragged (the file's frames, keys included); posed keys have only
    // the network's length f.
    int length = k.edited ? k.frames : k.end - k.start + 1;
    ImGui::SetNextItemWidth(-1);
    const int longest = k.edited ? kMaxFrames : std::max(kMinFrames, std::min(n - k.start, kMaxFrames));
    if (ImGui::SliderInt("##length", &length, kMinFrames, longest, k.edited ? "f = %d model frames" : "length %d frames")) {
      s.end_follows_model = false;
      if (Status st = s.set_frames(length); !st) set_status(app, "Length: " + st.message(), true);
    }
    note_control(app, "keys.length");
    undoable_item(s, "transition length");
    if (!k.edited)
      ImGui::TextDisabled("%.2f s at %.0f fps; network f = %d", (length - 1) / c.clip.fps, c.clip.fps, k.frames);
  } else {
    ImGui::TextWrapped("Keys posed by hand (%d frames). Load a clip and pick a start frame for ground truth.", k.frames);
    int frames = k.frames;
    if (ImGui::SliderInt("Frames f", &frames, kMinFrames, std::max(4 * f, s.model()->info.frames))) (void)s.set_frames(frames);
    undoable_item(s, "transition length");
  }
  if (const std::string w = s.length_warning(); !w.empty()) text_warning(w);
  if (ImGui::Button("Demo keys")) s.set_demo_keys();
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

// The selected joint's rotation relative to its parent, Z X Y degrees (pose_edit.hpp): shown as
// it is now, typed or dragged as absolute values.
void rotation_fields(App& app) {
  StudioState& s = app.state;
  const Selection sel = s.selection;
  const JointProfile& p = s.profile();
  if (sel.joint < 0) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("Click a joint in a pane (or pick one above) to turn it.");
    ImGui::PopTextWrapPos();
    return;
  }
  if (child_count(p, sel.joint) == 0) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("%s is an end of the model's skeleton: no joint the model sees hangs below it, so turning it "
                        "changes nothing. Turn %s to move it.",
                        p.joint_names[sel.joint].c_str(), p.joint_names[p.parents[sel.joint]].c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  TypedAngles& typed = app.typed_angles;
  const bool keep_typed = typed.revision == s.revision() && typed.key == sel.key && typed.joint == sel.joint;
  Eigen::Vector3f zxy = keep_typed ? typed.zxy_deg : euler_zxy_deg(local_rotation(p, s.pose(sel.key), sel.joint));
  ImGui::SetNextItemWidth(-110);
  if (ImGui::DragFloat3("Z X Y (deg)", zxy.data(), 0.5f, -180, 180, "%.1f")) {
    if (Status st = s.set_joint_angles(sel.key, sel.joint, zxy); !st) {
      set_status(app, st.message(), true);
    } else {
      typed = {s.revision(), sel.key, sel.joint, zxy};
      app.last_edit_time_s = ImGui::GetTime();
    }
  }
  note_control(app, "pose.rotate");
  undoable_item(s, "rotate joint");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s relative to its parent, in the BVH channel order Z X Y (R = Rz Rx Ry).\n"
                      "Drag, or Ctrl+click / double-click a field to type an angle.\n"
                      "Positions do not show a twist about a bone with one child: read back, it counts as 0.",
                      p.joint_names[sel.joint].c_str());
}

void pose_section(App& app) {
  StudioState& s = app.state;
  if (s.keys().clip >= 0 && !s.clips()[s.keys().clip].model_can_use()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Posing works on the model's skeleton, which cannot use this rig: map it (Mapping) or take keys from another clip.");
    ImGui::PopStyleColor();
    return;
  }
  Selection& sel = s.selection;
  const JointProfile& p = s.profile();
  int key = static_cast<int>(sel.key);
  ImGui::RadioButton("Start key", &key, 0);
  ImGui::SameLine();
  ImGui::RadioButton("End key", &key, 1);
  const int key_frame = sel.key == KeyId::kFirst ? 0 : s.keys().frames - 1;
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
  note_control(app, "pose.joint");
  if (sel.joint >= 0 && s.playback.frame != key_frame) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("The gizmo edits the %s, shown at frame %d.", key_name(sel.key), key_frame + 1);
    ImGui::PopTextWrapPos();
    ImGui::SameLine();
    if (ImGui::SmallButton("Go there")) s.playback.playing = false, s.playback.frame = key_frame;
  }
  rotation_fields(app);
  float move_before[3] = {app.root_move_cm[0], app.root_move_cm[1], app.root_move_cm[2]};
  ImGui::SetNextItemWidth(-110);
  if (ImGui::DragFloat3("Move root (cm)", app.root_move_cm, 0.5f, -500, 500, "%.0f")) {
    const Eigen::Vector3f delta(app.root_move_cm[0] - move_before[0], app.root_move_cm[1] - move_before[1],
                                app.root_move_cm[2] - move_before[2]);
    if (!delta.allFinite()) {
      std::copy(move_before, move_before + 3, app.root_move_cm);
      set_status(app, "Move root: the offsets must be numbers (cm)", true);
    } else {
      s.move_root(sel.key, delta);
      app.last_edit_time_s = ImGui::GetTime();
    }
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
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.path.string().c_str());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    ImGui::DragInt("##copyframe", &app.copy_frame, 1, 0, c.clip.frame_count() - 1);
    app.copy_frame = std::clamp(app.copy_frame, 0, c.clip.frame_count() - 1);
    ImGui::SameLine();
    if (ImGui::Button("Copy pose"))
      if (Status st = s.copy_pose_from_clip(sel.key, app.copy_clip, app.copy_frame); !st) app.error_popup = st.message();
  }
  velocity_field(app, "Root velocity", "root velocity", s.keys().root_velocity,
                 [&](const Eigen::Vector3f& v) { s.set_root_velocity(v); });
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("g_2 = x_2 - x_1 of the root, cm per frame");
  // The end key's velocity handle (posed keys; clip keys arrive with the clip's own velocity).
  const bool clip_keys = s.keys().clip >= 0 && !s.keys().edited;
  bool key_velocity = s.key_velocity();
  if (ImGui::Checkbox("Arrive with the key velocities", &key_velocity)) s.set_key_velocity(key_velocity);
  note_control(app, "keys.key_velocity");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Every method leaves x_1 and arrives at x_f with the keys' velocities:\n"
                      "clip keys the clip's (its frames just outside the span: no jump when spliced),\n"
                      "posed keys the end velocity below (0 = the body comes to rest on x_f).");
  ImGui::BeginDisabled(clip_keys || !key_velocity);
  velocity_field(app, "End velocity", "end velocity", s.keys().end_velocity,
                 [&](const Eigen::Vector3f& v) { s.set_end_velocity(v); });
  note_control(app, "keys.end_velocity");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(clip_keys ? "Clip keys arrive with the clip's own velocity at x_f" : "Every joint's velocity at x_f, cm per frame");
  bool clean_feet = s.clean_feet();
  if (ImGui::Checkbox("Clean up planted feet", &clean_feet)) s.set_clean_feet(clean_feet);
  note_control(app, "keys.clean_feet");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Holds each planted foot in place (two-bone IK, blended in and out) where that lowers\n"
                      "skate without raising the error by more than 2 %% (docs/metrics.md \"Foot clean-up\").\n"
                      "The rings on the floor mark the planted feet.");
  ImGui::Checkbox("Velocity arrow (drag its tip)", &app.show_velocity_arrow);
}

// The menu-bar status, shortened until it fits `room` px.
std::string status_that_fits(const App& app, bool stale, float room) {
  if (!app.result) return "generating...";
  char text[160];
  const char* state = stale ? "generating..." : "up to date";
  const char* preview = app.result->preview ? " (fp16 preview)" : "";
  std::snprintf(text, sizeof text, "%s  generate %.1f ms%s  frame %.1f ms", state, app.result->generate_ms, preview, app.frame_ms);
  if (ImGui::CalcTextSize(text).x <= room) return text;
  std::snprintf(text, sizeof text, "%s  %.1f ms%s", state, app.result->generate_ms, app.result->preview ? " fp16" : "");
  if (ImGui::CalcTextSize(text).x <= room) return text;
  return state;
}

bool menu_item(App& app, const char* menu, const char* label, const char* shortcut = nullptr, bool selected = false,
               bool enabled = true) {
  const bool chosen = ImGui::MenuItem(label, shortcut, selected, enabled);
  note_control(app, std::string("menu.") + menu + "." + label);
  return chosen;
}

bool begin_menu(App& app, const char* label, bool enabled = true) {
  const bool open = ImGui::BeginMenu(label, enabled);
  note_control(app, std::string("menu.") + label);
  if (open) app.open_menu = label;
  return open;
}

}  // namespace

void text_warning(const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, kWarning);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

void set_status(App& app, std::string text, bool warning) {
  app.status = std::move(text);
  app.status_is_warning = warning;
}

void note_control(App& app, const std::string& name) {
  if (app.options.report_state.empty()) return;
  const ImVec2 a = ImGui::GetItemRectMin(), z = ImGui::GetItemRectMax();
  app.controls.push_back({name, {a.x, a.y, z.x - a.x, z.y - a.y}});
}

bool draw_menu_bar(App& app) {
  bool keep_running = true;
  app.open_menu.clear();
  if (!ImGui::BeginMainMenuBar()) {
    app.layout.menu_bar.height = ImGui::GetFrameHeight();
    return true;
  }
  app.layout.menu_bar.height = ImGui::GetWindowHeight();
  if (begin_menu(app, "File")) {
    if (menu_item(app, "File", "Load clip...")) open_browser(app, BrowseFor::kClip);
    if (menu_item(app, "File", "Open model...")) open_browser(app, BrowseFor::kModel);
    ImGui::Separator();
    if (menu_item(app, "File", "Open project...")) open_browser(app, BrowseFor::kProjectOpen);
    if (menu_item(app, "File", "Save project", "Ctrl+S")) {
      if (app.project_path.empty()) open_browser(app, BrowseFor::kProjectSave);
      else save_project_to(app, app.project_path);
    }
    if (menu_item(app, "File", "Save project as...")) open_browser(app, BrowseFor::kProjectSave);
    ImGui::Separator();
    if (menu_item(app, "File", "Export transition...", "Ctrl+E")) app.show_export = true;
    if (begin_menu(app, "Recent", !app.recent.clips.empty() || !app.recent.projects.empty())) {
      for (const auto& p : app.recent.projects)
        if (ImGui::MenuItem(p.string().c_str())) open_path(app, p);
      for (const auto& p : app.recent.clips)
        if (ImGui::MenuItem(p.string().c_str())) open_path(app, p);
      ImGui::EndMenu();
      app.open_menu = "File";
    }
    ImGui::Separator();
    if (menu_item(app, "File", "Screenshot", "F12")) app.want_screenshot = true;
    if (menu_item(app, "File", "Settings...")) app.show_settings = true;
    ImGui::Separator();
    if (menu_item(app, "File", "Quit")) keep_running = false;
    ImGui::EndMenu();
  }
  if (begin_menu(app, "Edit")) {
    if (menu_item(app, "Edit", "Undo", "Ctrl+Z", false, app.state.history().can_undo())) app.state.undo();
    if (menu_item(app, "Edit", "Redo", "Ctrl+Shift+Z", false, app.state.history().can_redo())) app.state.redo();
    ImGui::EndMenu();
  }
  if (begin_menu(app, "View")) {
    ViewSettings& v = app.state.view;
    if (menu_item(app, "View", "Panes", nullptr, v.layout == Layout::kPanes)) v.layout = Layout::kPanes;
    if (menu_item(app, "View", "Overlay", nullptr, v.layout == Layout::kOverlay)) v.layout = Layout::kOverlay;
    ImGui::MenuItem("Onion skin", nullptr, &v.onion_skin);
    if (menu_item(app, "View", "Frame the motion", "F")) frame_the_motion(app);
    ImGui::EndMenu();
  }
  if (begin_menu(app, "Help")) {
    if (menu_item(app, "Help", "Keyboard shortcuts", nullptr, app.show_shortcuts)) app.show_shortcuts = !app.show_shortcuts;
    if (menu_item(app, "Help", "About", nullptr, app.show_about)) app.show_about = !app.show_about;
    ImGui::EndMenu();
  }
  // The status, right-aligned in the room the menus leave (shortened rather than cut off).
  const bool stale = app.worker.busy() || !app.result || app.result->revision != app.state.revision();
  const bool failed = !app.worker.busy() && app.failed_revision == app.state.revision();
  const float pad = ImGui::GetStyle().ItemSpacing.x * 2;
  const float room = ImGui::GetWindowWidth() - ImGui::GetCursorPosX() - pad;
  const std::string status = failed ? std::string("generation failed (see the status bar)") : status_that_fits(app, stale, room);
  const float width = ImGui::CalcTextSize(status.c_str()).x;
  if (width <= room) {
    ImGui::SameLine(ImGui::GetWindowWidth() - width - pad);
    ImGui::TextDisabled("%s", status.c_str());
    note_control(app, "menu.status");
  }
  ImGui::EndMainMenuBar();
  return keep_running;
}

void draw_inspector(App& app) {
  ImVec2 size;
  const bool open = begin_docked(kInspector, app.layout.inspector, size);
  if (std::abs(size.x - app.layout.inspector.width) > 0.5f) app.dock.inspector_width = size.x;
  note_window(app, kInspector);
  if (!open) return ImGui::End();
  if (ImGui::CollapsingHeader("Model", ImGuiTreeNodeFlags_DefaultOpen)) model_section(app);
  if (ImGui::CollapsingHeader("Clips", ImGuiTreeNodeFlags_DefaultOpen)) clips_section(app);
  if (ImGui::CollapsingHeader("Keys", ImGuiTreeNodeFlags_DefaultOpen)) keys_section(app);
  if (ImGui::CollapsingHeader("Pose", ImGuiTreeNodeFlags_DefaultOpen)) pose_section(app);
  if (ImGui::CollapsingHeader("Mapping")) mapping_section(app);
  note_control(app, "inspector.mapping");
  ImGui::Separator();
  if (ImGui::Button("Export transition...")) app.show_export = true;
  note_control(app, "inspector.export");
  ImGui::End();
}

void draw_timeline(App& app) {
  StudioState& s = app.state;
  Playback& pb = s.playback;
  const int frames = s.keys().frames;
  ImVec2 size;
  const bool open = begin_docked(kTimeline, app.layout.timeline, size, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoResize);
  note_window(app, kTimeline);
  if (!open) return ImGui::End();
  if (ImGui::Button(pb.playing ? "Pause" : "Play", {52, 0})) pb.toggle(frames);
  note_control(app, "timeline.play");
  ImGui::SameLine();
  if (ImGui::ArrowButton("##back", ImGuiDir_Left)) pb.step(-1, frames);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##fwd", ImGuiDir_Right)) pb.step(+1, frames);
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &pb.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::SliderFloat("Speed", &pb.speed, 0.1f, 2.0f, "%.2fx");
  if (!std::isfinite(pb.speed)) pb.speed = 1.0f;  // Ctrl+click lets the user type anything
  pb.speed = std::clamp(pb.speed, 0.1f, 4.0f);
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
  // The label, shortened until it fits the bar (a narrow window leaves it little room): each
  // candidate is the slider's format ("%d" = the frame shown) and the text it gives now.
  std::string fmt;
  {
    const std::string f = std::to_string(frames), now = std::to_string(shown);
    std::vector<std::pair<std::string, std::string>> candidates;
    if (s.keys().clip >= 0) {
      const std::string clip = "  (file frame " + std::to_string(s.clip_frame_at(pb.frame)) + ")";
      candidates.push_back({"frame %d / " + f + clip, "frame " + now + " / " + f + clip});
    }
    candidates.push_back({"frame %d / " + f, "frame " + now + " / " + f});
    candidates.push_back({"%d/" + f, now + "/" + f});
    const float room = bar_w - 2 * ImGui::GetStyle().FramePadding.x;
    for (const auto& [format, text] : candidates) {
      fmt = format;
      if (ImGui::CalcTextSize(text.c_str()).x <= room) break;
    }
  }
  if (ImGui::SliderInt("##frame", &shown, 1, frames, fmt.c_str())) pb.frame = shown - 1, pb.playing = false;
  note_control(app, "timeline.frame");
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float h = ImGui::GetFrameHeight();
  auto mark = [&](float t, ImU32 c) {
    const float x = bar_min.x + 6 + t * (bar_w - 12);
    dl->AddTriangleFilled({x, bar_min.y + h}, {x - 5, bar_min.y + h + 7}, {x + 5, bar_min.y + h + 7}, c);
  };
  mark(0, IM_COL32(240, 180, 0, 255));
  mark(1, IM_COL32(240, 180, 0, 255));
  if (app.result && app.result->transition.index > 0 && frames > 1) {
    // The ARTN+ hand-over: the index, and the blend's window after it (ModelInfo::artn_plus_blend,
    // W = blend · (f − index) frames) as a bar to where the interpolation has taken over.
    const int index = app.result->transition.index;
    auto x_of = [&](double frame) { return bar_min.x + 6 + static_cast<float>((frame - 1) / (frames - 1)) * (bar_w - 12); };
    mark(static_cast<float>(index - 1) / static_cast<float>(frames - 1), IM_COL32(40, 100, 230, 255));
    const double blend = app.result->model ? app.result->model->info.artn_plus_blend : 0;
    if (blend > 0 && index < frames)
      dl->AddRectFilled({x_of(index), bar_min.y + h + 1}, {x_of(index + blend * (frames - index)), bar_min.y + h + 4},
                        IM_COL32(40, 100, 230, 200));
    const ImVec2 m = ImGui::GetIO().MousePos;
    if (std::abs(m.x - x_of(index)) < 6 && m.y > bar_min.y + h - 2 && m.y < bar_min.y + h + 9) {
      if (blend > 0)
        ImGui::SetTooltip("ARTN+ hands over at frame %d, blending into the interpolation over %.0f frames", index,
                          blend * (frames - index));
      else
        ImGui::SetTooltip("ARTN+ switches to the interpolation at frame %d", index);
    }
  }
  ImGui::End();
}

void draw_settings(App& app) {
  if (!app.show_settings) return;
  ImGui::SetNextWindowSize({520, 0}, ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, {0.5f, 0.5f});
  if (!ImGui::Begin("Settings", &app.show_settings, ImGuiWindowFlags_NoCollapse)) return ImGui::End();
  if (ImGui::IsWindowAppearing())
    std::snprintf(app.settings_folder_text, sizeof app.settings_folder_text, "%s", app.settings.screenshot_folder.string().c_str());
  ImGui::TextUnformatted("Screenshot folder (F12); empty = your pictures folder");
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##shots", pictures_dir().string().c_str(), app.settings_folder_text, sizeof app.settings_folder_text);
  if (ImGui::Button("Apply")) {
    const fs::path folder(app.settings_folder_text);
    if (!folder.empty() && folder.is_relative()) {
      set_status(app, "Settings: the screenshot folder must be an absolute path", true);
    } else {
      Settings next = app.settings;
      next.screenshot_folder = folder;
      if (Status s = ensure_dir(screenshot_folder(next)); !s) {
        set_status(app, "Settings: " + s.message(), true);
      } else {
        app.settings = next;
        if (Status w = save_settings(app.config_folder / "settings.json", app.settings); !w && !app.config_folder.empty())
          set_status(app, "Settings: " + w.message(), true);
        else set_status(app, "Screenshots go to " + screenshot_folder(app.settings).string());
      }
    }
  }
  ImGui::SameLine();
  ImGui::TextDisabled("now: %s", screenshot_folder(app.settings).string().c_str());
  ImGui::End();
}

void draw_messages(App& app) {
  // What the state reported (clips a new model cannot use, rigs the model cannot use, a pose
  // loaded from the command line, project entries that could not be loaded) goes to the status
  // bar at the window's foot, newest last.
  if (!app.state.messages.empty()) {
    std::string text;
    for (const std::string& m : app.state.messages) text += (text.empty() ? "" : "\n") + m;
    app.state.messages.clear();
    set_status(app, std::move(text), true);
  }
  if (!app.error_popup.empty() && !ImGui::IsPopupOpen("Problem")) ImGui::OpenPopup("Problem");
  ImGui::SetNextWindowSize({520, 0}, ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal("Problem", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    app.open_menu = "Problem";
    ImGui::PushTextWrapPos(500);
    ImGui::TextUnformatted(app.error_popup.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK", {120, 0})) {
      app.error_popup.clear();
      ImGui::CloseCurrentPopup();
    }
    note_control(app, "problem.ok");
    ImGui::EndPopup();
  }
}

const std::vector<Shortcut>& shortcuts() {
  // Keep in step with handle_shortcuts below, handle_viewport_input (viewport.cpp) and the file
  // browser's keys (file_browser.cpp).
  static const std::vector<Shortcut> list = {
      {"Anywhere", "Ctrl+Z", "Undo (key edits and model switches)"},
      {"Anywhere", "Ctrl+Shift+Z", "Redo"},
      {"Anywhere", "Ctrl+S", "Save the project (asks for a file the first time)"},
      {"Anywhere", "Ctrl+E", "Export the transition..."},
      {"Anywhere", "F12", "Screenshot to the screenshot folder (also while typing)"},
      {"Anywhere", "F or Home", "Frame the motion (the camera follows the keys again)"},
      {"Anywhere", "Space", "Play / pause"},
      {"Anywhere", "Left / Right", "One frame back / forward"},
      {"Anywhere", "Escape", "Deselect the joint"},
      {"Anywhere", "Drop files", ".bvh clips, a .safetensors model or a .json project open"},
      {"Panes", "Click a joint", "Select it (the panes show its key)"},
      {"Panes", "Left drag", "Orbit the camera"},
      {"Panes", "Right or middle drag", "Pan the camera"},
      {"Panes", "Wheel", "Zoom"},
      {"Panes", "Drag a ring", "Turn the selected joint about that axis"},
      {"Panes", "Drag the arrow's tip", "Set the root velocity"},
      {"Fields", "Ctrl+click a slider", "Type a value"},
      {"File browser", "Up / Down", "Pick an entry"},
      {"File browser", "Enter or double-click", "Open the file or folder"},
      {"File browser", "Backspace", "Up one folder"},
  };
  return list;
}

void draw_status_bar(App& app) {
  const PanelRect& r = app.layout.status_bar;
  if (r.height <= 0) return;
  ImGui::SetNextWindowPos({r.x, r.y}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({r.width, r.height}, ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8, (r.height - ImGui::GetTextLineHeight()) * 0.5f});
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoScrollWithMouse;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, {1, 1});  // one line: lower than ImGui's 32 px minimum
  const bool open = ImGui::Begin("##status-bar", nullptr, flags);
  ImGui::PopStyleVar(4);
  if (open) {
    note_window(app, "StatusBar");
    // One line: several messages are joined, newest last, and the tooltip shows each on its own line.
    std::string line = app.status.empty() ? std::string("Ready") : app.status;
    for (size_t at = line.find('\n'); at != std::string::npos; at = line.find('\n', at)) line.replace(at, 1, "  |  ");
    const bool cut = fitted_text(line, -1, app.status_is_warning ? &kWarning : nullptr);
    note_control(app, "status.text");
    if (!cut && app.status.find('\n') != std::string::npos && ImGui::IsItemHovered())
      ImGui::SetTooltip("%s", app.status.c_str());
  }
  ImGui::End();
}

void draw_help_windows(App& app) {
  const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
  if (app.show_shortcuts) {
    ImGui::SetNextWindowSize({560, 0}, ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, {0.5f, 0.5f});
    if (ImGui::Begin("Keyboard shortcuts", &app.show_shortcuts, ImGuiWindowFlags_NoCollapse)) {
      note_window(app, "Shortcuts");
      ImGui::TextDisabled("Keys act when no text field has the keyboard (F12 always).");
      if (ImGui::BeginTable("shortcuts", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
        ImGui::TableSetupColumn("where", ImGuiTableColumnFlags_WidthFixed, 90);
        ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed, 150);
        ImGui::TableSetupColumn("does");
        ImGui::TableHeadersRow();
        for (const Shortcut& k : shortcuts()) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextDisabled("%s", k.where);
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(k.keys);
          note_control(app, std::string("shortcut.") + k.keys);
          ImGui::TableNextColumn();
          ImGui::TextWrapped("%s", k.action);
        }
        ImGui::EndTable();
      }
    }
    ImGui::End();
  }
  if (app.show_about) {
    const ModelInfo& m = app.state.model()->info;
    ImGui::SetNextWindowSize({560, 0}, ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, {0.5f, 0.5f});
    if (ImGui::Begin("About Inbetween Studio", &app.show_about, ImGuiWindowFlags_NoCollapse)) {
      note_window(app, "About");
      ImGui::Text("Inbetween Studio %s", library_version());
      ImGui::TextWrapped("Transitions of 3D human motion between two key poses: INTER, HERMITE, ARTN and ARTN+.");
      ImGui::Separator();
      ImGui::TextUnformatted("Model file");
      ImGui::Indent();
      ImGui::TextWrapped("%s", app.state.model_path().string().c_str());
      ImGui::TextWrapped("Style %s, %s; written by version %s", m.style.c_str(), weights_origin(m).c_str(), m.code_version.c_str());
      ImGui::Unindent();
      ImGui::TextUnformatted("Trained on");
      ImGui::Indent();
      ImGui::TextWrapped("%s", m.training_data.empty() ? "(not recorded in the model file)" : m.training_data.c_str());
      ImGui::Unindent();
      ImGui::TextUnformatted("Licence of the weights");
      ImGui::Indent();
      if (m.licence.find("NC") != std::string::npos) text_warning(m.licence);
      else ImGui::TextWrapped("%s", m.licence.empty() ? "(not recorded in the model file)" : m.licence.c_str());
      ImGui::Unindent();
      if (!m.training_command.empty()) {
        ImGui::TextUnformatted("Training command");
        ImGui::Indent();
        ImGui::TextWrapped("%s", m.training_command.c_str());
        ImGui::Unindent();
      }
    }
    ImGui::End();
  }
}

void handle_shortcuts(App& app) {
  const ImGuiIO& io = ImGui::GetIO();
  for (const App::KeyPress& k : app.key_presses) {
    if (k.key == GLFW_KEY_F12) app.want_screenshot = true;
    if (io.WantCaptureKeyboard) continue;
    if ((k.key == GLFW_KEY_F || k.key == GLFW_KEY_HOME) && !(k.mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT))) frame_the_motion(app);
    if (!(k.mods & GLFW_MOD_CONTROL)) continue;
    if (k.key == GLFW_KEY_Z) {
      if (k.mods & GLFW_MOD_SHIFT) app.state.redo();
      else app.state.undo();
    }
    if (k.key == GLFW_KEY_E) app.show_export = true;
    if (k.key == GLFW_KEY_S) {
      if (app.project_path.empty()) open_browser(app, BrowseFor::kProjectSave);
      else save_project_to(app, app.project_path);
    }
  }
}

}  // namespace inbetween::studio
