// Viewport input and gizmos (see viewport.hpp).
#include "app/studio/window/viewport.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

#include "app/studio/state/picking.hpp"
#include "app/studio/view/panes.hpp"
#include "app/studio/window/frame.hpp"

namespace inbetween::studio {

namespace {

constexpr float kPickRadiusCm = 6.0f;
constexpr float kRingRadiusCm = 16.0f;
constexpr float kRingHitPx = 7.0f;
constexpr float kArrowFramesShown = 20.0f;  // the arrow is the root's travel over this many frames
constexpr float kMinArrowPx = 56.0f;        // ... or longer, so its tip can be grabbed at slow velocities
constexpr float kMaxArrowFrames = 1e5f;
constexpr float kMaxArrowCm = 120.0f;
constexpr float kArrowTipHitPx = 10.0f;
constexpr int kRingSegments = 48;
constexpr float kClickSlopPx = 3.0f;

struct Ray {
  Eigen::Vector3f origin, direction;
};

Ray mouse_ray(const render::OrbitCamera& cam, const render::Viewport& vp, float mx, float my) {
  const glm::mat4 inv = glm::inverse(cam.projection(vp.aspect()) * cam.view());
  const float nx = 2.0f * (mx - static_cast<float>(vp.x)) / static_cast<float>(vp.width) - 1.0f;
  const float ny = 1.0f - 2.0f * (my - static_cast<float>(vp.y)) / static_cast<float>(vp.height);
  glm::vec4 a = inv * glm::vec4(nx, ny, -1, 1), b = inv * glm::vec4(nx, ny, 1, 1);
  a /= a.w, b /= b.w;
  const glm::vec3 d = glm::normalize(glm::vec3(b - a));
  return {{a.x, a.y, a.z}, {d.x, d.y, d.z}};
}

ImVec2 to_screen(const render::OrbitCamera& cam, const render::Viewport& vp, const Eigen::Vector3f& p, float scale) {
  const glm::vec3 s = render::project_to_pixels(cam, vp, {p.x(), p.y(), p.z()});
  return {s.x / scale, s.y / scale};
}

int pane_at(const std::vector<render::Viewport>& panes, float x, float y) {
  for (size_t i = 0; i < panes.size(); ++i) {
    const auto& v = panes[i];
    if (x >= v.x && x < v.x + v.width && y >= v.y && y < v.y + v.height) return static_cast<int>(i);
  }
  return -1;
}

Eigen::Vector3f axis_of(int a) { return a == 0 ? Eigen::Vector3f::UnitX() : a == 1 ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ(); }

bool ray_plane(const Ray& r, const Eigen::Vector3f& point, const Eigen::Vector3f& normal, Eigen::Vector3f& out) {
  const float d = r.direction.dot(normal);
  if (std::abs(d) < 1e-5f) return false;
  const float t = (point - r.origin).dot(normal) / d;
  if (t <= 0) return false;
  out = r.origin + t * r.direction;
  return true;
}

float segment_distance(ImVec2 p, ImVec2 a, ImVec2 b) {
  const float dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  float t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0f, 1.0f);
  const float ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return std::sqrt(ex * ex + ey * ey);
}

std::vector<ImVec2> ring_points(const render::OrbitCamera& cam, const render::Viewport& vp, const Eigen::Vector3f& c,
                                int axis, float scale) {
  const Eigen::Vector3f u = axis_of((axis + 1) % 3), w = axis_of((axis + 2) % 3);
  std::vector<ImVec2> pts;
  for (int i = 0; i <= kRingSegments; ++i) {
    const float a = 2.0f * 3.14159265f * static_cast<float>(i) / kRingSegments;
    pts.push_back(to_screen(cam, vp, c + kRingRadiusCm * (std::cos(a) * u + std::sin(a) * w), scale));
  }
  return pts;
}

// The gizmo shows on the selected joint of the selected key while that key's frame is shown
// (elsewhere the panes show another pose than the one it would edit), for joints that carry others.
bool gizmo_shown(const App& app) {
  const StudioState& s = app.state;
  const Selection& sel = s.selection;
  if (sel.joint < 0 || child_count(s.profile(), sel.joint) == 0) return false;
  const int key_frame = sel.key == KeyId::kFirst ? 0 : s.keys().frames - 1;
  return s.playback.frame == key_frame || app.drag.kind == ViewportDrag::Kind::kGizmo;
}

int ring_under_mouse(const App& app, const render::Viewport& vp, ImVec2 m, float scale) {
  const Selection& sel = app.state.selection;
  if (!gizmo_shown(app)) return -1;
  const Eigen::Vector3f c = joint_position(app.state.pose(sel.key), sel.joint);
  int best = -1;
  float best_d = kRingHitPx;
  for (int a = 0; a < 3; ++a) {
    const auto pts = ring_points(app.camera, vp, c, a, scale);
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      const float d = segment_distance(m, pts[i], pts[i + 1]);
      if (d < best_d) best_d = d, best = a;
    }
  }
  return best;
}

// How many frames of root travel the arrow shows in pane `vp`: kArrowFramesShown, or more when
// that would be shorter than kMinArrowPx on screen (real clips move 0.01–0.1 cm a frame).
float arrow_frames(const App& app, const render::Viewport& vp, float scale) {
  const Eigen::Vector3f root = joint_position(app.state.keys().first, 0);
  const Eigen::Vector3f v = app.state.keys().root_velocity;
  if (v.norm() < 1e-6f) return kArrowFramesShown;
  const ImVec2 a = to_screen(app.camera, vp, root, scale);
  auto length_px = [&](float frames) {
    const ImVec2 b = to_screen(app.camera, vp, root + frames * v, scale);
    return std::hypot(b.x - a.x, b.y - a.y);
  };
  // Grows in steps of 1.5 (so it ends between kMinArrowPx and 1.5 times that on screen), at most
  // kMaxArrowCm long in the scene: a velocity seen end-on stays short instead of reaching the camera.
  float frames = kArrowFramesShown;
  while (length_px(frames) < kMinArrowPx && frames * 1.5f * v.norm() <= kMaxArrowCm && frames < kMaxArrowFrames) frames *= 1.5f;
  return frames;
}

Eigen::Vector3f arrow_tip(const App& app, float frames) {
  return joint_position(app.state.keys().first, 0) + frames * app.state.keys().root_velocity;
}

}  // namespace

void handle_viewport_input(App& app) {
  ImGuiIO& io = ImGui::GetIO();
  const float scale = io.DisplayFramebufferScale.x;
  const float mx = io.MousePos.x * scale, my = io.MousePos.y * scale;
  const auto panes = app_pane_viewports(app);
  StudioState& s = app.state;
  const int frames = s.keys().frames;

  if (!io.WantCaptureKeyboard)
    for (const App::KeyPress& k : app.key_presses) {  // every press since the last frame
      if (k.key == GLFW_KEY_SPACE) s.playback.toggle(frames);
      if (k.key == GLFW_KEY_RIGHT) s.playback.step(+1, frames);
      if (k.key == GLFW_KEY_LEFT) s.playback.step(-1, frames);
      if (k.key == GLFW_KEY_ESCAPE) s.selection.joint = -1;
    }

  // A drag in progress keeps the mouse even over panels.
  if (app.drag.kind != ViewportDrag::Kind::kNone) {
    const render::Viewport& vp = panes[std::min<size_t>(app.drag.pane, panes.size() - 1)];
    // A press that stays within kClickSlopPx is a click (pick a joint), not an orbit.
    if (std::hypot(mx - app.drag.press_x, my - app.drag.press_y) > kClickSlopPx * scale) app.drag.moved = true;
    const ImVec2 d = app.drag.moved || app.drag.kind != ViewportDrag::Kind::kOrbit ? io.MouseDelta : ImVec2(0, 0);
    const Ray ray = mouse_ray(app.camera, vp, mx, my);
    switch (app.drag.kind) {
      case ViewportDrag::Kind::kOrbit:
        if (d.x != 0 || d.y != 0) app.camera.orbit(-d.x * 0.4f, d.y * 0.4f), app.camera_moved_by_user = true, app.reframe = false;
        break;
      case ViewportDrag::Kind::kPan:
        if (d.x != 0 || d.y != 0)
          app.camera.pan(d.x * scale, d.y * scale, static_cast<float>(vp.height)), app.camera_moved_by_user = true, app.reframe = false;
        break;
      case ViewportDrag::Kind::kGizmo: {
        const Selection sel = s.selection;
        const Eigen::Vector3f c = joint_position(s.pose(sel.key), sel.joint), n = axis_of(app.drag.axis);
        Eigen::Vector3f hit;
        if (ray_plane(ray, c, n, hit)) {
          const Eigen::Vector3f a = (app.drag.grab_cm - c).normalized(), b = (hit - c).normalized();
          const float angle = std::atan2(n.dot(a.cross(b)), a.dot(b));
          if (std::abs(angle) > 1e-4f) {
            s.rotate_joint(sel.key, sel.joint, Eigen::Quaternionf(Eigen::AngleAxisf(angle, n)));
            app.last_edit_time_s = ImGui::GetTime();
          }
          app.drag.grab_cm = hit;
        }
        break;
      }
      case ViewportDrag::Kind::kVelocity: {
        const Eigen::Vector3f root = joint_position(s.keys().first, 0);
        Eigen::Vector3f hit;
        if (intersect_horizontal_plane(ray.origin, ray.direction, root.y(), hit)) {
          Eigen::Vector3f v = (hit - root) / app.drag.arrow_frames;
          v.y() = s.keys().root_velocity.y();
          s.set_root_velocity(v);
          app.last_edit_time_s = ImGui::GetTime();
        }
        break;
      }
      case ViewportDrag::Kind::kNone: break;
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
        !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
      if (app.drag.kind == ViewportDrag::Kind::kOrbit && !app.drag.moved) {
        // A click without a drag: pick a joint of either key.
        int best_joint = -1;
        KeyId best_key = KeyId::kFirst;
        float best_dist = 1e30f;
        for (KeyId k : {KeyId::kFirst, KeyId::kLast}) {
          const int j = pick_joint(s.pose(k), ray.origin, ray.direction, kPickRadiusCm);
          if (j < 0) continue;
          const float dist = (joint_position(s.pose(k), j) - ray.origin).norm();
          if (dist < best_dist) best_dist = dist, best_joint = j, best_key = k;
        }
        s.selection = {best_key, best_joint};
        if (best_joint >= 0) {
          s.playback.playing = false;
          s.playback.frame = best_key == KeyId::kFirst ? 0 : frames - 1;
        }
      }
      if (app.drag.kind == ViewportDrag::Kind::kGizmo || app.drag.kind == ViewportDrag::Kind::kVelocity) s.end_drag();
      app.drag.kind = ViewportDrag::Kind::kNone;
    }
    return;
  }

  if (io.WantCaptureMouse) return;
  const int pane = pane_at(panes, mx, my);
  if (pane < 0) return;
  const render::Viewport& vp = panes[pane];
  if (io.MouseWheel != 0) app.camera.zoom(std::pow(0.9f, io.MouseWheel)), app.camera_moved_by_user = true, app.reframe = false;
  const bool left = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  const bool pan = ImGui::IsMouseClicked(ImGuiMouseButton_Right) || ImGui::IsMouseClicked(ImGuiMouseButton_Middle);
  if (!left && !pan) return;
  app.drag = {};
  app.drag.pane = pane;
  app.drag.press_x = mx, app.drag.press_y = my;
  if (pan) {
    app.drag.kind = ViewportDrag::Kind::kPan;
    return;
  }
  const ImVec2 m{mx / scale, my / scale};
  if (const int ring = ring_under_mouse(app, vp, m, scale); ring >= 0) {
    const Selection sel = s.selection;
    const Eigen::Vector3f c = joint_position(s.pose(sel.key), sel.joint);
    Eigen::Vector3f hit;
    if (ray_plane(mouse_ray(app.camera, vp, mx, my), c, axis_of(ring), hit)) {
      app.drag.kind = ViewportDrag::Kind::kGizmo, app.drag.axis = ring, app.drag.grab_cm = hit;
      s.begin_drag(std::string("rotate ") + s.profile().joint_names[sel.joint]);
      return;
    }
  }
  if (app.show_velocity_arrow) {
    const float frames_shown = arrow_frames(app, vp, scale);
    const ImVec2 tip = to_screen(app.camera, vp, arrow_tip(app, frames_shown), scale);
    if (std::hypot(tip.x - m.x, tip.y - m.y) < kArrowTipHitPx) {
      app.drag.kind = ViewportDrag::Kind::kVelocity;
      app.drag.arrow_frames = frames_shown;
      s.begin_drag("root velocity");
      return;
    }
  }
  app.drag.kind = ViewportDrag::Kind::kOrbit;
}

void draw_viewport_gizmos(App& app) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const float scale = ImGui::GetIO().DisplayFramebufferScale.x;
  const auto panes = app_pane_viewports(app);
  const StudioState& s = app.state;
  if (!panes.empty() && !app.options.report_state.empty()) {
    // For scripted tests: where the end key's joints and a point on each ring are in the first pane.
    const render::Viewport& vp = panes.front();
    for (int j = 0; j < s.profile().joint_count(); ++j) {
      const ImVec2 p = to_screen(app.camera, vp, joint_position(s.pose(s.selection.key), j), scale);
      app.controls.push_back({"joint." + s.profile().joint_names[j], {p.x, p.y, 0, 0}});
    }
    if (gizmo_shown(app)) {
      const Eigen::Vector3f c = joint_position(s.pose(s.selection.key), s.selection.joint);
      for (int a = 0; a < 3; ++a) {
        const auto pts = ring_points(app.camera, vp, c, a, scale);
        const ImVec2 p = pts[kRingSegments / 8];
        app.controls.push_back({std::string("ring.") + "xyz"[a], {p.x, p.y, 0, 0}});
      }
    }
  }
  const ImU32 ring_colour[3] = {IM_COL32(220, 50, 50, 255), IM_COL32(40, 170, 60, 255), IM_COL32(50, 90, 230, 255)};
  const ImVec2 m = ImGui::GetIO().MousePos;
  for (const auto& vp : panes) {
    dl->PushClipRect({vp.x / scale, vp.y / scale}, {(vp.x + vp.width) / scale, (vp.y + vp.height) / scale}, true);
    if (app.show_velocity_arrow) {
      const Eigen::Vector3f root = joint_position(s.keys().first, 0);
      const float frames_shown =
          app.drag.kind == ViewportDrag::Kind::kVelocity ? app.drag.arrow_frames : arrow_frames(app, vp, scale);
      const ImVec2 a = to_screen(app.camera, vp, root, scale), b = to_screen(app.camera, vp, arrow_tip(app, frames_shown), scale);
      const ImU32 c = IM_COL32(150, 60, 190, 255);  // purple: no method's colour (HERMITE is amber)
      dl->AddLine(a, b, c, 3.0f);
      const float dx = b.x - a.x, dy = b.y - a.y, len = std::max(1.0f, std::hypot(dx, dy));
      const ImVec2 u{dx / len, dy / len}, n{-u.y, u.x};
      dl->AddTriangleFilled(b, {b.x - 12 * u.x + 6 * n.x, b.y - 12 * u.y + 6 * n.y},
                            {b.x - 12 * u.x - 6 * n.x, b.y - 12 * u.y - 6 * n.y}, c);
      dl->AddCircle(b, 7.0f, c, 16, 2.0f);
      if (std::hypot(m.x - b.x, m.y - b.y) < kArrowTipHitPx || app.drag.kind == ViewportDrag::Kind::kVelocity) {
        char text[80];
        std::snprintf(text, sizeof text, "g2 %.2f cm/frame (arrow: %.0f frames)", s.keys().root_velocity.norm(), frames_shown);
        dl->AddText({b.x + 10, b.y + 4}, c, text);
      }
    }
    const int key_frame = s.selection.key == KeyId::kFirst ? 0 : s.keys().frames - 1;
    if (s.selection.joint >= 0 && (s.playback.frame == key_frame || app.drag.kind == ViewportDrag::Kind::kGizmo)) {
      const Eigen::Vector3f c = joint_position(s.pose(s.selection.key), s.selection.joint);
      if (gizmo_shown(app)) {
        const int hot = app.drag.kind == ViewportDrag::Kind::kGizmo ? app.drag.axis : ring_under_mouse(app, vp, m, scale);
        for (int a = 0; a < 3; ++a) {
          const auto pts = ring_points(app.camera, vp, c, a, scale);
          dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), ring_colour[a], 0, a == hot ? 4.0f : 2.0f);
        }
      }
      const ImVec2 p = to_screen(app.camera, vp, c, scale);
      dl->AddCircleFilled(p, 5.0f, IM_COL32(255, 200, 0, 255));
      std::string label = s.profile().joint_names[s.selection.joint];
      if (child_count(s.profile(), s.selection.joint) == 0) label += " (end joint: turn its parent)";
      dl->AddText({p.x + 8, p.y - 18}, IM_COL32(30, 30, 30, 255), label.c_str());
    }
    dl->PopClipRect();
  }
}

}  // namespace inbetween::studio
