// Orbit camera maths (see camera.hpp).
#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace inbetween::render {

namespace {
constexpr float kMaxPitchDeg = 89.0f;
constexpr float kMinDistanceCm = 10.0f;
constexpr float kMaxDistanceCm = 10000.0f;
}  // namespace

glm::vec3 OrbitCamera::forward() const {
  const float yaw = glm::radians(yaw_deg), pitch = glm::radians(pitch_deg);
  // Eye direction from the target: yaw 0 → +Z, pitch > 0 → above.
  const glm::vec3 to_eye(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
  return -to_eye;
}

glm::vec3 OrbitCamera::eye_cm() const { return target_cm - distance_cm * forward(); }

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye_cm(), target_cm, glm::vec3(0, 1, 0)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  return glm::perspective(glm::radians(fov_y_deg), aspect, near_cm(), far_cm());
}

void OrbitCamera::orbit(float dyaw_deg, float dpitch_deg) {
  yaw_deg = std::fmod(yaw_deg + dyaw_deg, 360.0f);
  pitch_deg = std::clamp(pitch_deg + dpitch_deg, -kMaxPitchDeg, kMaxPitchDeg);
}

void OrbitCamera::pan(float dx_px, float dy_px, float viewport_height_px) {
  if (viewport_height_px <= 0) return;
  const float cm_per_px = 2.0f * distance_cm * std::tan(glm::radians(fov_y_deg) * 0.5f) / viewport_height_px;
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, f);
  target_cm += (-dx_px * right + dy_px * up) * cm_per_px;
}

void OrbitCamera::zoom(float factor) {
  if (!(factor > 0)) return;
  distance_cm = std::clamp(distance_cm * factor, kMinDistanceCm, kMaxDistanceCm);
}

void frame_points(OrbitCamera& camera, std::span<const glm::vec3> points_cm, float aspect, float margin_cm) {
  if (points_cm.empty()) return;
  glm::vec3 lo(points_cm[0]), hi(points_cm[0]);
  for (const auto& p : points_cm) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  camera.target_cm = 0.5f * (lo + hi);
  const glm::vec3 f = camera.forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, f);
  const float tan_v = std::tan(glm::radians(camera.fov_y_deg) * 0.5f);
  const float tan_h = tan_v * aspect;
  // A point q (relative to the target) at eye distance d sits at depth d + q·f; it is inside
  // the frustum when |q·right| + margin <= (d + q·f - margin) tan_h, and likewise for up.
  float distance = kMinDistanceCm;
  for (const auto& p : points_cm) {
    const glm::vec3 q = p - camera.target_cm;
    const float depth = glm::dot(q, f);
    distance = std::max(distance, (std::abs(glm::dot(q, right)) + margin_cm) / tan_h - depth + margin_cm);
    distance = std::max(distance, (std::abs(glm::dot(q, up)) + margin_cm) / tan_v - depth + margin_cm);
  }
  camera.distance_cm = std::min(distance, kMaxDistanceCm);
}

glm::vec3 project_to_pixels(const OrbitCamera& camera, const Viewport& viewport, const glm::vec3& point_cm) {
  const glm::vec4 clip = camera.projection(viewport.aspect()) * camera.view() * glm::vec4(point_cm, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {viewport.x + (ndc.x * 0.5f + 0.5f) * viewport.width,
          viewport.y + (0.5f - ndc.y * 0.5f) * viewport.height,
          ndc.z * 0.5f + 0.5f};
}

}  // namespace inbetween::render
