// Reading a clip of any rig with the rig flags (see rig_input.hpp).
#include "app/cli/rig_input.hpp"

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
  auto space = rig_space(in.clip, in.positions, profile, in.mapping, units, up);
  if (!space) return Error{std::string(a.has("--units") && !length_unit_named(units) ? "flag --units: " : "flag --up: ") +
                           space.message()};
  in.space = *space;
  return in;
}

}  // namespace inbetween::cli
