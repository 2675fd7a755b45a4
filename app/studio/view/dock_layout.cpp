// The docked panels' rectangles (see dock_layout.hpp).
#include "app/studio/view/dock_layout.hpp"

#include <algorithm>

namespace inbetween::studio {

DockLayout dock_layout(float w, float h, float menu_h, const DockSizes& sizes, float status_h) {
  w = std::max(w, 1.0f), h = std::max(h, menu_h + status_h + 1.0f);
  DockLayout d;
  d.menu_bar = {0, 0, w, menu_h};
  d.status_bar = {0, h - status_h, w, status_h};
  h -= status_h;  // the panels end where the status bar starts
  const float below = h - menu_h;
  const float inspector_w = std::clamp(sizes.inspector_width, std::min(kMinInspectorWidth, w * 0.5f),
                                       std::max(std::min(kMinInspectorWidth, w * 0.5f), w - kMinPaneAreaPx));
  d.inspector = {0, menu_h, inspector_w, below};
  const float right_w = w - inspector_w;
  const float timeline_h = std::min(sizes.timeline_height, below * 0.25f);
  const float errors_max = std::max(std::min(kMinErrorsHeight, below * 0.3f), below - timeline_h - kMinPaneAreaPx);
  const float errors_h = std::clamp(sizes.errors_height, std::min(kMinErrorsHeight, below * 0.3f), errors_max);
  d.errors = {inspector_w, h - errors_h, right_w, errors_h};
  d.timeline = {inspector_w, d.errors.y - timeline_h, right_w, timeline_h};
  d.panes = {inspector_w, menu_h, right_w, std::max(0.0f, d.timeline.y - menu_h)};
  return d;
}

}  // namespace inbetween::studio
