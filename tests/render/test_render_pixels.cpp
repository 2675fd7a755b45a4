// Pixel tests offscreen (OSMesa): a known pose under a fixed camera lands where the camera maths
// says (each joint's blob centre within 2 px of its projection), and each method's colour
// appears where its skeleton is, and only opaque poses darken the floor. No display needed.
#include <gtest/gtest.h>

#include "render/methods.hpp"
#include "render_fixtures.hpp"

namespace inbetween::render {
namespace {

// The figures' order, left to right: ground truth, INTER, ARTN, ARTN+.
constexpr Method kFigureMethods[] = {Method::kGroundTruth, Method::kInter, Method::kArtn, Method::kArtnPlus};

constexpr float kJointTolerancePx = 2.0f;  // projected joints within 2 px of where the camera puts them
constexpr int kInkThreshold = 40;          // max channel difference that counts as "drawn"
constexpr int kWidth = 320, kHeight = 240;

OrbitCamera fixed_camera() {
  OrbitCamera camera;
  camera.target_cm = {0, 90, 0};
  camera.yaw_deg = 25;
  camera.pitch_deg = 10;
  camera.distance_cm = 300;
  camera.fov_y_deg = 40;
  return camera;
}

Scene bare_scene() {  // no floor: only the skeleton differs from the sky
  Scene s;
  s.viewport = {0, 0, kWidth, kHeight};
  s.camera = fixed_camera();
  s.ground.visible = false;
  return s;
}

int ink(const Image& a, const Image& b, int x, int y) {
  int worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])));
  return worst;
}

TEST(RenderPixels, EachJointLandsOnItsProjectedPixel) {
  auto rig = test::OffscreenRig::make(kWidth, kHeight);
  ASSERT_TRUE(rig.ok());
  const Image empty = rig.render({bare_scene()});
  const JointPositions pose = test::figure_pose();
  for (int j = 0; j < 22; ++j) {
    Scene s = bare_scene();
    SkeletonDraw joint;
    joint.poses = pose.middleCols(3 * j, 3);
    joint.parents = {-1};
    joint.colour = {0.2f, 0.2f, 0.9f, 1.0f};
    s.skeletons.push_back(joint);
    const Image image = rig.render({s});
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        if (ink(image, empty, x, y) > kInkThreshold) sx += x + 0.5, sy += y + 0.5, n += 1;
    ASSERT_GT(n, 4) << "joint " << j << " drew nothing";
    const glm::vec3 expected = project_to_pixels(s.camera, s.viewport, {pose(0, 3 * j), pose(0, 3 * j + 1), pose(0, 3 * j + 2)});
    EXPECT_NEAR(sx / n, expected.x, kJointTolerancePx) << "joint " << j;
    EXPECT_NEAR(sy / n, expected.y, kJointTolerancePx) << "joint " << j;
  }
}

TEST(RenderPixels, WholePoseCoversEveryProjectedJointAndNothingFarAway) {
  auto rig = test::OffscreenRig::make(kWidth, kHeight);
  ASSERT_TRUE(rig.ok());
  const Image empty = rig.render({bare_scene()});
  Scene s = bare_scene();
  SkeletonDraw d;
  d.poses = test::figure_pose();
  d.parents = test::figure_parents();
  s.skeletons.push_back(d);
  const Image image = rig.render({s});
  for (int j = 0; j < 22; ++j) {
    const glm::vec3 p = project_to_pixels(s.camera, s.viewport, {d.poses(0, 3 * j), d.poses(0, 3 * j + 1), d.poses(0, 3 * j + 2)});
    EXPECT_GT(ink(image, empty, static_cast<int>(p.x), static_cast<int>(p.y)), kInkThreshold) << "joint " << j;
  }
  // Corners of the image are far from the body: untouched sky.
  for (auto [x, y] : {std::pair{2, 2}, {kWidth - 3, 2}, {2, kHeight - 3}, {kWidth - 3, kHeight - 3}})
    EXPECT_LE(ink(image, empty, x, y), 2) << x << "," << y;
}

// Which method colour a pixel looks like: 0 grey (ground truth), 1 red, 2 green, 3 blue, -1 sky.
int classify(const std::uint8_t* rgb) {
  const int r = rgb[0], g = rgb[1], b = rgb[2];
  const int hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi - lo < 35) return hi > 200 ? -1 : 0;
  if (r == hi) return 1;
  if (g == hi) return 2;
  return 3;
}

TEST(RenderPixels, EachMethodsColourAppearsWhereItsSkeletonIs) {
  auto rig = test::OffscreenRig::make(kWidth, kHeight);
  ASSERT_TRUE(rig.ok());
  Scene s = bare_scene();
  s.ground.visible = true;  // with floor and shadow: colours must still read
  s.camera.yaw_deg = 0;
  s.camera.distance_cm = 420;
  const float offsets[4] = {-105, -35, 35, 105};  // ground truth, INTER, ARTN, ARTN+ left to right
  for (int m = 0; m < 4; ++m) {
    SkeletonDraw d;
    d.poses = test::figure_pose(offsets[m]);
    d.parents = test::figure_parents();
    d.colour = method_colour(kFigureMethods[m]);
    s.skeletons.push_back(d);
  }
  const Image image = rig.render({s});
  for (int m = 0; m < 4; ++m) {
    int matches = 0;
    for (int j = 0; j < 22; ++j) {
      const JointPositions& p = s.skeletons[static_cast<size_t>(m)].poses;
      const glm::vec3 px = project_to_pixels(s.camera, s.viewport, {p(0, 3 * j), p(0, 3 * j + 1), p(0, 3 * j + 2)});
      matches += classify(image.pixel(static_cast<int>(px.x), static_cast<int>(px.y))) == m ? 1 : 0;
    }
    EXPECT_EQ(matches, 22) << method_name(kFigureMethods[m]) << ": joints drawn in its colour";
  }
  // Between INTER and ARTN at chest height there is neither red, green nor blue.
  const glm::vec3 gap = project_to_pixels(s.camera, s.viewport, {0, 130, 0});
  EXPECT_LE(classify(image.pixel(static_cast<int>(gap.x), static_cast<int>(gap.y))), 0);
}

TEST(RenderPixels, MultisampledFrameMatchesTheDirectOne) {
  // The MSAA path (an FBO resolved by end_frame) draws the same scene; only edges may differ.
  constexpr double kEdgeFraction = 0.05;
  auto direct = test::OffscreenRig::make(kWidth, kHeight);
  ASSERT_TRUE(direct.ok());
  Scene s = bare_scene();
  s.ground.visible = true;
  SkeletonDraw d;
  d.poses = test::figure_pose();
  d.parents = test::figure_parents();
  s.skeletons.push_back(d);
  const Image a = direct.render({s});
  RendererOptions msaa;
  msaa.msaa_samples = 4;
  auto multisampled = test::OffscreenRig::make(kWidth, kHeight, msaa);
  ASSERT_TRUE(multisampled.ok());
  EXPECT_EQ(multisampled.renderer->msaa_samples(), 4);
  const Image b = multisampled.render({s});
  const double differing = test::fraction_differing(a, b, kInkThreshold);
  EXPECT_LT(differing, kEdgeFraction);
  EXPECT_GT(test::fraction_differing(b, multisampled.render({bare_scene()}), kInkThreshold), 0.01)
      << "the multisampled frame shows the skeleton";
}

TEST(RenderPixels, OpaquePosesCastShadowsGhostsDoNot) {
  // The floor 9 cm in front of the right toe lies inside the soft shadow footprint of the foot
  // (radius + kShadowWidenCm + blur) but outside the drawn bones, so only a shadow changes it.
  constexpr int kShadowMinDarkening = 10;  // 0..255: an opaque foot's shadow darkens at least this
  constexpr int kNoShadowNoise = 2;        // a ghost's foot leaves the floor within this
  auto rig = test::OffscreenRig::make(kWidth, kHeight);
  ASSERT_TRUE(rig.ok());
  Scene floor_only = bare_scene();
  floor_only.ground.visible = true;
  const glm::vec3 px = project_to_pixels(floor_only.camera, floor_only.viewport, {-11, 0, 20});
  const int x = static_cast<int>(px.x), y = static_cast<int>(px.y);
  ASSERT_TRUE(x >= 0 && x < kWidth && y >= 0 && y < kHeight);
  const Image floor_image = rig.render({floor_only});
  auto darkening = [&](float opacity) {
    Scene s = floor_only;
    SkeletonDraw d;
    d.poses = test::figure_pose();
    d.parents = test::figure_parents();
    d.pose_opacity = {opacity};
    s.skeletons.push_back(d);
    const Image image = rig.render({s});
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, int(floor_image.pixel(x, y)[c]) - int(image.pixel(x, y)[c]));
    return worst;
  };
  EXPECT_GE(darkening(1.0f), kShadowMinDarkening) << "an opaque pose casts a shadow";
  EXPECT_LE(darkening(0.5f), kNoShadowNoise) << "a ghost casts none";
}

}  // namespace
}  // namespace inbetween::render
