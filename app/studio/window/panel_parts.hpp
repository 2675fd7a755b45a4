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
inline constexpr const char* kBrowser = "Open file";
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

}  // namespace inbetween::studio
