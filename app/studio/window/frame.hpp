// One frame of the panes: the ViewInput built from the app (result, keys, selection, camera), the
// layout file the smoke test reads next to a screenshot and the state report of scripted GUI
// tests (--report-state). Not for: ImGui panels.
#pragma once
#include <string>
#include <vector>

#include "app/studio/view/panes.hpp"
#include "app/studio/window/app.hpp"
#include "core/io/json.hpp"

namespace inbetween::studio {

// What to draw now; reframes the camera when asked to and a result for the keys is in.
ViewInput view_input(App& app);

// The panes' viewports this frame (framebuffer px), as view_input(app) lays them out: 1 overlaid,
// else 5 when the keys have a ground truth and 4 when they do not. For input and gizmos.
std::vector<render::Viewport> app_pane_viewports(const App& app);

// Pane rectangles (with titles) and the error plot's rectangle as JSON, framebuffer pixels.
Status write_layout(const std::string& path, const std::vector<render::Scene>& panes, const std::vector<std::string>& titles,
                    const render::Viewport& error_plot);

// The state report (--report-state): the document as the project file holds it, the result
// shown, messages, and where the panels, controls and panes are this frame (window px, top-left
// origin; framebuffer px divided by `framebuffer_scale`), with each pane's current pose's extent.
Json state_report(const App& app, const std::vector<render::Scene>& panes, float display_width, float display_height,
                  float framebuffer_scale);

}  // namespace inbetween::studio
