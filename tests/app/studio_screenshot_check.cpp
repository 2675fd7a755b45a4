// Checks a studio screenshot against the layout file written with it: six panes (3 on top, 3
// below, none overlapping), each titled and showing a skeleton in its method's colour (ground truth
// grey, INTER red, SLERP purple, HERMITE amber, ARTN green, ARTN+ blue), and an error plot holding
// curves in the method colours. Prints what it found; exit 1 on failure.
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/json.hpp"
#include "render/methods.hpp"

namespace {

constexpr int kMinSkeletonPixels = 300;  // a body in a ~480x270 pane covers thousands
constexpr int kMinCurvePixels = 40;      // a 2 px curve across the plot covers hundreds
constexpr int kTitleBandPx = 56;         // pane titles and notes
constexpr int kFrameLabelPx = 30;        // "frame t / f" at the bottom
constexpr int kColourTolerance = 40;     // per channel, 0..255 (shading darkens/brightens)

struct Rect {
  int x, y, w, h;
};

struct Rgb {
  int r, g, b;
};

// The panes in order and the colour each is drawn in (render/methods.hpp), in 0..255.
constexpr inbetween::Method kPaneMethods[] = {inbetween::Method::kGroundTruth, inbetween::Method::kInter,
                                              inbetween::Method::kSlerp,       inbetween::Method::kHermite,
                                              inbetween::Method::kArtn,        inbetween::Method::kArtnPlus};
Rgb rgb_of(inbetween::Method m) {
  const glm::vec4 c = inbetween::render::method_colour(m);
  return {int(std::lround(c.r * 255)), int(std::lround(c.g * 255)), int(std::lround(c.b * 255))};
}

bool hue_matches(const unsigned char* p, Rgb c) {
  // Shading scales the colour: compare the direction of (r, g, b), and saturated ones by channel.
  const int r = p[0], g = p[1], b = p[2];
  // The grey skeleton is slightly blue (b > r); the floor's grey lines are slightly yellow (b < r).
  if (c.r == rgb_of(inbetween::Method::kGroundTruth).r) return std::abs(r - g) < 6 && b - r >= 3 && b - r < 16 && r > 50 && r < 175;
  const float n1 = std::sqrt(float(r * r + g * g + b * b)), n2 = std::sqrt(float(c.r * c.r + c.g * c.g + c.b * c.b));
  if (n1 < 40) return false;
  const float cosine = (r * c.r + g * c.g + b * c.b) / (n1 * n2);
  const int spread = std::max({r, g, b}) - std::min({r, g, b});
  return cosine > 0.97f && spread > kColourTolerance;
}

int count(const unsigned char* img, int width, Rect r, Rgb c) {
  int n = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) n += hue_matches(img + 4 * (y * width + x), c);
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: studio_screenshot_check SHOT.png LAYOUT.json\n"), 2;
  int w = 0, h = 0, ch = 0;
  unsigned char* img = stbi_load(argv[1], &w, &h, &ch, 4);
  if (!img) return std::fprintf(stderr, "%s: cannot read the PNG\n", argv[1]), 1;
  std::ifstream in(argv[2]);
  std::stringstream text;
  text << in.rdbuf();
  auto layout = inbetween::parse_json(text.str());
  if (!layout || !layout->find("panes") || !layout->find("error_plot"))
    return std::fprintf(stderr, "%s: not a layout file\n", argv[2]), 1;
  auto rect = [&](const inbetween::Json& j) {
    Rect r{int(j.find("x")->as_number()), int(j.find("y")->as_number()), int(j.find("width")->as_number()),
           int(j.find("height")->as_number())};
    r.w = std::min(r.w, w - r.x), r.h = std::min(r.h, h - r.y);
    return r;
  };
  bool ok = true;
  const auto& panes = layout->find("panes")->as_array();
  constexpr size_t kPanes = 6;
  if (panes.size() != kPanes) std::printf("FAIL: %zu panes, expected %zu\n", panes.size(), kPanes), ok = false;
  Rgb colours[kPanes];
  const char* titles[kPanes];
  for (size_t i = 0; i < kPanes; ++i) colours[i] = rgb_of(kPaneMethods[i]), titles[i] = inbetween::method_name(kPaneMethods[i]);
  const char* names[kPanes] = {"ground truth (grey)", "INTER (red)", "SLERP (purple)", "HERMITE (amber)", "ARTN (green)",
                               "ARTN+ (blue)"};
  // The layout: titles in order (ARTN+'s carries its index), 3 panes on top and 3 below, disjoint.
  for (size_t i = 0; i < panes.size() && i < kPanes; ++i) {
    const std::string title = panes[i].find("title")->as_string();
    const std::string expected = titles[i];
    const bool pass = title == expected || (i + 1 == kPanes && title.rfind(expected + "  (index", 0) == 0);
    if (!pass) std::printf("FAIL: pane %zu is titled '%s', expected '%s'\n", i, title.c_str(), titles[i]), ok = false;
  }
  std::vector<Rect> rects;
  for (const auto& p : panes) rects.push_back(rect(p));
  if (rects.size() == kPanes) {
    const bool rows = rects[0].y == rects[1].y && rects[1].y == rects[2].y && rects[3].y == rects[4].y &&
                      rects[4].y == rects[5].y && rects[3].y >= rects[0].y + rects[0].h;
    std::printf("%s panes in rows of 3 and 3\n", rows ? "ok  " : "FAIL"), ok = ok && rows;
  }
  for (size_t i = 0; i < rects.size(); ++i)
    for (size_t k = i + 1; k < rects.size(); ++k) {
      const Rect &a = rects[i], &b = rects[k];
      if (a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h)
        std::printf("FAIL: panes %zu and %zu overlap\n", i, k), ok = false;
    }
  for (size_t i = 0; i < panes.size() && i < kPanes; ++i) {
    Rect body = rect(panes[i]);  // without the title band and the frame label (text is coloured too)
    body.y += kTitleBandPx, body.h -= kTitleBandPx + kFrameLabelPx;
    const int n = count(img, w, body, colours[i]);
    const bool pass = n >= kMinSkeletonPixels;
    std::printf("%s pane %zu '%s': %d %s pixels\n", pass ? "ok  " : "FAIL", i, panes[i].find("title")->as_string().c_str(),
                n, names[i]);
    ok = ok && pass;
  }
  const Rect plot = rect(*layout->find("error_plot"));
  for (size_t m = 1; m < kPanes; ++m) {
    const int n = count(img, w, plot, colours[m]);
    const bool pass = n >= kMinCurvePixels;
    std::printf("%s error plot: %d %s curve pixels\n", pass ? "ok  " : "FAIL", n, names[m]);
    ok = ok && pass;
  }
  stbi_image_free(img);
  std::printf("%s\n", ok ? "screenshot check passed" : "screenshot check FAILED");
  return ok ? 0 : 1;
}
