// Applying the command line to a StudioState (see session.hpp).
#include "app/studio/state/session.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace inbetween::studio {

Status apply_options(StudioState& state, const StudioOptions& o) {
  for (size_t i = 0; i < o.clips.size(); ++i) {
    auto index = state.load_clip(o.clips[i]);
    if (!index) return Error{"--clip " + o.clips[i] + ": " + index.message()};
    if (i == 0 && state.clips()[*index].pose_only() && !o.start && !o.end) {
      // A pose, not a motion: loaded for Pose > Copy pose; the keys stay as they are.
      state.report(pose_only_message(state.clips()[*index]));
    } else if (i == 0) {
      state.end_follows_model = !o.end.has_value();
      const int start = o.start.value_or(0);
      if (Status s = state.set_keys_from_clip(*index, start, o.end.value_or(-1)); !s)
        return Error{"--start/--end: " + s.message()};
    }
  }
  if (o.edit_joint) {
    // JOINT:AXIS:DEG, e.g. rShldr:z:40
    std::stringstream in(*o.edit_joint);
    std::string joint, axis, degrees;
    std::getline(in, joint, ':'), std::getline(in, axis, ':'), std::getline(in, degrees);
    const auto& names = state.profile().joint_names;
    auto it = std::find(names.begin(), names.end(), joint);
    if (it == names.end()) return Error{"--edit-joint: no joint named '" + joint + "' in the model's profile"};
    if (axis != "x" && axis != "y" && axis != "z") return Error{"--edit-joint: axis '" + axis + "' is not x, y or z"};
    char* end = nullptr;
    const float deg = std::strtof(degrees.c_str(), &end);
    if (degrees.empty() || *end != '\0' || !std::isfinite(deg)) return Error{"--edit-joint: '" + degrees + "' is not degrees"};
    const Eigen::Vector3f ax = axis == "x" ? Eigen::Vector3f::UnitX() : axis == "y" ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ();
    const int j = static_cast<int>(it - names.begin());
    state.rotate_joint(KeyId::kLast, j, Eigen::Quaternionf(Eigen::AngleAxisf(deg * 3.14159265f / 180, ax)));
    state.selection = {KeyId::kLast, j};
  }
  state.view.layout = o.layout == "overlay" ? Layout::kOverlay : Layout::kPanes;
  return Status::ok();
}

}  // namespace inbetween::studio
