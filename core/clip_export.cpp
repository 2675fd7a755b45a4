// Exporting a transition on the clip's own skeleton (see clip_export.hpp).
#include "core/clip_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/motion/bvh.hpp"
#include "core/io/text_file.hpp"

namespace inbetween {

JointPositions match_key_velocities(const JointPositions& q, const Eigen::RowVectorXf& before, const Eigen::RowVectorXf& after) {
  const Eigen::Index n = q.rows();
  JointPositions out = q;
  if (n < 3) return out;
  // The steps the offset must add at the keys: the clip's step outside the key minus the
  // transition's step inside it (zero for a side without a clip frame).
  const Eigen::RowVectorXf d0 = before.size() ? Eigen::RowVectorXf((q.row(0) - before) - (q.row(1) - q.row(0)))
                                              : Eigen::RowVectorXf::Zero(q.cols());
  const Eigen::RowVectorXf d1 = after.size() ? Eigen::RowVectorXf((after - q.row(n - 1)) - (q.row(n - 1) - q.row(n - 2)))
                                             : Eigen::RowVectorXf::Zero(q.cols());
  // Offset c_k = h10(s_k) a + h11(s_k) b, s_k = k / (n − 1): zero at both keys. a and b are chosen
  // so the first and last steps change by exactly d0 and d1 (c_1 = d0, c_{n−2} = −d1), so the
  // velocity does not change at the keys. With one frame between the keys (n = 3) both cannot
  // hold: its offset is the mean of the two.
  auto h10 = [](double s) { return s * s * s - 2 * s * s + s; };
  auto h11 = [](double s) { return s * s * s - s * s; };
  if (n == 3) {
    out.row(1) += 0.5f * (d0 - d1);
    return out;
  }
  const double s1 = 1.0 / (n - 1), s2 = (n - 2.0) / (n - 1);
  const double det = h10(s1) * h11(s2) - h11(s1) * h10(s2);
  const Eigen::RowVectorXf a = static_cast<float>(h11(s2) / det) * d0 + static_cast<float>(h11(s1) / det) * d1;
  const Eigen::RowVectorXf b = static_cast<float>(-h10(s2) / det) * d0 - static_cast<float>(h10(s1) / det) * d1;
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const double s = static_cast<double>(k) / (n - 1);
    out.row(k) += static_cast<float>(h10(s)) * a + static_cast<float>(h11(s)) * b;
  }
  return out;
}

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
  const Retarget* retarget = rig.retarget ? &*rig.retarget : nullptr;
  const double cm = rig.space.unit.cm;
  ClipExport e;
  e.method = method;
  e.spliced = splice;
  e.start = t.start;
  e.end = t.end;
  e.time_stretch = t.time_stretch;
  ChannelMatrix channels;
  if (options.match_velocity) {
    // The method's positions on every joint (the fitted ones for ARTN/ARTN+), offset, fitted again.
    const JointPositions& method_positions = method == Method::kInter     ? t.inter
                                             : method == Method::kHermite ? t.hermite
                                             : method == Method::kSlerp   ? t.slerp
                                             : method == Method::kArtn    ? t.artn
                                                                          : t.artn_plus;
    const Eigen::RowVectorXf before = t.start > 0 ? Eigen::RowVectorXf(rig.positions.row(t.start - 1)) : Eigen::RowVectorXf();
    const Eigen::RowVectorXf after =
        t.end + 1 < clip.frame_count() ? Eigen::RowVectorXf(rig.positions.row(t.end + 1)) : Eigen::RowVectorXf();
    const JointPositions matched = match_key_velocities(method_positions, before, after);
    channels = channels_for_positions(clip, retarget, t.start, t.end, matched, &e.fit_cm);
    e.fit_cm *= cm;
    e.rigid_cm = learned ? (method == Method::kArtn ? t.artn_bone_deviation_cm : t.artn_plus_bone_deviation_cm)
                         : rigid_deviation(clip.skeleton, method_positions) * cm;
    double offset = 0;
    for (Eigen::Index k = 0; k < matched.rows(); ++k)
      for (Eigen::Index j = 0; j + 2 < matched.cols(); j += 3) offset += (matched.block<1, 3>(k, j) - method_positions.block<1, 3>(k, j)).norm();
    e.match_offset_cm = offset / std::max<Eigen::Index>(1, matched.rows() * (matched.cols() / 3)) * cm;
    e.velocity_matched = true;
  } else if (learned) {
    const bool artn = method == Method::kArtn;
    channels = artn ? t.artn_channels : t.artn_plus_channels;
    e.fit_cm = artn ? t.artn_fit_cm : t.artn_plus_fit_cm;
    e.rigid_cm = artn ? t.artn_bone_deviation_cm : t.artn_plus_bone_deviation_cm;
  } else if (method == Method::kSlerp) {
    // The DCC's own curves: the slerped channels as they are (keys bit for bit, rigid).
    channels = t.slerp_channels;
    e.fit_cm = 0;
    e.rigid_cm = rigid_deviation(clip.skeleton, t.slerp) * cm;
  } else {
    const JointPositions& p = method == Method::kInter ? t.inter : t.hermite;
    channels = channels_for_positions(clip, retarget, t.start, t.end, p, &e.fit_cm);
    e.fit_cm *= cm;
    e.rigid_cm = rigid_deviation(clip.skeleton, p) * cm;
  }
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
  if (e.velocity_matched) {
    std::snprintf(buf, sizeof buf, "velocities matched at the keys: the frames between moved %.3f cm on average from the method's\n",
                  e.match_offset_cm);
    s += buf;
  }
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
