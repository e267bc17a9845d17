// Line and stacked bar charts into an RGB image. Sources: see plot.h (Heckbert's nice
// numbers; stb_easy_font).
#include <rlab/image/plot.h>

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rlab::plot {

namespace {

constexpr Rgb kAxis{40, 40, 40}, kGrid{225, 225, 225}, kText{20, 20, 20};

// Layout of a chart: the plot area inside the margins, and the data ranges.
struct Frame2D {
  int left, top, right, bottom;  // plot area in pixels
  double x0, x1, y0, y1;         // data range
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }
  double py(double y) const { return bottom - (y - y0) / (y1 - y0) * (bottom - top); }
};

// The ticks of a log axis over [lo, hi] in log10 units: the decades, with 2 and 5 between
// them when the range spans under two decades; the labels in data units.
std::vector<std::pair<double, std::string>> log_ticks(double lo, double hi) {
  std::vector<std::pair<double, std::string>> ticks;
  const bool fine = hi - lo < 2.0 + 1e-9;
  for (int k = int(std::floor(lo + 1e-9)); k <= int(std::ceil(hi - 1e-9)); ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && !fine) continue;
      const double v = std::log10(m) + k;
      if (v < lo - 1e-9 || v > hi + 1e-9) continue;
      ticks.push_back({v, tick_label(m * std::pow(10.0, k), std::pow(10.0, k))});
    }
  return ticks;
}

void widen(double& lo, double& hi) {
  if (!(hi > lo)) lo -= 1, hi += 1;
}

// Axes, grid and tick labels, title and axis labels; returns the frame with ranges snapped
// to the outer ticks.
Frame2D draw_axes(Canvas& c, const std::string& title, const std::string& x_label, const std::string& y_label,
                  double x0, double x1, double y0, double y1, bool snap_x, bool log_x = false, bool log_y = false) {
  widen(x0, x1);
  widen(y0, y1);
  // Ticks as (position on the axis, label); a log axis snaps out to whole decades.
  auto linear_ticks = [](double lo, double hi, int count) {
    const std::vector<double> t = nice_ticks(lo, hi, count);
    const double step = t.size() > 1 ? t[1] - t[0] : 1;
    std::vector<std::pair<double, std::string>> out;
    for (double v : t) out.push_back({v, tick_label(v, step)});
    return out;
  };
  if (log_y) y0 = std::floor(y0 + 1e-9), y1 = std::max(y0 + 1, std::ceil(y1 - 1e-9));
  if (log_x) x0 = std::floor(x0 + 1e-9), x1 = std::max(x0 + 1, std::ceil(x1 - 1e-9));
  const auto yt = log_y ? log_ticks(y0, y1) : linear_ticks(y0, y1, 6);
  if (!log_y) y0 = std::min(y0, yt.front().first), y1 = std::max(y1, yt.back().first);
  const auto xt = log_x ? log_ticks(x0, x1) : linear_ticks(x0, x1, 8);
  if (snap_x && !log_x) x0 = std::min(x0, xt.front().first), x1 = std::max(x1, xt.back().first);
  int label_w = 0;
  for (const auto& t : yt) label_w = std::max(label_w, Canvas::text_width(t.second, 2));
  Frame2D f{label_w + 44, 48, c.width() - 24, c.height() - 62, x0, x1, y0, y1};
  // Grid and ticks.
  for (const auto& [v, s] : yt) {
    const int y = int(std::lround(f.py(v)));
    c.fill_rect(f.left, y, f.right, y + 1, kGrid);
    c.fill_rect(f.left - 6, y, f.left, y + 1, kAxis);
    c.text(f.left - 9 - Canvas::text_width(s, 2), y - 7, s, kText, 2);
  }
  for (const auto& [v, s] : xt) {
    if (v < x0 - 1e-9 * (x1 - x0) || v > x1 + 1e-9 * (x1 - x0)) continue;
    const int x = int(std::lround(f.px(v)));
    c.fill_rect(x, f.top, x + 1, f.bottom, kGrid);
    c.fill_rect(x, f.bottom, x + 1, f.bottom + 6, kAxis);
    const int w = Canvas::text_width(s, 2);  // kept inside the canvas at the right edge
    c.text(std::min(x - w / 2, c.width() - w - 2), f.bottom + 10, s, kText, 2);
  }
  // The frame.
  c.fill_rect(f.left, f.top, f.right + 1, f.top + 1, kAxis);
  c.fill_rect(f.left, f.bottom, f.right + 1, f.bottom + 1, kAxis);
  c.fill_rect(f.left, f.top, f.left + 1, f.bottom + 1, kAxis);
  c.fill_rect(f.right, f.top, f.right + 1, f.bottom + 1, kAxis);
  const int title_scale = Canvas::text_width(title, 2) <= c.width() - 16 ? 2 : 1;
  c.text((c.width() - Canvas::text_width(title, title_scale)) / 2, title_scale == 2 ? 14 : 18, title, kText, title_scale);
  c.text((f.left + f.right - Canvas::text_width(x_label, 2)) / 2, c.height() - 24, x_label, kText, 2);
  c.text(8, (f.top + f.bottom + Canvas::text_width(y_label, 2)) / 2, y_label, kText, 2, true);
  return f;
}

// The legend box in the corner of the plot area that covers the fewest data points
// (top-right first on ties); points: the data in pixels.
void draw_legend(Canvas& c, const Frame2D& f, const std::vector<std::pair<std::string, Rgb>>& entries, bool boxes,
                 const std::vector<std::pair<double, double>>& points = {}) {
  int w = 0;
  for (const auto& e : entries) w = std::max(w, Canvas::text_width(e.first, 2));
  const int row = 20, box_w = w + 44, box_h = int(entries.size()) * row + 8;
  int x = f.right - box_w - 8, y = f.top + 8;
  const int corners[4][2] = {{f.right - box_w - 8, f.top + 8}, {f.left + 8, f.top + 8},
                             {f.right - box_w - 8, f.bottom - box_h - 8}, {f.left + 8, f.bottom - box_h - 8}};
  size_t best = SIZE_MAX;
  for (const auto& corner : corners) {
    size_t covered = 0;
    for (const auto& [px, py] : points)
      covered += px >= corner[0] - 4 && px <= corner[0] + box_w + 4 && py >= corner[1] - 4 && py <= corner[1] + box_h + 4;
    if (covered < best) best = covered, x = corner[0], y = corner[1];
  }
  c.fill_rect(x, y, x + box_w, y + box_h, {255, 255, 255});
  c.fill_rect(x, y, x + box_w, y + 1, kGrid);
  c.fill_rect(x, y + box_h - 1, x + box_w, y + box_h, kGrid);
  c.fill_rect(x, y, x + 1, y + box_h, kGrid);
  c.fill_rect(x + box_w - 1, y, x + box_w, y + box_h, kGrid);
  for (size_t i = 0; i < entries.size(); ++i) {
    const int ry = y + 6 + int(i) * row;
    if (boxes) c.fill_rect(x + 8, ry + 2, x + 28, ry + 14, entries[i].second);
    else c.fill_rect(x + 8, ry + 7, x + 28, ry + 10, entries[i].second);
    c.text(x + 36, ry + 1, entries[i].first, kText, 2);
  }
}

}  // namespace

Rgb palette(int i) {
  static const Rgb kColors[] = {{0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167},
                                {230, 159, 0}, {86, 180, 233}, {120, 120, 120}, {240, 228, 66}};
  return kColors[((i % 8) + 8) % 8];
}

Canvas::Canvas(int width, int height, Rgb bg) : width_(width), height_(height), rgb_(size_t(width) * height * 3) {
  for (size_t i = 0; i < rgb_.size(); i += 3) rgb_[i] = bg.r, rgb_[i + 1] = bg.g, rgb_[i + 2] = bg.b;
}

Rgb Canvas::pixel(int x, int y) const {
  const size_t i = (size_t(y) * width_ + x) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width_), y1 = std::min(y1, height_);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const size_t i = (size_t(y) * width_ + x) * 3;
      rgb_[i] = c.r, rgb_[i + 1] = c.g, rgb_[i + 2] = c.b;
    }
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, int thickness) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, int(std::ceil(len * 2)));
  const int lo = -(thickness - 1) / 2, hi = thickness / 2 + 1;
  for (int i = 0; i <= steps; ++i) {
    const double s = double(i) / steps;
    const int x = int(std::lround(x0 + (x1 - x0) * s)), y = int(std::lround(y0 + (y1 - y0) * s));
    fill_rect(x + lo, y + lo, x + hi, y + hi, c);
  }
}

void Canvas::text(int x, int y, const std::string& s, Rgb c, int scale, bool vertical) {
  std::string printable;
  for (char ch : s) printable += (ch >= 32 && ch < 127) ? ch : '?';
  std::vector<char> buffer(printable.size() * 64 * 16 + 64);
  const int quads = stb_easy_font_print(0, 0, printable.data(), nullptr, buffer.data(), int(buffer.size()));
  // Each quad: four vertices of (x, y, z float, rgba 4 bytes); axis-aligned, corners 0 and 2.
  for (int q = 0; q < quads; ++q) {
    const float* v0 = reinterpret_cast<const float*>(buffer.data() + q * 64);
    const float* v2 = reinterpret_cast<const float*>(buffer.data() + q * 64 + 32);
    const int qx0 = int(std::lround(std::min(v0[0], v2[0]))) * scale, qx1 = int(std::lround(std::max(v0[0], v2[0]))) * scale;
    const int qy0 = int(std::lround(std::min(v0[1], v2[1]))) * scale, qy1 = int(std::lround(std::max(v0[1], v2[1]))) * scale;
    if (!vertical) fill_rect(x + qx0, y + qy0, x + qx1, y + qy1, c);
    else fill_rect(x + qy0, y - qx1, x + qy1, y - qx0, c);  // (tx, ty) -> (x + ty, y - tx)
  }
}

int Canvas::text_width(const std::string& s, int scale) {
  std::string printable;
  for (char ch : s) printable += (ch >= 32 && ch < 127) ? ch : '?';
  return stb_easy_font_width(printable.data()) * scale;
}

Expected<Bytes> Canvas::encode_png() const { return encode_png_rgb8(width_, height_, rgb_); }

Status Canvas::write_png(const std::string& path) const { return write_png_rgb8(path, width_, height_, rgb_); }

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / std::max(1, count - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double step = (r < 1.5 ? 1.0 : r < 3.0 ? 2.0 : r < 7.0 ? 5.0 : 10.0) * mag;  // Heckbert's rounding
  std::vector<double> ticks;
  const double first = std::floor(lo / step + 1e-9) * step, last = std::ceil(hi / step - 1e-9) * step;
  for (double t = first; t <= last + step * 1e-6 && ticks.size() < 100; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, -int(std::floor(std::log10(step) + 1e-9)));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 9), value);
  return buf;
}

Canvas draw_line_chart(const LineChart& chart_in, int width, int height) {
  Canvas c(width, height);
  // On a log axis the chart is drawn in log10 units (values <= 0: not finite, skipped).
  LineChart chart = chart_in;
  auto lg = [](double v) { return v > 0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN(); };
  for (Series& s : chart.series) {
    if (chart.log_x) std::transform(s.x.begin(), s.x.end(), s.x.begin(), lg);
    if (chart.log_y) std::transform(s.y.begin(), s.y.end(), s.y.begin(), lg);
  }
  auto opt_lg = [&](std::optional<double>& v) {
    if (v) v = lg(*v);
  };
  if (chart.log_x) opt_lg(chart.x_min), opt_lg(chart.x_max);
  if (chart.log_y) opt_lg(chart.y_min), opt_lg(chart.y_max);
  double x0 = kInfinity, x1 = -kInfinity, y0 = kInfinity, y1 = -kInfinity;
  for (const Series& s : chart.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (!(x1 >= x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (y0 >= 0 && !chart.log_y) y0 = 0;
  if (!chart.log_y) y1 += 0.05 * (y1 - y0);  // headroom for the legend's corner
  if (chart.x_min && std::isfinite(*chart.x_min)) x0 = *chart.x_min;
  if (chart.x_max && std::isfinite(*chart.x_max)) x1 = *chart.x_max;
  if (chart.y_min && std::isfinite(*chart.y_min)) y0 = *chart.y_min;
  if (chart.y_max && std::isfinite(*chart.y_max)) y1 = *chart.y_max;
  const Frame2D f = draw_axes(c, chart.title, chart.x_label, chart.y_label, x0, x1, y0, y1, false, chart.log_x, chart.log_y);
  auto clampy = [&](double y) { return std::clamp(f.py(y), double(f.top), double(f.bottom)); };
  for (const Series& s : chart.series) {
    for (size_t i = 1; s.line && i < s.x.size() && i < s.y.size(); ++i) {
      if (s.x[i - 1] < f.x0 || s.x[i] > f.x1) continue;
      c.line(f.px(s.x[i - 1]), clampy(s.y[i - 1]), f.px(s.x[i]), clampy(s.y[i]), s.color, s.thickness);
    }
    for (size_t i = 0; s.marker > 0 && i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || s.x[i] < f.x0 || s.x[i] > f.x1) continue;
      const int x = int(std::lround(f.px(s.x[i]))), y = int(std::lround(clampy(s.y[i])));
      c.fill_rect(x - s.marker, y - s.marker, x + s.marker + 1, y + s.marker + 1, s.color);
    }
  }
  std::vector<std::pair<std::string, Rgb>> legend;
  std::vector<std::pair<double, double>> points;
  for (const Series& s : chart.series) {
    if (!s.label.empty()) legend.push_back({s.label, s.color});
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) points.push_back({f.px(s.x[i]), f.py(s.y[i])});
  }
  if (!legend.empty()) draw_legend(c, f, legend, false, points);
  return c;
}

Canvas draw_stacked_bars(const StackedBars& chart, int width, int height) {
  Canvas c(width, height);
  double top = 0;
  for (const auto& bar : chart.bars) {
    double sum = 0;
    for (double v : bar) sum += std::max(0.0, v);
    top = std::max(top, sum);
  }
  for (double r : chart.reference_lines) top = std::max(top, r);
  // Room for the legend above the bars: its box (20 px a row, 8 + 16 px of margins) over
  // the plot area's height (the canvas less 48 + 62 px of margins).
  const double legend_share = double(20 * chart.stages.size() + 24) / std::max(1, height - 110);
  top /= std::max(0.2, 1.0 - legend_share);
  const double n = double(std::max<size_t>(1, chart.bars.size()));
  const Frame2D f = draw_axes(c, chart.title, chart.x_label, chart.y_label, chart.first_x - 0.5,
                              chart.first_x + n - 0.5, 0, top, false);
  const double bar_px = (f.right - f.left) / n;
  const int gap = bar_px >= 6 ? std::max(1, int(bar_px * 0.15)) : 0;
  for (size_t i = 0; i < chart.bars.size(); ++i) {
    const int x0 = int(std::lround(f.px(chart.first_x + double(i) - 0.5))) + gap;
    const int x1 = int(std::lround(f.px(chart.first_x + double(i) + 0.5))) - gap;
    double base = 0;
    for (size_t s = 0; s < chart.bars[i].size(); ++s) {
      const double v = std::max(0.0, chart.bars[i][s]);
      const int ya = int(std::lround(f.py(base + v))), yb = int(std::lround(f.py(base)));
      c.fill_rect(x0, ya, std::max(x1, x0 + 1), yb, palette(int(s)));
      base += v;
    }
  }
  for (double r : chart.reference_lines) {
    const int y = int(std::lround(f.py(r)));
    for (int x = f.left; x < f.right; x += 12) c.fill_rect(x, y - 1, std::min(x + 7, f.right), y + 1, {200, 0, 0});
  }
  std::vector<std::pair<std::string, Rgb>> legend;
  for (int s = int(chart.stages.size()) - 1; s >= 0; --s) legend.push_back({chart.stages[size_t(s)], palette(s)});
  draw_legend(c, f, legend, true);
  return c;
}

}  // namespace rlab::plot
