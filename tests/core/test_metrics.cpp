// Eq. 1, per-frame errors, MPJPE and INTER on hand-built motions.
#include <gtest/gtest.h>

#include "core/inter.hpp"
#include "core/data/metrics.hpp"

namespace inbetween {
namespace {

constexpr float kExactTol = 1e-5f;

TEST(Inter, StraightLineBetweenKeysByHand) {
  Eigen::RowVectorXf a(3), b(3);
  a << 0, 0, 0;
  b << 4, 8, -4;
  const JointPositions p = interpolate_linear(a, b, 5);
  ASSERT_EQ(p.rows(), 5);
  EXPECT_NEAR(p(1, 0), 1.0f, kExactTol);
  EXPECT_NEAR(p(2, 1), 4.0f, kExactTol);
  EXPECT_NEAR(p(3, 2), -3.0f, kExactTol);
  EXPECT_EQ(p.row(4), b);
  EXPECT_EQ(p.row(0), a);
}

TEST(Metrics, FrameErrorsAndEq1ByHand) {
  FeatureMatrix pred(3, 2), truth(3, 2);
  pred << 3, 4, 0, 0, 6, 8;
  truth.setZero();
  const Eigen::VectorXf e = frame_errors(pred, truth);
  EXPECT_NEAR(e(0), 5.0f, kExactTol);
  EXPECT_NEAR(e(1), 0.0f, kExactTol);
  EXPECT_NEAR(e(2), 10.0f, kExactTol);
  EXPECT_NEAR(eq1_error(pred, truth), 5.0f, kExactTol);        // (5 + 0 + 10) / 3
  EXPECT_NEAR(eq1_error(pred, truth, 1, 2), 10.0f / 3, kExactTol);  // Eq. 1 still divides by f
}

TEST(Metrics, MpjpeAveragesJointDistancesByHand) {
  JointPositions pred(1, 6), truth(1, 6);
  pred << 3, 4, 0, 0, 0, 2;
  truth.setZero();
  EXPECT_NEAR(mpjpe_cm(pred, truth), 3.5f, kExactTol);  // (5 + 2) / 2
}

TEST(Metrics, SpacesAreNamed) {
  EXPECT_STREQ(space_name(ErrorSpace::kFeatures), "unnormalized features (cm)");
  EXPECT_STREQ(space_key(ErrorSpace::kNormalized), "normalized");
}

}  // namespace
}  // namespace inbetween
