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

MotionClip model_view(const RigClip& rig, double fps) {
  MotionClip out;
  out.source = rig.clip.source;
  out.fps = rig.clip.fps();
  out.positions = to_model(*rig.retarget, rig.positions);
  if (fps > 0 && !rig.retarget->own_rig && std::abs(out.fps - fps) > 1e-6) out = resample(out, fps);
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

int clip_frame_of(const RigClip& rig, int frame, double model_fps) {
  // The model's view keeps the file's frames for its own rig (model_view) and for a rig it cannot
  // use (nothing is resampled); else it is resampled to the model's rate.
  const bool same_rate = !rig.retarget || rig.retarget->own_rig || !(model_fps > 0);
  const double f = same_rate ? frame : frame * rig.clip.fps() / model_fps;
  return std::clamp(static_cast<int>(std::lround(f)), 0, std::max(0, rig.clip.frame_count() - 1));
}

}  // namespace inbetween
