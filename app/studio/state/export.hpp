// The studio's Export: the current transition as BVH on the clip's own skeleton (spliced into the
// whole clip or alone) and optionally a CSV of joint positions, through the same code as
// `inbetween export` (core/clip_export.hpp). Not for: the file browser or the menu (window/).
#pragma once
#include <filesystem>
#include <string>

#include "app/studio/state/studio_state.hpp"
#include "core/data/evaluation.hpp"

namespace inbetween::studio {

struct ExportChoice {
  Method method = Method::kArtnPlus;
  bool splice = true;  // the whole clip with the transition's frames replaced; else the transition alone
  bool csv = false;    // also <name>.csv: FK of the transition's frames, every joint, file units
};

// A file name for the choice: "<clip>-<method>-<start>-<end>.bvh" (file frames), or "transition.bvh".
std::string export_file_name(const StudioState& state, const ExportChoice& choice);

// Why the current keys cannot be exported (posed keys, no clip), or "" when they can.
std::string export_unavailable_reason(const StudioState& state);

// Writes the export of the current keys to `bvh` (and the CSV beside it, same name with .csv).
// The keys must come unedited from a clip (posed keys have no file skeleton to write on); errors
// say so, or name the file that could not be written. Returns the summary lines (first: where it
// went).
Result<std::string> export_transition(const StudioState& state, const ExportChoice& choice, const std::filesystem::path& bvh);

}  // namespace inbetween::studio
