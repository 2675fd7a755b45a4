// Plot geometry without GL: box-plot statistics, axis rounding and the click-to-frame mapping.
#include <gtest/gtest.h>

#include "render/plot.hpp"

namespace inbetween::render {
namespace {

constexpr float kTol = 1e-5f;

TEST(Plot, BoxStatsByHand) {
  const BoxStats s = box_stats({4, 1, 100, 3, 2});
  EXPECT_NEAR(s.q1, 2.0f, kTol);
  EXPECT_NEAR(s.median, 3.0f, kTol);
  EXPECT_NEAR(s.q3, 4.0f, kTol);
  EXPECT_NEAR(s.whisker_low, 1.0f, kTol);
  EXPECT_NEAR(s.whisker_high, 4.0f, kTol);  // 100 > q3 + 1.5 IQR = 7: an outlier
  ASSERT_EQ(s.outliers.size(), 1u);
  EXPECT_NEAR(s.outliers[0], 100.0f, kTol);
}

TEST(Plot, QuartilesInterpolateBetweenOrderStatistics) {
  const BoxStats s = box_stats({1, 2, 3, 4});
  EXPECT_NEAR(s.q1, 1.75f, kTol);  // position 0.75 between 1 and 2
  EXPECT_NEAR(s.median, 2.5f, kTol);
}

TEST(Plot, NiceCeilingByHand) {
  float step = 0;
  EXPECT_NEAR(nice_ceiling(7.3f, &step), 10.0f, kTol);
  EXPECT_NEAR(step, 2.0f, kTol);
  EXPECT_NEAR(nice_ceiling(22.5f, &step), 25.0f, kTol);
  EXPECT_NEAR(step, 5.0f, kTol);
  EXPECT_NEAR(nice_ceiling(150.0f, &step), 200.0f, kTol);
  EXPECT_NEAR(nice_ceiling(0.0f, &step), 1.0f, kTol);
}

TEST(Plot, ClickMapsBackToFrame) {
  LinePlot p;
  p.series.push_back({"a", std::vector<float>(30, 1.0f), {1, 0, 0, 1}});
  const PlotRect area{0, 0, 400, 200};
  Overlay o;
  add_line_plot(p, area, o);
  // The first and last points of the series sit at frames 1 and 30.
  const Polyline2D* line = nullptr;
  for (const auto& l : o.lines)
    if (l.points_px.size() == 30) line = &l;
  ASSERT_NE(line, nullptr);
  EXPECT_NEAR(line_plot_x_at(p, area, line->points_px.front().x), 1.0f, 1e-3f);
  EXPECT_NEAR(line_plot_x_at(p, area, line->points_px.back().x), 30.0f, 1e-3f);
  EXPECT_NEAR(line_plot_x_at(p, area, line->points_px[14].x), 15.0f, 1e-3f);
}

}  // namespace
}  // namespace inbetween::render
