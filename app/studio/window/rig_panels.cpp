// The Export window and the Inspector's mapping section (see panels.hpp): what a clip of any rig
// needs beyond the keys.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "app/studio/window/panels.hpp"
#include "core/motion/rig_mapping.hpp"

namespace inbetween::studio {

void draw_export_window(App& app) {
  if (!app.show_export) return;
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, {0.5f, 0.5f});
  ImGui::SetNextWindowSize({480, 0}, ImGuiCond_Appearing);
  // A new export summary: the height fits the window's content again (height 0 = fit), so the
  // figures are seen without scrolling, within the main window.
  if (app.last_export_summary != app.export_window_fitted) {
    ImGui::SetNextWindowSize({std::max(480.0f, app.export_window_width), 0}, ImGuiCond_Always);
    app.export_window_fitted = app.last_export_summary;
  }
  ImGui::SetNextWindowSizeConstraints({240, 0}, {ImGui::GetMainViewport()->WorkSize.x, ImGui::GetMainViewport()->WorkSize.y - 24});
  if (!ImGui::Begin("Export", &app.show_export, ImGuiWindowFlags_NoCollapse)) return ImGui::End();
  app.export_window_width = ImGui::GetWindowWidth();
  note_control(app, "export.window");
  StudioState& s = app.state;
  const std::string why = export_unavailable_reason(s);
  if (!why.empty()) text_warning(why);
  else {
    const KeyState& k = s.keys();
    ImGui::TextWrapped("Frames %d..%d of %s, on its own skeleton (%zu joints).", k.start,
                       k.end, s.clips()[k.clip].path.filename().string().c_str(),
                       s.clips()[k.clip].rig->clip.skeleton.joints.size());
  }
  ExportChoice& c = app.export_choice;
  ImGui::TextUnformatted("Method");
  const std::pair<Method, const char*> methods[] = {
      {Method::kInter, "INTER"}, {Method::kSlerp, "SLERP"}, {Method::kHermite, "HERMITE"}, {Method::kArtn, "ARTN"},
      {Method::kArtnPlus, "ARTN+"}};
  for (const auto& [m, label] : methods) {
    ImGui::SameLine();
    if (ImGui::RadioButton(label, c.method == m)) c.method = m;
    note_control(app, std::string("export.method.") + method_key(m));
  }
  if (ImGui::RadioButton("Spliced into the whole clip", c.splice)) c.splice = true;
  note_control(app, "export.spliced");
  ImGui::SameLine();
  if (ImGui::RadioButton("The transition alone", !c.splice)) c.splice = false;
  note_control(app, "export.alone");
  // The studio's setting (Generate panel too): the export is what the panes show.
  bool key_velocity = s.key_velocity();
  if (ImGui::Checkbox("Arrive with the clip's velocity at the keys (no jump)", &key_velocity)) s.set_key_velocity(key_velocity);
  note_control(app, "export.key_velocity");
  bool clean_feet = s.clean_feet();
  if (ImGui::Checkbox("Clean up planted feet", &clean_feet)) s.set_clean_feet(clean_feet);
  note_control(app, "export.clean_feet");
  ImGui::Checkbox("Also a CSV of joint positions (same name, .csv)", &c.csv);
  note_control(app, "export.csv");
  ImGui::BeginDisabled(!why.empty());
  if (ImGui::Button("Choose the file and export...")) {
    std::snprintf(app.browser.file_name, sizeof app.browser.file_name, "%s", export_file_name(s, c).c_str());
    open_browser(app, BrowseFor::kExport);
  }
  note_control(app, "export.choose");
  ImGui::EndDisabled();
  if (!app.last_export_summary.empty()) {
    ImGui::Separator();
    ImGui::TextUnformatted("Last export");
    ImGui::TextWrapped("%s", app.last_export_summary.c_str());
  }
  ImGui::End();
}

void mapping_section(App& app) {
  StudioState& s = app.state;
  // The clip of the keys, else the newest clip.
  const int ci = s.keys().clip >= 0 ? s.keys().clip : static_cast<int>(s.clips().size()) - 1;
  if (ci < 0) {
    ImGui::TextDisabled("Load a clip to see how its joints map onto the model's.");
    return;
  }
  const ClipEntry& e = s.clips()[ci];
  const RigClip& rig = *e.rig;
  const JointProfile& p = s.profile();
  ImGui::TextWrapped("%s: %zu joints, %s%s, %s up%s", e.path.filename().string().c_str(), rig.clip.skeleton.joints.size(),
                     rig.space.unit.name, rig.space.unit_guessed ? " (guessed)" : "", rig.space.up.name().c_str(),
                     rig.space.up_guessed ? " (guessed)" : "");
  ImGui::Checkbox("Draw the file's own skeleton", &s.view.own_skeleton);
  note_control(app, "mapping.own_skeleton");
  ImGui::SameLine();
  // A change replaces the clip's rig (and so `rig`): it is applied after the table is drawn.
  bool automatic = ImGui::SmallButton("Automatic");
  note_control(app, "mapping.automatic");
  int pick_joint = -1, pick_file = -2;
  const auto& joints = rig.clip.skeleton.joints;
  if (!ImGui::BeginTable("##mapping", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) return;
  ImGui::TableSetupColumn("model joint");
  ImGui::TableSetupColumn("file joint");
  ImGui::TableSetupColumn("found by");
  ImGui::TableHeadersRow();
  for (int k = 0; k < p.joint_count(); ++k) {
    ImGui::PushID(k);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    if (ImGui::Selectable(p.joint_names[k].c_str(), s.selection.joint == k, ImGuiSelectableFlags_SpanAllColumns |
                                                                              ImGuiSelectableFlags_AllowItemOverlap))
      s.selection.joint = s.selection.joint == k ? -1 : k;
    note_control(app, "mapping.row." + p.joint_names[k]);
    ImGui::TableNextColumn();
    const int j = rig.mapping.skeleton_joint[k];
    const MappedBy how = rig.mapping.how[k];
    const std::string shown = j >= 0 ? joints[j].name : how == MappedBy::kVirtual ? "(virtual)" : "(missing)";
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##file-joint", shown.c_str())) {
      if (may_be_virtual(p, k) && ImGui::Selectable("(virtual)", how == MappedBy::kVirtual)) pick_joint = k, pick_file = -1;
      for (int f = 0; f < static_cast<int>(joints.size()); ++f)
        if (!joints[f].end_site && ImGui::Selectable(joints[f].name.c_str(), f == j)) pick_joint = k, pick_file = f;
      ImGui::EndCombo();
    }
    // The combo cuts long names ("mixamorig:RightShoulder"): the whole name on hover.
    if (ImGui::IsItemHovered() && ImGui::CalcTextSize(shown.c_str()).x > ImGui::GetItemRectSize().x - ImGui::GetFrameHeight())
      ImGui::SetTooltip("%s", shown.c_str());
    note_control(app, "mapping.joint." + p.joint_names[k]);
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s", mapped_by_name(how));
    ImGui::PopID();
  }
  ImGui::EndTable();
  const std::string clip_name = e.path.filename().string();
  if (automatic) {
    if (Status st = s.reset_clip_mapping(ci); !st) set_status(app, st.message(), true);
    else set_status(app, "Mapping of " + clip_name + ": automatic");
  } else if (pick_joint >= 0) {
    const std::string target = pick_file >= 0 ? joints[pick_file].name : std::string("virtual");
    if (Status st = s.set_clip_mapping(ci, pick_joint, pick_file); !st) set_status(app, st.message(), true);
    else set_status(app, "Mapping of " + clip_name + ": " + p.joint_names[pick_joint] + " → " + target);
  }
}

}  // namespace inbetween::studio
