#include "map_view.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rlab::ui {

namespace {

ImU32 to_u32(Vec3 c, int a = 255) {
  auto b = [](float v) { return int(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return IM_COL32(b(c.x), b(c.y), b(c.z), a);
}

}  // namespace

Vec3 cycle_color(size_t i) {
  // Golden-angle hues, full saturation: neighbouring indices are far apart.
  float h = std::fmod(float(i) * 0.618034f + 0.95f, 1.0f) * 6.0f;
  float f = h - std::floor(h);
  switch (int(h) % 6) {
    case 0: return {1, f, 0};
    case 1: return {1 - f, 1, 0};
    case 2: return {0, 1, f};
    case 3: return {0, 1 - f, 1};
    case 4: return {f, 0, 1};
    default: return {1, 0, 1 - f};
  }
}

MapImage colorize_map(const DepthImage& map, const std::string& name, ColorMap colors) {
  MapImage out;
  out.image = blank_image(map.width, map.height);
  bool first = true;
  for (float v : map.pixels) {
    if (v == 0.0f) continue;
    out.nonzero++;
    out.sum += double(v);
    if (first || v < out.lo) out.lo = v;
    if (first || v > out.hi) out.hi = v;
    first = false;
  }
  const bool categorical = name == "cycles";
  const float span = out.hi > out.lo ? out.hi - out.lo : 1.0f;
  for (size_t i = 0; i < map.pixels.size(); ++i) {
    float v = map.pixels[i];
    Vec3 c(0.08f, 0.08f, 0.09f);  // zero: nothing counted here
    if (v != 0.0f)
      c = categorical ? cycle_color(size_t(std::max(0.0f, v - 1.0f)))
                      : color_map(colors, out.hi > out.lo ? (v - out.lo) / span : 1.0f);
    out.image.rgb[3 * i + 0] = uint8_t(std::clamp(c.x, 0.0f, 1.0f) * 255.0f + 0.5f);
    out.image.rgb[3 * i + 1] = uint8_t(std::clamp(c.y, 0.0f, 1.0f) * 255.0f + 0.5f);
    out.image.rgb[3 * i + 2] = uint8_t(std::clamp(c.z, 0.0f, 1.0f) * 255.0f + 0.5f);
  }
  return out;
}

void tint_cycles(Rgb8Image& image, const DepthImage& mask, float strength) {
  if (image.width != mask.width || image.height != mask.height) return;
  for (size_t i = 0; i < mask.pixels.size(); ++i) {
    if (mask.pixels[i] <= 0.0f) continue;
    Vec3 c = cycle_color(size_t(mask.pixels[i] - 1.0f)) * 255.0f;
    for (int ch = 0; ch < 3; ++ch) {
      float v = float(image.rgb[3 * i + size_t(ch)]);
      image.rgb[3 * i + size_t(ch)] = uint8_t(std::clamp(v + (c[ch] - v) * strength, 0.0f, 255.0f) + 0.5f);
    }
  }
}

const GlTexture* map_texture(MapPanel& mp, const Slot& s, ColorMap colors, std::string* missing) {
  if (!s.frame) {
    *missing = !s.error.empty() ? s.error : std::string("rendering ") + s.algorithm + "...";
    return nullptr;
  }
  const auto& maps = s.frame->maps;
  if (maps.empty()) {
    *missing = s.algorithm + " has no per-pixel maps (painters: overdraw, cycles; ray casters: tests, nodes)";
    return nullptr;
  }
  auto it = maps.find(mp.name);
  if (it == maps.end()) {  // another algorithm's map: show this frame's first one
    it = maps.begin();
    mp.name = it->first;
  }
  if (mp.source != s.frame || mp.source_name != mp.name || mp.source_colors != colors) {
    mp.picture = colorize_map(it->second, mp.name, colors);
    if (!mp.picture.image.empty()) mp.tex.upload(mp.picture.image);
    mp.source = s.frame;
    mp.source_name = mp.name;
    mp.source_colors = colors;
  }
  if (!mp.tex.valid()) {
    *missing = "empty map";
    return nullptr;
  }
  return &mp.tex;
}

void draw_map_legend(const MapPanel& mp, ColorMap colors, ImDrawList* dl, float px, float py, float pw, float ph) {
  if (!mp.tex.valid()) return;
  // The colour bar over lo..hi in the bottom-left corner.
  const float bw = std::min(180.0f, pw - 20.0f), bh = 10.0f;
  ImVec2 b0(px + 8.0f, py + ph - bh - 24.0f);
  dl->AddRectFilled(ImVec2(b0.x - 4, b0.y - 4), ImVec2(b0.x + bw + 4, b0.y + bh + 20), IM_COL32(0, 0, 0, 170));
  const bool categorical = mp.name == "cycles";
  for (int i = 0; i < 32; ++i) {
    float t0 = float(i) / 32.0f, t1 = float(i + 1) / 32.0f;
    Vec3 c = categorical ? cycle_color(size_t(std::max(1.0f, mp.picture.hi) * (t0 + t1) * 0.5f))
                         : color_map(colors, (t0 + t1) * 0.5f);
    dl->AddRectFilled(ImVec2(b0.x + t0 * bw, b0.y), ImVec2(b0.x + t1 * bw, b0.y + bh), to_u32(c));
  }
  char text[128];
  std::snprintf(text, sizeof text, "%.6g", double(mp.picture.lo));
  dl->AddText(ImVec2(b0.x, b0.y + bh + 2), IM_COL32(230, 230, 230, 255), text);
  std::snprintf(text, sizeof text, "%.6g %s", double(mp.picture.hi), mp.name.c_str());
  ImVec2 ts = ImGui::CalcTextSize(text);
  dl->AddText(ImVec2(b0.x + bw - ts.x, b0.y + bh + 2), IM_COL32(230, 230, 230, 255), text);
  // The header line: what the map counts.
  std::snprintf(text, sizeof text, "%s: %llu px non-zero, mean %.3g (0 = dark)", mp.name.c_str(),
                static_cast<unsigned long long>(mp.picture.nonzero),
                mp.picture.nonzero ? mp.picture.sum / double(mp.picture.nonzero) : 0.0);
  ts = ImGui::CalcTextSize(text);
  dl->AddRectFilled(ImVec2(px + 4, py + 4), ImVec2(px + 12 + ts.x, py + 8 + ts.y), IM_COL32(0, 0, 0, 170));
  dl->AddText(ImVec2(px + 8, py + 6), IM_COL32(235, 235, 235, 255), text);
}

}  // namespace rlab::ui
