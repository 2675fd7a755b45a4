// Where the studio keeps what persists between runs — $XDG_CONFIG_HOME/inbetween or
// ~/.config/inbetween: imgui.ini (window layout), recent.json (recent files), autosave.json (the
// open work) — and the recent-files list. Not for: the project format (project_file.hpp).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace inbetween::studio {

// The folder (not created); empty when neither XDG_CONFIG_HOME nor HOME is set.
std::filesystem::path config_dir();
// Creates the folder when missing.
Status ensure_dir(const std::filesystem::path& dir);

struct RecentFiles {
  static constexpr size_t kMax = 12;
  std::vector<std::filesystem::path> clips, models, projects;  // newest first
  void add_clip(const std::filesystem::path& p) { add(clips, p); }
  void add_model(const std::filesystem::path& p) { add(models, p); }
  void add_project(const std::filesystem::path& p) { add(projects, p); }
  static void add(std::vector<std::filesystem::path>& list, const std::filesystem::path& p);
};

Status save_recent(const std::filesystem::path& file, const RecentFiles& r);
// A missing file is an empty list; a malformed one is an error naming the field.
Result<RecentFiles> read_recent(const std::filesystem::path& file);

}  // namespace inbetween::studio
