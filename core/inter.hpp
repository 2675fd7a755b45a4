// INTER (paper §1, §6): linear interpolation of global joint positions between x_1 and x_f.
// Not for: ARTN or ARTN+ (core/nn, core/artn_plus).
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI

#include "core/motion/kinematics.hpp"

namespace inbetween {

// frames ≥ 2 rows: row 0 = first, row frames − 1 = last, rows between on the straight line.
// first/last: one frame, (1, 3J) in cm.
JointPositions interpolate_linear(const Eigen::Ref<const Eigen::RowVectorXf>& first,
                                  const Eigen::Ref<const Eigen::RowVectorXf>& last, int frames);

}  // namespace inbetween
