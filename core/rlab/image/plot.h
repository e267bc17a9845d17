// Charts drawn into an RGB image: line charts (several series, a legend) and stacked bar
// charts, with axes, grid lines and tick labels in a small bitmap font (stb_easy_font:
// text as axis-aligned quads, drawn at an integer scale). For the CLI's and benches' PNG
// charts (renderlab latency --charts), in C++ so that users need no Python.
//
// Sources: Heckbert, "Nice numbers for graph labels", Graphics Gems I (1990): tick steps of
// 1, 2 or 5 times a power of ten; the font: Sean Barrett's stb_easy_font (public domain).
//
// Numeric contract: data coordinates map linearly to the plot area, y up (or their log10 on
// a log axis, whose range is snapped out to whole decades and whose ticks are the decades,
// with 2 and 5 between them when it spans under two); a range with lo == hi is widened by 1
// on each side; non-finite points, and points <= 0 on a log axis, break a line (skipped).
// Pixels: 8-bit sRGB-coded colours as given (no colour management), row 0 at the top.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/image/image.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rlab::plot {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

// A categorical palette that stays apart for colour-blind readers (Okabe and Ito, 2008).
Rgb palette(int i);

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = {255, 255, 255});
  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<uint8_t>& rgb() const { return rgb_; }
  Rgb pixel(int x, int y) const;

  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);           // [x0, x1) x [y0, y1), clipped
  void line(double x0, double y0, double x1, double y1, Rgb c, int thickness = 1);
  // Text with its top-left at (x, y); vertical: rotated 90 degrees counter-clockwise,
  // reading upward, (x, y) its bottom-left.
  void text(int x, int y, const std::string& s, Rgb c, int scale = 1, bool vertical = false);
  static int text_width(const std::string& s, int scale = 1);
  static int text_height(int scale = 1) { return 8 * scale; }

  Status write_png(const std::string& path) const;
  Expected<Bytes> encode_png() const;

 private:
  int width_, height_;
  std::vector<uint8_t> rgb_;
};

// Tick positions with a 1, 2 or 5 x 10^k step, about `count` of them, covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int count = 6);
// A tick label: the fewest digits that tell neighbouring ticks apart.
std::string tick_label(double value, double step);

struct Series {
  std::string label;
  std::vector<double> x, y;
  Rgb color;
  int thickness = 2;
  bool line = true;  // false: markers only (a scatter)
  int marker = 0;    // > 0: a filled square of this half-width at each point
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::optional<double> y_min, y_max, x_min, x_max;  // default: the data's range (y from 0 when all >= 0)
  bool log_x = false, log_y = false;                 // log10 axes (the limits above in data units)
};

struct StackedBars {
  std::string title, x_label, y_label;
  std::vector<std::string> stages;            // one colour each, bottom to top
  std::vector<std::vector<double>> bars;      // bars[i][stage]
  double first_x = 0;                         // the x value of bar 0 (the labels count on from it)
  std::vector<double> reference_lines;        // horizontal dashed lines (e.g. a 20 ms budget)
};

Canvas draw_line_chart(const LineChart& chart, int width = 900, int height = 520);
Canvas draw_stacked_bars(const StackedBars& chart, int width = 900, int height = 520);

}  // namespace rlab::plot
