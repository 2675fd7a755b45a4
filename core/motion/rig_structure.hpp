// The hierarchy queries and the structural fallback of the rig mapper: a skeleton's tree with
// the lengths and paths the rules measure, joints found by alias, and each limb's chain found
// from the hierarchy and frame 0's pose. Internal to rig_mapping.cpp (and its tests through
// map_rig). Not for: which profile joint is which (rig_mapping.hpp).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "core/motion/rig_names.hpp"
#include "core/motion/skeleton.hpp"

namespace inbetween::rig_structure {

// The hierarchy with the queries the rules need.
class Tree {
 public:
  explicit Tree(const Skeleton& s) : s_(s), children_(s.joints.size()), depth_(s.joints.size(), 0) {
    for (size_t j = 0; j < s.joints.size(); ++j) {
      words_.push_back(joint_words(s.joints[j].name));
      const int p = s.joints[j].parent;
      if (p >= 0) {
        children_[p].push_back(static_cast<int>(j));
        depth_[j] = depth_[p] + 1;
      }
    }
  }
  int size() const { return static_cast<int>(s_.joints.size()); }
  bool end_site(int j) const { return s_.joints[j].end_site; }
  const JointWords& words(int j) const { return words_[j]; }
  int depth(int j) const { return depth_[j]; }
  int parent(int j) const { return s_.joints[j].parent; }
  const std::vector<int>& children(int j) const { return children_[j]; }
  double bone(int j) const { return s_.joints[j].offset_cm.norm(); }
  // j strictly below `ancestor`.
  bool below(int j, int ancestor) const {
    if (j < 0 || ancestor < 0) return false;
    for (int a = parent(j); a >= 0; a = parent(a))
      if (a == ancestor) return true;
    return false;
  }
  int lca(int a, int b) const {
    if (a < 0 || b < 0) return -1;
    while (a != b) {
      if (depth_[a] >= depth_[b]) a = parent(a);
      else b = parent(b);
      if (a < 0 || b < 0) return -1;
    }
    return a;
  }
  // The child of `ancestor` on the path down to `j` (j itself when it is a child).
  int child_toward(int ancestor, int j) const {
    if (!below(j, ancestor)) return -1;
    while (parent(j) != ancestor) j = parent(j);
    return j;
  }
  // Length of the longest chain below j (sum of bone lengths, file units).
  double reach(int j) const {
    double best = 0;
    for (int c : children_[j]) best = std::max(best, bone(c) + reach(c));
    return best;
  }
  // Joints with channels in the longest-path subtree of j (j included).
  int chain_joints(int j) const {
    int best = 0;
    for (int c : children_[j])
      if (!end_site(c)) best = std::max(best, chain_joints(c));
    return 1 + best;
  }
  // The path from j down the child of longest reach at each step, to a leaf.
  std::vector<int> longest_chain(int j) const {
    std::vector<int> chain = {j};
    while (!children_[j].empty()) {
      int next = children_[j][0];
      for (int c : children_[j])
        if (bone(c) + reach(c) > bone(next) + reach(next)) next = c;
      chain.push_back(next);
      j = next;
    }
    return chain;
  }

 private:
  const Skeleton& s_;
  std::vector<std::vector<int>> children_;
  std::vector<int> depth_;
  std::vector<JointWords> words_;
};

// The first alias (in order) any joint of `side` carries, among joints that pass `ok`; of several
// such joints, the one nearest the root. -1 when none.
template <class Ok>
int find_alias(const Tree& t, Side side, const std::vector<std::string>* aliases, Ok ok) {
  if (!aliases) return -1;
  for (const std::string& alias : *aliases) {
    int best = -1;
    for (int j = 0; j < t.size(); ++j) {
      if (t.end_site(j) || t.words(j).side != side || t.words(j).base != alias || !ok(j)) continue;
      if (best < 0 || t.depth(j) < t.depth(best)) best = j;
    }
    if (best >= 0) return best;
  }
  return -1;
}

// Role results per side: index 0 = right, 1 = left (the profile's r/l prefixes).
struct Limbs {
  int thigh[2] = {-1, -1}, shin[2] = {-1, -1}, foot[2] = {-1, -1};
  int shldr[2] = {-1, -1}, forearm[2] = {-1, -1}, hand[2] = {-1, -1};
  bool complete() const {
    for (int s = 0; s < 2; ++s)
      if (thigh[s] < 0 || shin[s] < 0 || foot[s] < 0 || forearm[s] < 0 || hand[s] < 0) return false;
    return true;
  }
};

// Two consecutive bones of the chain with the largest summed length: returns i so that chain[i]
// → chain[i+1] → chain[i+2] are upper limb, lower limb and the end joint (hip–knee–ankle,
// shoulder–elbow–wrist; the end joint may be an End Site, the wrist of an arm that has no hand
// joint); -1 when the chain is too short.
int longest_two_bones(const Tree& t, const std::vector<int>& chain);

// The structural fallback: the hip is the joint nearest the root where three long chains branch
// (two legs, one spine); the chest is where the spine splits into two long chains (arms) and
// another (neck); in each limb the two longest consecutive bones are upper and lower limb. Left
// and right come from frame 0's pose: up = chest − hip, forward = where the toes point, left =
// up × forward (right-handed axes).
Limbs structural_limbs(const Tree& t, const JointPositions& frame0, int* out_hip, int* out_chest);

// The End Site that stands for a missing end joint below `j` (a hand below the forearm of a rig
// whose arms end in End Sites, a foot below the shin): j's children are all End Sites; of
// several, the farthest. -1 when j has a child with channels or no child.
int end_site_below(const Tree& t, int j);

// Sum of bone lengths from `ancestor` down to `j` (file units); -1 when j is not below it.
double path_length(const Tree& t, int ancestor, int j);

}  // namespace inbetween::rig_structure
