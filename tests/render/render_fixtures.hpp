// Hand-built fixtures for the render tests: a 22-joint standing figure (cm, Y up, facing +Z),
// an OSMesa context + Renderer pair, and image comparison helpers. No real data here.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "render/image.hpp"
#include "render/offscreen/osmesa_context.hpp"
#include "render/renderer.hpp"

namespace inbetween::render::test {

// Parents of the figure: hip, spine, neck, head, arms, legs (parent-before-child).
inline std::vector<int> figure_parents() {
  return {-1, 0, 1, 2, 3, 4, 2, 6, 7, 8, 2, 10, 11, 12, 0, 14, 15, 16, 0, 18, 19, 20};
}

// (1, 66): a standing pose, feet on y = 0, arms hanging slightly away from the body.
inline JointPositions figure_pose(float x_offset_cm = 0, float z_offset_cm = 0) {
  const float joints[22][3] = {
      {0, 95, 0},     {0, 110, -1},   {0, 126, -1},  {0, 148, -1},  {0, 158, 1},   {0, 173, 1},
      {-4, 145, -1},  {-18, 144, -2}, {-24, 117, -3}, {-28, 92, 2},  {4, 145, -1},  {18, 144, -2},
      {24, 117, -3},  {28, 92, 2},    {-9, 92, 0},   {-11, 50, 2},  {-11, 8, -3},  {-11, 2, 11},
      {9, 92, 0},     {11, 50, 2},    {11, 8, -3},   {11, 2, 11}};
  JointPositions pose(1, 66);
  for (int j = 0; j < 22; ++j) {
    pose(0, 3 * j) = joints[j][0] + x_offset_cm;
    pose(0, 3 * j + 1) = joints[j][1];
    pose(0, 3 * j + 2) = joints[j][2] + z_offset_cm;
  }
  return pose;
}

// An OSMesa context with a renderer; the test fails (not crashes) when either is missing.
struct OffscreenRig {
  std::optional<OffscreenContext> context;
  std::optional<Renderer> renderer;
  static OffscreenRig make(int width, int height, const RendererOptions& options = {}) {
    OffscreenRig rig;
    auto context = OffscreenContext::create(width, height);
    EXPECT_TRUE(context.is_ok()) << (context ? "" : context.message());
    if (!context) return rig;
    rig.context.emplace(std::move(*context));
    auto renderer = Renderer::create(options);
    EXPECT_TRUE(renderer.is_ok()) << (renderer ? "" : renderer.message());
    if (renderer) rig.renderer.emplace(std::move(*renderer));
    return rig;
  }
  bool ok() const { return context && renderer; }
  // Renders the scenes as one frame and reads it back.
  Image render(const std::vector<Scene>& scenes) {
    EXPECT_TRUE(renderer->begin_frame(context->width(), context->height(), {1, 1, 1}, 0).is_ok());
    for (const Scene& s : scenes) renderer->draw(s);
    renderer->end_frame();
    return context->read_pixels();
  }
};

// Fraction of pixels whose largest channel difference exceeds `threshold` (0..255).
inline double fraction_differing(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height) return 1.0;
  long differing = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    if (worst > threshold) ++differing;
  }
  return static_cast<double>(differing) / (static_cast<double>(a.rgba.size()) / 4.0);
}

}  // namespace inbetween::render::test
