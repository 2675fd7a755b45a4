// What the command line asks to open, applied to a StudioState: clips (the first gives the keys
// at --start/--end), --edit-joint on the end key and the layout. Shared by the window and the
// offscreen fallback so both show the same work. Not for: parsing (options.hpp).
#pragma once
#include "app/studio/state/options.hpp"
#include "app/studio/state/studio_state.hpp"

namespace inbetween::studio {

// The model must be loaded. Errors name the flag.
Status apply_options(StudioState& state, const StudioOptions& options);

}  // namespace inbetween::studio
