// Forward kinematics: BVH channels -> global joint positions in centimetres (Y up).
// One linear loop over parent-before-child joints per frame: global[i] = global[parent[i]] * local[i].
// Not for: joint selection (profile.hpp) or features (features.hpp).
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <Eigen/Geometry>

#include "core/motion/skeleton.hpp"

namespace inbetween {

// Global joint positions: (frames, 3 * joints), row t = [x0 y0 z0 x1 y1 z1 ...] in cm, Y up.
using JointPositions = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Local rotation of joint `j` at the given frame from its rotation channels (degrees),
// composed in channel order: R = R(c1) * R(c2) * R(c3), the BVH convention.
Eigen::Matrix3d joint_rotation(const Joint& j, const double* frame_channels);

// Local translation: OFFSET, each axis that has a position channel replaced by the channel's
// value (Xposition sets x, ...); axes without one keep OFFSET's.
Eigen::Vector3d joint_translation(const Joint& j, const double* frame_channels);

// Global positions of every joint (End Sites included) for every frame of the clip.
JointPositions forward_kinematics(const Clip& clip);

// Global positions of every joint for one frame.
void forward_kinematics_frame(const Skeleton& s, const double* frame_channels,
                              float* out_positions /* 3 * joints */);

}  // namespace inbetween
