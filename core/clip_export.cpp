// Exporting a transition on the clip's own skeleton (see clip_export.hpp).
#include "core/clip_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/motion/bvh.hpp"
#include "core/io/text_file.hpp"

namespace inbetween {

Result<ClipExport> export_clip(const RigClip& rig, const ClipTransition& t, Method method, const ExportOptions& options) {
  const bool splice = options.splice;
  const Clip& clip = rig.clip;
  const bool learned = method == Method::kArtn || method == Method::kArtnPlus;
  if (method == Method::kSlerp && t.slerp_channels.rows() == 0)
    return Error{clip.source + ": SLERP could not be made between frames " + std::to_string(t.start) + " and " +
                 std::to_string(t.end)};
  if (learned && !t.has_model)
    return Error{clip.source + ": " + method_name(method) + " needs the model, and the rig cannot be mapped onto it" +
                 (rig.mapping.usable() ? "" : " (" + rig.mapping.problems.front() + ")")};
  const double cm = rig.space.unit.cm;
  ClipExport e;
  e.method = method;
  e.spliced = splice;
  e.start = t.start;
  e.end = t.end;
  e.time_stretch = t.time_stretch;
  // Every method's channels are the transition's (the panes draw their forward kinematics).
  ChannelMatrix channels;
  switch (method) {
    case Method::kInter:
      channels = t.inter_channels, e.fit_cm = t.inter_fit_cm, e.rigid_cm = t.inter_bone_deviation * cm;
      break;
    case Method::kHermite:
      channels = t.hermite_channels, e.fit_cm = t.hermite_fit_cm, e.rigid_cm = t.hermite_bone_deviation * cm;
      break;
    case Method::kSlerp:  // the DCC's own curves: rigid (fitted only after a key-velocity match)
      channels = t.slerp_channels, e.fit_cm = t.slerp_fit_cm, e.rigid_cm = rigid_deviation(clip.skeleton, t.slerp) * cm;
      break;
    case Method::kArtn:
      channels = t.artn_channels, e.fit_cm = t.artn_fit_cm, e.rigid_cm = t.artn_bone_deviation_cm;
      break;
    case Method::kArtnPlus:
    case Method::kGroundTruth:
      channels = t.artn_plus_channels, e.fit_cm = t.artn_plus_fit_cm, e.rigid_cm = t.artn_plus_bone_deviation_cm;
      break;
  }
  e.velocity_matched = t.key_velocity_matched;
  e.out = clip;
  if (splice) {
    e.out.channels.middleRows(t.start, channels.rows()) = channels;
    e.first_frame = 0;
    if (t.start >= 1 && t.end + 1 < clip.frame_count()) {
      const JointPositions played = forward_kinematics(e.out);
      e.jump_measured = true;
      e.jump_at_keys_cm = std::max(velocity_change(played, t.start), velocity_change(played, t.end)) * cm;
      e.jump_elsewhere_cm = max_velocity_change(played, t.start, t.end) * cm;
    }
  } else {
    e.out.channels = channels;
    e.first_frame = t.start;
  }
  return e;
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

std::string export_positions_csv(const ClipExport& e) {
  Clip transition;
  transition.skeleton = e.out.skeleton;
  transition.channels = e.out.channels.middleRows(e.start - e.first_frame, e.end - e.start + 1);
  return joint_positions_csv(e.out.skeleton, forward_kinematics(transition), e.spliced ? e.start : 0);
}

Status write_clip_export(const ClipExport& e, const std::filesystem::path& bvh, const std::filesystem::path& csv) {
  if (Status s = write_bvh(e.out, bvh); !s) return s;
  if (!csv.empty())
    if (Status s = write_text_file_atomic(csv, export_positions_csv(e)); !s) return s;
  return Status::ok();
}

std::string export_summary(const ClipExport& e, const std::filesystem::path& bvh) {
  const bool learned = e.method == Method::kArtn || e.method == Method::kArtnPlus;
  char buf[512];
  std::string s;
  std::snprintf(buf, sizeof buf, "wrote %s: %s, frames %d..%d of %s%s (%d frames, %zu joints)\n", bvh.string().c_str(),
                method_key(e.method), e.start, e.end, e.out.source.c_str(), e.spliced ? " spliced into the whole clip" : "",
                static_cast<int>(e.out.channels.rows()), e.out.skeleton.joints.size());
  s += buf;
  std::snprintf(buf, sizeof buf,
                "exported motion vs the generated directions on the clip's bone lengths: %.3f cm mean over frames and "
                "mapped joints\n",
                e.fit_cm);
  s += buf;
  std::snprintf(buf, sizeof buf, "generated positions vs a rigid skeleton: %.3f cm mean bone-length deviation (%s)\n",
                e.rigid_cm, learned ? "the model's profile bones" : "the clip's bones");
  s += buf;
  if (e.velocity_matched) s += "velocity at the keys: the clip's (its frames outside the span)\n";
  if (e.jump_measured && e.jump_elsewhere_cm > 0) {
    std::snprintf(buf, sizeof buf,
                  "jump at the keys: largest per-joint velocity change %.3f cm/frame at the keys, %.3f cm/frame "
                  "elsewhere in the clip (outside the transition)%s\n",
                  e.jump_at_keys_cm, e.jump_elsewhere_cm, e.jump_at_keys_cm <= e.jump_elsewhere_cm ? "" : "  [larger at the keys]");
    s += buf;
  }
  if (learned && std::abs(e.time_stretch - 1) > 0.2) {
    std::snprintf(buf, sizeof buf, "note: the keys span %.2f× the model's duration; the model's frames were stretched to fit\n",
                  e.time_stretch);
    s += buf;
  }
  return s;
}

}  // namespace inbetween
