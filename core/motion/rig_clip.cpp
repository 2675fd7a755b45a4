// Reading a clip of any rig (see rig_clip.hpp).
#include "core/motion/rig_clip.hpp"

#include <algorithm>
#include <cmath>

#include "core/motion/bvh.hpp"

namespace inbetween {

Result<RigClip> remap_rig_clip(RigClip rig, const JointProfile& profile, const RigClipOptions& options) {
  rig.mapping = map_rig(rig.clip, profile, cmu_aclstm_22_aliases(), options.user);
  rig.retarget.reset();
  if (auto u = length_unit_named(options.units); !options.units.empty() && !u) return Error{"units: " + u.message()};
  if (auto x = up_axis_named(options.up); !options.up.empty() && !x) return Error{"up axis: " + x.message()};
  auto space = rig_space(rig.clip, rig.positions, profile, rig.mapping, options.units, options.up);
  if (!space) return Error{rig.clip.source + ": " + space.message()};
  rig.space = *space;
  if (rig.mapping.usable()) {
    // A mapped rig without height (every joint at one point) cannot be scaled: the model cannot
    // use it, but it still loads and is described.
    if (auto r = make_retarget(rig.clip, profile, rig.mapping, rig.space))
      rig.retarget = std::move(*r);
    else
      rig.mapping.problems.push_back(r.message());
  }
  return rig;
}

Result<RigClip> read_rig_clip(const std::filesystem::path& path, const JointProfile& profile,
                              const RigClipOptions& options) {
  RigClip rig;
  auto clip = read_bvh(path, &rig.warnings);
  if (!clip) return clip.error();
  rig.clip = std::move(*clip);
  rig.positions = forward_kinematics(rig.clip);
  return remap_rig_clip(std::move(rig), profile, options);
}

namespace {

// Whether the model's view of `rig` at `fps` is resampled: only a usable rig at another rate
// (relative difference above 1e-3, so a model of 120.00004 fps keeps a 120 fps clip's frames).
bool resampled_at(const RigClip& rig, double fps) {
  return rig.retarget && fps > 0 && std::abs(rig.clip.fps() - fps) > 1e-3 * fps;
}

}  // namespace

MotionClip model_view(const RigClip& rig, double fps) {
  MotionClip out;
  out.source = rig.clip.source;
  out.fps = rig.clip.fps();
  out.positions = to_model(*rig.retarget, rig.positions);
  if (resampled_at(rig, fps)) out = resample(out, fps);
  return out;
}

JointPositions display_positions(const RigClip& rig, const JointPositions& file_positions) {
  Eigen::Matrix3f m;
  if (rig.retarget) {
    m = rig.retarget->scale * rig.retarget->axes;
  } else {
    m = static_cast<float>(rig.space.unit.cm) * to_y_up(rig.space.up);
  }
  JointPositions out(file_positions.rows(), file_positions.cols());
  for (Eigen::Index j = 0; j + 2 < file_positions.cols(); j += 3)
    out.middleCols(j, 3) = file_positions.middleCols(j, 3) * m.transpose();
  return out;
}

std::vector<int> drawn_parents(const Skeleton& s, const JointPositions& positions, double cm_per_unit) {
  std::vector<int> parents;
  for (const Joint& j : s.joints) parents.push_back(j.parent);
  if (s.joints.empty() || positions.rows() < 2) return parents;
  const Eigen::MatrixXf root = positions.leftCols(3);
  const bool still = ((root.rowwise() - root.row(0)).rowwise().norm().maxCoeff() * cm_per_unit) < 1e-3;
  if (!still) return parents;
  for (size_t k = 1; k < s.joints.size(); ++k) {
    if (s.joints[k].parent != 0) continue;
    const Eigen::VectorXf d = (positions.middleCols(3 * static_cast<Eigen::Index>(k), 3) - root).rowwise().norm();
    if ((d.maxCoeff() - d.minCoeff()) * cm_per_unit > kReferenceTravelCm) parents[k] = -1;
  }
  return parents;
}

int clip_frame_of(const RigClip& rig, int frame, double model_fps) {
  // The model's view keeps the file's frames at the model's own rate and for a rig it cannot use
  // (nothing is resampled); else it is resampled to the model's rate (model_view).
  const double f = resampled_at(rig, model_fps) ? frame * rig.clip.fps() / model_fps : frame;
  return std::clamp(static_cast<int>(std::lround(f)), 0, std::max(0, rig.clip.frame_count() - 1));
}

}  // namespace inbetween
