// Tests of SLERP, the DCC baseline (core/slerp.hpp), on clips and profiles built in code: the keys
// bit for bit, every local rotation on the geodesic between the keys, the root lerped, Euler wraps
// taken the short way, two channel orders round-tripping, and the positions-only variant.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "core/slerp.hpp"
#include "motion_fixtures.hpp"

namespace inbetween {
namespace {

constexpr double kAngleTol_rad = 1e-9;      // Euler → matrix → Euler → matrix in double
constexpr double kAxisTol = 1e-9;           // 1 − cos of the angle between rotation axes
constexpr double kChannelTol_deg = 1e-9;    // channel values recomputed in double
constexpr double kPositionTol_cm = 1e-4;    // float positions of a skeleton ~100 cm across
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

using test::make_joint;

// root: Xposition Yposition Zposition Zrotation Xrotation Yrotation (columns 0–5, order ZXY);
// spine: Xrotation Yrotation Zrotation (columns 6–8, order XYZ); arm: Zrotation (column 9).
constexpr int kRootX = 0, kRootY = 1, kRootZ = 2, kRootRz = 3, kRootRx = 4, kRootRy = 5;
constexpr int kSpineRx = 6, kSpineRy = 7, kSpineRz = 8, kArmRz = 9;
constexpr int kRoot = 0, kSpine = 1;  // joint indices (3 is the arm)

// A clip of `frames` frames of that skeleton, every value 0 (the tests set the key rows).
Clip three_joint_clip(int frames) {
  using C = Channel;
  Clip clip;
  clip.source = "three-joint.bvh";
  Skeleton& s = clip.skeleton;
  s.joints.push_back(make_joint("root", -1, {0, 0, 0}, {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation}, 0));
  s.joints.push_back(make_joint("spine", 0, {0, 10, 0}, {C::Xrotation, C::Yrotation, C::Zrotation}, 6));
  s.joints.push_back(make_joint("spine_end", 1, {0, 10, 0}, {}, 9, true));
  s.joints.push_back(make_joint("arm", 1, {5, 0, 0}, {C::Zrotation}, 9));
  s.joints.push_back(make_joint("arm_end", 3, {5, 0, 0}, {}, 10, true));
  clip.channels = ChannelMatrix::Zero(frames, s.channel_count());
  return clip;
}

// Keys at clip frames 2 and 10 (n = 9 rows, u = i/8), the frames around them filled with values
// no method should read. Key values are not round in binary (1/3, 0.1 + 0.2) on purpose.
constexpr int kFirst = 2, kLast = 10, kRows = kLast - kFirst + 1;
Clip keyed_clip() {
  Clip clip = three_joint_clip(13);
  clip.channels.setConstant(77.0);
  auto& a = clip.channels;
  const double first[10] = {1.0 / 3, 90.1, -4.7, -30.0, -50.0 + 0.1 + 0.2, 70.0, -100.0, 40.0 / 3, -160.0, 12.5};
  const double last[10] = {40.2, 95.0 / 7, -10.9, 60.0, 20.0, -35.5, -10.0, 80.0, 5.0 / 3, -48.0};
  for (int c = 0; c < 10; ++c) a(kFirst, c) = first[c], a(kLast, c) = last[c];
  return clip;
}

Eigen::Matrix3d rotation_at(const Clip& clip, const ChannelMatrix& rows, int row, int joint) {
  return joint_rotation(clip.skeleton.joints[joint], rows.row(row).data());
}

TEST(Slerp, KeysAreTheClipRowsBitForBit) {
  const Clip clip = keyed_clip();
  const Result<ChannelMatrix> out = slerp_channels(clip, kFirst, kLast);
  ASSERT_TRUE(out) << out.message();
  ASSERT_EQ(out->rows(), kRows);
  ASSERT_EQ(out->cols(), clip.channels.cols());
  const size_t bytes = sizeof(double) * static_cast<size_t>(clip.channels.cols());
  EXPECT_EQ(std::memcmp(out->row(0).data(), clip.channels.row(kFirst).data(), bytes), 0);
  EXPECT_EQ(std::memcmp(out->row(kRows - 1).data(), clip.channels.row(kLast).data(), bytes), 0);
}

// Each joint with three rotation channels: R_a⁻¹ R_i turns by u·θ about one fixed axis, θ the
// angle of R_a⁻¹ R_b (the relative rotation of the slerp a (a⁻¹ b)^u).
TEST(Slerp, LocalRotationsLieOnTheGeodesic) {
  const Clip clip = keyed_clip();
  const ChannelMatrix out = slerp_channels(clip, kFirst, kLast).value();
  for (int joint : {kRoot, kSpine}) {
    SCOPED_TRACE(clip.skeleton.joints[joint].name);
    const Eigen::Matrix3d Ra = rotation_at(clip, out, 0, joint);
    const Eigen::AngleAxisd total(Ra.transpose() * rotation_at(clip, out, kRows - 1, joint));
    ASSERT_GT(total.angle(), 60 * kRadPerDeg);  // large enough that nlerp or u² would be far off
    ASSERT_LT(total.angle(), std::numbers::pi);
    for (int i = 1; i < kRows - 1; ++i) {
      const double u = static_cast<double>(i) / (kRows - 1);
      const Eigen::AngleAxisd step(Ra.transpose() * rotation_at(clip, out, i, joint));
      EXPECT_NEAR(step.angle(), u * total.angle(), kAngleTol_rad) << "row " << i;
      EXPECT_NEAR(step.axis().dot(total.axis()), 1.0, kAxisTol) << "row " << i;
    }
  }
}

TEST(Slerp, RootPositionHalfwayIsTheMidpoint) {
  const Clip clip = keyed_clip();
  const ChannelMatrix out = slerp_channels(clip, kFirst, kLast).value();
  const int mid = (kRows - 1) / 2;  // u = 1/2
  for (int c : {kRootX, kRootY, kRootZ})
    EXPECT_NEAR(out(mid, c), 0.5 * (clip.channels(kFirst, c) + clip.channels(kLast, c)), 1e-12) << "column " << c;
  const JointPositions p = slerp_positions(clip, kFirst, kLast).value();
  ASSERT_EQ(p.rows(), kRows);
  ASSERT_EQ(p.cols(), 3 * 5);
  const JointPositions keys = forward_kinematics(clip);
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_NEAR(p(mid, axis), 0.5 * (keys(kFirst, axis) + keys(kLast, axis)), kPositionTol_cm) << "axis " << axis;
}

// Root Z 0° → 350° is a turn of −10°: the channels run 0, −1.25, …, −8.75 (each nearest the
// previous frame), then the last key's own 350. Spine X 100° → −100° is +160° through 180° (its
// quaternions from the matrices lie in opposite hemispheres, so only the sign flip finds it):
// 120, 140, …, 240, then −100. The arm's single channel 170° → −170° turns +20° through 180°.
TEST(Slerp, EulerWrapIsTakenTheShortWay) {
  const int frames = 9;
  Clip clip = three_joint_clip(frames);
  clip.channels(frames - 1, kRootRz) = 350.0;
  clip.channels(0, kSpineRx) = 100.0;
  clip.channels(frames - 1, kSpineRx) = -100.0;
  clip.channels(0, kArmRz) = 170.0;
  clip.channels(frames - 1, kArmRz) = -170.0;
  const ChannelMatrix out = slerp_channels(clip, 0, frames - 1).value();
  EXPECT_EQ(out(frames - 1, kRootRz), 350.0);
  EXPECT_EQ(out(frames - 1, kSpineRx), -100.0);
  for (int i = 1; i < frames - 1; ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    const double u = static_cast<double>(i) / (frames - 1);
    EXPECT_NEAR(out(i, kRootRz), -10.0 * u, kChannelTol_deg);
    EXPECT_NEAR(out(i, kRootRx), 0.0, kChannelTol_deg);
    EXPECT_NEAR(out(i, kRootRy), 0.0, kChannelTol_deg);
    EXPECT_NEAR(out(i, kSpineRx), 100.0 + 160.0 * u, kChannelTol_deg);
    EXPECT_NEAR(out(i, kSpineRy), 0.0, kChannelTol_deg);
    EXPECT_NEAR(out(i, kSpineRz), 0.0, kChannelTol_deg);
    EXPECT_NEAR(out(i, kArmRz), 170.0 + 20.0 * u, kChannelTol_deg);
  }
}

// Equal keys whose angles are not Eigen's canonical Euler solution (first angle negative): every
// row between must give back the same angles in the joint's own order, ZXY (root) and XYZ (spine).
// Different keys: each row's channels rebuild the quaternion slerp computed here from its formula.
TEST(Slerp, ChannelOrdersZxyAndXyzRoundTrip) {
  Clip clip = keyed_clip();
  clip.channels.row(kLast) = clip.channels.row(kFirst);
  const ChannelMatrix same = slerp_channels(clip, kFirst, kLast).value();
  for (int i = 1; i < kRows - 1; ++i)
    for (int c : {kRootRz, kRootRx, kRootRy, kSpineRx, kSpineRy, kSpineRz})
      EXPECT_NEAR(same(i, c), clip.channels(kFirst, c), kChannelTol_deg) << "row " << i << " column " << c;

  const Clip keyed = keyed_clip();
  const ChannelMatrix out = slerp_channels(keyed, kFirst, kLast).value();
  for (int joint : {kRoot, kSpine}) {
    SCOPED_TRACE(keyed.skeleton.joints[joint].name);
    const Eigen::Quaterniond a(rotation_at(keyed, out, 0, joint));
    Eigen::Quaterniond b(rotation_at(keyed, out, kRows - 1, joint));
    if (a.dot(b) < 0) b.coeffs() = -b.coeffs();
    const double theta = std::acos(a.dot(b));
    for (int i = 1; i < kRows - 1; ++i) {
      const double u = static_cast<double>(i) / (kRows - 1);
      Eigen::Quaterniond expected;
      expected.coeffs() = std::sin((1 - u) * theta) / std::sin(theta) * a.coeffs() + std::sin(u * theta) / std::sin(theta) * b.coeffs();
      const Eigen::Matrix3d got = rotation_at(keyed, out, i, joint);
      EXPECT_LT((got - expected.toRotationMatrix()).cwiseAbs().maxCoeff(), kAngleTol_rad) << "row " << i;
    }
  }
}

TEST(Slerp, BadKeyFramesAreErrorsThatNameTheClip) {
  const Clip clip = keyed_clip();  // 13 frames
  for (auto [first, last] : {std::pair{-1, 5}, std::pair{2, 13}, std::pair{5, 5}, std::pair{6, 5}}) {
    const Result<ChannelMatrix> out = slerp_channels(clip, first, last);
    ASSERT_FALSE(out) << first << ".." << last;
    EXPECT_NE(out.message().find("three-joint.bvh"), std::string::npos) << out.message();
    EXPECT_FALSE(slerp_positions(clip, first, last)) << first << ".." << last;
  }
}

JointProfile test_profile() { return test::eleven_joint_profile(); }

// Test-side forward kinematics of the profile with local rotations and a root position.
Eigen::RowVectorXf pose(const JointProfile& p, const std::vector<Eigen::Quaterniond>& local, const Eigen::Vector3d& root) {
  const int J = p.joint_count();
  std::vector<Eigen::Quaterniond> g(J);
  std::vector<Eigen::Vector3d> x(J);
  Eigen::RowVectorXf out(3 * J);
  for (int k = 0; k < J; ++k) {
    const int par = p.parents[k];
    g[k] = par < 0 ? local[k] : g[par] * local[k];
    x[k] = par < 0 ? root : Eigen::Vector3d(x[par] + g[par] * p.rest_offsets_cm.row(k).transpose().cast<double>());
    out.segment<3>(3 * k) = x[k].transpose().cast<float>();
  }
  return out;
}

Eigen::Quaterniond about(double deg, Eigen::Vector3d axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kRadPerDeg, axis.normalized()));
}

// Rigid keys (the profile posed by local rotations) come back at rows 0 and frames − 1, and every
// row keeps the rest bone lengths.
TEST(SlerpProfile, RigidKeysComeBackAndBonesKeepTheirLengths) {
  const JointProfile p = test_profile();
  const int J = p.joint_count();
  std::vector<Eigen::Quaterniond> la(J, Eigen::Quaterniond::Identity()), lb = la;
  la[0] = about(30, {0, 1, 0});
  la[1] = about(20, {1, 0, 0.3});
  la[2] = about(-25, {0.2, 1, 0});
  la[3] = about(40, {1, 0, 0});
  la[7] = about(-35, {1, 0, 0.1});
  la[9] = about(50, {1, 0.2, 0});
  lb[0] = about(-70, {0, 1, 0.1});
  lb[1] = about(-15, {1, 0, 0});
  lb[2] = about(45, {0, 1, 0.4});
  lb[5] = about(60, {0, 0, 1});
  lb[7] = about(80, {1, 0, 0});
  lb[9] = about(-20, {1, 0, 0});
  const Eigen::RowVectorXf first = pose(p, la, {0, 90, 0});
  const Eigen::RowVectorXf last = pose(p, lb, {30, 95, -10});
  const int frames = 7;
  const JointPositions out = slerp_profile_positions(p, first, last, frames);
  ASSERT_EQ(out.rows(), frames);
  ASSERT_EQ(out.cols(), 3 * J);
  EXPECT_LT((out.row(0) - first).cwiseAbs().maxCoeff(), kSlerpProfileKeyTol_cm);
  EXPECT_LT((out.row(frames - 1) - last).cwiseAbs().maxCoeff(), kSlerpProfileKeyTol_cm);
  for (int i = 0; i < frames; ++i)
    for (int k = 1; k < J; ++k) {
      const float bone = (out.block<1, 3>(i, 3 * k) - out.block<1, 3>(i, 3 * p.parents[k])).norm();
      EXPECT_NEAR(bone, p.rest_offsets_cm.row(k).norm(), kPositionTol_cm) << "row " << i << " joint " << k;
    }
}

// root → a → b, bones (0, 10, 0): a's bone turns 90° about Z between the keys and the root moves
// 10 cm along X. Halfway: root (5, 0, 0), a (5, 10, 0), b = a + 10 (−sin 45°, cos 45°, 0).
TEST(SlerpProfile, HalfwayTurnsHalfTheAngle) {
  JointProfile p;
  p.name = "chain-3";
  p.joint_names = {"root", "a", "b"};
  p.parents = {-1, 0, 1};
  p.rest_offsets_cm.resize(3, 3);
  p.rest_offsets_cm << 0, 0, 0, 0, 10, 0, 0, 10, 0;
  Eigen::RowVectorXf first(9), last(9);
  first << 0, 0, 0, 0, 10, 0, 0, 20, 0;
  last << 10, 0, 0, 10, 10, 0, 0, 10, 0;
  const JointPositions out = slerp_profile_positions(p, first, last, 3);
  const double h = 10 * std::sin(45 * kRadPerDeg);
  Eigen::RowVectorXf expected(9);
  expected << 5, 0, 0, 5, 10, 0, static_cast<float>(5 - h), static_cast<float>(10 + h), 0;
  EXPECT_LT((out.row(1) - expected).cwiseAbs().maxCoeff(), kPositionTol_cm) << out.row(1);
}

// Keys that are not rigid poses of the profile (every bone 10 % longer, as retargeted clips of
// another proportion are): rows 0 and f − 1 are the keys bit for bit, and the middle row is the
// rigid slerped skeleton plus the mean of the two keys' residuals.
TEST(SlerpProfile, NonRigidKeysAreKeptBitForBit) {
  JointProfile p = test_profile();
  const int J = p.joint_count();
  std::vector<Eigen::Quaterniond> la(J, Eigen::Quaterniond::Identity()), lb = la;
  la[1] = about(20, {1, 0, 0.3});
  lb[1] = about(-15, {1, 0, 0});
  lb[3] = about(35, {0, 0, 1});
  JointProfile longer = p;
  longer.rest_offsets_cm *= 1.1f;
  const Eigen::RowVectorXf first = pose(longer, la, {0, 90, 0});
  const Eigen::RowVectorXf last = pose(longer, lb, {20, 92, 0});
  const JointPositions out = slerp_profile_positions(p, first, last, 5);
  EXPECT_EQ(out.row(0), first);
  EXPECT_EQ(out.row(4), last);
  // Without the residuals the keys would miss by the bones' extra 10 %.
  const Eigen::RowVectorXf rigid_first = pose(p, la, {0, 90, 0});
  EXPECT_GT((first - rigid_first).cwiseAbs().maxCoeff(), 0.5f);
  // The middle row lies between the keys: no joint further from both than the keys are apart.
  for (int k = 0; k < J; ++k) {
    const float span = (last.segment<3>(3 * k) - first.segment<3>(3 * k)).norm();
    EXPECT_LE((out.block<1, 3>(2, 3 * k) - first.segment<3>(3 * k)).norm(), span + 1.0f) << k;
  }
}

}  // namespace
}  // namespace inbetween
