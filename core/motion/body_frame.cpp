// Heading and mirroring of poses (see body_frame.hpp).
#include "core/motion/body_frame.hpp"

#include <cassert>
#include <cctype>
#include <cmath>
#include <string>

namespace inbetween {

JointPositions turn(const JointPositions& p, const VerticalTurn& r) {
  assert(p.cols() % 3 == 0);
  JointPositions out(p.rows(), p.cols());
  for (Eigen::Index j = 0; j < p.cols(); j += 3) {
    out.col(j) = r.c * p.col(j) - r.s * p.col(j + 2);
    out.col(j + 1) = p.col(j + 1);
    out.col(j + 2) = r.s * p.col(j) + r.c * p.col(j + 2);
  }
  return out;
}

namespace {

int find_joint(const JointProfile& p, const std::string& name) {
  for (int j = 0; j < p.joint_count(); ++j)
    if (p.joint_names[j] == name) return j;
  return -1;
}

// The name with its side swapped, or "" when the name carries no side.
std::string swapped_side(const std::string& n) {
  for (auto [a, b] : {std::pair{"Right", "Left"}, {"Left", "Right"}, {"right", "left"}, {"left", "right"}}) {
    const std::string sa = a;
    if (const size_t at = n.find(sa); at != std::string::npos) return n.substr(0, at) + b + n.substr(at + sa.size());
  }
  // One-letter prefixes of the acLSTM and many other rigs: rHand / lHand, R_Hand / L_Hand.
  if (n.size() >= 2 && (n[0] == 'r' || n[0] == 'l') && std::isupper(static_cast<unsigned char>(n[1])))
    return std::string(1, n[0] == 'r' ? 'l' : 'r') + n.substr(1);
  if (n.size() >= 2 && (n[0] == 'R' || n[0] == 'L') && (n[1] == '_' || n[1] == '.'))
    return std::string(1, n[0] == 'R' ? 'L' : 'R') + n.substr(1);
  return "";
}

}  // namespace

AcrossPairs across_pairs(const JointProfile& p) {
  AcrossPairs out;
  for (auto [r, l] : {std::pair{"rThigh", "lThigh"}, {"rShldr", "lShldr"}, {"RightUpLeg", "LeftUpLeg"},
                      {"RightArm", "LeftArm"}}) {
    const int jr = find_joint(p, r), jl = find_joint(p, l);
    if (jr >= 0 && jl >= 0) out.right_left.push_back({jr, jl});
  }
  if (out.right_left.empty())
    for (auto [r, l] : {std::pair{"rButtock", "lButtock"}, {"rCollar", "lCollar"}}) {
      const int jr = find_joint(p, r), jl = find_joint(p, l);
      if (jr >= 0 && jl >= 0) out.right_left.push_back({jr, jl});
    }
  return out;
}

VerticalTurn facing_turn(const Eigen::Ref<const Eigen::RowVectorXf>& pose, const AcrossPairs& pairs) {
  double ax = 0, az = 0;
  for (auto [r, l] : pairs.right_left) {
    ax += pose(3 * l) - pose(3 * r);
    az += pose(3 * l + 2) - pose(3 * r + 2);
  }
  const double len = std::hypot(ax, az);
  if (!(len >= kMinAcrossCm)) return {};
  // Turn (ax, az) onto +X: c = ax/len, s = −az/len, since (c·ax − s·az, s·ax + c·az) = (len, 0).
  return {static_cast<float>(ax / len), static_cast<float>(-az / len)};
}

Result<std::vector<int>> mirror_map(const JointProfile& p) {
  std::vector<int> m(p.joint_count());
  for (int j = 0; j < p.joint_count(); ++j) {
    const std::string other = swapped_side(p.joint_names[j]);
    if (other.empty()) {
      m[j] = j;
      continue;
    }
    const int k = find_joint(p, other);
    if (k < 0)
      return Error{"profile " + p.name + ": joint " + p.joint_names[j] + " has no mirror partner " + other};
    m[j] = k;
  }
  return m;
}

JointPositions mirror_positions(const JointPositions& p, const std::vector<int>& mirror) {
  assert(p.cols() == 3 * static_cast<Eigen::Index>(mirror.size()));
  JointPositions out(p.rows(), p.cols());
  for (size_t j = 0; j < mirror.size(); ++j) {
    const Eigen::Index from = 3 * static_cast<Eigen::Index>(mirror[j]), to = 3 * static_cast<Eigen::Index>(j);
    out.col(to) = -p.col(from);
    out.col(to + 1) = p.col(from + 1);
    out.col(to + 2) = p.col(from + 2);
  }
  return out;
}

}  // namespace inbetween
