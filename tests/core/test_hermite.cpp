// HERMITE (core/hermite.hpp) on hand-built keys: exact end keys, the chord case equals INTER, a
// midpoint computed by hand, the start velocity g_2; and its place among the evaluated methods.
#include <gtest/gtest.h>

#include "core/data/evaluation.hpp"
#include "core/hermite.hpp"
#include "core/inter.hpp"

namespace inbetween {
namespace {

constexpr float kExactTol = 1e-5f;           // cm: float rounding of a few products of small numbers
constexpr float kMatchesInterTol = 1e-4f;    // cm: two float evaluations of the same line, |x| ≤ 20 cm
constexpr float kStartVelocityTol = 0.1f;    // cm/frame at f = 200 (the O(1/f) terms are ≈ 0.04 here)

// Keys of one joint (3 coordinates), global cm.
TransitionKeys one_joint_keys(const Eigen::Vector3f& first, const Eigen::Vector3f& root_velocity,
                              const Eigen::Vector3f& last, int frames) {
  TransitionKeys k;
  k.first = first.transpose();
  k.root_velocity = root_velocity;
  k.last = last.transpose();
  k.frames = frames;
  return k;
}

TEST(Hermite, EndFramesAreTheKeysBitForBit) {
  // Three joints with values that do not round trip through the cubic weights exactly.
  TransitionKeys k;
  k.first.resize(9);
  k.last.resize(9);
  k.first << 0.1f, 93.7f, -1.0f / 3, 12.345f, 88.8f, 0.7f, -5.55f, 101.1f, 3.3f;
  k.last << 40.9f, 90.1f, -77.7f, 51.2f, 86.6f, -70.3f, 33.3f, 97.9f, -80.8f;
  k.root_velocity = Eigen::Vector3f(1.7f, -0.3f, -2.9f);
  for (int f : {2, 3, 7, 30, 61})
    for (HermiteEnd end : kHermiteEnds) {
      k.frames = f;
      const JointPositions p = interpolate_hermite(k, end);
      ASSERT_EQ(p.rows(), f);
      ASSERT_EQ(p.cols(), 9);
      EXPECT_EQ(p.row(0), k.first) << "f = " << f << ", end " << hermite_end_key(end);
      EXPECT_EQ(p.row(f - 1), k.last) << "f = " << f << ", end " << hermite_end_key(end);
    }
}

TEST(Hermite, ChordTangentsAtBothEndsGiveInter) {
  // g_2 = (x_f − x_1)/(f − 1) makes m0 = x_f − x_1 = m1 (kChord): h10 + h11 + h01 = s, a line.
  const int f = 9;
  const Eigen::Vector3f first(1, 2, 3), last(17, -6, 11);
  const TransitionKeys k = one_joint_keys(first, (last - first) / static_cast<float>(f - 1), last, f);
  const JointPositions hermite = interpolate_hermite(k, HermiteEnd::kChord);
  const JointPositions inter = interpolate_linear(k.first, k.last, f);
  ASSERT_EQ(hermite.rows(), inter.rows());
  EXPECT_LT((hermite - inter).cwiseAbs().maxCoeff(), kMatchesInterTol);
}

TEST(Hermite, MidpointOfThreeFramesByHand) {
  // f = 3: frame 2 is s = 1/2, where h00 = 1/2, h10 = 1/8, h01 = 1/2, h11 = −1/8.
  // x_1 = (2, 10, −6), x_f = (10, 14, −8), g_2 = (2, 0, 1) so m0 = g_2·(f − 1) = (4, 0, 2).
  const TransitionKeys k = one_joint_keys({2, 10, -6}, {2, 0, 1}, {10, 14, -8}, 3);
  // kRest (m1 = 0): (1, 5, −3) + (0.5, 0, 0.25) + (5, 7, −4) = (6.5, 12, −6.75).
  const JointPositions rest = interpolate_hermite(k, HermiteEnd::kRest);
  EXPECT_NEAR(rest(1, 0), 6.5f, kExactTol);
  EXPECT_NEAR(rest(1, 1), 12.0f, kExactTol);
  EXPECT_NEAR(rest(1, 2), -6.75f, kExactTol);
  // kChord (m1 = x_f − x_1 = (8, 4, −2)): kRest's value − (1, 0.5, −0.25) = (5.5, 11.5, −6.5).
  const JointPositions chord = interpolate_hermite(k, HermiteEnd::kChord);
  EXPECT_NEAR(chord(1, 0), 5.5f, kExactTol);
  EXPECT_NEAR(chord(1, 1), 11.5f, kExactTol);
  EXPECT_NEAR(chord(1, 2), -6.5f, kExactTol);
}

TEST(Hermite, RootStartsWithTheGivenVelocity) {
  // x_2 − x_1 = g_2 (1 − 2/(f−1) + 1/(f−1)²) + O(|x_f − x_1| / (f−1)²): g_2 as f grows.
  const int f = 200;
  const Eigen::Vector3f g2(1.5f, -0.3f, 2.0f);
  const Eigen::Vector3f first(5, 90, -3), last(65, 95, -83);
  for (HermiteEnd end : kHermiteEnds) {
    const JointPositions p = interpolate_hermite(one_joint_keys(first, g2, last, f), end);
    const Eigen::Vector3f v = (p.row(1) - p.row(0)).transpose();
    EXPECT_LT((v - g2).norm(), kStartVelocityTol) << "end " << hermite_end_key(end) << ": frame-2 velocity "
                                                  << v.transpose() << " vs g_2 " << g2.transpose();
  }
}

// The table order: the classical baselines (INTER, SLERP, HERMITE), then the network.
TEST(Hermite, IsTheThirdEvaluatedMethodAfterInterAndSlerp) {
  ASSERT_EQ(kMethodCount, 5);
  const char* names[kMethodCount] = {"INTER", "SLERP", "HERMITE", "ARTN", "ARTN+"};
  const char* keys[kMethodCount] = {"inter", "slerp", "hermite", "artn", "artnplus"};
  for (int k = 0; k < kMethodCount; ++k) {
    EXPECT_STREQ(method_name(kMethods[k]), names[k]);
    EXPECT_STREQ(method_key(kMethods[k]), keys[k]);
    EXPECT_EQ(method_index(kMethods[k]), k);
  }
}

}  // namespace
}  // namespace inbetween
