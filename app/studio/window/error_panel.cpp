// The Errors panel: per-frame error curves of INTER, HERMITE, ARTN and ARTN+ against the ground
// truth (the paper's Figures 5-6), the ARTN+ index dashed, the timeline cursor, click to scrub;
// each method's Eq. 1 total beside it (see panels.hpp).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/window/panel_parts.hpp"
#include "app/studio/window/panels.hpp"
#include "app/studio/window/plot_drawlist.hpp"
#include "render/methods.hpp"
#include "render/plot.hpp"

namespace inbetween::studio {

void draw_error_panel(App& app) {
  StudioState& s = app.state;
  ImVec2 size;
  const bool open = begin_docked(kErrors, app.layout.errors, size, ImGuiWindowFlags_NoScrollbar);
  if (std::abs(size.y - app.layout.errors.height) > 0.5f) app.dock.errors_height = size.y;
  note_window(app, kErrors);
  if (!open) return ImGui::End();
  // Left column: the space and each method's Eq. 1 total.
  ImGui::BeginGroup();
  int space = static_cast<int>(s.view.error_space);
  const char* spaces[] = {space_name(ErrorSpace::kFeatures), space_name(ErrorSpace::kGlobal), space_name(ErrorSpace::kNormalized)};
  float widest = 0;
  for (const char* name : spaces) widest = std::max(widest, ImGui::CalcTextSize(name).x);
  ImGui::SetNextItemWidth(widest + ImGui::GetFrameHeight() + 2 * ImGui::GetStyle().FramePadding.x);
  if (ImGui::Combo("##space", &space, spaces, 3)) s.view.error_space = static_cast<ErrorSpace>(space);
  note_control(app, "errors.space");
  ImGui::TextUnformatted("Eq. 1 error");
  if (app.curves) {
    // Motion quality of the current transition (docs/metrics.md "Motion quality"), on hover.
    ImGui::SameLine();
    ImGui::TextDisabled("(?) more");
    note_control(app, "errors.quality");
    if (ImGui::IsItemHovered()) {
      const ErrorCurves& c = *app.curves;
      std::string text = "Motion quality of this transition (docs/metrics.md)\n"
                         "          at x_1   at x_f   switch   skate    bones    jerk\n"
                         "          cm/fr    cm/fr    cm/fr    cm/fr    cm       cm/fr3\n";
      char line[160];
      for (int m = 0; m <= kCurveMethods; ++m) {
        const std::string name = m < kCurveMethods ? std::string(method_name(kCurveMethodIds[m])) : "truth";
        char start[16] = "      -", end[16] = "      -";
        if (c.has_key_dv && m < kCurveMethods) {
          std::snprintf(start, sizeof start, "%7.3f", c.start_dv[m]);
          std::snprintf(end, sizeof end, "%7.3f", c.end_dv[m]);
        }
        std::snprintf(line, sizeof line, "%-8s %s  %s  %7.3f  %7.3f  %7.3f  %7.3f\n", name.c_str(), start, end, c.switch_dv[m],
                      c.skate_cm[m], c.bone_cm[m], c.jerk[m]);
        text += line;
      }
      if (c.has_key_dv) {
        std::snprintf(line, sizeof line, "the clip's own velocity change: %.3f cm/frame (95th percentile)\n", c.clip_dv_p95);
        text += line;
      }
      text += "at x_1, x_f: velocity change against the clip's frames outside the span;\n"
              "switch: at the ARTN+ index; skate: foot travel while the ground truth's foot is planted";
      ImGui::SetTooltip("%s", text.c_str());
    }
  }
  for (int m = 0; m < kCurveMethods; ++m) {
    const Method id = kCurveMethodIds[m];
    const std::string name(method_name(id));
    if (app.curves) {
      ImGui::TextColored(colour_of(id), "%-7s %8.3f", name.c_str(), app.curves->eq1[m]);
      // Beside the error, what an animator sees: the jump at the keys (the larger of the two, over the
      // clip's own 95th percentile; > 1 = a visible jump) and the foot skate.
      const ErrorCurves& c = *app.curves;
      if (c.has_key_dv && c.clip_dv_p95 > 0) {
        ImGui::SameLine();
        const float jump = std::max(c.start_dv[m], c.end_dv[m]) / c.clip_dv_p95;
        ImGui::TextColored(jump > 1 ? ImVec4(0.75f, 0.2f, 0.1f, 1) : ImVec4(0.35f, 0.35f, 0.35f, 1), "jump %.1f", jump);
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("Velocity change at the keys over the clip's own 95th percentile (%.2f and %.2f over %.2f cm/frame);\n"
                            "above 1 the spliced motion jumps at a key",
                            c.start_dv[m], c.end_dv[m], c.clip_dv_p95);
      }
      if (c.skate_cm[kCurveMethods] >= 0 && s.model()) {
        ImGui::SameLine();
        ImGui::TextDisabled("skate %.2f", c.skate_cm[m]);
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("Foot travel while the ground truth's foot is planted, cm per planted frame (the capture's own: %.2f)",
                            c.skate_cm[kCurveMethods]);
      }
    } else {
      ImGui::TextColored(colour_of(id), "%-7s        -", name.c_str());
    }
  }
  if (app.curves) ImGui::TextDisabled("ARTN+ index %d (dashed)", app.curves->index);
  if (s.view.error_space == ErrorSpace::kNormalized) {
    ImGui::TextDisabled("(?) frames 1 and f");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("The features hold the root's velocity g_t = root(t+1) - root(t). INTER matches the keys'\n"
                        "positions at frames 1 and f but not the clip's velocity there, so its error is not 0\n"
                        "at the ends. In cm that difference is a few hundredths; in z-scores it is divided by\n"
                        "the velocity's small spread over the training set, so it shows.");
  }
  ImGui::EndGroup();
  ImGui::SameLine();
  // The plot: click or drag to scrub.
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  ImGui::InvisibleButton("plot", {std::max(avail.x, 50.0f), std::max(avail.y, 40.0f)});
  note_control(app, "errors.plot");
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p1{p0.x + std::max(avail.x, 50.0f), p0.y + std::max(avail.y, 40.0f)};
  app.error_plot = {static_cast<int>(p0.x), static_cast<int>(p0.y), static_cast<int>(p1.x - p0.x), static_cast<int>(p1.y - p0.y)};
  dl->AddRectFilled(p0, p1, IM_COL32(250, 250, 248, 255));
  dl->AddRect(p0, p1, IM_COL32(160, 160, 160, 255));
  const int frames = s.keys().frames;
  // The plot model of the eval figures (render/plot.hpp), with a compact frame and no legend
  // (the column on the left names the methods), drawn by ImGui's draw list.
  render::LinePlot plot;
  plot.margins = {44, 8, 8, 34};
  plot.legend = false;
  plot.x_label = "frame, " + std::string(space_name(s.view.error_space));
  plot.cursor_x = static_cast<float>(s.playback.frame + 1);
  const render::PlotRect area{p0.x, p0.y, p1.x - p0.x, p1.y - p0.y};
  if (!app.curves) {
    const bool partial = s.keys().clip >= 0 && !s.clips()[s.keys().clip].model_can_use();
    const std::string why = partial ? std::string("No error curves: the model cannot use this rig (see Clips), so there is no "
                                                  "ground truth in the model's features.")
                            : s.ground_truth_missing_reason().empty()
                                ? std::string(app.result ? "Comparing with the ground truth..." : "Generating...")
                                : s.ground_truth_missing_reason();
    dl->PushClipRect(p0, p1, true);
    dl->AddText(nullptr, 0, {p0.x + 12, p0.y + 12}, IM_COL32(90, 90, 90, 255), why.c_str(), nullptr, p1.x - p0.x - 24);
    dl->PopClipRect();
  } else {
    const ErrorCurves& c = *app.curves;
    plot.dashed_x = c.index;
    plot.dashed_colour = render::method_colour(Method::kArtnPlus);  // the index belongs to ARTN+
    plot.y_max = c.max_error > 0 ? c.max_error * 1.1f : 1.0f;
    for (int m = 0; m < kCurveMethods; ++m) {
      render::Series series{method_name(kCurveMethodIds[m]),
                            std::vector<float>(c.per_frame[m].data(), c.per_frame[m].data() + c.per_frame[m].size()),
                            render::method_colour(kCurveMethodIds[m])};
      // ARTN+ is ARTN up to the index: drawn wide and light underneath so both stay visible.
      if (m == kArtnPlusCurve) series.colour.a = 0.55f, series.width_px = 5.0f, series.underlay = true;
      // SLERP often lies within a line's width of INTER (both lerp the root; on short spans the
      // rotations' arcs are small): drawn the same way, so INTER stays visible over it.
      if (kCurveMethodIds[m] == Method::kSlerp) series.colour.a = 0.55f, series.width_px = 5.0f, series.underlay = true;
      plot.series.push_back(std::move(series));
    }
    render::Overlay overlay;
    render::add_line_plot(plot, area, overlay);
    draw_overlay(dl, overlay, p0, p1);
  }
  // Click or drag on the plot: the frame under the pointer (1-based x of the plot).
  if (ImGui::IsItemActive() && frames > 1) {
    if (plot.series.empty()) plot.series.push_back({"", std::vector<float>(static_cast<size_t>(frames), 0.0f)});
    const float x = render::line_plot_x_at(plot, area, ImGui::GetIO().MousePos.x);
    s.playback.frame = std::clamp(static_cast<int>(std::lround(x)) - 1, 0, frames - 1);
    s.playback.playing = false;
  }
  ImGui::End();
}

}  // namespace inbetween::studio
