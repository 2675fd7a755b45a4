// What the studio's panel files share (see panel_parts.hpp).
#include "app/studio/window/panel_parts.hpp"

#include <algorithm>
#include <cctype>

#include "render/methods.hpp"

namespace inbetween::studio {

ImVec4 colour_of(Method m) {
  const glm::vec4 c = render::method_colour(m);
  return {c.r, c.g, c.b, c.a};
}

void undoable_item(StudioState& s, const char* label) {
  if (ImGui::IsItemActivated()) s.begin_drag(label);
  if (ImGui::IsItemDeactivated()) s.end_drag();
}

bool begin_docked(const char* name, const PanelRect& r, ImVec2& size_after, ImGuiWindowFlags extra) {
  ImGui::SetNextWindowPos({r.x, r.y}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({r.width, r.height}, ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings | extra;
  const bool open = ImGui::Begin(name, nullptr, flags);
  size_after = ImGui::GetWindowSize();
  return open;
}

void note_window(App& app, const char* name) {
  if (app.options.report_state.empty()) return;
  const ImVec2 p = ImGui::GetWindowPos(), z = ImGui::GetWindowSize();
  app.controls.push_back({std::string("window.") + name, {p.x, p.y, z.x, z.y}});
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string fit_to_width(const std::string& text, float room) {
  if (ImGui::CalcTextSize(text.c_str()).x <= room) return text;
  // Bisection over byte lengths, then back to a character boundary (UTF-8 continuation bytes
  // are 10xxxxxx).
  size_t lo = 0, hi = text.size();
  while (lo < hi) {
    const size_t mid = (lo + hi + 1) / 2;
    if (ImGui::CalcTextSize((text.substr(0, mid) + "...").c_str()).x <= room) lo = mid;
    else hi = mid - 1;
  }
  while (lo > 0 && (static_cast<unsigned char>(text[lo]) & 0xC0) == 0x80) --lo;
  return text.substr(0, lo) + "...";
}

bool fitted_text(const std::string& text, float room, const ImVec4* colour) {
  if (room < 0) room = ImGui::GetContentRegionAvail().x;
  const std::string shown = fit_to_width(text, room);
  if (colour) ImGui::PushStyleColor(ImGuiCol_Text, *colour);
  ImGui::TextUnformatted(shown.c_str());
  if (colour) ImGui::PopStyleColor();
  const bool cut = shown != text;
  if (cut && ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
  return cut;
}

}  // namespace inbetween::studio
