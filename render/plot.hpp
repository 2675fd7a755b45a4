// 2D plots as render Overlays (lines, rectangles, labels in pixels): per-frame error curves with a
// dashed index line and a cursor, and box plots. One plot model, two thin backends: `inbetween
// eval` figures draw the Overlay offscreen (renderer.hpp), the studio's error panel with ImGui's
// draw list (app/studio/window/plot_drawlist.hpp), and scrubs through line_plot_x_at. Plain
// geometry, no GL. Not for: 3D scenes.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "render/scene.hpp"

namespace inbetween::render {

struct PlotRect {
  float x = 0, y = 0, width = 0, height = 0;  // pixels, origin top-left
};

struct Series {
  std::string label;
  std::vector<float> values;  // y at x = 1, 2, …, n
  glm::vec4 colour{0, 0, 0, 1};
  float width_px = 2.0f;
  bool underlay = false;  // drawn before the others (wide and pale: stays visible when equal)
};

// Room around the plot's interior for ticks and labels, pixels. The default leaves room for the
// 5×7 font at scale 1–2 (figures); a compact panel takes less.
struct PlotMargins {
  float left = 58, right = 12, top = 40, bottom = 34;
};

struct LinePlot {
  std::string title, x_label, y_label;
  PlotMargins margins;
  bool legend = true;     // method names and colours, top right inside the plot
  std::vector<Series> series;
  int dashed_x = 0;       // > 0: dashed vertical line at this x (the ARTN+ index)
  glm::vec4 dashed_colour{0.15f, 0.15f, 0.15f, 1};  // the axes' colour unless set
  float cursor_x = 0;     // > 0: solid vertical cursor at this x
  float y_max = 0;        // 0 = automatic
};

struct BoxGroup {
  std::string label;
  std::vector<float> values;
  glm::vec4 colour{0, 0, 0, 1};
};

struct BoxPlot {
  std::string title, y_label;
  PlotMargins margins;
  std::vector<BoxGroup> groups;
};

// Quartiles by linear interpolation between order statistics (numpy's default).
struct BoxStats {
  float q1 = 0, median = 0, q3 = 0, whisker_low = 0, whisker_high = 0;  // whiskers: 1.5 IQR rule
  std::vector<float> outliers;
};
BoxStats box_stats(std::vector<float> values);

// A "nice" axis maximum ≥ v (1, 2, 2.5, 5 × 10^k) and its tick step.
float nice_ceiling(float v, float* out_step);

// Appends the plot's geometry inside `area` to `out`.
void add_line_plot(const LinePlot& plot, const PlotRect& area, Overlay& out);
void add_box_plot(const BoxPlot& plot, const PlotRect& area, Overlay& out);

// The x value (1 … n) under pixel column `px` of a line plot drawn in `area` (for click-to-scrub).
float line_plot_x_at(const LinePlot& plot, const PlotRect& area, float px);

}  // namespace inbetween::render
