// BVH motion files: read (HIERARCHY + MOTION -> Clip) and write (Clip -> text, atomic file).
// Anything read is untrusted: malformed input is an Error "<source>:<line>: <reason>", never a
// crash. Not for: kinematics (kinematics.hpp) or joint selection (profile.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"
#include "core/motion/skeleton.hpp"

namespace inbetween {

// Limits on untrusted input; anything beyond them is an Error, not an allocation.
inline constexpr int kBvhMaxDepth = 1000;             // nesting of ROOT/JOINT/End Site blocks
inline constexpr int kBvhMaxJoints = 100000;          // joints incl. End Sites
inline constexpr long long kBvhMaxFrames = 10000000;  // "Frames:" (about 23 h at 120 fps)

// Parses BVH text. `source` names the text in messages ("walk.bvh:12: expected '{'").
// Accepts: ROOT/JOINT/End Site (an End Site becomes a Joint with end_site = true, no channels,
// name = parent name + "_end"); CHANNELS 0..6 of distinct channel names in any order on any
// joint; several ROOTs; LF, CRLF, CR and mixed line endings; tabs; blank lines; no final newline.
// Joints come out in file order (parent-before-child), Joint::first_channel = its column.
// Text after the declared frames is ignored with a warning appended to `out_warnings`.
Result<Clip> parse_bvh(std::string_view text, const std::string& source,
                       std::vector<std::string>* out_warnings = nullptr);

// Reads and parses a file; the path is the source in every message, including open/read errors.
Result<Clip> read_bvh(const std::filesystem::path& path,
                      std::vector<std::string>* out_warnings = nullptr);

// BVH text of a clip: channel orders and frame time kept, values in shortest round-trip form
// (read -> write -> read reproduces every double exactly). Joints are written depth-first from
// each root, children in index order; each frame's values follow that order via first_channel.
// Precondition (asserted): the clip is consistent, as write_bvh checks.
std::string format_bvh(const Clip& clip);

// Checks the clip (names, parents, channel columns, finite values, frame time > 0), then writes
// `path` + ".tmp" and renames it over `path`, so `path` is never left half-written.
Status write_bvh(const Clip& clip, const std::filesystem::path& path);

}  // namespace inbetween
