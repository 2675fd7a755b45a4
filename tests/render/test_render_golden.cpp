// Golden images: hand-built scenes rendered offscreen and compared with PNGs committed under
// tests/render/golden/. The tolerance is tight enough that shifting the skeletons by one pixel
// fails (checked here too). Regenerate after an intended visual change with:
//   INBETWEEN_REGEN_GOLDEN=1 ctest --test-dir build/release -R RenderGolden
// then look at the new PNGs before committing them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/figures.hpp"
#include "render/methods.hpp"
#include "render/onion_skin.hpp"
#include "render_fixtures.hpp"
#include "test_support.hpp"

namespace inbetween::render {
namespace {

// The figures' order, left to right: ground truth, INTER, ARTN, ARTN+.
constexpr Method kFigureMethods[] = {Method::kGroundTruth, Method::kInter, Method::kArtn, Method::kArtnPlus};

constexpr int kChannelThreshold = 8;      // 0..255: smaller differences are rendering noise
constexpr double kGoldenTolerance = 0.002;  // at most 0.2 % of the pixels may differ by more

std::filesystem::path golden_path(const std::string& name) {
  return std::filesystem::path(INBETWEEN_SOURCE_DIR) / "tests" / "render" / "golden" / (name + ".png");
}

bool regenerating() {
  const char* env = std::getenv("INBETWEEN_REGEN_GOLDEN");
  return env && std::string(env) == "1";
}

// A walk-like transition of the fixture figure: forward along +Z, legs and arms swinging.
JointPositions walk(int frames, float x_offset_cm) {
  JointPositions out(frames, 66);
  for (int t = 0; t < frames; ++t) {
    JointPositions pose = test::figure_pose(x_offset_cm, 3.0f * static_cast<float>(t));
    const float swing = 14.0f * std::sin(0.35f * static_cast<float>(t));
    for (int j : {15, 16, 17}) pose(0, 3 * j + 2) += swing;   // right shin, foot, toe
    for (int j : {19, 20, 21}) pose(0, 3 * j + 2) -= swing;   // left
    for (int j : {8, 9}) pose(0, 3 * j + 2) -= 0.6f * swing;  // right forearm, hand
    for (int j : {12, 13}) pose(0, 3 * j + 2) += 0.6f * swing;
    out.row(t) = pose.row(0);
  }
  return out;
}

// Four methods side by side, each an onion skin of its walk; floor, shadows and a label. Ghosts
// at `ghost_resolution` of the pane (1: straight into the pane, as figures draw them).
Scene methods_scene(float shift_cm, float ghost_resolution = 1.0f) {
  Scene s;
  s.ghost_resolution = ghost_resolution;
  s.ghost_layer_min_bones = 0;  // a layer whenever ghost_resolution < 1
  s.viewport = {0, 0, 320, 240};
  s.camera.target_cm = {0, 85, 30};
  s.camera.yaw_deg = 55;
  s.camera.pitch_deg = 14;
  s.camera.distance_cm = 520;
  OnionSkinStyle style;
  style.every = 4;
  const float offsets[4] = {-120, -40, 40, 120};
  const glm::vec3 f = s.camera.forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  for (int m = 0; m < 4; ++m) {
    SkeletonDraw d = onion_skin(walk(20, offsets[m]), test::figure_parents(), method_colour(kFigureMethods[m]), style);
    for (Eigen::Index r = 0; r < d.poses.rows(); ++r)
      for (int j = 0; j < 22; ++j)
        for (int c = 0; c < 3; ++c) d.poses(r, 3 * j + c) += shift_cm * right[c];
    s.skeletons.push_back(std::move(d));
  }
  s.overlay.labels.push_back({"INTER ARTN 0123", {4, 4}, {0.1f, 0.1f, 0.1f, 1}, 1, Anchor::kTopLeft});
  return s;
}

// Fails (with the paths) when `image` is not within tolerance of the golden `name`; writes the
// golden instead under INBETWEEN_REGEN_GOLDEN=1.
void expect_matches_golden(const Image& image, const std::string& name) {
  const auto path = golden_path(name);
  if (regenerating()) {
    ASSERT_TRUE(write_png(image, path.string()).is_ok());
    std::printf("regenerated %s\n", path.c_str());
    return;
  }
  auto golden = read_png(path.string());
  ASSERT_TRUE(golden.is_ok()) << golden.message() << "\n(create it with INBETWEEN_REGEN_GOLDEN=1)";
  const double differing = test::fraction_differing(image, *golden, kChannelThreshold);
  const auto actual = ::inbetween::test::scratch_dir("golden-" + name) / (name + ".actual.png");
  if (differing > kGoldenTolerance) (void)write_png(image, actual.string());
  EXPECT_LE(differing, kGoldenTolerance) << name << ": " << 100 * differing << " % of pixels differ; actual image "
                                         << actual << ", golden " << path;
}

TEST(RenderGolden, MethodsWithOnionSkins) {
  auto rig = test::OffscreenRig::make(320, 240);
  ASSERT_TRUE(rig.ok());
  expect_matches_golden(rig.render({methods_scene(0)}), "methods_onion");
}

// The ghost layer at half resolution (interactive panes default to 0.3, Scene::ghost_resolution;
// 0.5 keeps the golden image readable): ghosts under the opaque poses, upsampled; a misplaced or missing layer changes far more than the tolerance.
TEST(RenderGolden, GhostLayerAtHalfResolution) {
  auto rig = test::OffscreenRig::make(320, 240);
  ASSERT_TRUE(rig.ok());
  expect_matches_golden(rig.render({methods_scene(0, 0.5f)}), "methods_onion_half");
}

TEST(RenderGolden, OnePixelShiftExceedsTheTolerance) {
  if (regenerating()) GTEST_SKIP() << "regenerating goldens";
  auto rig = test::OffscreenRig::make(320, 240);
  ASSERT_TRUE(rig.ok());
  const Scene base = methods_scene(0);
  // One pixel at the target's distance, in cm.
  const float px_cm = 2.0f * base.camera.distance_cm * std::tan(glm::radians(base.camera.fov_y_deg) / 2) / 240.0f;
  auto golden = read_png(golden_path("methods_onion").string());
  ASSERT_TRUE(golden.is_ok()) << golden.message();
  const double unshifted = test::fraction_differing(rig.render({base}), *golden, kChannelThreshold);
  const double shifted = test::fraction_differing(rig.render({methods_scene(px_cm)}), *golden, kChannelThreshold);
  std::printf("differing pixels: unshifted %.4f %%, shifted by 1 px %.4f %% (tolerance %.4f %%)\n", 100 * unshifted,
              100 * shifted, 100 * kGoldenTolerance);
  EXPECT_LE(unshifted, kGoldenTolerance);
  EXPECT_GT(shifted, kGoldenTolerance) << "the golden tolerance would not notice a one-pixel shift";
}

TEST(RenderGolden, SideBySidePanel) {
  FigureInput input;
  input.parents = test::figure_parents();
  input.first_frame = 100;
  input.yaw_deg = 60;
  const JointPositions gt = walk(24, 0);
  JointPositions inter(24, 66);
  for (int t = 0; t < 24; ++t) inter.row(t) = gt.row(0) + (gt.row(23) - gt.row(0)) * (static_cast<float>(t) / 23.0f);
  input.tracks.push_back({"Ground truth", method_colour(kFigureMethods[0]), gt});
  input.tracks.push_back({"INTER", method_colour(kFigureMethods[1]), inter});
  PanelOptions options;
  options.pane_width = 160;
  options.pane_height = 180;
  options.onion.every = 4;
  const Figure figure = panel_figure(input, {11}, options);
  auto rig = test::OffscreenRig::make(figure.width, figure.height);
  ASSERT_TRUE(rig.ok());
  ASSERT_TRUE(draw_figure(*rig.renderer, figure).is_ok());
  expect_matches_golden(rig.context->read_pixels(), "panel");
}

}  // namespace
}  // namespace inbetween::render
