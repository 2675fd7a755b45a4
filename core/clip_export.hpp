// A transition leaving the tool: one method's frames as BVH motion on the clip's own skeleton,
// alone (the key frames and those between) or spliced into the whole clip, with a CSV of the
// positions and the figures the user checks (fit, rigidity, the jump at the keys). Shared by
// `inbetween export` and the studio's Export. Not for: generating (clip_transition.hpp).
#pragma once

#include <filesystem>
#include <string>

#include "core/clip_transition.hpp"
#include "core/data/evaluation.hpp"
#include "core/motion/rig_clip.hpp"

namespace inbetween {

struct ClipExport {
  Method method = Method::kArtnPlus;
  bool spliced = false;
  int start = 0, end = 0;  // the keys (clip frames, 0-based)
  Clip out;                // the file to write: the clip with frames start … end, or only those
  int first_frame = 0;     // clip frame of out's row 0 (0 spliced, else start)
  // Mean distance (cm) of the exported motion's mapped joints from the generated directions laid
  // out with the clip's bone lengths, and mean bone-length deviation (cm) of the generated
  // positions from a rigid skeleton (the model's profile bones for ARTN/ARTN+, else the clip's).
  double fit_cm = 0, rigid_cm = 0;
  // Spliced with frames on both sides: the largest per-joint velocity change (cm per frame) at
  // the two keys and anywhere else in the clip outside the transition (velocity_change).
  bool jump_measured = false;
  double jump_at_keys_cm = 0, jump_elsewhere_cm = 0;
  double time_stretch = 1;  // ClipTransition::time_stretch (ARTN/ARTN+ frames stretched to the keys)
  // The transition was made with the clip's velocity at the keys (ClipTransitionOptions::key_velocity).
  bool velocity_matched = false;
};

struct ExportOptions {
  bool splice = false;  // the whole clip with frames start+1 … end−1 replaced; else start … end only
  // (The velocity at the keys is the transition's: ClipTransitionOptions::key_velocity.)
};

// `t` was made by clip_transition on rig's clip; ARTN and ARTN+ need t.has_model. Errors name
// the clip and what is missing.
Result<ClipExport> export_clip(const RigClip& rig, const ClipTransition& t, Method method, const ExportOptions& options);

// CSV of every joint's position per frame: a header `frame,<joint>_x,<joint>_y,<joint>_z,...`
// then one row per frame numbered from `first_frame`, `%.6g` values (the file's units and axes).
std::string joint_positions_csv(const Skeleton& s, const JointPositions& positions, int first_frame);

// FK of the exported transition's frames (start … end), numbered as in the written file.
std::string export_positions_csv(const ClipExport& e);

// Writes the BVH (and, when csv is not empty, the CSV), each atomically. Errors name the file.
Status write_clip_export(const ClipExport& e, const std::filesystem::path& bvh, const std::filesystem::path& csv = {});

// "wrote F: artnplus, frames 10..39 of C spliced into the whole clip (…)" and the figures, one
// line each, as `export` prints them and the studio's status line shows the first.
std::string export_summary(const ClipExport& e, const std::filesystem::path& bvh);

}  // namespace inbetween
