// Ray picking of joints (click a joint in the viewport to select it): the nearest joint sphere
// hit by a ray in world space (cm). Pure geometry; the window turns the mouse into the ray.
// Not for: camera maths (render/camera.hpp).
#pragma once
#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI

#include "app/studio/state/pose_edit.hpp"

namespace inbetween::studio {

// Index of the joint whose sphere of `radius_cm` the ray (origin, unit direction) enters first,
// or -1. Spheres behind the origin are ignored.
int pick_joint(const KeyPose& pose, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
               float radius_cm);

// Where the ray meets the horizontal plane y = height_cm, or false when it runs parallel/away.
bool intersect_horizontal_plane(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float height_cm,
                                Eigen::Vector3f& out_point);

}  // namespace inbetween::studio
