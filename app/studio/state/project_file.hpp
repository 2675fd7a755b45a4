// The project file: the open work (model, clip paths, keys and pose edits, selection, playback,
// view) as versioned JSON, written atomically (temporary name, then rename). Reading validates
// every field and names it in errors ("project.json: keys.first[3]: expected a number").
// Not for: window layout (imgui.ini) or recent files (config.hpp).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "app/studio/state/studio_state.hpp"
#include "core/io/json.hpp"
#include "core/io/text_file.hpp"  // read_text_file, write_text_file_atomic for the studio files

namespace inbetween::studio {

inline constexpr const char* kProjectFormat = "inbetween-studio-project";
// 2: keys.source start and end are the file's own frames (0-based). 1: they counted the model's
// view of the file, resampled to the project model's rate for a usable rig at another rate; such
// files are converted on load (apply_project).
inline constexpr int kProjectVersion = 2;

struct Project {
  int version = kProjectVersion;  // the version read (1 or 2); files are written as kProjectVersion
  std::filesystem::path model;
  std::vector<std::filesystem::path> clips;
  // Per clip (same order): the joints the user mapped in the mapping panel (profile joint → file
  // joint, "" = virtual); empty = the automatic mapping. JSON "mappings", absent when all are empty.
  std::vector<std::vector<std::pair<std::string, std::string>>> mappings;
  KeyState keys;
  bool key_velocity = true;  // StudioState::key_velocity (JSON "key_velocity"; absent = on)
  bool clean_feet = true;    // StudioState::clean_feet (JSON "clean_feet"; absent = on)
  Selection selection;
  Playback playback;
  ViewSettings view;
};

Project project_of(const StudioState& state);
Json project_to_json(const Project& p);
// `source` names the text in errors.
Result<Project> project_from_json(const Json& j, const std::string& source);

// Written atomically (core/text_file: temporary, flush, rename); never half-written.
Status save_project(const std::filesystem::path& path, const Project& p);
Result<Project> read_project(const std::filesystem::path& path);

// Reading a project the studio will write over later (the autosave): a file that exists but is
// not a readable project (truncated, corrupted, not JSON, invalid fields) is renamed to
// `<path>.corrupt-<YYYYmmdd-HHMMSS>` (a number added if taken) so nothing overwrites it, and the
// error says where it went and that the studio starts fresh. A missing file is an error too,
// with nothing moved. `out_set_aside` receives the new name when the file was moved.
Result<Project> read_project_or_set_aside(const std::filesystem::path& path,
                                          std::filesystem::path* out_set_aside = nullptr);

// Renames `path` to its first free `<path>.corrupt-<YYYYmmdd-HHMMSS>[-N]` name; returns it.
Result<std::filesystem::path> set_aside_corrupt(const std::filesystem::path& path);

// The autosave's restore on start: read_project_or_set_aside, then apply_project; a project that
// reads but cannot be applied (its model moved, a clip got shorter) is set aside too (renamed as
// above, bytes intact), so the next autosave, a second later, cannot overwrite the work in it. The
// error names the file, why, and where it went.
Status restore_project_or_set_aside(StudioState& state, const std::filesystem::path& path,
                                    std::filesystem::path* out_set_aside = nullptr);

// Loads the model and clips the project names and restores keys, selection, playback and view.
// A version 1 project's key frames (the model's view at its rate) become the nearest file frames
// (clip_frame_of); an end key that followed the model's length still follows it.
// Problems with single clips are reported in state.messages and skipped; a model that cannot be
// loaded or keys that do not fit are errors (the state keeps what it had for those). The undo
// history starts empty at the opened work.
Status apply_project(StudioState& state, const Project& p);


}  // namespace inbetween::studio
