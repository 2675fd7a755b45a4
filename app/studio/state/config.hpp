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

// The user's pictures folder as XDG names it: $XDG_PICTURES_DIR, else XDG_PICTURES_DIR in
// user-dirs.dirs of the config home, else ~/Pictures. Empty when HOME is not set either.
std::filesystem::path pictures_dir();
// Where saved work goes by default: XDG_DOCUMENTS_DIR of user-dirs.dirs when that folder exists,
// else ~/Documents when it exists, else HOME; the current folder when HOME is not set. Never the
// data folder: a save there would write into the dataset.
std::filesystem::path documents_dir();
// One entry of a user-dirs.dirs text (`XDG_PICTURES_DIR="$HOME/Pictures"` lines; $HOME expanded);
// empty when the key is missing or its value is not an absolute path.
std::filesystem::path user_dir_from(const std::string& user_dirs_text, const std::string& key, const std::string& home);

// What the user set in the studio's settings window (settings.json in the config folder).
struct Settings {
  std::filesystem::path screenshot_folder;  // where F12 writes; empty = pictures_dir()
  std::filesystem::path export_folder;      // where the last export went; empty = documents_dir()
  std::filesystem::path project_folder;     // where the last project was saved; empty = documents_dir()
};
Status save_settings(const std::filesystem::path& file, const Settings& s);
// A missing file is the defaults; a malformed one is an error naming the field.
Result<Settings> read_settings(const std::filesystem::path& file);
// Where F12 writes now: the chosen folder, else pictures_dir(), else the config folder's parent.
std::filesystem::path screenshot_folder(const Settings& s);

// Where a picture named `file_name` goes when no path was given (the no-display fallback): the
// screenshot folder of the saved settings, created when missing; else the current folder.
std::filesystem::path default_picture_path(const std::string& file_name);

Status save_recent(const std::filesystem::path& file, const RecentFiles& r);
// A missing file is an empty list; a malformed one is an error naming the field.
Result<RecentFiles> read_recent(const std::filesystem::path& file);

}  // namespace inbetween::studio
