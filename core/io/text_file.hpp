// Whole files read and written atomically: every file the command line, the trainer and the
// studio write (models, checkpoints, BVH, JSON, CSV, settings, projects, PNG and MP4 through
// their libraries) goes through write_file_atomic, so a crash, a full disk or a kill never leaves
// a half-written file or a stray temporary behind. Not for: streams appended while running (the
// training log CSV).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "core/result.hpp"

namespace inbetween {

// Reads a whole text file of at most 64 MiB; errors name the path.
Result<std::string> read_text_file(const std::filesystem::path& path);

// The temporary a write of `path` goes through, in the same folder (the rename cannot cross file
// systems): `path` + ".tmp", or with `keep_extension` `path` + ".tmp" + its extension for
// libraries that pick a format by extension ("out.mp4" -> "out.mp4.tmp.mp4").
std::filesystem::path atomic_temporary(const std::filesystem::path& path, bool keep_extension = false);

// Writes `bytes` to the temporary, flushes it to disk (fsync), then renames it over `path`. On
// any failure the temporary is removed and `path` is left as it was. Errors name the file and
// the reason.
Status write_file_atomic(const std::filesystem::path& path, std::string_view bytes);
Status write_file_atomic(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

// For writers that create the file themselves (an image library, ffmpeg): `write(temporary)`
// must create the temporary and return ok; then the same flush, rename and clean-up as above.
Status write_file_atomic_with(const std::filesystem::path& path,
                              const std::function<Status(const std::filesystem::path& temporary)>& write,
                              bool keep_extension = false);

// Text files: write_file_atomic of the text.
Status write_text_file_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace inbetween
