// ghost_cover: the rectangles the ghost layer is composited over must hold every pixel a ghost
// tube can touch, and not much more. Checked against brute force over the pixels of a target.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <vector>

#include "render/ghost_cover.hpp"

namespace inbetween::render {
namespace {

constexpr int kStride = 16;  // as the renderer's instances

std::vector<float> bone(glm::vec3 a, glm::vec3 b, float radius_cm) {
  std::vector<float> inst(kStride, 0.0f);
  inst[0] = a.x, inst[1] = a.y, inst[2] = a.z, inst[3] = radius_cm;
  inst[4] = b.x, inst[5] = b.y, inst[6] = b.z;
  return inst;
}

bool covered(const std::vector<PixelRect>& rects, int x, int y) {
  for (const PixelRect& r : rects)
    if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) return true;
  return false;
}

// Distance from the pixel centre (x + 0.5, y + 0.5) to the segment a-b, pixels.
float distance_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float t = glm::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0f, 1.0f);
  return glm::length(p - (a + t * d));
}

// With clip = world (view_projection = identity, w = 1), world x in [-1, 1] spans the width,
// and a radius of r cm is r * focal_px pixels.
TEST(GhostCover, HoldsEveryPixelTheTubeTouchesAndLittleElse) {
  const int width = 200, height = 120;
  const float focal_px = 4.0f, radius_cm = 1.0f;  // 4 px tube radius
  const std::vector<float> inst = bone({-0.6f, -0.5f, 0}, {0.3f, 0.4f, 0}, radius_cm);
  const auto rects = ghost_cover(inst.data(), 1, kStride, glm::mat4(1.0f), width, height, focal_px, {}, 1, 0.0f);
  ASSERT_FALSE(rects.empty());
  // Window positions of the ends, computed here: x = (0.5 * clip_x + 0.5) * width.
  const glm::vec2 a(0.2f * width, 0.25f * height), b(0.65f * width, 0.7f * height);
  const float reach = radius_cm * focal_px + 0.5f;  // ghost.frag's coverage ends here
  int touched = 0, covered_pixels = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool in = covered(rects, x, y);
      covered_pixels += in ? 1 : 0;
      if (distance_to_segment({x + 0.5f, y + 0.5f}, a, b) <= reach) {
        ++touched;
        EXPECT_TRUE(in) << "pixel " << x << "," << y << " of the tube is outside the cover";
      }
    }
  ASSERT_GT(touched, 0);
  // A diagonal bone's box (cells of 1 px, no pad): far less than the whole target.
  EXPECT_LT(covered_pixels, width * height / 2);
  for (const PixelRect& r : rects) {  // inside the target, not empty
    EXPECT_GE(r.x0, 0);
    EXPECT_GE(r.y0, 0);
    EXPECT_LE(r.x1, width);
    EXPECT_LE(r.y1, height);
    EXPECT_LT(r.x0, r.x1);
    EXPECT_LT(r.y0, r.y1);
  }
}

TEST(GhostCover, ABoneBehindTheEyeCoversEverything) {
  const std::vector<float> inst = bone({0, 0, 0}, {0, 0, 0}, 1.0f);
  glm::mat4 flip(1.0f);
  flip[3][3] = -1.0f;  // w = -1: behind the eye
  const auto rects = ghost_cover(inst.data(), 1, kStride, flip, 64, 48, 4.0f);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].x0, 0);
  EXPECT_EQ(rects[0].y0, 0);
  EXPECT_EQ(rects[0].x1, 64);
  EXPECT_EQ(rects[0].y1, 48);
}

TEST(GhostCover, NothingForNoBonesOrBonesOutsideTheTarget) {
  EXPECT_TRUE(ghost_cover(nullptr, 0, kStride, glm::mat4(1.0f), 64, 48, 4.0f).empty());
  const std::vector<float> inst = bone({3, 3, 0}, {4, 3, 0}, 1.0f);  // x, y > 1: right of and above it
  EXPECT_TRUE(ghost_cover(inst.data(), 1, kStride, glm::mat4(1.0f), 64, 48, 4.0f).empty());
}

// The floor shadow's square drawn with the ghosts: its projected box is covered too, without
// overlapping the bones' rectangles (the layer must not be composited twice anywhere).
TEST(GhostCover, AnAreaIsCoveredOnceBesideTheBones) {
  const int width = 160, height = 100;
  const std::vector<float> inst = bone({-0.8f, 0.5f, 0}, {-0.4f, 0.6f, 0}, 0.5f);
  // A square from x, y = -0.5 to 0.5: pixels 40..120 by 25..75, overlapping nothing of the bone.
  const std::vector<glm::vec3> square = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {-0.5f, 0.5f, 0}, {0.5f, 0.5f, 0}};
  const auto rects = ghost_cover(inst.data(), 1, kStride, glm::mat4(1.0f), width, height, 4.0f, square, 8, 0.0f);
  for (int y = 25; y < 75; ++y)
    for (int x = 40; x < 120; ++x) ASSERT_TRUE(covered(rects, x, y)) << "pixel " << x << "," << y << " of the area";
  EXPECT_TRUE(covered(rects, 32, 77));  // the bone's middle: (-0.6, 0.55) -> pixel 32, 77
  EXPECT_FALSE(covered(rects, 150, 5));  // far from both
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      int n = 0;
      for (const PixelRect& r : rects) n += x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1 ? 1 : 0;
      ASSERT_LE(n, 1) << "pixel " << x << "," << y << " is in " << n << " rectangles";
    }
  // Area only (no bones); an area point behind the eye covers everything.
  EXPECT_FALSE(ghost_cover(nullptr, 0, kStride, glm::mat4(1.0f), width, height, 4.0f, square).empty());
  glm::mat4 flip(1.0f);
  flip[3][3] = -1.0f;
  const auto all = ghost_cover(nullptr, 0, kStride, flip, width, height, 4.0f, square);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].x1 - all[0].x0, width);
}

}  // namespace
}  // namespace inbetween::render
