// The chart writer (core/rlab/image/plot.h): nice tick steps, tick labels, and where a
// line chart and a stacked bar chart put their pixels.
#include "test_support.h"

#include <rlab/image/plot.h>

using namespace rlab;
using namespace rlab::plot;

namespace {

bool same(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

int count_color(const Canvas& c, Rgb color, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += same(c.pixel(x, y), color);
  return n;
}

}  // namespace

TEST_CASE("nice ticks: steps of 1, 2 or 5 times a power of ten covering the range") {
  CHECK(nice_ticks(0, 47, 6) == std::vector<double>{0, 10, 20, 30, 40, 50});
  CHECK(nice_ticks(0, 4.7, 6) == std::vector<double>{0, 1, 2, 3, 4, 5});
  CHECK(nice_ticks(-60, 60, 6) == std::vector<double>{-60, -40, -20, 0, 20, 40, 60});
  const std::vector<double> small = nice_ticks(0, 0.45, 6);
  REQUIRE(small.size() == 6);
  CHECK(small[1] == doctest::Approx(0.1));
  CHECK(tick_label(0.3, 0.1) == "0.3");
  CHECK(tick_label(20, 10) == "20");
  CHECK(tick_label(0.25, 0.05) == "0.25");
}

TEST_CASE("text has ink; a line chart draws its series where the data maps") {
  Canvas c(200, 40);
  c.text(4, 4, "0123 abc", {0, 0, 0}, 2);
  const int ink = count_color(c, {0, 0, 0}, 0, 0, 200, 40);
  CHECK(ink > 100);
  CHECK(Canvas::text_width("0123 abc", 2) > 8 * 8);
  CHECK(count_color(c, {0, 0, 0}, Canvas::text_width("0123 abc", 2) + 6, 0, 200, 40) == 0);  // nothing past its width

  // A horizontal line at y = 5 on a 0..10 axis sits at the middle row of the plot area.
  LineChart chart;
  chart.series.push_back({"", {0, 1, 2}, {5, 5, 5}, {255, 0, 0}, 1});
  chart.y_min = 0;
  chart.y_max = 10;
  const Canvas lc = draw_line_chart(chart, 400, 300);
  int rows_hit = 0, row_sum = 0;
  for (int y = 0; y < 300; ++y)
    if (count_color(lc, {255, 0, 0}, 0, y, 400, y + 1) > 100) ++rows_hit, row_sum += y;
  REQUIRE(rows_hit == 1);
  // The plot area runs from row 48 (top) to row 300 - 62 = 238 (bottom): middle 143.
  CHECK(row_sum == 143);
}

TEST_CASE("stacked bars: each stage's height in proportion, stacked bottom to top") {
  StackedBars bars;
  bars.stages = {"a", "b"};
  bars.bars = {{1, 3}, {2, 2}};
  const Canvas c = draw_stacked_bars(bars, 400, 300);
  // Column through bar 0's centre: stage a (palette 0) 1 unit, stage b (palette 1) 3 units.
  auto column_count = [&](int x, Rgb color) { return count_color(c, color, x, 0, x + 1, 300); };
  int x0 = -1;
  for (int x = 0; x < 400 && x0 < 0; ++x)
    if (column_count(x, palette(0)) > 0) x0 = x;
  REQUIRE(x0 >= 0);
  const int a = column_count(x0 + 5, palette(0)), b = column_count(x0 + 5, palette(1));
  CHECK(a > 10);
  CHECK(double(b) / a == doctest::Approx(3.0).epsilon(0.1));
}

TEST_CASE("log axes: decades equally spaced, the range snapped to decades, points <= 0 skipped") {
  // (10, 10) and (100, 1): log10 (1, 1) and (2, 0), the corners of a [1, 2] x [0, 1] frame.
  LineChart chart;
  chart.log_x = chart.log_y = true;
  chart.series.push_back({"", {10, 100, -5, 50}, {10, 1, 3, 0}, {0, 0, 255}, 1, false, 2});
  const Canvas c = draw_line_chart(chart, 400, 300);
  // Marker pixels (5 x 5 squares) near the top-left and bottom-right of the plot area
  // (rows 48 and 238; the columns from the left margin to 400 - 24 = 376).
  long top_rows = 0, bottom_rows = 0, top_n = 0, bottom_n = 0, right_cols = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 400; ++x)
      if (same(c.pixel(x, y), {0, 0, 255})) {
        if (y < 143) top_rows += y, ++top_n;
        else bottom_rows += y, bottom_n += 1, right_cols += x;
      }
  REQUIRE(top_n == 25);     // the point at (-5, 3) and the one at (50, 0) are not drawn
  REQUIRE(bottom_n == 25);
  CHECK(top_rows / top_n == 48);
  CHECK(bottom_rows / bottom_n == 238);
  CHECK(right_cols / bottom_n == 376);
  // The decade labels: "10" and "100" under the x axis, "1" and "10" beside the y axis; a
  // one-decade range gets the 2 and 5 ticks too ("20", "50").
  CHECK(count_color(c, {20, 20, 20}, 0, 240, 400, 270) > 0);
}
