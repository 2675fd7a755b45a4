// The units and axes of a clip from another exporter, and how big its body is: what `info`
// reports and what retargeting (retarget.hpp) converts. BVH declares neither units nor an up
// axis, so both are guesses from the skeleton and its motion, which the user can override.
// Not for: which joint is which (rig_mapping.hpp).
#pragma once

#include "core/eigen.hpp"  // Eigen/Core, configured for the library's ABI
#include <string>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "core/motion/profile.hpp"
#include "core/result.hpp"
#include "core/motion/rig_mapping.hpp"
#include "core/motion/skeleton.hpp"

namespace inbetween {

struct LengthUnit {
  const char* name;  // "cm", "m", "mm", "dm", "in", "cmu-asf"
  double cm;         // centimetres per unit (CMU's ASF unit is 1/0.45 inch)
};
const std::vector<LengthUnit>& length_units();
Result<LengthUnit> length_unit_named(const std::string& name);  // errors list the names

// The up axis of a file: +Y (BVH's usual), −Y, +Z (Blender, 3ds Max), −Z.
struct UpAxis {
  int axis = 1;  // 1 = Y, 2 = Z
  int sign = 1;
  std::string name() const;  // "Y", "-Y", "Z", "-Z"
};
Result<UpAxis> up_axis_named(const std::string& name);
// Rotation taking file axes to Y up (a proper rotation: +Z up → (x, z, −y)).
Eigen::Matrix3f to_y_up(const UpAxis& up);

// A standing body's height, in the skeleton's own units, measured along its bones so that any
// rest pose gives the same: the chain from the head down to the hip plus the longer chain from
// the hip down to a toe tip (head-to-sole height without the skull above the head joint). The
// model's profile measures 169 cm this way. 0 when the mapping lacks those joints.
double chain_height(const Skeleton& s, const JointProfile& p, const RigMapping& m);
double chain_height(const JointProfile& p);  // the profile's own (rest offsets, cm)
// Without a mapping: the longest path between two leaves of the hierarchy along the bones (a
// hand to a foot, about 1.25 × the standing height), divided by 1.25.
double leaf_span_height(const Skeleton& s);

// A typical adult's height, the reference the unit guess compares with.
inline constexpr double kTypicalHeightCm = 170.0;
// The unit that makes `height` (file units) closest to kTypicalHeightCm on a log scale.
LengthUnit guess_unit(double height);

// The up axis from the motion: the mean over (up to 200 evenly spread) frames of head − hip
// from FK, or, without a mapping, the axis (Y or Z) of the larger extent of frame 0's pose.
UpAxis guess_up(const Clip& clip, const JointPositions& positions, const RigMapping* m, const JointProfile* p);

// What `info` and the retargeting use: the unit and up axis (guessed or given) and the height.
struct RigSpace {
  LengthUnit unit = {"cm", 1.0};
  bool unit_guessed = true;
  UpAxis up;
  bool up_guessed = true;
  double height = 0;  // file units (chain_height, or leaf_span_height without a mapping)
};
// `unit` / `up`: "" = guess.
Result<RigSpace> rig_space(const Clip& clip, const JointPositions& positions, const JointProfile& p,
                           const RigMapping& m, const std::string& unit = "", const std::string& up = "");

}  // namespace inbetween
