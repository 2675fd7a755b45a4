// Heading and mirroring of poses (see body_frame.hpp).
#include "core/motion/body_frame.hpp"

#include <cassert>
#include <cmath>
#include <string>

#include "core/motion/sides.hpp"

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

AcrossPairs across_pairs(const JointProfile& p) { return {body_across_pairs(p)}; }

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
  SidePartners sides = side_partners(p);
  if (!sides.unpaired.empty()) {
    const std::string& name = p.joint_names[sides.unpaired.front()];
    return Error{"profile " + p.name + ": joint " + name + " has no mirror partner " + mirrored_name(name)};
  }
  return std::move(sides.partner);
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
