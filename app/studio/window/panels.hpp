// The ImGui panels of the studio, each a function taking the app state it draws: menu bar,
// inspector (model, clips, keys, pose editing), timeline, error curves, file browser, settings,
// messages. Inspector, Timeline and Errors are docked where app.layout puts them each frame.
// Not for: the viewport (viewport.hpp) or the frame loop (main.cpp).
#pragma once
#include "app/studio/window/app.hpp"

namespace inbetween::studio {

// Returns false when the user chose File > Quit. Stores the menu bar's height in app.layout.
bool draw_menu_bar(App& app);
void draw_inspector(App& app);
void draw_timeline(App& app);
void draw_error_panel(App& app);
void draw_file_browser(App& app);
void draw_settings(App& app);
void draw_messages(App& app);
// The Export window (File > Export transition..., Ctrl+E): method, spliced or alone, CSV, then
// the file browser (rig_panels.cpp).
void draw_export_window(App& app);
// The Inspector's mapping section: the profile's joints, the file joint each maps to (pick
// another), how it was found; a row selects the joint, which the viewport highlights (rig_panels.cpp).
void mapping_section(App& app);
// Ctrl+Z, Ctrl+Shift+Z, Ctrl+S, Ctrl+E (export), F12, F / Home (frame the motion) when ImGui does not want the keyboard.
void handle_shortcuts(App& app);

// Opens the file browser for `purpose` (menus, buttons, Ctrl+S).
void open_browser(App& app, BrowseFor purpose);

// Shared by the panels: wrapped amber text, and the status line (amber when `warning`).
void text_warning(const std::string& text);
void set_status(App& app, std::string text, bool warning = false);

}  // namespace inbetween::studio
