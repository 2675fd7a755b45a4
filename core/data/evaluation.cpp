// INTER / HERMITE / ARTN / ARTN+ evaluation over windows (see evaluation.hpp).
#include "core/data/evaluation.hpp"

#include <algorithm>

#include "core/data/field_metrics.hpp"
#include "core/data/motion_quality.hpp"
#include "core/hermite.hpp"
#include "core/inter.hpp"
#include "core/slerp.hpp"
#include "core/transition.hpp"

namespace inbetween {

namespace {

// The window moved on the floor plane so that its first frame's root is at the origin (L2P).
JointPositions floor_centred(JointPositions p) {
  const float x = p(0, 0), z = p(0, 2);
  for (Eigen::Index j = 0; j < p.cols(); j += 3) {
    p.col(j).array() -= x;
    p.col(j + 2).array() -= z;
  }
  return p;
}

}  // namespace

void position_statistics(const Dataset& d, const std::vector<Window>& windows, Eigen::RowVectorXf& mean,
                         Eigen::RowVectorXf& std) {
  const size_t step = std::max<size_t>(1, (windows.size() + 3999) / 4000);
  Eigen::RowVectorXd sum, sum2;
  double n = 0;
  for (size_t k = 0; k < windows.size(); k += step) {
    const Eigen::MatrixXd p = floor_centred(window_positions(d, windows[k])).cast<double>();
    if (sum.size() == 0) sum = sum2 = Eigen::RowVectorXd::Zero(p.cols());
    sum += p.colwise().sum();
    sum2 += p.array().square().matrix().colwise().sum();
    n += static_cast<double>(p.rows());
  }
  if (n == 0) return;
  const Eigen::RowVectorXd mu = sum / n;
  mean = mu.cast<float>();
  std = ((sum2 / n).array() - mu.array().square()).max(0.0).sqrt().max(Normalizer::kStdFloor).matrix().cast<float>();
}

Evaluation evaluate(const Model& m, const Dataset& d, const std::vector<Window>& windows, const EvaluationOptions& options) {
  Evaluation ev;
  ev.feet_cleaned = options.clean_feet;
  ev.feet_by_method = options.clean_feet && options.feet_by_method;
  const int f = d.options.frames;
  position_statistics(d, d.train.empty() ? windows : d.train, ev.position_mean, ev.position_std);
  std::vector<JointQuaternions> npss_truth;
  std::vector<double> clip_p95(d.clips.size(), -1.0);  // per clip, computed on first use
  const std::vector<int> feet = foot_joints(m.info.profile);
  std::vector<JointQuaternions> npss_pred[kMethodCount];
  ev.frames = f;
  ev.key_velocity = options.key_velocity;
  const int stored = artn_plus_index_for(m.info, f);  // per length for a variable-length model
  ev.index = stored > 0 ? stored : f;
  const Normalizer& z = m.info.normalizer;
  for_each_artn_window(m, d, windows, [&](size_t n, const JointPositions& truth_pos, const TransitionKeys& keys,
                                          const JointPositions& artn) {
    AnimationErrors a;
    a.window = windows[n];
    a.source = d.clips[a.window.clip].source;
    // The clip's frames around the window (turned and mirrored as the window is): the velocity at
    // the keys, for the motion-quality measures and, with options.key_velocity, for the methods.
    const MotionClip& clip = d.clips[a.window.clip];
    a.has_neighbours = a.window.start >= 1 && a.window.start + f < clip.frame_count();
    JointPositions around;  // (f + 2, 3J): x_0, the window, x_{f+1}
    if (a.has_neighbours) {
      Window w = a.window;
      --w.start;
      around = window_positions(d.clips, w, f + 2, d.options.mirror_map);
    }
    TransitionKeys given = keys;
    if (options.key_velocity && a.has_neighbours) {
      given.velocities.start = around.row(1) - around.row(0);
      given.velocities.end = around.row(f + 1) - around.row(f);
    }
    JointPositions motions[kMethodCount];  // each (f, 3J), global cm, in kMethods order
    for (int k = 0; k < kMethodCount; ++k) {
      switch (kMethods[k]) {
        case Method::kInter: motions[k] = interpolate_linear(keys.first, keys.last, f); break;
        case Method::kHermite: motions[k] = interpolate_hermite(given); break;
        case Method::kSlerp: motions[k] = slerp_profile_positions(m.info.profile, keys.first, keys.last, f); break;
        case Method::kArtn: motions[k] = artn; break;
        case Method::kArtnPlus: motions[k] = artn_plus_from_artn(artn, keys.last, ev.index, m.info.artn_plus_blend); break;
        case Method::kGroundTruth: motions[k] = truth_pos; break;  // not in kMethods
      }
    }
    if (options.clean_feet)  // after ARTN+ is made from the raw ARTN frames, before any measure
      for (int k = 0; k < kMethodCount; ++k)
        motions[k] = clean_foot_contacts(motions[k], m.info.profile, d.clips[a.window.clip].fps,
                                         options.feet_by_method ? foot_cleanup_default(kMethods[k], f) : options.foot_cleanup);
    // The key velocities after the clean-up, as TransitionGenerator::generate does.
    for (int k = 0; k < kMethodCount; ++k)
      arrive_with_key_velocities(kMethods[k], motions[k], given, m.info.fps,
                                 options.key_velocity_window_s > 0 ? options.key_velocity_window_s : kKeyVelocityWindowS,
                                 options.key_velocity_window_s > 0);  // a window given: every length (the rule's own test)
    for (int s = 0; s < kSpaceCount; ++s) {
      const FeatureMatrix truth = in_space(truth_pos, kSpaces[s], &z);
      for (int k = 0; k < kMethodCount; ++k) {
        const FeatureMatrix pred = in_space(motions[k], kSpaces[s], &z);
        a.whole[s][k] = eq1_error(pred, truth);
        a.tail[s][k] = eq1_error(pred, truth, ev.index - 1, f - 1);  // Table 3: j = index … f
        a.curve[s][k] = frame_errors(pred, truth);
      }
    }
    for (int k = 0; k < kMethodCount; ++k) a.mpjpe_cm[k] = mpjpe_cm(motions[k], truth_pos);
    if (f > 2) {
      // The field's metrics on the generated frames 2 … f − 1 (the keys are given).
      const JointPositions truth_mid = floor_centred(truth_pos).middleRows(1, f - 2);
      const JointQuaternions q_truth = global_quaternions(m.info.profile, truth_pos).middleRows(1, f - 2);
      npss_truth.push_back(q_truth);
      for (int k = 0; k < kMethodCount; ++k) {
        JointPositions centred = motions[k];
        for (Eigen::Index j = 0; j < centred.cols(); j += 3) {
          centred.col(j).array() -= truth_pos(0, 0);
          centred.col(j + 2).array() -= truth_pos(0, 2);
        }
        a.l2p[k] = l2p(centred.middleRows(1, f - 2), truth_mid, ev.position_mean, ev.position_std);
        const JointQuaternions q = global_quaternions(m.info.profile, motions[k]).middleRows(1, f - 2);
        a.l2q[k] = l2q(q, q_truth);
        npss_pred[k].push_back(q);
      }
    }
    // Motion quality (motion_quality.hpp): the clip's frames around the window, turned and
    // mirrored as the window is, give the velocity at the keys.
    {
      if (clip_p95[a.window.clip] < 0) clip_p95[a.window.clip] = velocity_change_p95(clip.positions);
      a.clip_dv_p95 = clip_p95[a.window.clip];
      const std::vector<std::vector<bool>> contacts = foot_contacts(truth_pos, feet, clip.fps);
      auto measure = [&](const JointPositions& p) {
        MotionQuality q;
        if (a.has_neighbours && f >= 3) {
          JointPositions with = around;
          with.middleRows(1, f) = p;
          q.start_dv = max_velocity_change_at(with, 1);
          q.end_dv = max_velocity_change_at(with, f);
        }
        const int row = ev.index - 1;  // the switch frame, 0-based
        if (row >= 1 && row + 1 < f) q.switch_dv = max_velocity_change_at(p, row);
        q.skate_cm = foot_skate_cm(p, feet, contacts);
        q.bone_cm = bone_length_deviation_cm(m.info.profile, p);
        q.jerk = mean_jerk(p);
        return q;
      };
      for (int k = 0; k < kMethodCount; ++k) a.quality[k] = measure(motions[k]);
      a.truth_quality = measure(truth_pos);
    }
    ev.animations.push_back(std::move(a));
  });
  const double n = std::max<size_t>(1, ev.animations.size());
  for (const auto& a : ev.animations)
    for (int k = 0; k < kMethodCount; ++k) {
      for (int s = 0; s < kSpaceCount; ++s) {
        ev.whole[s][k] += a.whole[s][k] / n;
        ev.tail[s][k] += a.tail[s][k] / n;
      }
      ev.mpjpe_cm[k] += a.mpjpe_cm[k] / n;
      ev.l2p[k] += a.l2p[k] / n;
      ev.l2q[k] += a.l2q[k] / n;
    }
  // Motion quality: means over animations (the key velocities over those with neighbours).
  for (const auto& a : ev.animations) ev.quality_neighbours += a.has_neighbours ? 1 : 0;
  const double nq = std::max<size_t>(1, ev.quality_neighbours);
  auto add = [&](MotionQuality& sum, const MotionQuality& q, bool neighbours) {
    if (neighbours) sum.start_dv += q.start_dv / nq, sum.end_dv += q.end_dv / nq;
    sum.switch_dv += q.switch_dv / n;
    sum.skate_cm += q.skate_cm / n;
    sum.bone_cm += q.bone_cm / n;
    sum.jerk += q.jerk / n;
  };
  for (const auto& a : ev.animations) {
    const double scale = a.clip_dv_p95 > 0 ? a.clip_dv_p95 : 1.0;
    for (int k = 0; k < kMethodCount; ++k) {
      add(ev.quality[k], a.quality[k], a.has_neighbours);
      if (a.has_neighbours) {
        ev.start_dv_ratio[k] += a.quality[k].start_dv / scale / nq;
        ev.end_dv_ratio[k] += a.quality[k].end_dv / scale / nq;
      }
      ev.switch_dv_ratio[k] += a.quality[k].switch_dv / scale / n;
    }
    add(ev.truth_quality, a.truth_quality, a.has_neighbours);
    ev.truth_switch_dv_ratio += a.truth_quality.switch_dv / scale / n;
  }
  for (int k = 0; k < kMethodCount; ++k) ev.npss[k] = npss_truth.empty() ? 0.0 : npss(npss_pred[k], npss_truth);
  return ev;
}

}  // namespace inbetween
