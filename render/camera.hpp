// Orbit/pan/zoom camera around a target point (GLM, cm, Y up) and the projection helpers the
// tests use to know where a joint must land. No GL here. Not for: input handling (app/).
#pragma once

#include <glm/glm.hpp>
#include <span>

namespace inbetween::render {

// A rectangle of the framebuffer in pixels, origin at the TOP-left (image convention).
struct Viewport {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  float aspect() const { return height > 0 ? static_cast<float>(width) / static_cast<float>(height) : 1.0f; }
};

struct OrbitCamera {
  glm::vec3 target_cm{0.0f, 90.0f, 0.0f};  // the point orbited and looked at
  float yaw_deg = 30.0f;     // about +Y; 0 puts the eye on +Z looking towards -Z
  float pitch_deg = 12.0f;   // eye elevation above the target's horizontal plane, |pitch| < 89
  float distance_cm = 450.0f;
  float fov_y_deg = 30.0f;   // vertical field of view

  glm::vec3 eye_cm() const;
  glm::vec3 forward() const;  // unit vector from eye to target
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;  // near/far follow distance_cm
  float near_cm() const { return distance_cm * 0.02f; }
  float far_cm() const { return distance_cm * 20.0f + 2000.0f; }

  // Interaction (the app maps mouse deltas onto these).
  void orbit(float dyaw_deg, float dpitch_deg);
  // Moves the target in the view plane by a drag of (dx, dy) pixels (y down) in a viewport of
  // `viewport_height_px`, so the point under the cursor follows it.
  void pan(float dx_px, float dy_px, float viewport_height_px);
  // distance *= factor (factor < 1 zooms in), clamped to [10 cm, 100 m].
  void zoom(float factor);
};

// Keeps yaw/pitch/fov, moves target and distance so every point, padded by `margin_cm`,
// is inside a viewport of this aspect. No-op for an empty span.
void frame_points(OrbitCamera& camera, std::span<const glm::vec3> points_cm, float aspect, float margin_cm);

// Where a world point lands: x, y in framebuffer pixels (origin top-left, pixel centres at .5),
// z = window depth in [0, 1]. Same matrices as the renderer.
glm::vec3 project_to_pixels(const OrbitCamera& camera, const Viewport& viewport, const glm::vec3& point_cm);

}  // namespace inbetween::render
