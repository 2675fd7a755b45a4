// What the studio's panel files share (panels.cpp, error_panel.cpp, file_browser.cpp,
// rig_panels.cpp): window names, the warning colour, method colours for ImGui, docking, and the
// hooks that report controls for the UI tests. Not for: drawing any one panel.
#pragma once
#include <imgui.h>

#include <string>

#include "app/studio/window/app.hpp"
#include "core/method.hpp"

namespace inbetween::studio {

inline constexpr const char* kInspector = "Inspector";
inline constexpr const char* kTimeline = "Timeline";
inline constexpr const char* kErrors = "Errors";
// The file browser's ImGui ID: its title says what it does ("Export the transition###..."), the
// ID stays one window.
inline constexpr const char* kBrowser = "###file-browser";
inline const ImVec4 kWarning{0.80f, 0.40f, 0.0f, 1.0f};

// A method's colour (render/methods.hpp) as ImGui's.
ImVec4 colour_of(Method m);
// Opens an undo step while the last item is being dragged or edited, closes it after.
void undoable_item(StudioState& s, const char* label);
// A panel docked at `r` (placed every frame, so it follows the window; never moved by the user;
// kept behind floating windows). Returns ImGui::Begin's result and the size after the user's
// drag of an edge, which the caller may adopt.
bool begin_docked(const char* name, const PanelRect& r, ImVec2& size_after, ImGuiWindowFlags extra = 0);
// Records the current window's rectangle for --report-state.
void note_window(App& app, const char* name);
std::string lower(std::string s);
// `text` as far as it fits in `room` px ("..." where it is cut; room < 0: what is left of the
// line), on one line; when cut, hovering it shows the whole text. True when it was cut.
bool fitted_text(const std::string& text, float room = -1, const ImVec4* colour = nullptr);
// The longest start of `text` (whole UTF-8 characters) that fits `room` px with "..." after it;
// `text` itself when it fits.
std::string fit_to_width(const std::string& text, float room);

}  // namespace inbetween::studio
