// The studio's file browser: one window for opening clips, models and projects, saving projects
// and choosing export files; folders, a name filter, the kind of file shown, typed paths, and a
// problem line for anything that cannot be opened (see panels.hpp).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/studio/window/panel_parts.hpp"
#include "app/studio/window/panels.hpp"

namespace inbetween::studio {

namespace fs = std::filesystem;

namespace {

bool listed_file(const FileBrowser& b, const fs::path& p) {
  const std::string ext = lower(p.extension().string());
  const bool supported = ext == ".bvh" || ext == ".safetensors" || ext == ".json";
  bool kind = true;
  switch (b.filter) {
    case BrowseFilter::kForPurpose:
      kind = b.purpose == BrowseFor::kClip || b.purpose == BrowseFor::kExport ? ext == ".bvh"
             : b.purpose == BrowseFor::kModel ? ext == ".safetensors"
                                              : ext == ".json";
      break;
    case BrowseFilter::kAllSupported: kind = supported; break;
    case BrowseFilter::kEverything: kind = true; break;
  }
  if (!kind) return false;
  return b.name_filter[0] == '\0' || lower(p.filename().string()).find(lower(b.name_filter)) != std::string::npos;
}

void go_to_folder(FileBrowser& b, const fs::path& folder) {
  b.folder = folder;
  b.highlighted = -1;
  b.problem.clear();
}

// A folder that is there, or nothing.
fs::path existing(const fs::path& folder) {
  std::error_code ec;
  return !folder.empty() && fs::is_directory(folder, ec) ? folder : fs::path();
}

}  // namespace

const char* browser_title(BrowseFor purpose) {
  switch (purpose) {
    case BrowseFor::kClip: return "Load clip";
    case BrowseFor::kModel: return "Open model";
    case BrowseFor::kProjectOpen: return "Open project";
    case BrowseFor::kProjectSave: return "Save project as";
    case BrowseFor::kExport: return "Export transition";
    case BrowseFor::kNone: break;
  }
  return "File browser";
}

void open_browser(App& app, BrowseFor purpose) {
  FileBrowser& b = app.browser;
  // Opening starts where opening last was; an export where the last export went, a project
  // where it (or the last project) was saved; else the documents folder.
  const fs::path documents = documents_dir();
  if (purpose == BrowseFor::kExport) {
    const fs::path last = existing(app.settings.export_folder);
    b.folder = !last.empty() ? last : documents;
  } else if (purpose == BrowseFor::kProjectSave) {
    fs::path last = existing(app.project_path.parent_path());
    if (last.empty()) last = existing(app.settings.project_folder);
    b.folder = !last.empty() ? last : documents;
  } else if (!b.open_folder.empty()) {
    b.folder = b.open_folder;
  }
  b.purpose = purpose;
  b.highlighted = -1;
  b.problem.clear();
  b.filter = BrowseFilter::kForPurpose;
  // The save field holds the export's file name after an export: a project is saved as .json.
  if (purpose == BrowseFor::kProjectSave && fs::path(b.file_name).extension() != ".json")
    std::snprintf(b.file_name, sizeof b.file_name, "%s", "project.json");
  ImGui::SetWindowFocus(kBrowser);
}

void draw_file_browser(App& app) {
  FileBrowser& b = app.browser;
  if (b.purpose == BrowseFor::kNone) return;
  const bool exporting = b.purpose == BrowseFor::kExport;
  const bool saving = b.purpose == BrowseFor::kProjectSave || exporting;
  const char* what = b.purpose == BrowseFor::kClip          ? "Load a BVH clip"
                      : b.purpose == BrowseFor::kModel       ? "Open a model (.safetensors)"
                      : b.purpose == BrowseFor::kProjectOpen ? "Open a project (.json)"
                      : exporting                            ? "Export the transition as (.bvh)"
                                                             : "Save the project as";
  ImGui::SetNextWindowSize({560, 460}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_FirstUseEver, {0.5f, 0.5f});
  bool open = true;
  const std::string window_title = std::string(browser_title(b.purpose)) + kBrowser;
  if (!ImGui::Begin(window_title.c_str(), &open)) {
    ImGui::End();
    if (!open) b.purpose = BrowseFor::kNone;
    return;
  }
  note_window(app, "Browser");
  const bool focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
  ImGui::TextUnformatted(what);
  std::optional<fs::path> enter, chosen;

  // The path field: a folder goes there, a file opens (or is the save target); Enter applies.
  if (b.path_shown != b.folder) {
    std::snprintf(b.path_text, sizeof b.path_text, "%s", b.folder.string().c_str());
    b.path_shown = b.folder;
  }
  ImGui::SetNextItemWidth(-60);
  const bool path_entered = ImGui::InputText("##path", b.path_text, sizeof b.path_text,
                                             ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
  note_control(app, "browser.path");
  ImGui::SameLine();
  const bool go = ImGui::Button("Go");
  if (path_entered || go) {
    std::string typed = b.path_text;
    if (typed.rfind("~/", 0) == 0 || typed == "~")
      if (const char* home = std::getenv("HOME")) typed = std::string(home) + typed.substr(1);
    fs::path target(typed);
    if (target.is_relative()) target = b.folder / target;
    std::error_code ec;
    if (typed.empty()) {
      b.problem = "Type a folder or a file path.";
    } else if (fs::is_directory(target, ec)) {
      go_to_folder(b, target.lexically_normal());
    } else if (saving && fs::is_directory(target.parent_path(), ec)) {
      chosen = target;
    } else if (fs::is_regular_file(target, ec)) {
      chosen = target;
    } else {
      b.problem = target.string() + ": no such file or folder";
    }
    b.path_shown.clear();  // refill the field from the folder
  }
  if (ImGui::Button("Up")) go_to_folder(b, b.folder.parent_path());
  ImGui::SameLine();
  if (ImGui::Button("Data folder") && fs::exists(INBETWEEN_DEFAULT_DATA_DIR))
    go_to_folder(b, fs::path(INBETWEEN_DEFAULT_DATA_DIR).lexically_normal());
  ImGui::SameLine();
  if (ImGui::Button("Models")) go_to_folder(b, fs::path(INBETWEEN_STUDIO_MODELS_DIR).lexically_normal());
  ImGui::SameLine();
  if (ImGui::Button("Home") && std::getenv("HOME")) go_to_folder(b, std::getenv("HOME"));
  ImGui::SameLine();
  const char* filters[] = {b.purpose == BrowseFor::kClip || exporting ? ".bvh clips"
                           : b.purpose == BrowseFor::kModel ? ".safetensors models"
                                                            : ".json projects",
                           ".bvh, .safetensors, .json", "all files"};
  int filter = static_cast<int>(b.filter);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::Combo("##filter", &filter, filters, 3)) b.filter = static_cast<BrowseFilter>(filter), b.highlighted = -1;
  note_control(app, "browser.filter");
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputTextWithHint("##name-filter", "names containing...", b.name_filter, sizeof b.name_filter)) b.highlighted = -1;
  note_control(app, "browser.name_filter");

  std::vector<fs::directory_entry> dirs, files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(b.folder, fs::directory_options::skip_permission_denied, ec)) {
    std::error_code ec2;
    if (e.is_directory(ec2)) {
      if (e.path().filename().string().rfind('.', 0) != 0) dirs.push_back(e);
    } else if (listed_file(b, e.path())) {
      files.push_back(e);
    }
  }
  if (ec) text_warning("Cannot list " + b.folder.string() + ": " + ec.message());
  auto by_name = [](const auto& a, const auto& c) { return a.path().filename() < c.path().filename(); };
  std::sort(dirs.begin(), dirs.end(), by_name), std::sort(files.begin(), files.end(), by_name);
  const int count = static_cast<int>(dirs.size() + files.size());
  auto entry = [&](int i) { return i < static_cast<int>(dirs.size()) ? dirs[i].path() : files[i - dirs.size()].path(); };
  auto activate = [&](int i) {
    if (i < 0 || i >= count) return;
    if (i < static_cast<int>(dirs.size())) enter = entry(i);
    else if (saving) std::snprintf(b.file_name, sizeof b.file_name, "%s", entry(i).filename().string().c_str());
    else chosen = entry(i);
  };

  // Keyboard: Up/Down pick an entry, Enter opens it, Backspace goes up (when no field is typed in).
  if (focused && !ImGui::GetIO().WantTextInput) {
    std::vector<App::KeyPress> rest;
    for (const App::KeyPress& k : app.key_presses) {
      if (k.key == GLFW_KEY_DOWN) b.highlighted = std::min(count - 1, b.highlighted + 1);
      else if (k.key == GLFW_KEY_UP) b.highlighted = std::max(0, b.highlighted - 1);
      else if (k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER) activate(b.highlighted);
      else if (k.key == GLFW_KEY_BACKSPACE) enter = b.folder.parent_path();
      else rest.push_back(k);
    }
    app.key_presses = std::move(rest);  // handled here, not by the viewport
  }

  const float footer = ImGui::GetFrameHeightWithSpacing() * (saving ? 2.0f : 1.0f) + (b.problem.empty() ? 0 : 40);
  ImGui::BeginChild("entries", {0, -footer}, true);
  for (int i = 0; i < count; ++i) {
    const bool is_dir = i < static_cast<int>(dirs.size());
    const std::string name = entry(i).filename().string() + (is_dir ? "/" : "");
    // One click selects, a double click (or Enter) opens.
    if (ImGui::Selectable(name.c_str(), i == b.highlighted, ImGuiSelectableFlags_AllowDoubleClick)) {
      b.highlighted = i;
      if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) activate(i);
      else if (saving && !is_dir) activate(i);
    }
    note_control(app, "browser.entry." + name);
    if (i == b.highlighted && ImGui::IsWindowAppearing()) ImGui::SetScrollHereY();
  }
  if (count == 0) ImGui::TextDisabled("(no %s here)", filters[static_cast<int>(b.filter)]);
  ImGui::EndChild();
  if (!b.problem.empty()) text_warning(b.problem);
  if (saving) {
    ImGui::SetNextItemWidth(-60);
    const bool save_enter = ImGui::InputText("##file-name", b.file_name, sizeof b.file_name,
                                             ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    note_control(app, "browser.file_name");
    ImGui::SameLine();
    if ((ImGui::Button("Save") || save_enter)) {
      const std::string name = b.file_name;
      if (name.empty() || name.find('/') != std::string::npos)
        b.problem = exporting ? "Type a file name (no folders) for the BVH file." : "Type a file name (no folders) for the project.";
      else chosen = b.folder / (fs::path(name).extension().empty() ? name + (exporting ? ".bvh" : ".json") : name);
    }
    note_control(app, "browser.save");
  } else {
    ImGui::BeginDisabled(b.highlighted < 0 || b.highlighted >= count);
    if (ImGui::Button(b.highlighted >= 0 && b.highlighted < static_cast<int>(dirs.size()) ? "Open folder" : "Open", {120, 0}))
      activate(b.highlighted);
    note_control(app, "browser.open");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("double-click or Enter opens; Backspace goes up");
  }
  ImGui::End();
  if (enter) go_to_folder(b, *enter);
  if (!saving) b.open_folder = b.folder;
  if (chosen) {
    if (saving) {
      // The next save of this kind starts here (kept in settings.json).
      (exporting ? app.settings.export_folder : app.settings.project_folder) = chosen->parent_path();
      if (!app.config_folder.empty())
        if (Status w = save_settings(app.config_folder / "settings.json", app.settings); !w)
          app.state.report("Settings: " + w.message());
    }
    if (exporting) export_to(app, *chosen);
    else if (saving) save_project_to(app, *chosen);
    else open_path(app, *chosen);
    b.purpose = BrowseFor::kNone;
  }
  if (!open) b.purpose = BrowseFor::kNone;
}

}  // namespace inbetween::studio
