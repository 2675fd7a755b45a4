// Reading a clip of any rig with the rig flags (see rig_input.hpp).
#include "app/cli/rig_input.hpp"

#include <cstdio>

#include <cassert>

#include "core/bvh.hpp"

namespace inbetween::cli {

Result<RigInput> read_rig_input(const std::string& path, const JointProfile& profile, const Args& a) {
  RigInput in;
  auto clip = read_bvh(path, &in.warnings);
  if (!clip) return clip.error();
  in.clip = std::move(*clip);
  in.positions = forward_kinematics(in.clip);
  std::optional<UserMapping> user;
  if (auto m = a.get("--mapping")) {
    auto u = read_user_mapping(*m);
    if (!u) return Error{"flag --mapping: " + u.message()};
    user = std::move(*u);
  }
  in.mapping = map_rig(in.clip, profile, cmu_aclstm_22_aliases(), user ? &*user : nullptr);
  const std::string units = a.get_or("--units", ""), up = a.get_or("--up", "");
  if (auto u = length_unit_named(units); !units.empty() && !u) return Error{"flag --units: " + u.message()};
  if (auto x = up_axis_named(up); !up.empty() && !x) return Error{"flag --up: " + x.message()};
  auto space = rig_space(in.clip, in.positions, profile, in.mapping, units, up);
  if (!space) return space.error();
  in.space = *space;
  return in;
}

MotionClip profile_clip(const RigInput& in) {
  assert(in.mapping.by_name());
  MotionClip m;
  m.source = in.clip.source;
  m.fps = in.clip.fps();
  m.positions = select_joints(in.positions, ProfileMapping{in.mapping.skeleton_joint});
  return m;
}

std::string joint_positions_csv(const Skeleton& s, const JointPositions& positions, int first_frame) {
  std::string csv = "frame";
  for (const Joint& j : s.joints) csv += "," + j.name + "_x," + j.name + "_y," + j.name + "_z";
  csv += "\n";
  char buf[32];
  for (Eigen::Index r = 0; r < positions.rows(); ++r) {
    csv += std::to_string(first_frame + r);
    for (Eigen::Index c = 0; c < positions.cols(); ++c) {
      std::snprintf(buf, sizeof buf, ",%.6g", positions(r, c));
      csv += buf;
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace inbetween::cli
