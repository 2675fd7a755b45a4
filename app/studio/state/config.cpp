// Config folder and recent files (see config.hpp).
#include "app/studio/state/config.hpp"

#include <algorithm>
#include <cstdlib>

#include "app/studio/state/project_file.hpp"
#include "core/json.hpp"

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
