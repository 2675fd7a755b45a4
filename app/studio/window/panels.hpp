// The ImGui panels of the studio, each a function taking the app state it draws: menu bar,
// inspector (model, clips, keys, pose editing), timeline, error curves, file browser, messages.
// Not for: the viewport (viewport.hpp) or the frame loop (main.cpp).
#pragma once
#include "app/studio/window/app.hpp"

namespace inbetween::studio {

inline constexpr float kInspectorWidth = 320;
inline constexpr float kTimelineHeight = 62;
inline constexpr float kErrorPanelHeight = 160;

// Returns false when the user chose File > Quit.
bool draw_menu_bar(App& app);
void draw_inspector(App& app);
void draw_timeline(App& app);
void draw_error_panel(App& app);
void draw_file_browser(App& app);
void draw_messages(App& app);
// Ctrl+Z, Ctrl+Shift+Z, Ctrl+S, F12 (when ImGui does not want the keyboard).
void handle_shortcuts(App& app);

// The rectangle left for the panes (framebuffer pixels), from where the panels sit.
// Panels record where they sit while drawn (app.panel_left / panel_bottom, reset each frame).
render::Viewport pane_area_from_panels(const App& app, float display_w, float display_h, float framebuffer_scale);

}  // namespace inbetween::studio
