// Where the studio's docked panels sit in the window: the menu bar on top, the status bar along
// the bottom, the Inspector down the left side between them, Timeline and Errors above the
// status bar on the right, and the panes in the rest.
// Recomputed every frame from the window's size, so the panels follow a resize and never cover
// the menu bar. Plain arithmetic in window pixels (top-left origin). Not for: drawing.
#pragma once

namespace inbetween::studio {

struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;
  float right() const { return x + width; }
  float bottom() const { return y + height; }
};

// Sizes the user can drag (the Inspector's right edge, the Errors panel's top edge), px.
struct DockSizes {
  float inspector_width = 330;
  float timeline_height = 62;
  float errors_height = 170;
};

inline constexpr float kMinInspectorWidth = 240;
inline constexpr float kMinErrorsHeight = 110;
inline constexpr float kMinPaneAreaPx = 120;  // the panes keep at least this width and height

struct DockLayout {
  PanelRect menu_bar, inspector, timeline, errors, panes, status_bar;
};

// `menu_bar_height` is the main menu bar's height this frame, `status_bar_height` the status
// bar's (one line of text). Sizes are clamped so the panes keep kMinPaneAreaPx in both
// directions when the window allows it.
DockLayout dock_layout(float display_width, float display_height, float menu_bar_height, const DockSizes& sizes,
                       float status_bar_height = 0);

}  // namespace inbetween::studio
