// The viewport behind the panels: orbit/pan/zoom with the mouse, click a joint to select it
// (ray picking on the key poses), drag the rotation gizmo's rings and the root-velocity arrow.
// Handles input only when ImGui does not want the mouse; draws its gizmos with ImGui's
// background draw list. Not for: the panes' 3D drawing (view/panes.hpp + render/).
#pragma once
#include "app/studio/window/app.hpp"

namespace inbetween::studio {

// Mouse and keyboard for the panes this frame; `frames` = transition length.
void handle_viewport_input(App& app);

// Rotation rings around the selected joint and the velocity arrow, in every pane.
void draw_viewport_gizmos(App& app);

}  // namespace inbetween::studio
