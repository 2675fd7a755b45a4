// Transitions on any clip's skeleton (see clip_transition.hpp).
#include "core/clip_transition.hpp"

#include <algorithm>
#include <cmath>

#include "core/hermite.hpp"
#include "core/inter.hpp"
#include "core/key_velocity.hpp"
#include "core/motion/foot_cleanup.hpp"
#include "core/slerp.hpp"

namespace inbetween {
namespace {

// Rows of `m` at fractional row `r` (linear between neighbours), (1, cols).
Eigen::RowVectorXf row_at(const JointPositions& m, double r) {
  const int last = static_cast<int>(m.rows()) - 1;
  const int lo = std::clamp(static_cast<int>(std::floor(r)), 0, last);
  const int hi = std::min(lo + 1, last);
  const float w = static_cast<float>(r - lo);
  return (1 - w) * m.row(lo) + w * m.row(hi);
}

// (f, D) model frames → (n, D) clip frames, linear in time, rows 0 and n − 1 exact.
JointPositions resample_rows(const JointPositions& m, int n) {
  JointPositions out(n, m.cols());
  for (int t = 0; t < n; ++t) out.row(t) = row_at(m, static_cast<double>(t) * (m.rows() - 1) / (n - 1));
  out.row(0) = m.row(0);
  out.row(n - 1) = m.row(m.rows() - 1);
  return out;
}

// How far generated profile positions ((f, 3J), model cm) are from a rigid skeleton: mean over
// frames and bones of | |x_k − x_parent| − the model's bone length | (cm).
double bone_deviation_cm(const JointProfile& p, const JointPositions& g) {
  double sum = 0;
  long count = 0;
  for (Eigen::Index f = 0; f < g.rows(); ++f)
    for (int k = 1; k < p.joint_count(); ++k) {
      const float len = (g.block<1, 3>(f, 3 * k) - g.block<1, 3>(f, 3 * p.parents[k])).norm();
      sum += std::abs(len - p.rest_offsets_cm.row(k).norm());
      ++count;
    }
  return count ? sum / count : 0;
}

// The generated directions with the clip's own lengths: from the hip's target down, each mapped
// profile joint at its mapped ancestor plus the clip's distance between the two joints (lerped
// between the key poses, so chains with joints between them keep their span) along the
// generated direction. (n, 3J) file units; these are the positions the fit aims at.
JointPositions on_clip_lengths(const Retarget& r, const JointPositions& keys_positions_start,
                               const JointPositions& keys_positions_end, const JointPositions& targets) {
  const JointProfile& p = r.profile;
  const int n = static_cast<int>(targets.rows());
  JointPositions out = targets;
  for (int t = 0; t < n; ++t) {
    const float u = n > 1 ? static_cast<float>(t) / (n - 1) : 0.f;
    for (int k = 1; k < p.joint_count(); ++k) {
      const int j = r.mapping.skeleton_joint[k];
      if (j < 0) continue;
      int a = p.parents[k];
      while (a >= 0 && r.mapping.skeleton_joint[a] < 0) a = p.parents[a];
      const int ja = r.mapping.skeleton_joint[a];
      const float len = (1 - u) * (keys_positions_start.block<1, 3>(0, 3 * j) - keys_positions_start.block<1, 3>(0, 3 * ja)).norm() +
                        u * (keys_positions_end.block<1, 3>(0, 3 * j) - keys_positions_end.block<1, 3>(0, 3 * ja)).norm();
      const Eigen::RowVector3f d = targets.block<1, 3>(t, 3 * k) - targets.block<1, 3>(t, 3 * a);
      if (d.norm() > 0) out.block<1, 3>(t, 3 * k) = out.block<1, 3>(t, 3 * a) + len * d.normalized();
    }
  }
  return out;
}

}  // namespace

Result<ClipTransition> clip_transition(const Clip& clip, const JointPositions& positions, const Retarget* retarget,
                                       TransitionGenerator* generator, const ModelInfo* model, int start, int end,
                                       const ClipTransitionOptions& options) {
  const int frames = clip.frame_count();
  if (start < 0 || end >= frames || end < start + 2)
    return Error{clip.source + ": keys at frames " + std::to_string(start) + " and " + std::to_string(end) +
                 " do not fit: the clip has frames 0 … " + std::to_string(frames - 1) +
                 " and a transition needs end ≥ start + 2"};
  ClipTransition t;
  t.start = start, t.end = end;
  const int n = end - start + 1;
  t.truth = positions.middleRows(start, n);
  // The clip's steps into and out of the span (file units per clip frame), every clip joint.
  const KeyVelocities velocities = options.key_velocity ? clip_key_velocities(positions, start, end) : KeyVelocities{};
  t.key_velocity_matched = velocities.any();
  const int window = key_velocity_window_frames(clip.fps(), n, kKeyVelocityWindowS);
  auto matched = [&](JointPositions p) { return velocities.any() ? match_key_velocities(p, velocities, window) : p; };
  const double cm = retarget ? retarget->space.unit.cm : 1.0;  // fit errors in cm of the clip's unit
  auto forward = [&](const ChannelMatrix& channels) {
    Clip fitted;
    fitted.skeleton = clip.skeleton;
    fitted.channels = channels;
    return forward_kinematics(fitted);
  };
  // The mapped joints' key velocities in profile order (file units per clip frame); a virtual joint
  // keeps the targets' own first and last steps (no change).
  auto profile_velocities = [&](const JointPositions& targets) {
    KeyVelocities v;
    if (velocities.start.size()) v.start = targets.row(1) - targets.row(0);
    if (velocities.end.size()) v.end = targets.row(n - 1) - targets.row(n - 2);
    for (int k = 0; k < retarget->profile.joint_count(); ++k)
      if (const int j = retarget->mapping.skeleton_joint[k]; j >= 0) {
        if (v.start.size()) v.start.segment<3>(3 * k) = velocities.start.segment<3>(3 * j);
        if (v.end.size()) v.end.segment<3>(3 * k) = velocities.end.segment<3>(3 * j);
      }
    return v;
  };
  // A motion on the profile ((f or n, 3J) model cm) fitted onto the clip's skeleton; `window` the
  // key-velocity correction's at the clip's rate.
  auto fit = [&](const JointPositions& method, int window, bool learned, ChannelMatrix& out_channels,
                 JointPositions& out_positions, double& out_fit_cm, double& out_bones_cm) {
    JointPositions targets = on_clip_lengths(*retarget, positions.middleRows(start, 1), positions.middleRows(end, 1),
                                             from_model(*retarget, resample_rows(method, n)));
    // The round trip to the profile and back does not give the clip's own key positions exactly
    // (joints placed from their neighbours: cm off on some rigs), and the fit keeps the clip's key
    // rows, so the motion would pop at both keys. Each key's difference, lerped between the keys,
    // is added back: the targets pass through the clip's keys.
    for (int k = 0; k < retarget->profile.joint_count(); ++k)
      if (const int j = retarget->mapping.skeleton_joint[k]; j >= 0) {
        const Eigen::RowVector3f e0 = positions.block<1, 3>(start, 3 * j) - targets.block<1, 3>(0, 3 * k);
        const Eigen::RowVector3f e1 = positions.block<1, 3>(end, 3 * j) - targets.block<1, 3>(n - 1, 3 * k);
        for (int r = 0; r < n; ++r) {
          const float u = static_cast<float>(r) / static_cast<float>(n - 1);
          targets.block<1, 3>(r, 3 * k) += (1 - u) * e0 + u * e1;
        }
      }
    // At the clip's rate after the resampling: the same velocities on the fit's targets.
    if (velocities.any() && (!learned || key_velocity_applies(Method::kArtn, (n - 1) / clip.fps())))
      targets = match_key_velocities(targets, profile_velocities(targets), window);
    out_channels = fit_channels(clip, *retarget, start, end, targets);
    out_positions = forward(out_channels);
    out_fit_cm = mean_target_distance(*retarget, out_positions, targets) * cm;
    out_bones_cm = bone_deviation_cm(retarget->profile, method);
  };
  // The foot clean-up's length: the span at the model's rate (the rate its defaults were measured at).
  const int feet_frames = model ? model_length_for_span(*model, clip.fps(), n).frames
                                : static_cast<int>(std::lround((n - 1) * 30.0 / clip.fps())) + 1;
  t.feet_cleaned = options.clean_feet && retarget;
  // The methods on the profile's legs: cleaned (model cm, Y up; foot_cleanup_default of `method`).
  auto clean = [&](Method method, const JointPositions& on_profile, double fps, int frames) {
    return clean_foot_contacts(on_profile, retarget->profile, fps, foot_cleanup_default(method, frames));
  };
  // INTER, HERMITE and SLERP on every clip joint, then fitted: the panes draw what export writes.
  // With the foot clean-up they go through the profile (to_model) and the learned methods' fit.
  auto classical = [&](Method method, const JointPositions& p, JointPositions& out_positions, ChannelMatrix& out_channels,
                       double& out_fit_cm, double& out_rigid) {
    out_rigid = rigid_deviation(clip.skeleton, p);
    if (t.feet_cleaned) {
      const JointPositions on_profile = to_model(*retarget, p);
      const JointPositions cleaned = clean(method, on_profile, clip.fps(), feet_frames);
      if (!(cleaned == on_profile)) {
        double bones = 0;
        fit(cleaned, window, false, out_channels, out_positions, out_fit_cm, bones);
        return;
      }
    }
    out_channels = channels_for_positions(clip, retarget, start, end, p, &out_fit_cm);
    out_fit_cm *= cm;
    out_positions = retarget ? forward(out_channels) : p;
  };
  classical(Method::kInter, matched(interpolate_linear(positions.row(start), positions.row(end), n)), t.inter, t.inter_channels,
            t.inter_fit_cm, t.inter_bone_deviation);
  // HERMITE starts with the velocity of the body's root: the hip (mapped) or the file's root.
  const int hip = retarget ? retarget->mapping.skeleton_joint[0] : 0;
  TransitionKeys keys;
  keys.first = positions.row(start);
  keys.last = positions.row(end);
  keys.root_velocity = (positions.block<1, 3>(start + 1, 3 * hip) - positions.block<1, 3>(start, 3 * hip)).transpose();
  keys.frames = n;
  classical(Method::kHermite, matched(interpolate_hermite(keys)), t.hermite, t.hermite_channels, t.hermite_fit_cm,
            t.hermite_bone_deviation);
  if (auto channels = inbetween::slerp_channels(clip, start, end)) {
    t.slerp_channels = std::move(*channels);
    t.slerp = forward(t.slerp_channels);
    if (velocities.any() || t.feet_cleaned) {  // the slerped positions matched, then fitted like any positions
      double rigid = 0;
      const JointPositions slerped = matched(t.slerp);
      classical(Method::kSlerp, slerped, t.slerp, t.slerp_channels, t.slerp_fit_cm, rigid);
    }
  }
  if (!retarget || !generator || !model) return t;

  // The network's keys from the one route (clip_keys.hpp): f from the span, g_2 over one model frame.
  auto ck = clip_keys(clip, positions, *retarget, *model, start, end);
  if (!ck) return ck.error();
  t.time_stretch = ck->length.time_stretch;
  t.network_keys = ck->keys;
  if (!options.key_velocity) t.network_keys.velocities = {};
  Transition generated = generator->generate(t.network_keys, options.index);
  if (t.feet_cleaned)
    for (auto [method, m] : {std::pair{Method::kArtn, &generated.artn}, std::pair{Method::kArtnPlus, &generated.artn_plus}})
      *m = clean(method, *m, model->fps, t.network_keys.frames);
  t.has_model = true;
  t.index = generated.index;
  fit(generated.artn, window, true, t.artn_channels, t.artn, t.artn_fit_cm, t.artn_bone_deviation_cm);
  fit(generated.artn_plus, window, true, t.artn_plus_channels, t.artn_plus, t.artn_plus_fit_cm,
      t.artn_plus_bone_deviation_cm);
  return t;
}

ChannelMatrix channels_for_positions(const Clip& clip, const Retarget* retarget, int start, int end,
                                     const JointPositions& positions, double* out_fit) {
  if (!retarget) {
    Retarget none;  // J = 0: slerp only
    if (out_fit) *out_fit = 0;
    return fit_channels(clip, none, start, end, JointPositions(end - start + 1, 0));
  }
  const JointProfile& p = retarget->profile;
  JointPositions targets = JointPositions::Zero(positions.rows(), p.feature_dim());
  for (int k = 0; k < p.joint_count(); ++k)
    if (const int j = retarget->mapping.skeleton_joint[k]; j >= 0) targets.middleCols(3 * k, 3) = positions.middleCols(3 * j, 3);
  targets = on_clip_lengths(*retarget, positions.topRows(1), positions.bottomRows(1), targets);
  ChannelMatrix channels = fit_channels(clip, *retarget, start, end, targets);
  if (out_fit) {
    Clip fitted;
    fitted.skeleton = clip.skeleton;
    fitted.channels = channels;
    *out_fit = mean_target_distance(*retarget, forward_kinematics(fitted), targets);
  }
  return channels;
}

double rigid_deviation(const Skeleton& s, const JointPositions& positions) {
  double sum = 0;
  long count = 0;
  for (size_t j = 0; j < s.joints.size(); ++j) {
    const int parent = s.joints[j].parent;
    const double rest = s.joints[j].offset_cm.norm();
    if (parent < 0 || rest <= 0) continue;
    for (Eigen::Index f = 0; f < positions.rows(); ++f) {
      sum += std::abs((positions.block<1, 3>(f, 3 * j) - positions.block<1, 3>(f, 3 * parent)).norm() - rest);
      ++count;
    }
  }
  return count ? sum / count : 0;
}

double velocity_change(const JointPositions& positions, int t) {
  double worst = 0;
  for (Eigen::Index j = 0; 3 * j < positions.cols(); ++j) {
    const Eigen::RowVector3f a = positions.block<1, 3>(t + 1, 3 * j) - 2 * positions.block<1, 3>(t, 3 * j) +
                                 positions.block<1, 3>(t - 1, 3 * j);
    worst = std::max(worst, static_cast<double>(a.norm()));
  }
  return worst;
}

double max_velocity_change(const JointPositions& positions, int skip_from, int skip_to) {
  double worst = 0;
  for (int t = 1; t + 1 < positions.rows(); ++t)
    if (t < skip_from || t > skip_to) worst = std::max(worst, velocity_change(positions, t));
  return worst;
}

}  // namespace inbetween
