// Units, up axis and body height of a rig (see rig_space.hpp).
#include "core/motion/rig_space.hpp"

#include <algorithm>
#include <cmath>

namespace inbetween {

const std::vector<LengthUnit>& length_units() {
  static const std::vector<LengthUnit> units = {
      {"mm", 0.1}, {"cm", 1.0}, {"in", 2.54}, {"cmu-asf", 2.54 / 0.45}, {"dm", 10.0}, {"m", 100.0}};
  return units;
}

Result<LengthUnit> length_unit_named(const std::string& name) {
  std::string names;
  for (const LengthUnit& u : length_units()) {
    if (name == u.name) return u;
    names += (names.empty() ? "" : ", ") + std::string(u.name);
  }
  return Error{"unit '" + name + "' is not one of " + names};
}

std::string UpAxis::name() const { return std::string(sign < 0 ? "-" : "") + (axis == 2 ? "Z" : "Y"); }

Result<UpAxis> up_axis_named(const std::string& name) {
  for (int axis : {1, 2})
    for (int sign : {1, -1}) {
      UpAxis u{axis, sign};
      const std::string n = u.name();
      if (name == n || (name.size() == n.size() + 1 && name[0] == '+' && name.compare(1, n.size(), n) == 0)) return u;
    }
  return Error{"up axis '" + name + "' is not one of Y, -Y, Z, -Z"};
}

Eigen::Matrix3f to_y_up(const UpAxis& up) {
  Eigen::Matrix3f r;
  if (up.axis == 1 && up.sign > 0) r.setIdentity();
  else if (up.axis == 1) r << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // 180° about X
  else if (up.sign > 0) r << 1, 0, 0, 0, 0, 1, 0, -1, 0;    // −90° about X: (x, y, z) → (x, z, −y)
  else r << 1, 0, 0, 0, 0, -1, 0, 1, 0;                     // +90° about X: (x, y, z) → (x, −z, y)
  return r;
}

namespace {

// Sum of bone lengths from `ancestor` down to `j` (file units); -1 when j is not below it.
double chain_length(const Skeleton& s, int ancestor, int j) {
  double len = 0;
  for (; j >= 0 && j != ancestor; j = s.joints[j].parent) len += s.joints[j].offset_cm.norm();
  return j == ancestor ? len : -1;
}

int profile_index(const JointProfile& p, const std::string& name) {
  for (int k = 0; k < p.joint_count(); ++k)
    if (p.joint_names[k] == name) return k;
  return -1;
}

}  // namespace

double chain_height(const Skeleton& s, const JointProfile& p, const RigMapping& m) {
  const int hip = profile_index(p, "hip"), head = profile_index(p, "head");
  const int toes[2] = {profile_index(p, "rFoot_end"), profile_index(p, "lFoot_end")};
  if (hip < 0 || head < 0 || m.skeleton_joint[hip] < 0 || m.skeleton_joint[head] < 0) return 0;
  const double up = chain_length(s, m.skeleton_joint[hip], m.skeleton_joint[head]);
  double down = -1;
  for (int t : toes)
    if (t >= 0 && m.skeleton_joint[t] >= 0) down = std::max(down, chain_length(s, m.skeleton_joint[hip], m.skeleton_joint[t]));
  return up < 0 || down < 0 ? 0 : up + down;
}

double chain_height(const JointProfile& p) {
  auto up_to = [&](int k, int ancestor) {
    double len = 0;
    for (; k >= 0 && k != ancestor; k = p.parents[k]) len += p.rest_offsets_cm.row(k).norm();
    return len;
  };
  const int hip = profile_index(p, "hip"), head = profile_index(p, "head");
  const int r = profile_index(p, "rFoot_end"), l = profile_index(p, "lFoot_end");
  if (hip < 0 || head < 0 || r < 0 || l < 0) return 0;
  return up_to(head, hip) + std::max(up_to(r, hip), up_to(l, hip));
}

double leaf_span_height(const Skeleton& s) {
  // Tree diameter by two passes of "farthest joint" along the bones (undirected).
  const int n = static_cast<int>(s.joints.size());
  if (n == 0) return 0;
  std::vector<std::vector<std::pair<int, double>>> adj(n);
  for (int j = 0; j < n; ++j)
    if (s.joints[j].parent >= 0) {
      const double len = s.joints[j].offset_cm.norm();
      adj[j].push_back({s.joints[j].parent, len});
      adj[s.joints[j].parent].push_back({j, len});
    }
  auto farthest = [&](int from, double* out_dist) {
    std::vector<double> dist(n, -1);
    std::vector<int> stack = {from};
    dist[from] = 0;
    int best = from;
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      if (dist[j] > dist[best]) best = j;
      for (auto [k, len] : adj[j])
        if (dist[k] < 0) dist[k] = dist[j] + len, stack.push_back(k);
    }
    *out_dist = dist[best];
    return best;
  };
  double d = 0;
  const int a = farthest(0, &d);
  farthest(a, &d);
  return d / 1.25;
}

LengthUnit guess_unit(double height) {
  LengthUnit best = length_units()[1];
  double best_err = 1e300;
  for (const LengthUnit& u : length_units()) {
    const double err = std::abs(std::log(std::max(height, 1e-9) * u.cm / kTypicalHeightCm));
    if (err < best_err) best_err = err, best = u;
  }
  return best;
}

UpAxis guess_up(const Clip& clip, const JointPositions& positions, const RigMapping* m, const JointProfile* p) {
  const int frames = static_cast<int>(positions.rows());
  if (frames == 0) return {};
  Eigen::Vector3d dir = Eigen::Vector3d::Zero();
  const int hip = p ? profile_index(*p, "hip") : -1, head = p ? profile_index(*p, "head") : -1;
  if (m && hip >= 0 && head >= 0 && m->skeleton_joint[hip] >= 0 && m->skeleton_joint[head] >= 0) {
    const int jh = m->skeleton_joint[hip], jd = m->skeleton_joint[head];
    const int step = std::max(1, frames / 200);
    for (int f = 0; f < frames; f += step)
      dir += (positions.block<1, 3>(f, 3 * jd) - positions.block<1, 3>(f, 3 * jh)).transpose().cast<double>();
  } else {
    const int n = static_cast<int>(clip.skeleton.joints.size());
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d q = positions.block<1, 3>(0, 3 * j).transpose().cast<double>();
      lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    }
    dir = hi - lo;  // extents: the sign cannot be told from a box
  }
  UpAxis up;
  up.axis = std::abs(dir.z()) > std::abs(dir.y()) ? 2 : 1;
  up.sign = dir[up.axis] < 0 ? -1 : 1;
  return up;
}

Result<RigSpace> rig_space(const Clip& clip, const JointPositions& positions, const JointProfile& p,
                           const RigMapping& m, const std::string& unit, const std::string& up) {
  RigSpace s;
  s.height = chain_height(clip.skeleton, p, m);
  if (s.height <= 0) s.height = leaf_span_height(clip.skeleton);
  if (unit.empty()) {
    s.unit = guess_unit(s.height);
  } else {
    auto u = length_unit_named(unit);
    if (!u) return Error{u.message()};
    s.unit = *u, s.unit_guessed = false;
  }
  if (up.empty()) {
    s.up = guess_up(clip, positions, &m, &p);
  } else {
    auto a = up_axis_named(up);
    if (!a) return Error{a.message()};
    s.up = *a, s.up_guessed = false;
  }
  return s;
}

}  // namespace inbetween
