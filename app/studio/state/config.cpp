// Config folder and recent files (see config.hpp).
#include "app/studio/state/config.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "app/studio/state/project_file.hpp"
#include "core/io/json.hpp"

namespace inbetween::studio {

namespace fs = std::filesystem;

fs::path config_dir() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return fs::path(xdg) / "inbetween";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".config" / "inbetween";
  return {};
}

Status ensure_dir(const fs::path& dir) {
  if (dir.empty()) return Error{"no config folder: neither XDG_CONFIG_HOME nor HOME is set"};
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create (" + ec.message() + ")"};
  return Status::ok();
}

fs::path user_dir_from(const std::string& text, const std::string& key, const std::string& home) {
  // Lines look like XDG_PICTURES_DIR="$HOME/Pictures"; '#' starts a comment (xdg-user-dirs(1)).
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(at, end - at);
    at = end + 1;
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    line = line.substr(first);
    if (line.rfind(key + "=", 0) != 0) continue;
    std::string value = line.substr(key.size() + 1);
    while (!value.empty() && (value.back() == '\r' || value.back() == ' ')) value.pop_back();
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
    if (value.rfind("$HOME", 0) == 0) value = home + value.substr(5);
    if (value.empty() || value.front() != '/') return {};
    return fs::path(value);
  }
  return {};
}

fs::path pictures_dir() {
  if (const char* env = std::getenv("XDG_PICTURES_DIR"); env && *env == '/') return fs::path(env);
  const char* home = std::getenv("HOME");
  if (!home || !*home) return {};
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const fs::path config_home = xdg && *xdg ? fs::path(xdg) : fs::path(home) / ".config";
  if (auto text = read_text_file(config_home / "user-dirs.dirs"))
    if (fs::path p = user_dir_from(*text, "XDG_PICTURES_DIR", home); !p.empty()) return p;
  return fs::path(home) / "Pictures";
}

fs::path documents_dir() {
  const char* home = std::getenv("HOME");
  if (!home || !*home) return fs::current_path();
  std::error_code ec;
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const fs::path config_home = xdg && *xdg ? fs::path(xdg) : fs::path(home) / ".config";
  if (auto text = read_text_file(config_home / "user-dirs.dirs"))
    if (fs::path p = user_dir_from(*text, "XDG_DOCUMENTS_DIR", home); !p.empty() && fs::is_directory(p, ec)) return p;
  if (fs::is_directory(fs::path(home) / "Documents", ec)) return fs::path(home) / "Documents";
  return fs::path(home);
}

fs::path screenshot_folder(const Settings& s) {
  if (!s.screenshot_folder.empty()) return s.screenshot_folder;
  if (fs::path p = pictures_dir(); !p.empty()) return p;
  return config_dir().empty() ? fs::current_path() : config_dir();
}

fs::path default_picture_path(const std::string& file_name) {
  Settings settings;
  if (!config_dir().empty())
    if (auto read = read_settings(config_dir() / "settings.json")) settings = *read;
  const fs::path folder = screenshot_folder(settings);
  if (ensure_dir(folder)) return folder / file_name;
  return fs::current_path() / file_name;
}

Status save_settings(const fs::path& file, const Settings& s) {
  Json j = Json::object();
  j.set("format", "inbetween-studio-settings");
  j.set("screenshot_folder", s.screenshot_folder.string());
  if (!s.export_folder.empty()) j.set("export_folder", s.export_folder.string());
  if (!s.project_folder.empty()) j.set("project_folder", s.project_folder.string());
  return write_text_file_atomic(file, write_json_pretty(j) + "\n");
}

Result<Settings> read_settings(const fs::path& file) {
  Settings s;
  std::error_code ec;
  if (!fs::exists(file, ec)) return s;
  auto text = read_text_file(file);
  if (!text) return text.error();
  auto j = parse_json(*text);
  if (!j) return Error{file.string() + ": " + j.message()};
  if (!j->is_object()) return Error{file.string() + ": expected a JSON object"};
  if (const Json* f = j->find("screenshot_folder")) {
    if (!f->is_string()) return Error{file.string() + ": screenshot_folder: expected a string"};
    s.screenshot_folder = f->as_string();
  }
  for (auto [key, folder] : {std::pair{"export_folder", &s.export_folder}, {"project_folder", &s.project_folder}})
    if (const Json* f = j->find(key)) {
      if (!f->is_string()) return Error{file.string() + ": " + key + ": expected a string"};
      *folder = f->as_string();
    }
  return s;
}

void RecentFiles::add(std::vector<fs::path>& list, const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) abs = p;
  list.erase(std::remove(list.begin(), list.end(), abs), list.end());
  list.insert(list.begin(), abs);
  if (list.size() > kMax) list.resize(kMax);
}

Status save_recent(const fs::path& file, const RecentFiles& r) {
  Json j = Json::object();
  j.set("format", "inbetween-studio-recent");
  auto list = [](const std::vector<fs::path>& v) {
    Json a = Json::array();
    for (const auto& p : v) a.push_back(p.string());
    return a;
  };
  j.set("clips", list(r.clips));
  j.set("models", list(r.models));
  j.set("projects", list(r.projects));
  return write_text_file_atomic(file, write_json_pretty(j) + "\n");
}

Result<RecentFiles> read_recent(const fs::path& file) {
  RecentFiles r;
  std::error_code ec;
  if (!fs::exists(file, ec)) return r;
  auto text = read_text_file(file);
  if (!text) return text.error();
  auto j = parse_json(*text);
  if (!j) return Error{file.string() + ": " + j.message()};
  if (!j->is_object()) return Error{file.string() + ": expected a JSON object"};
  for (auto [name, list] : {std::pair{"clips", &r.clips}, {"models", &r.models}, {"projects", &r.projects}}) {
    const Json* a = j->find(name);
    if (!a) continue;
    if (!a->is_array()) return Error{file.string() + ": " + name + ": expected an array"};
    for (size_t i = 0; i < a->as_array().size(); ++i) {
      const Json& e = a->as_array()[i];
      if (!e.is_string()) return Error{file.string() + ": " + name + "[" + std::to_string(i) + "]: expected a string"};
      if (list->size() < RecentFiles::kMax) list->emplace_back(e.as_string());
    }
  }
  return r;
}

}  // namespace inbetween::studio
