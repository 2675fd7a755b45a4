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
  double lowest = 1e300;
  for (const Leg& l : legs)
    for (int t = 0; t < rows; ++t) lowest = std::min(lowest, static_cast<double>(p(t, 3 * l.ankle + 1)));
  const int ankle = legs[leg].ankle;
  const double max_step_cm = options.contact_speed_cm_per_s / fps;
  // planted[t]: low at row t and slow from row t − 1 to t (the skate measure's rule); the hold
  // then covers both ends of that step, rows t − 1 and t.
  std::vector<bool> planted(rows, false);
  for (int t = 1; t < rows; ++t)
    planted[t] = p(t, 3 * ankle + 1) - lowest <= options.contact_height_cm &&
                 (at(p, t, ankle) - at(p, t - 1, ankle)).norm() < max_step_cm;
  auto add = [&](int first, int last) {
    FootContact c{first, last, Eigen::Vector3d::Zero()};
    if (first == 0) {
      c.anchor = at(p, 0, ankle);
    } else if (last == rows - 1) {
      c.anchor = at(p, rows - 1, ankle);
    } else {
      for (int t = first; t <= last; ++t) c.anchor += at(p, t, ankle);
      c.anchor /= last - first + 1;
    }
    contacts.push_back(c);
  };
  for (int t = 1; t < rows;) {
    if (!planted[t]) {
      ++t;
      continue;
    }
    int last = t;
    while (last + 1 < rows && planted[last + 1]) ++last;
    const int first = t - 1;
    if (first == 0 && last == rows - 1) {
      // Planted at both keys: each half holds its own key's foot.
      const int mid = (rows - 1) / 2;
      add(0, mid);
      add(mid + 1, rows - 1);
    } else {
      add(first, last);
    }
    t = last + 1;
  }
  return contacts;
}

void solve_two_bone_ik(const Eigen::Vector3d& hip, const Eigen::Vector3d& knee, const Eigen::Vector3d& ankle,
                       const Eigen::Vector3d& target, Eigen::Vector3d& out_knee, Eigen::Vector3d& out_ankle) {
  const double thigh = (knee - hip).norm(), shin = (ankle - knee).norm();
  const Eigen::Vector3d d = target - hip;
  const double distance = d.norm();
  if (distance < 1e-9) {  // the target at the hip: no direction to bend towards
    out_knee = knee;
    out_ankle = ankle;
    return;
  }
  const Eigen::Vector3d u = d / distance;
  const double reach = std::clamp(distance, std::abs(thigh - shin), thigh + shin);
  // Law of cosines: the knee's projection on the hip → target line and its distance from it.
  const double along = reach > 0 ? (thigh * thigh + reach * reach - shin * shin) / (2 * reach) : 0.0;
  const double off = std::sqrt(std::max(0.0, thigh * thigh - along * along));
  Eigen::Vector3d bend = (knee - hip) - (knee - hip).dot(u) * u;  // the given knee's side, ⊥ u
  if (bend.norm() < 1e-9) bend = u.unitOrthogonal();              // a straight leg: any side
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
      double total = 0;
      Eigen::Vector3d held = Eigen::Vector3d::Zero();
      for (const FootContact& c : contacts) {
        const double w = hold_weight(c, t, rows, blend);
        total += w;
        held += w * c.anchor;
      }
      if (total <= 0) continue;  // no hold reaches this row: bit for bit
      const Eigen::Vector3d ankle = at(transition, t, leg.ankle);
      // Partition of unity: the original ankle keeps what the holds leave (nothing above 1).
      const Eigen::Vector3d target = total >= 1 ? Eigen::Vector3d(held / total) : Eigen::Vector3d(held + (1 - total) * ankle);
      Eigen::Vector3d knee_new, ankle_new;
      solve_two_bone_ik(at(transition, t, leg.hip), at(transition, t, leg.knee), ankle, target, knee_new, ankle_new);
      set(out, t, leg.knee, knee_new);
      set(out, t, leg.ankle, ankle_new);
      for (int k : leg.foot) set(out, t, k, at(transition, t, k) + (ankle_new - ankle));
    }
  }
  return out;
}

bool foot_cleanup_by_default(Method method, int frames) {
  (void)method;
  (void)frames;
  return false;
}

}  // namespace inbetween
