// Tests of forward kinematics (core/motion/kinematics.hpp): exact positions on tiny hand-built
// skeletons (every rotation order, worked out by hand below) and bone lengths on real data.
// Skeletons here are built in code, not parsed, so a parser bug cannot hide a kinematics bug.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/motion/bvh.hpp"
#include "core/motion/kinematics.hpp"
#include "motion_fixtures.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr double kExactTol_cm = 1e-5;       // float output; cos(90 deg) is 6e-17, not 0
constexpr double kRotationTol = 1e-12;      // entries of a rotation matrix built from 90 deg
constexpr double kBoneLengthTol_cm = 1e-4;  // real data: |p_child - p_parent| vs |OFFSET|

using test::make_joint;

Eigen::Vector3d position(const std::vector<float>& positions, int joint) {
  const size_t i = 3 * static_cast<size_t>(joint);
  return {positions[i], positions[i + 1], positions[i + 2]};
}

::testing::AssertionResult near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                                double tol) {
  if ((actual - expected).cwiseAbs().maxCoeff() <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "(" << actual.transpose() << ") vs expected (" << expected.transpose() << ")";
}

Channel rotation_channel(char axis) {
  return axis == 'X' ? Channel::Xrotation : axis == 'Y' ? Channel::Yrotation : Channel::Zrotation;
}

// A root at OFFSET (10, 20, 30) with three rotation channels in `order`, and an End Site at
// OFFSET (1, 2, 3). The root's channel values are the angles of each axis.
struct OrderCase {
  const char* order;  // channel order, e.g. "ZXY" = "Zrotation Xrotation Yrotation"
  double x_deg, y_deg, z_deg;
  Eigen::Vector3d rotated;  // R * (1, 2, 3), worked out by hand
};

// Rx(90): (x,y,z) -> (x,-z,y)    Ry(90): (x,y,z) -> (z,y,-x)    Rz(90): (x,y,z) -> (-y,x,z)
// Ry(-90): (x,y,z) -> (-z,y,x)   Rz(180): (x,y,z) -> (-x,-y,z)
// R = R(c1) R(c2) R(c3) acts on v = (1,2,3) as R(c1)(R(c2)(R(c3) v)): rightmost first.
const OrderCase kOrderCases[] = {
    // All 90: XYZ: Rz (-2,1,3), Ry (3,1,2), Rx (3,-2,1).
    {"XYZ", 90, 90, 90, {3, -2, 1}},
    // XZY: Ry (3,2,-1), Rz (-2,3,-1), Rx (-2,1,3).
    {"XZY", 90, 90, 90, {-2, 1, 3}},
    // YXZ: Rz (-2,1,3), Rx (-2,-3,1), Ry (1,-3,2).
    {"YXZ", 90, 90, 90, {1, -3, 2}},
    // YZX: Rx (1,-3,2), Rz (3,1,2), Ry (2,1,-3).
    {"YZX", 90, 90, 90, {2, 1, -3}},
    // ZXY: Ry (3,2,-1), Rx (3,1,2), Rz (-1,3,2).
    {"ZXY", 90, 90, 90, {-1, 3, 2}},
    // ZYX: Rx (1,-3,2), Ry (2,-3,-1), Rz (3,2,-1).
    {"ZYX", 90, 90, 90, {3, 2, -1}},
    // X = 90, Y = -90, Z = 180 (a different angle per axis catches angles read from the
    // wrong column). XYZ: Rz (-1,-2,3), Ry (-3,-2,-1), Rx (-3,1,-2).
    {"XYZ", 90, -90, 180, {-3, 1, -2}},
    // XZY: Ry (-3,2,1), Rz (3,-2,1), Rx (3,-1,-2).
    {"XZY", 90, -90, 180, {3, -1, -2}},
    // YXZ: Rz (-1,-2,3), Rx (-1,-3,-2), Ry (2,-3,-1).
    {"YXZ", 90, -90, 180, {2, -3, -1}},
    // YZX: Rx (1,-3,2), Rz (-1,3,2), Ry (-2,3,-1).
    {"YZX", 90, -90, 180, {-2, 3, -1}},
    // ZXY: Ry (-3,2,1), Rx (-3,-1,2), Rz (3,1,2).
    {"ZXY", 90, -90, 180, {3, 1, 2}},
    // ZYX: Rx (1,-3,2), Ry (-2,-3,1), Rz (2,3,1).
    {"ZYX", 90, -90, 180, {2, 3, 1}},
};

TEST(Kinematics, EveryRotationOrderBy90Degrees) {
  for (const OrderCase& c : kOrderCases) {
    const std::string order = c.order;
    Skeleton s;
    std::vector<Channel> channels;
    std::vector<double> frame;
    for (char axis : order) {
      channels.push_back(rotation_channel(axis));
      frame.push_back(axis == 'X' ? c.x_deg : axis == 'Y' ? c.y_deg : c.z_deg);
    }
    s.joints = {make_joint("root", -1, {10, 20, 30}, channels, 0),
                make_joint("root_end", 0, {1, 2, 3}, {}, 3, true)};
    std::vector<float> out(6);
    forward_kinematics_frame(s, frame.data(), out.data());
    const std::string label = order + " at (" + std::to_string(c.x_deg) + ", " +
                              std::to_string(c.y_deg) + ", " + std::to_string(c.z_deg) + ")";
    EXPECT_TRUE(near(position(out, 0), {10, 20, 30}, kExactTol_cm)) << label;
    EXPECT_TRUE(near(position(out, 1), Eigen::Vector3d(10, 20, 30) + c.rotated, kExactTol_cm))
        << label;
    const Eigen::Matrix3d r = joint_rotation(s.joints[0], frame.data());
    EXPECT_TRUE(near(r * Eigen::Vector3d(1, 2, 3), c.rotated, kRotationTol)) << label;
    EXPECT_TRUE(near(joint_translation(s.joints[0], frame.data()), {10, 20, 30}, 0.0)) << label;
  }
}

// root: OFFSET (1,2,3), position channels (4,0,0) replace it, Zrotation 90 -> at (4,0,0)
//       (adding them to OFFSET, the old reading, would put it at (5,2,3))
// arm:  OFFSET (1,0,0), Xrotation 90                              -> (4,0,0) + Rz(1,0,0) = (4,1,0)
// end:  OFFSET (0,1,0)    -> (4,0,0) + Rz((1,0,0) + Rx(0,1,0)) = (4,0,0) + Rz(1,0,1) = (4,1,1)
// (composing the other way round, Rx Rz (0,1,0) = (-1,0,0), would put the end at (3,1,1)).
Skeleton chain_skeleton() {
  Skeleton s;
  s.joints = {
      make_joint("root", -1, {1, 2, 3},
                 {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation},
                 0),
      make_joint("arm", 0, {1, 0, 0}, {Channel::Xrotation}, 4),
      make_joint("arm_end", 1, {0, 1, 0}, {}, 5, true)};
  return s;
}

TEST(Kinematics, GlobalIsParentThenLocal) {
  const Skeleton s = chain_skeleton();
  const double frame[] = {4, 0, 0, 90, 90};
  std::vector<float> out(9);
  forward_kinematics_frame(s, frame, out.data());
  EXPECT_TRUE(near(position(out, 0), {4, 0, 0}, kExactTol_cm));
  EXPECT_TRUE(near(position(out, 1), {4, 1, 0}, kExactTol_cm));
  EXPECT_TRUE(near(position(out, 2), {4, 1, 1}, kExactTol_cm));
  EXPECT_TRUE(near(joint_translation(s.joints[0], frame), {4, 0, 0}, 0.0));
}

// root:   Zrotation 90 at the origin
// slider: OFFSET (1,2,0), Yposition 5 replaces its y (x and z keep OFFSET's 1 and 0), then
//         Zrotation 90   -> Rz(1,5,0) = (-5,1,0)   (adding would give Rz(1,7,0) = (-7,1,0))
// end:    OFFSET (2,0,0)   -> (-5,1,0) + Rz Rz (2,0,0) = (-5,1,0) + (-2,0,0) = (-7,1,0)
TEST(Kinematics, PositionChannelsOnANonRootJoint) {
  Skeleton s;
  s.joints = {make_joint("root", -1, {0, 0, 0}, {Channel::Zrotation}, 0),
              make_joint("slider", 0, {1, 2, 0}, {Channel::Yposition, Channel::Zrotation}, 1),
              make_joint("slider_end", 1, {2, 0, 0}, {}, 3, true)};
  const double frame[] = {90, 5, 90};
  std::vector<float> out(9);
  forward_kinematics_frame(s, frame, out.data());
  EXPECT_TRUE(near(position(out, 0), {0, 0, 0}, kExactTol_cm));
  EXPECT_TRUE(near(position(out, 1), {-5, 1, 0}, kExactTol_cm));
  EXPECT_TRUE(near(position(out, 2), {-7, 1, 0}, kExactTol_cm));
  EXPECT_TRUE(near(joint_translation(s.joints[1], frame), {1, 5, 0}, 0.0));
}

// Two roots: the second one's channels sit after the first one's columns.
// second: OFFSET (0,0,7), Yrotation 90, End Site (1,0,0) -> (0,0,7) + Ry(1,0,0) = (0,0,6)
TEST(Kinematics, SeveralRootsUseTheirOwnColumns) {
  Skeleton s = chain_skeleton();
  s.joints.push_back(make_joint("second", -1, {0, 0, 7}, {Channel::Yrotation}, 5));
  s.joints.push_back(make_joint("second_end", 3, {1, 0, 0}, {}, 6, true));
  const double frame[] = {4, 0, 0, 90, 90, 90};
  std::vector<float> out(15);
  forward_kinematics_frame(s, frame, out.data());
  EXPECT_TRUE(near(position(out, 2), {4, 1, 1}, kExactTol_cm));
  EXPECT_TRUE(near(position(out, 3), {0, 0, 7}, kExactTol_cm));
  EXPECT_TRUE(near(position(out, 4), {0, 0, 6}, kExactTol_cm));
}

// forward_kinematics(clip) row f equals forward_kinematics_frame on row f; an all-zero row puts
// the root at the origin (its position channels replace OFFSET) and the rest of the chain at
// its offsets from there: end at (1,0,0) + (0,1,0) = (1,1,0).
TEST(Kinematics, ClipRowsMatchSingleFrames) {
  Clip clip;
  clip.skeleton = chain_skeleton();
  clip.channels.resize(3, 5);
  clip.channels << 0, 0, 0, 0, 0,  //
      4, 0, 0, 90, 90,             //
      -1, 2, 0.5, 30, -45;
  const JointPositions p = forward_kinematics(clip);
  ASSERT_EQ(p.rows(), 3);
  ASSERT_EQ(p.cols(), 9);
  EXPECT_TRUE(near(p.row(0).segment<3>(6).cast<double>(), {1, 1, 0}, kExactTol_cm));
  EXPECT_TRUE(near(p.row(1).segment<3>(6).cast<double>(), {4, 1, 1}, kExactTol_cm));
  for (Eigen::Index f = 0; f < 3; ++f) {
    std::vector<float> one(9);
    forward_kinematics_frame(clip.skeleton, clip.channels.row(f).data(), one.data());
    for (Eigen::Index k = 0; k < 9; ++k)
      EXPECT_EQ(p(f, k), one[static_cast<size_t>(k)]) << "frame " << f << " value " << k;
  }
}

// Rotations only move joints around their parents: every bone keeps its rest length.
TEST(Kinematics, RealDataBoneLengthsAreConstant) {
  INBETWEEN_REQUIRE_DATA();
  Result<Clip> clip = read_bvh(test::data_dir() / "martial" / "04.bvh");
  ASSERT_TRUE(clip.is_ok()) << clip.message();
  const JointPositions p = forward_kinematics(*clip);
  const auto& joints = clip->skeleton.joints;
  ASSERT_EQ(p.rows(), clip->frame_count());
  ASSERT_EQ(p.cols(), 3 * static_cast<Eigen::Index>(joints.size()));
  double worst_cm = 0.0;
  for (size_t i = 0; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    if (j.parent < 0) continue;
    const double rest_cm = j.offset_cm.norm();
    const Eigen::Index a = 3 * static_cast<Eigen::Index>(i);
    const Eigen::Index b = 3 * static_cast<Eigen::Index>(j.parent);
    for (Eigen::Index f = 0; f < p.rows(); ++f) {
      const double length_cm =
          (p.row(f).segment<3>(a) - p.row(f).segment<3>(b)).cast<double>().norm();
      worst_cm = std::max(worst_cm, std::abs(length_cm - rest_cm));
    }
  }
  EXPECT_LE(worst_cm, kBoneLengthTol_cm);
  // The pose is not the rest pose: the test would be empty if every angle were zero.
  EXPECT_GT((p.row(0) - p.row(p.rows() / 2)).cwiseAbs().maxCoeff(), 1.0f);
}

}  // namespace
}  // namespace inbetween
