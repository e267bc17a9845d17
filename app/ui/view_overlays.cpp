#include "view_overlays.h"

#include <algorithm>
#include <cstdio>

namespace rlab::ui {

namespace {

ImU32 to_u32(Vec3 c) { return IM_COL32(int(c.x * 255.0f + 0.5f), int(c.y * 255.0f + 0.5f), int(c.z * 255.0f + 0.5f), 255); }

}  // namespace

void draw_missing(const ImageArea& a, const std::string& missing) {
  ImVec2 ts = ImGui::CalcTextSize(missing.c_str(), nullptr, false, a.size.x - 20.0f);
  ImVec2 at(a.pos.x + std::max(10.0f, (a.size.x - ts.x) * 0.5f), a.pos.y + (a.size.y - ts.y) * 0.5f);
  a.dl->AddText(nullptr, 0.0f, at, IM_COL32(200, 200, 200, 255), missing.c_str(), nullptr, a.size.x - 20.0f);
}

void draw_pixel_grid(const ImageArea& a) {
  const float z = a.z;
  const ImVec2 o = a.o;
  int x_lo = std::max(0, int((a.pos.x - o.x) / z)), x_hi = std::min(int(a.w), int((a.pos.x + a.size.x - o.x) / z) + 1);
  int y_lo = std::max(0, int((a.pos.y - o.y) / z)), y_hi = std::min(int(a.h), int((a.pos.y + a.size.y - o.y) / z) + 1);
  for (int x = x_lo; x <= x_hi; ++x)
    a.dl->AddLine(ImVec2(o.x + float(x) * z, o.y + float(y_lo) * z), ImVec2(o.x + float(x) * z, o.y + float(y_hi) * z),
                  IM_COL32(0, 0, 0, 70));
  for (int y = y_lo; y <= y_hi; ++y)
    a.dl->AddLine(ImVec2(o.x + float(x_lo) * z, o.y + float(y) * z), ImVec2(o.x + float(x_hi) * z, o.y + float(y) * z),
                  IM_COL32(0, 0, 0, 70));
}

void mark_pixel(const ImageArea& a, int x, int y, ImU32 color) {
  // At least 3 screen pixels wide, so a pixel at a small zoom stays visible.
  float s = std::max(a.z, 3.0f), d = (s - a.z) * 0.5f;
  ImVec2 p(a.o.x + float(x) * a.z - d, a.o.y + float(y) * a.z - d);
  a.dl->AddRect(p, ImVec2(p.x + s, p.y + s), color, 0.0f, 0, 1.5f);
}

void draw_depth_bar(const ImageArea& a, const DepthViewOptions& options, float lo, float hi) {
  const float bw = std::min(180.0f, a.size.x - 20.0f), bh = 10.0f;
  ImVec2 b0(a.pos.x + 8.0f, a.pos.y + a.size.y - bh - 24.0f);
  a.dl->AddRectFilled(ImVec2(b0.x - 4, b0.y - 4), ImVec2(b0.x + bw + 4, b0.y + bh + 20), IM_COL32(0, 0, 0, 160));
  for (int i = 0; i < 32; ++i) {
    float t0 = float(i) / 32.0f, t1 = float(i + 1) / 32.0f;
    a.dl->AddRectFilled(ImVec2(b0.x + t0 * bw, b0.y), ImVec2(b0.x + t1 * bw, b0.y + bh),
                        to_u32(color_map(options.map, (t0 + t1) * 0.5f)));
  }
  char text[96];
  std::snprintf(text, sizeof text, "%.5g", double(lo));
  a.dl->AddText(ImVec2(b0.x, b0.y + bh + 2), IM_COL32(230, 230, 230, 255), text);
  std::snprintf(text, sizeof text, "%.5g %s", double(hi), options.linear ? "w" : "d");
  ImVec2 ts = ImGui::CalcTextSize(text);
  a.dl->AddText(ImVec2(b0.x + bw - ts.x, b0.y + bh + 2), IM_COL32(230, 230, 230, 255), text);
}

void draw_diff_counts(const ImageArea& a, const DiffResult& diff, int tolerance) {
  char lines[3][128];
  std::snprintf(lines[0], sizeof lines[0], "%llu px differ by more than %d/255 (%.3f%%)",
                static_cast<unsigned long long>(diff.differing), tolerance,
                100.0 * double(diff.differing) / double(diff.compared));
  std::snprintf(lines[1], sizeof lines[1], "ids differ: %llu px (coverage %llu)",
                static_cast<unsigned long long>(diff.id_mismatch),
                static_cast<unsigned long long>(diff.coverage_mismatch));
  std::snprintf(lines[2], sizeof lines[2], "largest difference: %d/255", diff.max_code_diff);
  float line_h = ImGui::GetTextLineHeight(), wmax = 0;
  for (const char* l : lines) wmax = std::max(wmax, ImGui::CalcTextSize(l).x);
  a.dl->AddRectFilled(ImVec2(a.pos.x + 4, a.pos.y + 4), ImVec2(a.pos.x + 12 + wmax, a.pos.y + 10 + 3 * line_h),
                      IM_COL32(0, 0, 0, 190));
  for (int i = 0; i < 3; ++i)
    a.dl->AddText(ImVec2(a.pos.x + 8, a.pos.y + 7 + float(i) * line_h), IM_COL32(235, 235, 235, 255), lines[i]);
}

void draw_error_banner(const ImageArea& a, const std::string& error) {
  a.dl->AddRectFilled(a.pos, ImVec2(a.pos.x + a.size.x, a.pos.y + 40.0f), IM_COL32(60, 0, 0, 200));
  a.dl->AddText(nullptr, 0.0f, ImVec2(a.pos.x + 6, a.pos.y + 4), IM_COL32(255, 120, 120, 255), error.c_str(),
                nullptr, a.size.x - 12.0f);
}

}  // namespace rlab::ui
