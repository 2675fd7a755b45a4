// Small text files read whole and written atomically (name.tmp, then rename), for the JSON,
// CSV and settings files the command line and the studio write. Not for: binary formats
// (bvh.hpp and safetensors.hpp write their own).
#pragma once

#include <filesystem>
#include <string>

#include "core/result.hpp"

namespace inbetween {

// Reads a whole text file of at most 64 MiB; errors name the path.
Result<std::string> read_text_file(const std::filesystem::path& path);
// Writes `path` + ".tmp" then renames it over `path`; on failure the temporary is removed and
// `path` is left as it was. Errors name the file.
Status write_text_file_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace inbetween
