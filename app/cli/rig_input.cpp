// Reading a clip of any rig with the rig flags (see rig_input.hpp).
#include "app/cli/rig_input.hpp"

#include "core/data/any_rig_clips.hpp"

#include <cassert>
#include <cstdio>
#include <unistd.h>
#include <optional>

namespace inbetween::cli {

RigFlags::RigFlags(FlagSet& set) {
  set.text("--mapping", mapping, "M.json",
           "profile joint → file joint, for what the automatic mapping gets wrong "
           "({\"profile\": \"cmu-aclstm-22\", \"joints\": {\"rShldr\": \"R_UpperArm\", ...}})");
  set.checked(
      "--units", units, "U", [](const std::string& t) { auto u = length_unit_named(t); return u ? std::string() : u.message(); },
      "the file's length unit: mm, cm, in, cmu-asf, dm, m (default: guessed)");
  set.checked(
      "--up", up, "A", [](const std::string& t) { auto x = up_axis_named(t); return x ? std::string() : x.message(); },
      "the file's up axis: Y, -Y, Z, -Z (default: guessed)");
}

namespace {

// The rig flags as read_rig_clip's options; `user` holds the mapping file the options point to.
Result<RigClipOptions> rig_options(const RigFlags& flags, std::optional<UserMapping>& user) {
  if (!flags.mapping.empty()) {
    auto u = read_user_mapping(flags.mapping);
    if (!u) return Error{"flag --mapping: " + u.message()};
    user = std::move(*u);
  }
  RigClipOptions o;
  o.user = user ? &*user : nullptr;
  o.units = flags.units;
  o.up = flags.up;
  return o;
}

}  // namespace

Result<RigInput> read_rig_input(const std::string& path, const JointProfile& profile, const RigFlags& flags) {
  std::optional<UserMapping> user;
  auto o = rig_options(flags, user);
  if (!o) return o.error();
  auto rig = read_rig_clip(path, profile, *o);
  // Odd limb proportions are not an error but the user should know (core/motion/rig_plausibility).
  if (rig)
    for (const std::string& w : rig->mapping.warnings) std::fprintf(stderr, "%s: mapping warning: %s\n", path.c_str(), w.c_str());
  return rig;
}

Result<std::vector<MotionClip>> read_rig_inputs(const std::vector<std::filesystem::path>& paths,
                                                const JointProfile& profile, const RigFlags& flags) {
  std::optional<UserMapping> user;
  auto o = rig_options(flags, user);
  if (!o) return o.error();
  return load_any_rig_clips(paths, profile, *o, [](size_t done, size_t all) {
    if (all > 200 && isatty(fileno(stderr))) std::fprintf(stderr, "\rread %zu/%zu clips%s", done, all, done == all ? "\n" : "");
  });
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
