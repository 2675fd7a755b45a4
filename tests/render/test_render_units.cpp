// GL-free parts of render/: camera maths, onion-skin selection, the built-in font, overlay text
// layout and pane grids. Exact expectations on tiny hand-built cases.
#include <gtest/gtest.h>

#include <filesystem>
#include <glm/glm.hpp>

#include "render/camera.hpp"
#include "render/figures.hpp"
#include "render/font.hpp"
#include "render/image.hpp"
#include "render/onion_skin.hpp"
#include "render/overlay_geometry.hpp"
#include "test_support.hpp"

namespace inbetween::render {
namespace {

constexpr float kPixelTolerance = 1e-3f;  // px, for exact projections

TEST(Camera, TargetProjectsToTheViewportCentre) {
  OrbitCamera camera;
  camera.target_cm = {10, 80, -30};
  camera.yaw_deg = 47;
  camera.pitch_deg = 20;
  const Viewport vp{100, 50, 400, 300};
  const glm::vec3 p = project_to_pixels(camera, vp, camera.target_cm);
  EXPECT_NEAR(p.x, 300.0f, kPixelTolerance);
  EXPECT_NEAR(p.y, 200.0f, kPixelTolerance);
}

TEST(Camera, HandComputedProjection) {
  // Eye at (0, 0, 100) looking at the origin, 90 degree field of view, square 200 px viewport:
  // x / 100 cm at depth 100 maps to x / 100 of the half-width (100 px).
  OrbitCamera camera;
  camera.target_cm = {0, 0, 0};
  camera.yaw_deg = 0;
  camera.pitch_deg = 0;
  camera.distance_cm = 100;
  camera.fov_y_deg = 90;
  const Viewport vp{0, 0, 200, 200};
  const glm::vec3 right = project_to_pixels(camera, vp, {50, 0, 0});
  EXPECT_NEAR(right.x, 150.0f, kPixelTolerance);
  EXPECT_NEAR(right.y, 100.0f, kPixelTolerance);
  const glm::vec3 up = project_to_pixels(camera, vp, {0, 25, 0});
  EXPECT_NEAR(up.y, 75.0f, kPixelTolerance);
  const glm::vec3 nearer = project_to_pixels(camera, vp, {50, 0, 50});  // depth 50: twice as far out
  EXPECT_NEAR(nearer.x, 200.0f, kPixelTolerance);
}

TEST(Camera, YawZeroLooksDownMinusZAndUpIsUp) {
  OrbitCamera camera;
  camera.yaw_deg = 0;
  camera.pitch_deg = 0;
  camera.target_cm = {0, 0, 0};
  camera.distance_cm = 100;
  EXPECT_NEAR(camera.eye_cm().z, 100.0f, 1e-4f);
  const Viewport vp{0, 0, 200, 200};
  // +X is to the right of the centre, +Y above it (smaller row).
  EXPECT_GT(project_to_pixels(camera, vp, {10, 0, 0}).x, 100.0f);
  EXPECT_LT(project_to_pixels(camera, vp, {0, 10, 0}).y, 100.0f);
}

TEST(Camera, OrbitClampsPitchAndZoomClampsDistance) {
  OrbitCamera camera;
  camera.orbit(10, 500);
  EXPECT_FLOAT_EQ(camera.pitch_deg, 89.0f);
  camera.zoom(1e-9f);
  EXPECT_FLOAT_EQ(camera.distance_cm, 10.0f);
}

TEST(Camera, PanMovesTheTargetWithTheCursor) {
  OrbitCamera camera;
  camera.yaw_deg = 0;
  camera.pitch_deg = 0;
  const Viewport vp{0, 0, 300, 300};
  const glm::vec3 point = camera.target_cm;
  const glm::vec3 before = project_to_pixels(camera, vp, point);
  camera.pan(30, 0, 300);  // drag 30 px to the right: the scene follows the cursor
  const glm::vec3 after = project_to_pixels(camera, vp, point);
  EXPECT_NEAR(after.x - before.x, 30.0f, 0.01f);
  EXPECT_NEAR(after.y - before.y, 0.0f, 0.01f);
}

TEST(Camera, FramePointsKeepsEveryPointInside) {
  OrbitCamera camera;
  camera.yaw_deg = 33;
  camera.pitch_deg = 15;
  const std::vector<glm::vec3> points = {{-50, 0, -20}, {60, 170, 30}, {0, 90, 80}, {120, 10, 0}};
  const Viewport vp{0, 0, 400, 300};
  frame_points(camera, points, vp.aspect(), 5.0f);
  bool touches_an_edge = false;
  for (const auto& p : points) {
    const glm::vec3 px = project_to_pixels(camera, vp, p);
    EXPECT_GE(px.x, 0);
    EXPECT_LE(px.x, 400);
    EXPECT_GE(px.y, 0);
    EXPECT_LE(px.y, 300);
    touches_an_edge = touches_an_edge || px.x < 60 || px.x > 340 || px.y < 45 || px.y > 255;
  }
  EXPECT_TRUE(touches_an_edge) << "framing should be tight, not merely inside";
}

TEST(OnionSkin, EveryKthFrameAndTheLastKey) {
  OnionSkinStyle style;
  style.every = 4;
  EXPECT_EQ(onion_skin_frames(10, style), (std::vector<int>{0, 4, 8, 9}));
  style.every = 3;
  EXPECT_EQ(onion_skin_frames(10, style), (std::vector<int>{0, 3, 6, 9}));
  style.current = 5;
  EXPECT_EQ(onion_skin_frames(10, style), (std::vector<int>{0, 3, 5, 6, 9}));
  EXPECT_TRUE(onion_skin_frames(0, style).empty());
}

TEST(OnionSkin, KeysOpaqueAndHighlightedGhostsFadeIn) {
  JointPositions transition(9, 3);
  for (int t = 0; t < 9; ++t) transition.row(t) << static_cast<float>(t), 0, 0;
  OnionSkinStyle style;
  style.every = 2;
  const SkeletonDraw d = onion_skin(transition, {-1}, {1, 0, 0, 1}, style);
  ASSERT_EQ(d.poses.rows(), 5);  // frames 0 2 4 6 8
  EXPECT_FLOAT_EQ(d.poses(2, 0), 4.0f);
  EXPECT_EQ(d.pose_highlight, (std::vector<unsigned char>{1, 0, 0, 0, 1}));
  EXPECT_FLOAT_EQ(d.pose_opacity.front(), 1.0f);
  EXPECT_FLOAT_EQ(d.pose_opacity.back(), 1.0f);
  EXPECT_LT(d.pose_opacity[1], d.pose_opacity[2]);
  EXPECT_LT(d.pose_opacity[2], d.pose_opacity[3]);
  EXPECT_GE(d.pose_opacity[1], style.min_opacity);
  EXPECT_LE(d.pose_opacity[3], style.max_opacity);
}

TEST(Font, GlyphsAreWhereTheAtlasSaysAndUnknownBytesAreQuestionMarks) {
  const FontAtlas atlas = make_font_atlas();
  ASSERT_EQ(atlas.width, kAtlasColumns * kCellWidth);
  ASSERT_EQ(atlas.height, kAtlasRows * kCellHeight);
  EXPECT_EQ(glyph_cell('\n'), glyph_cell('?'));
  EXPECT_EQ(glyph_cell('A'), 'A' - 32);
  auto ink = [&](char c, int x, int y) {
    const int cell = glyph_cell(c);
    const int x0 = (cell % kAtlasColumns) * kCellWidth, y0 = (cell / kAtlasColumns) * kCellHeight;
    return atlas.coverage[static_cast<size_t>((y0 + y) * atlas.width + x0 + x)] == 255;
  };
  // 'T': full top row, then only the middle column.
  for (int x = 0; x < 5; ++x) EXPECT_TRUE(ink('T', x, 0));
  EXPECT_TRUE(ink('T', 2, 6));
  EXPECT_FALSE(ink('T', 0, 6));
  EXPECT_TRUE(ink('g', 1, 8));  // descender row
  int blank = 0;
  for (int y = 0; y < kGlyphHeight; ++y)
    for (int x = 0; x < kGlyphWidth; ++x) blank += ink(' ', x, y) ? 0 : 1;
  EXPECT_EQ(blank, kGlyphWidth * kGlyphHeight);
}

TEST(Overlay, LabelAnchorsAndGlyphQuads) {
  TextLabel label{"AB", {100, 50}, {0, 0, 0, 1}, 2, Anchor::kCentre};
  const glm::vec2 origin = label_origin(label);
  EXPECT_FLOAT_EQ(origin.x, 100.0f - text_width_px("AB", 2) / 2.0f);
  EXPECT_FLOAT_EQ(origin.y, 50.0f - text_height_px(2) / 2.0f);
  Overlay overlay;
  overlay.labels.push_back(label);
  overlay.labels.push_back({"a b", {0, 0}, {0, 0, 0, 1}, 1, Anchor::kTopLeft});  // space: no quad
  std::vector<float> vertices;
  append_overlay_triangles(overlay, vertices);
  EXPECT_EQ(vertices.size(), static_cast<size_t>(4 * 6 * kOverlayFloatsPerVertex));
}

TEST(Layout, GridViewportsTileBelowTheHeader) {
  const std::vector<Viewport> v = grid_viewports(1000, 540, 2, 3, 4, 40);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0].y, 40);
  EXPECT_EQ(v[0].width, 330);
  EXPECT_EQ(v[0].height, 248);
  EXPECT_EQ(v[4].x, 334);
  EXPECT_EQ(v[4].y, 40 + 248 + 4);
}

TEST(Png, RoundTripAndErrorsNameThePath) {
  Image image;
  image.width = 3;
  image.height = 2;
  for (int i = 0; i < 24; ++i) image.rgba.push_back(static_cast<std::uint8_t>(10 * i));
  const auto path = (::inbetween::test::scratch_dir("png") / "tiny.png").string();
  ASSERT_TRUE(write_png(image, path).is_ok());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  auto back = read_png(path);
  ASSERT_TRUE(back.is_ok()) << back.message();
  EXPECT_EQ(back->rgba, image.rgba);
  const Status missing_folder = write_png(image, "/nonexistent-folder/x.png");
  ASSERT_FALSE(missing_folder.is_ok());
  EXPECT_NE(missing_folder.message().find("/nonexistent-folder/x.png"), std::string::npos);
  auto unreadable = read_png("/nonexistent-folder/x.png");
  ASSERT_FALSE(unreadable.is_ok());
  EXPECT_NE(unreadable.message().find("x.png"), std::string::npos);
}

}  // namespace
}  // namespace inbetween::render
