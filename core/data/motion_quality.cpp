// Motion-quality measures (see motion_quality.hpp, docs/metrics.md "Motion quality").
#include "core/data/motion_quality.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace inbetween {
namespace {

Eigen::Vector3d at(const JointPositions& p, Eigen::Index t, Eigen::Index j) {
  return p.block<1, 3>(t, 3 * j).transpose().cast<double>();
}

}  // namespace

double max_velocity_change_at(const JointPositions& p, int t) {
  assert(t >= 1 && t + 1 < p.rows());
  double worst = 0;
  for (Eigen::Index j = 0; 3 * j < p.cols(); ++j)
    worst = std::max(worst, (at(p, t + 1, j) - 2 * at(p, t, j) + at(p, t - 1, j)).norm());
  return worst;
}

double velocity_change_p95(const JointPositions& p) {
  if (p.rows() < 3) return 0;
  std::vector<double> v;
  for (int t = 1; t + 1 < p.rows(); ++t) v.push_back(max_velocity_change_at(p, t));
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double mean_jerk(const JointPositions& p) {
  if (p.rows() < 4) return 0;
  double sum = 0;
  long count = 0;
  for (Eigen::Index t = 1; t + 2 < p.rows(); ++t)
    for (Eigen::Index j = 0; 3 * j < p.cols(); ++j) {
      sum += (at(p, t + 2, j) - 3 * at(p, t + 1, j) + 3 * at(p, t, j) - at(p, t - 1, j)).norm();
      ++count;
    }
  return count ? sum / static_cast<double>(count) : 0;
}

double bone_length_deviation_cm(const JointProfile& profile, const JointPositions& p) {
  double sum = 0;
  long count = 0;
  for (int k = 0; k < profile.joint_count(); ++k) {
    const int parent = profile.parents[k];
    const double rest = profile.rest_offsets_cm.row(k).cast<double>().norm();
    if (parent < 0 || rest <= 0) continue;
    for (Eigen::Index t = 0; t < p.rows(); ++t) {
      sum += std::abs((at(p, t, k) - at(p, t, parent)).norm() - rest);
      ++count;
    }
  }
  return count ? sum / static_cast<double>(count) : 0;
}

std::vector<int> foot_joints(const JointProfile& profile) {
  std::vector<int> feet;
  for (const char* name : {"lFoot", "rFoot", "lFoot_end", "rFoot_end"}) {
    auto it = std::find(profile.joint_names.begin(), profile.joint_names.end(), std::string(name));
    if (it != profile.joint_names.end()) feet.push_back(static_cast<int>(it - profile.joint_names.begin()));
  }
  return feet;
}

std::vector<std::vector<bool>> foot_contacts(const JointPositions& truth, const std::vector<int>& feet, double fps) {
  std::vector<std::vector<bool>> contact(truth.rows(), std::vector<bool>(feet.size(), false));
  const double max_step_cm = kContactSpeedCmPerS / fps;
  for (size_t i = 0; i < feet.size(); ++i) {
    const int j = feet[i];
    double lowest = 1e300;
    for (Eigen::Index t = 0; t < truth.rows(); ++t) lowest = std::min(lowest, static_cast<double>(truth(t, 3 * j + 1)));
    for (Eigen::Index t = 1; t < truth.rows(); ++t)
      contact[t][i] = truth(t, 3 * j + 1) - lowest <= kContactHeightCm && (at(truth, t, j) - at(truth, t - 1, j)).norm() < max_step_cm;
  }
  return contact;
}

double foot_skate_cm(const JointPositions& p, const std::vector<int>& feet, const std::vector<std::vector<bool>>& contacts) {
  assert(static_cast<Eigen::Index>(contacts.size()) == p.rows());
  double travel = 0;
  long frames = 0;
  for (Eigen::Index t = 1; t < p.rows(); ++t)
    for (size_t i = 0; i < feet.size(); ++i) {
      if (!contacts[t][i]) continue;
      Eigen::Vector3d d = at(p, t, feet[i]) - at(p, t - 1, feet[i]);
      d.y() = 0;
      travel += d.norm();
      ++frames;
    }
  return frames ? travel / static_cast<double>(frames) : 0;
}

}  // namespace inbetween
