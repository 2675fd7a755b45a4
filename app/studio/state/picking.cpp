// Ray-sphere and ray-plane tests for viewport picking (see picking.hpp).
#include "app/studio/state/picking.hpp"

#include <cmath>
#include <limits>

namespace inbetween::studio {

int pick_joint(const KeyPose& pose, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
               float radius_cm) {
  int best = -1;
  float best_t = std::numeric_limits<float>::infinity();
  for (Eigen::Index j = 0; j < pose.size() / 3; ++j) {
    const Eigen::Vector3f c = joint_position(pose, static_cast<int>(j));
    const Eigen::Vector3f oc = c - origin;
    const float along = oc.dot(direction);
    const float d2 = oc.squaredNorm() - along * along;  // squared distance of the centre to the ray
    if (along <= 0 || d2 > radius_cm * radius_cm) continue;
    const float t = along - std::sqrt(radius_cm * radius_cm - d2);
    if (t < best_t) best_t = t, best = static_cast<int>(j);
  }
  return best;
}

bool intersect_horizontal_plane(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float height_cm,
                                Eigen::Vector3f& out_point) {
  if (std::abs(direction.y()) < 1e-6f) return false;
  const float t = (height_cm - origin.y()) / direction.y();
  if (t <= 0) return false;
  out_point = origin + t * direction;
  return true;
}

}  // namespace inbetween::studio
