// Reading a clip of any rig with the rig flags (see rig_input.hpp).
#include "app/cli/rig_input.hpp"

#include <cassert>

namespace inbetween::cli {

Result<RigInput> read_rig_input(const std::string& path, const JointProfile& profile, const Args& a) {
  std::optional<UserMapping> user;
  if (auto m = a.get("--mapping")) {
    auto u = read_user_mapping(*m);
    if (!u) return Error{"flag --mapping: " + u.message()};
    user = std::move(*u);
  }
  RigClipOptions o;
  o.user = user ? &*user : nullptr;
  o.units = a.get_or("--units", "");
  o.up = a.get_or("--up", "");
  if (auto u = length_unit_named(o.units); !o.units.empty() && !u) return Error{"flag --units: " + u.message()};
  if (auto x = up_axis_named(o.up); !o.up.empty() && !x) return Error{"flag --up: " + x.message()};
  return read_rig_clip(path, profile, o);
}

MotionClip profile_clip(const RigInput& in) {
  assert(in.mapping.by_name());
  MotionClip m;
  m.source = in.clip.source;
  m.fps = in.clip.fps();
  m.positions = select_joints(in.positions, ProfileMapping{in.mapping.skeleton_joint});
  return m;
}

}  // namespace inbetween::cli
