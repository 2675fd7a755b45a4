// The ImGui panels of the studio, each a function taking the app state it draws: menu bar,
// inspector (model, clips, keys, pose editing), timeline, error curves, file browser, settings,
// messages. Inspector, Timeline and Errors are docked where app.layout puts them each frame.
// Not for: the viewport (viewport.hpp) or the frame loop (main.cpp).
#pragma once
#include <vector>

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
// The status bar along the window's foot (app.layout.status_bar): the status line, newest
// message last, cut with "..." where it does not fit and whole in a tooltip.
void draw_status_bar(App& app);
// Help > Keyboard shortcuts and Help > About.
void draw_help_windows(App& app);

// Every key and mouse action the studio handles (handle_shortcuts, handle_viewport_input, the
// file browser), as Help > Keyboard shortcuts lists them.
struct Shortcut {
  const char* where;  // "Anywhere", "Panes", "File browser"
  const char* keys;   // "Ctrl+Z"
  const char* action;
};
const std::vector<Shortcut>& shortcuts();
// The Export window (File > Export transition..., Ctrl+E): method, spliced or alone, CSV, then
// the file browser (rig_panels.cpp).
void draw_export_window(App& app);
// The Inspector's mapping section: the profile's joints, the file joint each maps to (pick
// another), how it was found; a row selects the joint, which the viewport highlights (rig_panels.cpp).
void mapping_section(App& app);
// Ctrl+Z, Ctrl+Shift+Z, Ctrl+S, Ctrl+E (export), F12, F / Home (frame the motion) when ImGui does not want the keyboard.
void handle_shortcuts(App& app);

// Opens the file browser for `purpose` (menus, buttons, Ctrl+S): opening where opening last
// was, saving where that kind of file was last saved (else the documents folder).
void open_browser(App& app, BrowseFor purpose);

// Shared by the panels: wrapped amber text, and the status line (amber when `warning`).
void text_warning(const std::string& text);
void set_status(App& app, std::string text, bool warning = false);

}  // namespace inbetween::studio
