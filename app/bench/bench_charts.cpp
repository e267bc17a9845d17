// The benches' PNG charts from their CSVs (bench_charts.h).
#include "bench_charts.h"

#include <rlab/image/plot.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace rlab::bench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A CSV with a header row, no quoting (what the benches write).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return int(i);
    return -1;
  }
};

std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Expected<Table> read_table(const std::string& path, const std::vector<std::string>& needed) {
  std::ifstream in(path);
  if (!in) return make_error(path + ": cannot read");
  Table t;
  std::string line;
  if (!std::getline(in, line)) return make_error(path + ": empty");
  t.header = split_line(line);
  for (const std::string& n : needed)
    if (t.column(n) < 0) return make_error(path + ": no column '" + n + "'");
  while (std::getline(in, line))
    if (!line.empty()) {
      t.rows.push_back(split_line(line));
      if (t.rows.back().size() < t.header.size())
        return make_error(path + ": row " + std::to_string(t.rows.size()) + " has fewer cells than the header");
    }
  return t;
}

double number(const std::string& s) {
  if (s.empty() || s == "null") return kNaN;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' ? v : kNaN;
}

std::vector<double> column(const Table& t, const std::string& name, bool positive_only = false) {
  std::vector<double> out;
  const int c = t.column(name);
  for (const auto& r : t.rows) {
    const double v = number(r[size_t(c)]);
    out.push_back(positive_only && !(v > 0) ? kNaN : v);
  }
  return out;
}

// Canvases side by side into one image.
plot::Canvas side_by_side(const std::vector<plot::Canvas>& parts) {
  int w = 0, h = 0;
  for (const plot::Canvas& p : parts) w += p.width(), h = std::max(h, p.height());
  plot::Canvas out(w, h);
  int x0 = 0;
  for (const plot::Canvas& p : parts) {
    for (int y = 0; y < p.height(); ++y)
      for (int x = 0; x < p.width(); ++x) out.fill_rect(x0 + x, y, x0 + x + 1, y + 1, p.pixel(x, y));
    x0 += p.width();
  }
  return out;
}

Expected<std::vector<std::string>> write(const plot::Canvas& c, const std::string& png) {
  if (Status st = c.write_png(png); !st) return make_error(st.error());
  return std::vector<std::string>{png};
}

plot::LineChart log_chart(const std::string& title, const std::string& x_label, const std::string& y_label, bool log_y) {
  plot::LineChart c;
  c.title = title;
  c.x_label = x_label;
  c.y_label = y_label;
  c.log_x = true;
  c.log_y = log_y;
  return c;
}

// The Pareto front of (x, y): by x, each point that lowers y.
void frontier(std::vector<std::pair<double, double>> points, plot::Series& out) {
  std::sort(points.begin(), points.end());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [x, y] : points)
    if (y < best) out.x.push_back(x), out.y.push_back(y), best = y;
}

}  // namespace

Expected<std::vector<std::string>> write_painter_sweep_chart(const std::string& csv, const std::string& png) {
  auto t = read_table(csv, {"triangles", "bsp_build_ms", "random_build_ms", "bsp_pieces_per_triangle",
                            "random_pieces_per_triangle", "zbuffer_ms", "painter_ms", "painter_bsp_ms",
                            "painter_newell_ms"});
  if (!t) return make_error(t.error());
  const std::vector<double> n = column(*t, "triangles");
  const std::string x_label = "triangles (eight spheres)";
  plot::LineChart build = log_chart("BSP build time (ms)", x_label, "ms", true);
  build.series.push_back({"heuristic", n, column(*t, "bsp_build_ms", true), plot::palette(0), 2, true, 3});
  build.series.push_back({"random splitter", n, column(*t, "random_build_ms", true), plot::palette(1), 2, true, 3});
  plot::LineChart pieces = log_chart("BSP pieces per input triangle", x_label, "pieces / triangle", false);
  pieces.series.push_back({"heuristic", n, column(*t, "bsp_pieces_per_triangle", true), plot::palette(0), 2, true, 3});
  pieces.series.push_back({"random", n, column(*t, "random_pieces_per_triangle", true), plot::palette(1), 2, true, 3});
  plot::LineChart frame = log_chart("frame time at 1280x720 (ms)", x_label, "ms", true);
  const char* keys[][2] = {{"zbuffer_ms", "z-buffer"}, {"painter_ms", "painter (sort + draw)"},
                           {"painter_bsp_ms", "painter-bsp (walk + draw)"}, {"painter_newell_ms", "painter-newell"}};
  for (int i = 0; i < 4; ++i) frame.series.push_back({keys[i][1], n, column(*t, keys[i][0], true), plot::palette(i), 2, true, 3});
  return write(side_by_side({plot::draw_line_chart(build, 620, 460), plot::draw_line_chart(pieces, 620, 460),
                             plot::draw_line_chart(frame, 620, 460)}),
               png);
}

Expected<std::vector<std::string>> write_raycast_sweep_chart(const std::string& csv, const std::string& png) {
  auto t = read_table(csv, {"triangles", "brute_ms", "brute_sampled", "bvh_ms", "kd_ms"});
  if (!t) return make_error(t.error());
  const std::vector<double> n = column(*t, "triangles"), brute = column(*t, "brute_ms", true),
                            sampled = column(*t, "brute_sampled");
  plot::LineChart chart =
      log_chart("Ray casting: O(n) per ray against O(log n)", "triangles (uv sphere)", "time per frame, ms", true);
  plot::Series measured{"brute force (the lecture's loop)", {}, {}, plot::palette(1), 2, true, 3};
  plot::Series scaled{"brute force, sampled rays, scaled", {}, {}, plot::palette(4), 2, false, 5};
  for (size_t i = 0; i < n.size(); ++i) {
    measured.x.push_back(n[i]);
    measured.y.push_back(brute[i]);
    if (sampled[i] == 1) scaled.x.push_back(n[i]), scaled.y.push_back(brute[i]);
  }
  chart.series.push_back(measured);
  if (!scaled.x.empty()) chart.series.push_back(scaled);
  chart.series.push_back({"BVH (binned SAH)", n, column(*t, "bvh_ms", true), plot::palette(0), 2, true, 3});
  chart.series.push_back({"kd-tree (SAH)", n, column(*t, "kd_ms", true), plot::palette(2), 2, true, 3});
  return write(plot::draw_line_chart(chart, 900, 560), png);
}

Expected<std::vector<std::string>> write_quality_charts(const std::string& csv, const std::string& out_dir) {
  auto t = read_table(csv, {"scene", "algorithm", "pattern", "samples", "filter", "median_ms", "rmse", "edge_rmse"});
  if (!t) return make_error(t.error());
  const int c_scene = t->column("scene"), c_algo = t->column("algorithm"), c_pattern = t->column("pattern"),
            c_filter = t->column("filter");
  const std::vector<double> ms = column(*t, "median_ms", true), samples = column(*t, "samples");
  const std::vector<double> err[2] = {column(*t, "rmse", true), column(*t, "edge_rmse", true)};
  const char* part[2] = {"whole image", "edge pixels"};
  std::set<std::string> scenes;
  for (const auto& r : t->rows) scenes.insert(r[size_t(c_scene)]);
  std::vector<std::string> written;
  for (const std::string& scene : scenes) {
    // Frontier: per algorithm (colour) every pattern with bilinear filtering as points,
    // other filters as smaller points, and the frontier over all of them.
    std::vector<plot::Canvas> frontier_parts, sample_parts;
    for (int k = 0; k < 2; ++k) {
      plot::LineChart chart = log_chart(scene + ": " + part[k] + ", RMSE against time",
                                        "median time per frame, ms (2 shared cores)", "RMSE vs the 16x16 reference", true);
      std::map<std::string, size_t> by_algo;   // series per algorithm and filter kind
      std::map<std::string, int> algo_color;   // one colour per algorithm
      plot::Series front{"speed-accuracy frontier", {}, {}, {30, 30, 30}, 1, true, 0};
      std::vector<std::pair<double, double>> all;
      for (size_t i = 0; i < t->rows.size(); ++i) {
        const auto& r = t->rows[i];
        if (r[size_t(c_scene)] != scene || !(ms[i] > 0) || !(err[k][i] > 0)) continue;
        const bool bilinear = r[size_t(c_filter)] == "bilinear";
        const std::string& algo = r[size_t(c_algo)];
        const std::string key = algo + (bilinear ? "" : " (nearest / trilinear)");
        if (!algo_color.count(algo)) algo_color[algo] = int(algo_color.size());
        if (!by_algo.count(key)) {
          by_algo[key] = chart.series.size();
          // Bilinear filtering: the big squares, named in the legend; the other filters small.
          plot::Series s{bilinear ? algo : "", {}, {}, plot::palette(algo_color[algo]), 2, false, bilinear ? 4 : 2};
          chart.series.push_back(s);
        }
        chart.series[by_algo[key]].x.push_back(ms[i]);
        chart.series[by_algo[key]].y.push_back(err[k][i]);
        all.push_back({ms[i], err[k][i]});
      }
      frontier(all, front);
      chart.series.push_back(front);
      chart.series.push_back({"small: nearest / trilinear filter", {}, {}, {160, 160, 160}, 2, false, 0});
      frontier_parts.push_back(plot::draw_line_chart(chart, 760, 520));

      // Samples: the z-buffer with bilinear filtering, per pattern (none is every pattern's first point).
      plot::LineChart s_chart = log_chart(scene + " (z-buffer): " + part[k] + ", RMSE against samples per pixel",
                                          "samples per pixel", "RMSE vs the 16x16 reference", true);
      const char* kinds[] = {"grid", "rotated", "jittered", "msaa"};
      for (int p = 0; p < 4; ++p) {
        std::vector<std::pair<double, double>> pts;
        for (size_t i = 0; i < t->rows.size(); ++i) {
          const auto& r = t->rows[i];
          const std::string kind = r[size_t(c_pattern)].substr(0, r[size_t(c_pattern)].find(' '));
          if (r[size_t(c_scene)] != scene || r[size_t(c_algo)] != "zbuffer" || r[size_t(c_filter)] != "bilinear") continue;
          if ((kind == kinds[p] || kind == "none") && err[k][i] > 0) pts.push_back({samples[i], err[k][i]});
        }
        std::sort(pts.begin(), pts.end());
        if (pts.size() < 2) continue;
        plot::Series s{kinds[p], {}, {}, plot::palette(p), 2, true, 3};
        for (const auto& [x, y] : pts) s.x.push_back(x), s.y.push_back(y);
        s_chart.series.push_back(s);
      }
      sample_parts.push_back(plot::draw_line_chart(s_chart, 640, 460));
    }
    const std::string f = out_dir + "/quality_frontier_" + scene + ".png", s = out_dir + "/quality_samples_" + scene + ".png";
    if (Status st = side_by_side(frontier_parts).write_png(f); !st) return make_error(st.error());
    if (Status st = side_by_side(sample_parts).write_png(s); !st) return make_error(st.error());
    written.push_back(f);
    written.push_back(s);
  }
  return written;
}

int bench_charts(const std::vector<std::string>& args) {
  if (args.size() != 3 || args[0] == "--help") {
    std::printf("renderlab bench charts quality|raycast|painter CSV OUT\n"
                "  quality: CSV = DIR/quality.csv, OUT a folder (quality_frontier_SCENE.png, quality_samples_SCENE.png)\n"
                "  raycast: CSV = the --sweep file, OUT the PNG;  painter: CSV = bench_painter_sweep.csv, OUT the PNG\n");
    return args.size() == 1 && args[0] == "--help" ? 0 : 2;
  }
  if (args[0] == "quality") {
    std::filesystem::create_directories(args[2]);
    return report_charts(write_quality_charts(args[1], args[2]));
  }
  if (args[0] == "raycast") return report_charts(write_raycast_sweep_chart(args[1], args[2]));
  if (args[0] == "painter") return report_charts(write_painter_sweep_chart(args[1], args[2]));
  std::fprintf(stderr, "renderlab: error: bench charts: '%s' is not quality, raycast or painter\n", args[0].c_str());
  return 2;
}

int report_charts(const Expected<std::vector<std::string>>& written) {
  if (!written) {
    std::fprintf(stderr, "renderlab: error: chart: %s\n", written.error().c_str());
    return 1;
  }
  for (const std::string& png : *written) std::printf("chart: %s\n", png.c_str());
  return 0;
}

}  // namespace rlab::bench
