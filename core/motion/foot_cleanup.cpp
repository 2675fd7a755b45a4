// Foot-contact clean-up: contacts, the hold with its blend, two-bone IK (see foot_cleanup.hpp,
// docs/metrics.md "Foot clean-up").
#include "core/motion/foot_cleanup.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace inbetween {
namespace {

Eigen::Vector3d at(const JointPositions& p, Eigen::Index t, int j) {
  return p.block<1, 3>(t, 3 * j).transpose().cast<double>();
}

void set(JointPositions& p, Eigen::Index t, int j, const Eigen::Vector3d& v) {
  p.block<1, 3>(t, 3 * j) = v.transpose().cast<float>();
}

int joint_named(const JointProfile& profile, const std::string& name) {
  auto it = std::find(profile.joint_names.begin(), profile.joint_names.end(), name);
  return it == profile.joint_names.end() ? -1 : static_cast<int>(it - profile.joint_names.begin());
}

double smoothstep(double x) { return x * x * (3 - 2 * x); }

// Hold weight of contact c at row t: 1 inside, smoothstep down to 0 over `blend` rows outside;
// times an envelope that is 0 at each key the contact does not contain, so a key not in the
// contact keeps its own foot without a jump next to it.
double hold_weight(const FootContact& c, int t, int rows, int blend) {
  const int distance = t < c.first ? c.first - t : t > c.last ? t - c.last : 0;
  double w = distance == 0 ? 1.0 : distance <= blend ? smoothstep(1.0 - distance / (blend + 1.0)) : 0.0;
  if (blend > 0)
    for (int key : {0, rows - 1})
      if (key < c.first || key > c.last) w *= smoothstep(std::min(1.0, std::abs(t - key) / (blend + 1.0)));
  return w;
}

}  // namespace

std::vector<Leg> profile_legs(const JointProfile& profile) {
  std::vector<Leg> legs;
  for (const char* name : {"lFoot", "rFoot"}) {
    Leg leg;
    leg.ankle = joint_named(profile, name);
    if (leg.ankle < 0) continue;
    leg.knee = profile.parents[leg.ankle];
    if (leg.knee < 0) continue;
    leg.hip = profile.parents[leg.knee];
    if (leg.hip < 0) continue;
    // Descendants of the ankle: the profile is parent-before-child, so one pass finds them all.
    std::vector<bool> below(profile.joint_count(), false);
    below[leg.ankle] = true;
    for (int k = leg.ankle + 1; k < profile.joint_count(); ++k)
      if (profile.parents[k] >= 0 && below[profile.parents[k]]) {
        below[k] = true;
        leg.foot.push_back(k);
      }
    legs.push_back(leg);
  }
  return legs;
}

std::vector<FootContact> foot_contacts_of_leg(const JointPositions& p, const std::vector<Leg>& legs, size_t leg,
                                              double fps, const FootCleanupOptions& options) {
  std::vector<FootContact> contacts;
  const int rows = static_cast<int>(p.rows());
  if (rows < 2 || leg >= legs.size()) return contacts;
  const int ankle = legs[leg].ankle, toe = legs[leg].foot.empty() ? -1 : legs[leg].foot.back();
  // The floor of each kind of joint: the lowest ankle (toe) of any leg over the rows.
  double ankle_floor = 1e300, toe_floor = 1e300;
  for (const Leg& l : legs)
    for (int t = 0; t < rows; ++t) {
      ankle_floor = std::min(ankle_floor, static_cast<double>(p(t, 3 * l.ankle + 1)));
      if (!l.foot.empty()) toe_floor = std::min(toe_floor, static_cast<double>(p(t, 3 * l.foot.back() + 1)));
    }
  const double max_step_cm = options.contact_speed_cm_per_s / fps;
  // Joint j planted at row t ≥ 1: low at t and slow from t − 1 to t (the skate measure's rule).
  auto planted = [&](int j, double floor, int t) {
    return j >= 0 && p(t, 3 * j + 1) - floor <= options.contact_height_cm && (at(p, t, j) - at(p, t - 1, j)).norm() < max_step_cm;
  };
  for (int t = 1; t < rows;) {
    if (!planted(ankle, ankle_floor, t) && !planted(toe, toe_floor, t)) {
      ++t;
      continue;
    }
    FootContact c;
    c.first = t - 1;  // both ends of each slow step are held
    c.offset.push_back(Eigen::Vector3d::Zero());
    for (c.last = t; c.last < rows && (planted(ankle, ankle_floor, c.last) || planted(toe, toe_floor, c.last)); ++c.last) {
      // Cancel the step of the joint that bears the weight: the toe once it is down, else the heel.
      const int held = planted(toe, toe_floor, c.last) ? toe : ankle;
      Eigen::Vector3d step = at(p, c.last, held) - at(p, c.last - 1, held);
      step.y() = 0;  // horizontal only: heights stay the method's
      // Only the slide beyond the residual the capture itself has is taken out.
      const double length = step.norm(), residual = options.residual_slide_cm_per_s / fps;
      step *= length > residual ? 1.0 - residual / length : 0.0;
      c.offset.push_back(c.offset.back() - step);
    }
    --c.last;
    t = c.last + 1;
    // Where the foot is held: at a key it holds the key's foot; between the keys, where it stood on
    // average; a contact with both keys holds each key's foot, handing over around its middle.
    const int n = c.last - c.first + 1;
    const bool at_start = c.first == 0, at_end = c.last == rows - 1;
    const Eigen::Vector3d to_end = -c.offset.back();  // makes the offset 0 at the last row
    if (at_start && at_end) {
      const int blend = std::max(1, options.blend_frames), mid = (n - 1) / 2;
      for (int i = 0; i < n; ++i)
        c.offset[i] += smoothstep(std::clamp((i - (mid - blend)) / (2.0 * blend), 0.0, 1.0)) * to_end;
    } else if (at_end) {
      for (auto& o : c.offset) o += to_end;
    } else if (!at_start) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& o : c.offset) mean += o;
      mean /= n;
      for (auto& o : c.offset) o -= mean;
    }
    contacts.push_back(std::move(c));
  }
  return contacts;
}

void solve_two_bone_ik(const Eigen::Vector3d& hip, const Eigen::Vector3d& knee, const Eigen::Vector3d& ankle,
                       const Eigen::Vector3d& target, const Eigen::Vector3d& forward, Eigen::Vector3d& out_knee,
                       Eigen::Vector3d& out_ankle) {
  const double thigh = (knee - hip).norm(), shin = (ankle - knee).norm();
  const Eigen::Vector3d d = target - hip;
  const double distance = d.norm(), leg = (ankle - hip).norm();
  if (distance < 1e-9 || leg < 1e-9) {  // the target or the ankle at the hip: no direction to bend towards
    out_knee = knee;
    out_ankle = ankle;
    return;
  }
  const Eigen::Vector3d u = d / distance, u0 = (ankle - hip) / leg;
  const double reach = std::clamp(distance, std::abs(thigh - shin), thigh + shin);
  // Law of cosines: the knee's projection on the hip → target line and its distance from it.
  const double along = reach > 0 ? (thigh * thigh + reach * reach - shin * shin) / (2 * reach) : 0.0;
  const double off = std::sqrt(std::max(0.0, thigh * thigh - along * along));
  // The plane: the given knee's offset from its hip → ankle line; for a leg straighter than
  // kStraightLegCm, `forward` fills in what that offset no longer says (continuously).
  Eigen::Vector3d pole = (knee - hip) - (knee - hip).dot(u0) * u0;
  const double bent = pole.norm();
  if (bent < kStraightLegCm) {
    Eigen::Vector3d ahead = forward - forward.dot(u0) * u0;
    if (ahead.norm() < 1e-9) ahead = u0.unitOrthogonal();
    pole += (kStraightLegCm - bent) * ahead.normalized();
  }
  Eigen::Vector3d bend = pole - pole.dot(u) * u;
  if (bend.norm() < 1e-9) bend = u.unitOrthogonal();  // the target along the pole itself
  bend.normalize();
  out_knee = hip + along * u + off * bend;
  out_ankle = hip + reach * u;
}

JointPositions clean_foot_contacts(const JointPositions& transition, const JointProfile& profile, double fps,
                                   const FootCleanupOptions& options) {
  JointPositions out = transition;
  const int rows = static_cast<int>(transition.rows());
  if (!options.enabled || rows < 3 || fps <= 0 || transition.cols() != profile.feature_dim()) return out;
  const std::vector<Leg> legs = profile_legs(profile);
  const int blend = std::max(0, options.blend_frames);
  for (size_t l = 0; l < legs.size(); ++l) {
    const Leg& leg = legs[l];
    const std::vector<FootContact> contacts = foot_contacts_of_leg(transition, legs, l, fps, options);
    if (contacts.empty()) continue;
    for (int t = 1; t + 1 < rows; ++t) {  // the keys, rows 0 and f − 1, are never written
      // Each contact moves the foot by its offset: on its rows the step cancellation, outside them
      // the offset at its nearest row, faded; so a fade carries only what the contact left at its
      // end, not the gap to a foot that has lifted and moved on.
      const Eigen::Vector3d ankle = at(transition, t, leg.ankle);
      double total = 0;
      Eigen::Vector3d offset = Eigen::Vector3d::Zero();
      for (const FootContact& c : contacts) {
        const double w = hold_weight(c, t, rows, blend);
        if (w <= 0) continue;
        total += w;
        offset += w * c.offset[std::clamp(t, c.first, c.last) - c.first];
      }
      if (total <= 0) continue;  // no hold reaches this row: bit for bit
      const Eigen::Vector3d target = ankle + offset / std::max(1.0, total);  // weights above 1 share the move
      Eigen::Vector3d knee_new, ankle_new;
      const Eigen::Vector3d forward = leg.foot.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(at(transition, t, leg.foot[0]) - ankle);
      solve_two_bone_ik(at(transition, t, leg.hip), at(transition, t, leg.knee), ankle, target, forward, knee_new, ankle_new);
      set(out, t, leg.knee, knee_new);
      set(out, t, leg.ankle, ankle_new);
      for (int k : leg.foot) set(out, t, k, at(transition, t, k) + (ankle_new - ankle));
    }
  }
  return out;
}

// Measured with `inbetween eval --model assets/models/general.safetensors ../shared/data/cmu-aclstm/martial
// ../shared/data/cmu-aclstm/indian <tools/unpack_bandai> --on validation --length F --stride 15
// --feet none|clean --json` (docs/metrics.md "Foot clean-up"): Eq. 1 (features, cm) none → clean
// and foot skate (cm per planted frame) none → clean, the full hold (residual 0):
//   F = 5  (825 animations): INTER 2.803 → 2.801, skate 0.399 → 0.396; SLERP 2.881 → 2.871, 0.405 → 0.393;
//          HERMITE 3.338 → 3.348, 0.571 → 0.494; ARTN 1.370 → 1.376, 0.335 → 0.296; ARTN+ 1.367 → 1.373, 0.335 → 0.296
//   F = 15 (776): INTER 20.269 → 20.279, 1.289 → 1.283; SLERP 20.833 → 20.851, 1.281 → 1.249;
//          HERMITE 20.009 → 19.976, 1.285 → 1.191; ARTN 7.415 → 7.874 (+6.2 %), 0.529 → 0.384; ARTN+ 7.414 → 7.873 (+6.2 %)
//   F = 30 (704): INTER 38.564 → 38.629, 2.023 → 2.027 (skate up); SLERP 39.325 → 39.396, 2.041 → 2.039;
//          HERMITE 38.455 → 38.424, 2.036 → 2.017; ARTN 12.859 → 13.546 (+5.3 %), 0.573 → 0.374; ARTN+ 12.853 → 13.566 (+5.5 %), 0.572 → 0.368
//   F = 45 (632): INTER 40.978 → 41.075, 1.977 → 1.970; SLERP 42.247 → 42.389, 1.996 → 1.986;
//          HERMITE 42.255 → 42.194, 2.059 → 2.029; ARTN 16.610 → 17.292 (+4.1 %), 0.609 → 0.419; ARTN+ 16.603 → 17.307 (+4.2 %), 0.608 → 0.417
//   F = 60 (563): INTER 45.009 → 45.171, 1.950 → 1.943; SLERP 46.608 → 46.839, 1.963 → 1.953;
//          HERMITE 45.720 → 45.770, 1.998 → 1.980; ARTN 20.710 → 21.312 (+2.9 %), 0.660 → 0.479; ARTN+ 20.702 → 21.360 (+3.2 %), 0.659 → 0.477
// (ground truth's own skate 0.287, 0.308, 0.306, 0.305, 0.303). With residual_slide_cm_per_s = 15
// (`--feet default`, which applies these options), ARTN / ARTN+: F = 15 Eq. 1 +1.43 % / +1.43 %,
// skate 0.529 → 0.465; F = 30 +1.00 % / +1.03 %, 0.572 → 0.488 (ARTN+); F = 45 +0.71 % / +0.66 %,
// 0.608 → 0.529; F = 60 +0.44 % / +0.53 %, 0.659 → 0.583; with 7.5 cm/s F = 15 and 30 rise by
// more than 2 % (+3.4 %, +2.8 %). INTER at 30 frames: neither hold lowers skate.
FootCleanupOptions foot_cleanup_default(Method method, int frames) {
  constexpr int kMeasured[] = {5, 15, 30, 45, 60};
  int nearest = kMeasured[0];
  for (int f : kMeasured)
    if (std::abs(f - frames) < std::abs(nearest - frames)) nearest = f;
  FootCleanupOptions options;
  switch (method) {
    case Method::kInter: options.enabled = nearest != 30; break;
    case Method::kSlerp:
    case Method::kHermite: break;
    case Method::kArtn:
    case Method::kArtnPlus:
      if (nearest > 5) options.residual_slide_cm_per_s = kFootLearnedResidualSlideCmPerS;
      break;
    case Method::kGroundTruth: options.enabled = false; break;
  }
  return options;
}

}  // namespace inbetween
