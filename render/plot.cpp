// Plot geometry (see plot.hpp). Margins leave room for the 5×7 font at scale 1–2.
#include "render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace inbetween::render {

namespace {

const glm::vec4 kAxis{0.15f, 0.15f, 0.15f, 1}, kGrid{0.85f, 0.85f, 0.85f, 1}, kText{0.1f, 0.1f, 0.1f, 1};

std::string number(float v) {
  char buf[32];
  if (std::fabs(v) >= 100 || v == std::floor(v))
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

struct Frame {
  float x0, y0, x1, y1;  // plot interior in pixels
  float px(float t, float lo, float hi) const { return x0 + (t - lo) / (hi - lo) * (x1 - x0); }
  float py(float v, float hi) const { return y1 - std::clamp(v / hi, 0.0f, 1.02f) * (y1 - y0); }
};

Frame frame_of(const PlotRect& a, const PlotMargins& m) {
  return {a.x + m.left, a.y + m.top, a.x + a.width - m.right, a.y + a.height - m.bottom};
}

void axes(const Frame& f, float y_max, float step, const std::string& title, const std::string& y_label,
          const PlotRect& a, Overlay& out) {
  for (float v = 0; v <= y_max + 1e-6f; v += step) {
    const float y = f.py(v, y_max);
    out.lines.push_back({{{f.x0, y}, {f.x1, y}}, kGrid, 1.0f});
    out.labels.push_back({number(v), {f.x0 - 6, y - 4}, kText, 1, Anchor::kTopRight});
  }
  out.lines.push_back({{{f.x0, f.y0}, {f.x0, f.y1}, {f.x1, f.y1}}, kAxis, 1.5f});
  out.labels.push_back({title, {a.x + a.width / 2, a.y + 4}, kText, 2, Anchor::kTopCentre});
  out.labels.push_back({y_label, {a.x + 4, a.y + 26}, kText, 1, Anchor::kTopLeft});
}

float quantile(const std::vector<float>& sorted, float q) {
  if (sorted.empty()) return 0;
  const float pos = q * static_cast<float>(sorted.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (pos - static_cast<float>(i)) * (sorted[j] - sorted[i]);
}

}  // namespace

float nice_ceiling(float v, float* out_step) {
  if (!(v > 0) || !std::isfinite(v)) v = 1;
  const float p = std::pow(10.0f, std::floor(std::log10(v)));
  float m = 10;
  for (float c : {1.0f, 2.0f, 2.5f, 5.0f, 10.0f})
    if (c * p >= v * 0.999f) {
      m = c;
      break;
    }
  const float top = m * p;
  if (out_step) *out_step = top / (m == 2.5f || m == 5.0f ? 5.0f : (m == 2.0f ? 4.0f : 5.0f));
  return top;
}

BoxStats box_stats(std::vector<float> v) {
  BoxStats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.q1 = quantile(v, 0.25f);
  s.median = quantile(v, 0.5f);
  s.q3 = quantile(v, 0.75f);
  const float iqr = s.q3 - s.q1, lo = s.q1 - 1.5f * iqr, hi = s.q3 + 1.5f * iqr;
  s.whisker_low = s.q1;
  s.whisker_high = s.q3;
  for (float x : v) {
    if (x < lo || x > hi) {
      s.outliers.push_back(x);
      continue;
    }
    s.whisker_low = std::min(s.whisker_low, x);
    s.whisker_high = std::max(s.whisker_high, x);
  }
  return s;
}

void add_line_plot(const LinePlot& p, const PlotRect& a, Overlay& out) {
  const Frame f = frame_of(a, p.margins);
  size_t n = 0;
  float top = p.y_max;
  for (const auto& s : p.series) {
    n = std::max(n, s.values.size());
    if (p.y_max <= 0)
      for (float v : s.values) top = std::max(top, v);
  }
  float step = 1;
  top = nice_ceiling(top, &step);
  axes(f, top, step, p.title, p.y_label, a, out);
  const float lo = 1, hi = static_cast<float>(std::max<size_t>(n, 2));
  // x ticks every 10 frames (every 5 below 20).
  const int every = n <= 20 ? 5 : 10;
  for (int t = 1; t <= static_cast<int>(n); ++t)
    if (t == 1 || t % every == 0)
      out.labels.push_back({std::to_string(t), {f.px(static_cast<float>(t), lo, hi), f.y1 + 5}, kText, 1, Anchor::kTopCentre});
  out.labels.push_back({p.x_label, {(f.x0 + f.x1) / 2, f.y1 + 18}, kText, 1, Anchor::kTopCentre});
  if (p.dashed_x > 0) {
    const float x = f.px(static_cast<float>(p.dashed_x), lo, hi);
    for (float y = f.y0; y < f.y1; y += 10) out.lines.push_back({{{x, y}, {x, std::min(y + 6, f.y1)}}, p.dashed_colour, 1.5f});
  }
  for (bool underlay : {true, false})
    for (const auto& s : p.series) {
      if (s.underlay != underlay) continue;
      Polyline2D line;
      line.colour = s.colour;
      line.width_px = s.width_px;
      for (size_t t = 0; t < s.values.size(); ++t)
        line.points_px.push_back({f.px(static_cast<float>(t + 1), lo, hi), f.py(s.values[t], top)});
      out.lines.push_back(std::move(line));
    }
  if (p.cursor_x > 0) {
    const float x = f.px(p.cursor_x, lo, hi);
    out.lines.push_back({{{x, f.y0}, {x, f.y1}}, {0.3f, 0.3f, 0.3f, 0.8f}, 1.0f});
  }
  // Legend, top right inside the plot.
  float ly = f.y0 + 4;
  for (const auto& s : p.series) {
    if (!p.legend) break;
    out.rects.push_back({{f.x1 - 92, ly + 2}, {f.x1 - 78, ly + 6}, s.colour});
    out.labels.push_back({s.label, {f.x1 - 72, ly}, kText, 1, Anchor::kTopLeft});
    ly += 12;
  }
}

float line_plot_x_at(const LinePlot& p, const PlotRect& a, float px) {
  size_t n = 2;
  for (const auto& s : p.series) n = std::max(n, s.values.size());
  const Frame f = frame_of(a, p.margins);
  const float t = 1 + (px - f.x0) / (f.x1 - f.x0) * static_cast<float>(n - 1);
  return std::clamp(t, 1.0f, static_cast<float>(n));
}

void add_box_plot(const BoxPlot& p, const PlotRect& a, Overlay& out) {
  const Frame f = frame_of(a, p.margins);
  float top = 0;
  for (const auto& g : p.groups)
    for (float v : g.values) top = std::max(top, v);
  float step = 1;
  top = nice_ceiling(top, &step);
  axes(f, top, step, p.title, p.y_label, a, out);
  const float slot = (f.x1 - f.x0) / static_cast<float>(std::max<size_t>(1, p.groups.size()));
  for (size_t k = 0; k < p.groups.size(); ++k) {
    const BoxGroup& g = p.groups[k];
    const BoxStats s = box_stats(g.values);
    const float cx = f.x0 + slot * (static_cast<float>(k) + 0.5f), hw = std::min(40.0f, slot * 0.25f);
    glm::vec4 fill = g.colour;
    fill.a = 0.35f;
    out.rects.push_back({{cx - hw, f.py(s.q3, top)}, {cx + hw, f.py(s.q1, top)}, fill});
    out.lines.push_back({{{cx - hw, f.py(s.q3, top)}, {cx + hw, f.py(s.q3, top)}, {cx + hw, f.py(s.q1, top)},
                          {cx - hw, f.py(s.q1, top)}, {cx - hw, f.py(s.q3, top)}}, g.colour, 2.0f});
    out.lines.push_back({{{cx - hw, f.py(s.median, top)}, {cx + hw, f.py(s.median, top)}}, kAxis, 2.5f});
    out.lines.push_back({{{cx, f.py(s.q3, top)}, {cx, f.py(s.whisker_high, top)}}, g.colour, 1.5f});
    out.lines.push_back({{{cx, f.py(s.q1, top)}, {cx, f.py(s.whisker_low, top)}}, g.colour, 1.5f});
    out.lines.push_back({{{cx - hw / 2, f.py(s.whisker_high, top)}, {cx + hw / 2, f.py(s.whisker_high, top)}}, g.colour, 1.5f});
    out.lines.push_back({{{cx - hw / 2, f.py(s.whisker_low, top)}, {cx + hw / 2, f.py(s.whisker_low, top)}}, g.colour, 1.5f});
    for (float o : s.outliers) {
      const float y = f.py(o, top);
      out.rects.push_back({{cx - 2, y - 2}, {cx + 2, y + 2}, g.colour});
    }
    out.labels.push_back({g.label, {cx, f.y1 + 6}, kText, 2, Anchor::kTopCentre});
  }
}

}  // namespace inbetween::render
