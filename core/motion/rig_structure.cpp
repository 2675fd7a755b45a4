// The rig mapper's structural fallback and hierarchy measures (see rig_structure.hpp).
#include "core/motion/rig_structure.hpp"

#include <algorithm>

namespace inbetween::rig_structure {

// Two consecutive bones of the chain with the largest summed length: returns i so that chain[i]
// → chain[i+1] → chain[i+2] are upper limb, lower limb and the end joint (hip–knee–ankle,
// shoulder–elbow–wrist; the end joint may be an End Site, the wrist of an arm that has no hand
// joint); -1 when the chain is too short.
int longest_two_bones(const Tree& t, const std::vector<int>& chain) {
  int best = -1;
  double best_len = -1;
  for (size_t i = 0; i + 2 < chain.size(); ++i) {
    const double len = t.bone(chain[i + 1]) + t.bone(chain[i + 2]);
    if (len > best_len) best_len = len, best = static_cast<int>(i);
  }
  return best;
}

// The structural fallback: the hip is the joint nearest the root where three long chains branch
// (two legs, one spine); the chest is where the spine splits into two long chains (arms) and
// another (neck); in each limb the two longest consecutive bones are upper and lower limb. Left
// and right come from frame 0's pose: up = chest − hip, forward = where the toes point, left =
// up × forward (right-handed axes).
Limbs structural_limbs(const Tree& t, const JointPositions& frame0, int* out_hip, int* out_chest) {
  Limbs limbs;
  auto long_children = [&](int j, int min_joints) {
    std::vector<int> out;
    for (int c : t.children(j))
      if (!t.end_site(c) && t.chain_joints(c) >= min_joints) out.push_back(c);
    return out;
  };
  auto chest_in = [&](int top) {
    // Breadth first from `top`: the first joint with ≥ 2 arm-long branches and one more branch.
    std::vector<int> queue = {top};
    for (size_t q = 0; q < queue.size(); ++q) {
      const int j = queue[q];
      if (long_children(j, 3).size() >= 2 && long_children(j, 1).size() >= 3) return j;
      for (int c : t.children(j)) queue.push_back(c);
    }
    return -1;
  };
  int hip = -1, chest = -1, spine = -1;
  std::vector<int> legs;
  for (int j = 0; j < t.size() && hip < 0; ++j) {
    const std::vector<int> branches = long_children(j, 3);
    if (branches.size() < 2) continue;
    for (int b : branches) {
      const int c = chest_in(b);
      if (c < 0) continue;
      spine = b, chest = c;
      break;
    }
    if (spine < 0) continue;
    for (int b : branches)
      if (b != spine) legs.push_back(b);
    // Legs that hang from a pelvis joint beside the spine (DAZ Genesis: hip → pelvis → thighs,
    // hip → abdomen): the pelvis's long branches are the legs.
    if (legs.size() == 1 && long_children(legs[0], 3).size() >= 2) legs = long_children(legs[0], 3);
    std::sort(legs.begin(), legs.end(), [&](int a, int b) { return t.reach(a) > t.reach(b); });
    if (legs.size() >= 2) hip = j;
  }
  if (hip < 0) return limbs;
  *out_hip = hip;
  *out_chest = chest;
  std::vector<int> arms = long_children(chest, 3);
  std::sort(arms.begin(), arms.end(), [&](int a, int b) { return t.reach(a) > t.reach(b); });
  auto at = [&](int j) { return Eigen::Vector3f(frame0.block<1, 3>(0, 3 * j).transpose()); };
  const Eigen::Vector3f up = (at(chest) - at(hip)).normalized();
  struct Found { int top, mid, end; };
  auto limb = [&](int branch) -> Found {
    const std::vector<int> chain = t.longest_chain(branch);
    const int i = longest_two_bones(t, chain);
    if (i < 0) return {-1, -1, -1};
    return {chain[i], chain[i + 1], chain[i + 2]};
  };
  const Found leg0 = limb(legs[0]), leg1 = limb(legs[1]);
  if (leg0.top < 0 || leg1.top < 0 || arms.size() < 2) return limbs;
  Eigen::Vector3f forward = Eigen::Vector3f::Zero();
  for (const Found& l : {leg0, leg1}) {
    const std::vector<int> toe = t.longest_chain(l.end);
    forward += at(toe.back()) - at(l.end);
  }
  forward -= forward.dot(up) * up;
  const Eigen::Vector3f left = up.cross(forward);
  if (forward.norm() < 1e-6f || !left.allFinite()) return limbs;
  const bool leg0_left = (at(leg0.top) - at(hip)).dot(left) > (at(leg1.top) - at(hip)).dot(left);
  const Found& lleg = leg0_left ? leg0 : leg1;
  const Found& rleg = leg0_left ? leg1 : leg0;
  limbs.thigh[0] = rleg.top, limbs.shin[0] = rleg.mid, limbs.foot[0] = rleg.end;
  limbs.thigh[1] = lleg.top, limbs.shin[1] = lleg.mid, limbs.foot[1] = lleg.end;
  const Found arm0 = limb(arms[0]), arm1 = limb(arms[1]);
  if (arm0.top < 0 || arm1.top < 0) return limbs;
  const bool arm0_left = (at(arm0.top) - at(chest)).dot(left) > (at(arm1.top) - at(chest)).dot(left);
  const Found& larm = arm0_left ? arm0 : arm1;
  const Found& rarm = arm0_left ? arm1 : arm0;
  limbs.shldr[0] = rarm.top, limbs.forearm[0] = rarm.mid, limbs.hand[0] = rarm.end;
  limbs.shldr[1] = larm.top, limbs.forearm[1] = larm.mid, limbs.hand[1] = larm.end;
  return limbs;
}

// The End Site that stands for a missing end joint below `j` (a hand below the forearm of a rig
// whose arms end in End Sites, a foot below the shin): j's children are all End Sites; of
// several, the farthest. -1 when j has a child with channels or no child.
int end_site_below(const Tree& t, int j) {
  if (j < 0) return -1;
  int best = -1;
  for (int c : t.children(j)) {
    if (!t.end_site(c)) return -1;
    if (best < 0 || t.bone(c) > t.bone(best)) best = c;
  }
  return best;
}

// Sum of bone lengths from `ancestor` down to `j` (file units); -1 when j is not below it.
double path_length(const Tree& t, int ancestor, int j) {
  double len = 0;
  for (; j >= 0 && j != ancestor; j = t.parent(j)) len += t.bone(j);
  return j == ancestor ? len : -1;
}

}  // namespace inbetween::rig_structure
