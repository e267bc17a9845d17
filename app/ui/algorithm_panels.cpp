// Map views, painter tools (counters, cycles, overlay, step-through) and the ray
// inspector (algorithm_panels.h).
#include "algorithm_panels.h"

#include "lab_app.h"

#include <imgui.h>

#include <rlab/base/render.h>
#include <rlab/painter/bsp.h>
#include <rlab/painter/newell.h>
#include <rlab/painter/painter.h>
#include <rlab/raster/pipeline.h>
#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rlab::ui {

namespace {

const ImVec4 kDim{0.65f, 0.65f, 0.65f, 1.0f};
const ImVec4 kErr{1.0f, 0.35f, 0.35f, 1.0f};

ImU32 to_u32(Vec3 c, int a = 255) {
  auto b = [](float v) { return int(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return IM_COL32(b(c.x), b(c.y), b(c.z), a);
}

bool is_map(ViewKind k) { return k == ViewKind::a_map || k == ViewKind::b_map; }

// The painter's extra counters shown in the panel, in this order, when present.
constexpr const char* kPainterKeys[] = {
    "wrong_pixels",      "equal_depth_pixels", "edge_pixels",         "crossing_pixels",
    "covered_pixels",    "overdraw_ratio",     "triangles_drawn",     "cycles",
    "cycle_triangles",   "interpenetrating_pairs", "overlapping_pairs", "bsp_nodes",
    "bsp_depth",         "bsp_pieces",         "bsp_splits",          "bsp_split_triangles",
    "pieces_per_triangle", "newell_moves",     "newell_splits",       "newell_pieces",
    "newell_unresolved", "sort_ms",            "draw_ms",             "bsp_build_ms",
    "newell_ms",         "compare_ms",         "cycles_ms"};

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

// ---------------------------------------------------------------------------------------
// Map views

bool LabApp::draw_kind_combo(int panel) {
  ViewKind& kind = panels_[size_t(panel)];
  MapPanel& mp = map_panels_[size_t(panel)];
  std::string preview = kViewKindNames[int(kind)];
  if (is_map(kind)) preview = std::string(kind == ViewKind::a_map ? "A" : "B") + " map: " + mp.name;
  bool changed = false;
  if (ImGui::BeginCombo("##kind", preview.c_str())) {
    for (int i = 0; i <= int(ViewKind::diff); ++i)
      if (ImGui::Selectable(kViewKindNames[i], int(kind) == i)) {
        kind = ViewKind(i);
        changed = true;
      }
    for (int s = 0; s < 2; ++s) {
      if (!slots_[size_t(s)].frame) continue;
      for (const auto& [name, map] : slots_[size_t(s)].frame->maps) {
        ViewKind mk = s == 0 ? ViewKind::a_map : ViewKind::b_map;
        std::string label = std::string(s == 0 ? "A" : "B") + " map: " + name;
        if (ImGui::Selectable(label.c_str(), kind == mk && mp.name == name)) {
          kind = mk;
          mp.name = name;
          changed = true;
        }
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

const GlTexture* LabApp::map_texture(int panel, const Slot** slot, std::string* missing) {
  const ViewKind kind = panels_[size_t(panel)];
  const Slot& s = kind == ViewKind::a_map ? slots_[0] : slots_[1];
  *slot = &s;
  if (!s.frame) {
    *missing = !s.error.empty() ? s.error : std::string("rendering ") + s.algorithm + "...";
    return nullptr;
  }
  MapPanel& mp = map_panels_[size_t(panel)];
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
  if (mp.source != s.frame || mp.source_name != mp.name || mp.source_colors != depth_options_.map) {
    mp.picture = colorize_map(it->second, mp.name, depth_options_.map);
    if (!mp.picture.image.empty()) mp.tex.upload(mp.picture.image);
    mp.source = s.frame;
    mp.source_name = mp.name;
    mp.source_colors = depth_options_.map;
  }
  if (!mp.tex.valid()) {
    *missing = "empty map";
    return nullptr;
  }
  return &mp.tex;
}

// ---------------------------------------------------------------------------------------
// Painter: step-through and overlay

void LabApp::update_step(int i) {
  AlgorithmState& st = algo_[size_t(i)];
  const Slot& s = slots_[size_t(i)];
  if (!s.frame || !s.job.scene || !s.job.world) return;
  const RenderSettings& settings = s.job.settings;
  const Camera cam = s.camera();
  if (st.plan_source != s.frame) {
    st.plan_source = s.frame;
    st.plan.reset();
    st.plan_error.clear();
    st.drawn_k = -1;
    st.bsp.valid = false;
    if (s.algorithm == "painter-bsp") {
      auto p = painter::plan_bsp_traced(*s.job.world, cam, settings);
      if (p) st.plan = set_bsp_plan(st.bsp, std::move(*p), cam, settings);
      else st.plan_error = p.error();
    } else if (s.algorithm == "painter-newell") {
      st.plan = painter::plan_newell(*s.job.world, cam, settings);
    } else {
      st.plan = painter::plan_painter(*s.job.world, cam, settings);
    }
  }
  if (!st.plan) return;
  const int n = int(st.plan->order.size());
  if (st.playing) {
    st.play_accum += double(ImGui::GetIO().DeltaTime) * double(st.speed);
    int adv = int(st.play_accum);
    st.play_accum -= adv;
    if (st.k >= n) st.k = 0;  // play from the start again
    st.k = std::min(n, st.k + adv);
    if (st.k >= n) st.playing = false;
    active_until_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  }
  st.k = std::clamp(st.k, 0, n);
  if (st.bsp.valid) {
    if (st.k > 0) {
      update_outlines(st.bsp, st.plan->order[size_t(st.k - 1)]);
    } else {
      st.bsp.path.clear();
      st.bsp.for_triangle = -1;
    }
  }
  if (st.drawn_k == st.k) return;
  std::vector<uint32_t> prefix(st.plan->order.begin(), st.plan->order.begin() + st.k);
  RenderSettings step_settings = settings;
  step_settings.diagnostic_maps = false;  // a preview: no overdraw map
  Frame f = painter::draw_in_order(st.plan->geometry, prefix, step_settings);
  if (settings.shade) shade_frame(*s.job.scene, *s.job.world, cam, settings, f);
  st.step_img = f.color.empty() ? blank_image(f.width, f.height) : encode_color(f.color);
  st.step_tex.upload(st.step_img);
  st.step_frame = std::make_shared<const Frame>(std::move(f));
  st.drawn_k = st.k;
}

const GlTexture* LabApp::algorithm_color_texture(int i, const GlTexture* base) {
  AlgorithmState& st = algo_[size_t(i)];
  const Slot& s = slots_[size_t(i)];
  if (!s.frame || !base || !is_painter(s.algorithm)) return base;
  const GlTexture* tex = base;
  const Rgb8Image* img = &s.color_img;
  int k = -1;
  if (st.step) {
    update_step(i);
    if (st.plan && st.step_tex.valid()) {
      tex = &st.step_tex;
      img = &st.step_img;
      k = st.k;
    }
  }
  auto mask = s.frame->maps.find("cycles");
  if (!st.overlay || mask == s.frame->maps.end()) return tex;
  if (st.overlay_source != s.frame || st.overlay_k != k || !st.overlay_tex.valid()) {
    st.overlay_img = *img;
    if (k >= 0 && st.step_frame && st.step_frame->ids.width == mask->second.width &&
        st.step_frame->ids.height == mask->second.height) {
      // Step-through: only where something has been drawn so far.
      DepthImage drawn = mask->second;
      for (size_t p = 0; p < drawn.pixels.size(); ++p)
        if (st.step_frame->ids.pixels[p] == kBackgroundId) drawn.pixels[p] = 0.0f;
      tint_cycles(st.overlay_img, drawn);
    } else {
      tint_cycles(st.overlay_img, mask->second);
    }
    if (!st.overlay_img.empty()) st.overlay_tex.upload(st.overlay_img);
    st.overlay_source = s.frame;
    st.overlay_k = k;
  }
  return st.overlay_tex.valid() ? &st.overlay_tex : tex;
}

void LabApp::draw_view_overlay(int panel, ViewKind kind, ImDrawList* dl, float ox, float oy, float z,
                               float px, float py, float pw, float ph) {
  (void)pw;
  if (is_map(kind)) {
    const MapPanel& mp = map_panels_[size_t(panel)];
    if (!mp.tex.valid()) return;
    const float bw = std::min(180.0f, pw - 20.0f), bh = 10.0f;
    ImVec2 b0(px + 8.0f, py + ph - bh - 24.0f);
    dl->AddRectFilled(ImVec2(b0.x - 4, b0.y - 4), ImVec2(b0.x + bw + 4, b0.y + bh + 20), IM_COL32(0, 0, 0, 170));
    const bool categorical = mp.name == "cycles";
    for (int i = 0; i < 32; ++i) {
      float t0 = float(i) / 32.0f, t1 = float(i + 1) / 32.0f;
      Vec3 c = categorical ? cycle_color(size_t(std::max(1.0f, mp.picture.hi) * (t0 + t1) * 0.5f))
                           : color_map(depth_options_.map, (t0 + t1) * 0.5f);
      dl->AddRectFilled(ImVec2(b0.x + t0 * bw, b0.y), ImVec2(b0.x + t1 * bw, b0.y + bh), to_u32(c));
    }
    char text[128];
    std::snprintf(text, sizeof text, "%.6g", double(mp.picture.lo));
    dl->AddText(ImVec2(b0.x, b0.y + bh + 2), IM_COL32(230, 230, 230, 255), text);
    std::snprintf(text, sizeof text, "%.6g %s", double(mp.picture.hi), mp.name.c_str());
    ImVec2 ts = ImGui::CalcTextSize(text);
    dl->AddText(ImVec2(b0.x + bw - ts.x, b0.y + bh + 2), IM_COL32(230, 230, 230, 255), text);
    std::snprintf(text, sizeof text, "%s: %llu px non-zero, mean %.3g (0 = dark)", mp.name.c_str(),
                  static_cast<unsigned long long>(mp.picture.nonzero),
                  mp.picture.nonzero ? mp.picture.sum / double(mp.picture.nonzero) : 0.0);
    ts = ImGui::CalcTextSize(text);
    dl->AddRectFilled(ImVec2(px + 4, py + 4), ImVec2(px + 12 + ts.x, py + 8 + ts.y), IM_COL32(0, 0, 0, 170));
    dl->AddText(ImVec2(px + 8, py + 6), IM_COL32(235, 235, 235, 255), text);
    return;
  }
  if (kind != ViewKind::a_color && kind != ViewKind::b_color) return;
  const int i = kind == ViewKind::a_color ? 0 : 1;
  const AlgorithmState& st = algo_[size_t(i)];
  if (!st.step || !st.plan || !is_painter(slots_[size_t(i)].algorithm)) return;
  char text[128];
  std::snprintf(text, sizeof text, "step %d / %zu", st.k, st.plan->order.size());
  if (st.k > 0) {
    const raster::ScreenTriangle& t = st.plan->geometry.triangles[st.plan->order[size_t(st.k - 1)]];
    ImVec2 v[3];
    for (int j = 0; j < 3; ++j)
      v[j] = ImVec2(ox + float(t.x[j]) / float(raster::kSubpixelScale) * z,
                    oy + float(t.y[j]) / float(raster::kSubpixelScale) * z);
    if (st.bsp.valid) draw_plane_outlines(st.bsp, dl, ox, oy, z);  // under the triangle
    dl->AddTriangleFilled(v[0], v[1], v[2], IM_COL32(255, 230, 0, 40));
    dl->AddTriangle(v[0], v[1], v[2], IM_COL32(0, 0, 0, 200), 4.0f);
    dl->AddTriangle(v[0], v[1], v[2], IM_COL32(255, 230, 0, 255), 2.0f);
    std::snprintf(text, sizeof text, "step %d / %zu: triangle %u", st.k, st.plan->order.size(), t.id);
    if (st.bsp.valid && !st.bsp.path.empty())
      std::snprintf(text, sizeof text, "step %d / %zu: triangle %u, BSP node %d (depth %d)", st.k,
                    st.plan->order.size(), t.id, st.bsp.path.back().node, st.bsp.path.back().depth);
  }
  ImVec2 ts = ImGui::CalcTextSize(text);
  dl->AddRectFilled(ImVec2(px + 4, py + 4), ImVec2(px + 12 + ts.x, py + 8 + ts.y), IM_COL32(0, 0, 0, 170));
  dl->AddText(ImVec2(px + 8, py + 6), IM_COL32(255, 230, 0, 255), text);
  if (st.bsp.valid && st.k > 0) draw_plane_legend(st.bsp, dl, px, py, ph);
}

// ---------------------------------------------------------------------------------------
// The controls column's "Algorithm tools" section

void LabApp::draw_painter_tools(int i) {
  AlgorithmState& st = algo_[size_t(i)];
  const Slot& s = slots_[size_t(i)];
  const Frame& f = *s.frame;
  if (ImGui::BeginTable("counters", 2, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
    for (const char* key : kPainterKeys) {
      auto it = f.extra.find(key);
      if (it == f.extra.end()) continue;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(key);
      ImGui::TableNextColumn();
      bool bad = (std::string(key) == "wrong_pixels" || std::string(key) == "cycles") && it->second > 0;
      if (bad) ImGui::TextColored(kErr, "%.6g", it->second);
      else ImGui::Text("%.6g", it->second);
    }
    ImGui::EndTable();
  }
  const bool has_mask = f.maps.count("cycles") > 0;
  if (has_mask) {
    ImGui::Checkbox("cycle overlay on the colour view", &st.overlay);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("tint the pixels nearest to a triangle of a depth cycle (maps[\"cycles\"] > 0), one colour per cycle");
  } else {
    ImGui::TextColored(kDim, "no cycle mask in this frame");
  }
  if (ImGui::TreeNode("cycles found")) {
    if (st.cycles_source != s.frame && s.job.world) {
      raster::ScreenGeometry g = raster::project_triangles(*s.job.world, s.camera(), s.job.settings);
      st.cycles = painter::find_depth_cycles(g, s.job.settings.threads);
      st.cycles_source = s.frame;
    }
    ImGui::Text("%zu cycles, %llu triangles in them, %zu interpenetrating pairs", st.cycles.cycles.size(),
                static_cast<unsigned long long>(st.cycles.triangles_in_cycles), st.cycles.interpenetrating.size());
    const size_t shown = std::min<size_t>(st.cycles.cycles.size(), 64);
    for (size_t c = 0; c < shown; ++c) {
      const painter::DepthCycle& dc = st.cycles.cycles[c];
      Vec3 col = cycle_color(c);
      ImGui::ColorButton("##cc", ImVec4(col.x, col.y, col.z, 1.0f), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
      ImGui::SameLine();
      std::string ids;
      for (size_t j = 0; j < dc.triangles.size() && j < 16; ++j) {
        if (j) ids += ' ';
        ids += std::to_string(dc.triangles[j]);
      }
      if (dc.triangles.size() > 16) ids += " ...";
      std::string path;
      for (size_t j = 0; j < dc.cycle.size() && j < 12; ++j) path += std::to_string(dc.cycle[j]) + " < ";
      if (!dc.cycle.empty()) path += dc.cycle.size() > 12 ? "..." : std::to_string(dc.cycle[0]);
      ImGui::TextWrapped("#%zu (%zu): %s", c, dc.triangles.size(), ids.c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("drawn-before path: %s", path.c_str());
    }
    if (shown < st.cycles.cycles.size()) ImGui::TextColored(kDim, "... %zu more", st.cycles.cycles.size() - shown);
    ImGui::TreePop();
  }
  if (ImGui::Checkbox("step through the draw order", &st.step) && st.step) {
    st.k = 0;
    st.playing = false;
  }
  if (!st.step) return;
  update_step(i);
  if (!st.plan_error.empty()) {
    ImGui::TextColored(kErr, "%s", st.plan_error.c_str());
    return;
  }
  if (!st.plan) return;
  const int n = int(st.plan->order.size());
  ImGui::SliderInt("triangles drawn", &st.k, 0, n);
  if (ImGui::Button(st.playing ? "Pause" : "Play")) {
    st.playing = !st.playing;
    st.play_accum = 0;
  }
  ImGui::SameLine();
  if (ImGui::Button("<")) st.k = std::max(0, st.k - 1), st.playing = false;
  ImGui::SameLine();
  if (ImGui::Button(">")) st.k = std::min(n, st.k + 1), st.playing = false;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(100.0f * ui_scale_);
  ImGui::SliderFloat("tri/s", &st.speed, 1.0f, 10000.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
  if (st.k > 0) {
    const raster::ScreenTriangle& t = st.plan->geometry.triangles[st.plan->order[size_t(st.k - 1)]];
    ImGui::Text("current: scene triangle %u (screen triangle %u)", t.id, st.plan->order[size_t(st.k - 1)]);
  }
  ImGui::TextColored(kDim, "%zu screen triangles%s, plan %.2f ms", st.plan->geometry.triangles.size(),
                     s.algorithm == "painter" ? "" : " (pieces after splitting)", st.plan->plan_ms);
  if (st.bsp.valid && ImGui::TreeNodeEx("splitting planes", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_bsp_step_panel(st.bsp);
    ImGui::TreePop();
  }
}

void LabApp::draw_algorithm_section() {
  bool any = false;
  for (const Slot& s : slots_) any = any || is_painter(s.algorithm) || is_raycast(s.algorithm);
  if (!any) return;
  if (!ImGui::CollapsingHeader("Algorithm tools", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (int i = 0; i < 2; ++i) {
    const Slot& s = slots_[size_t(i)];
    if (!is_painter(s.algorithm) && !is_raycast(s.algorithm)) continue;
    ImGui::PushID(100 + i);
    ImGui::Text("%s: %s", s.label, s.algorithm.c_str());
    if (!s.frame) {
      ImGui::TextColored(kDim, "no frame yet");
    } else if (is_painter(s.algorithm)) {
      draw_painter_tools(i);
    } else {
      ImGui::TextWrapped("Click a pixel in a view (pin it): the pixel inspector shows its primary ray, the "
                         "nodes and triangles it tested and the closest hit. Maps: tests, nodes (view combo).");
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(kDim, "shadows %s: the rasterizers (zbuffer, painters, gl) draw no shadows; with "
                               "--shadows the ray casters do, so the images differ there by design.",
                         s.job.settings.shadows ? "on" : "off");
      ImGui::PopTextWrapPos();
    }
    ImGui::PopID();
  }
}

// ---------------------------------------------------------------------------------------
// Ray inspector (in the pixel inspector, for the pinned pixel)

void LabApp::draw_ray_inspector(int x, int y) {
  for (int i = 0; i < 2; ++i) {
    const Slot& s = slots_[size_t(i)];
    if (!is_raycast(s.algorithm) || !s.frame || !s.job.scene) continue;
    AlgorithmState& st = algo_[size_t(i)];
    ImGui::Separator();
    ImGui::Text("%s ray: %s", s.label, s.algorithm.c_str());
    if (!pin_valid_) {
      ImGui::TextColored(kDim, "click a pixel to trace its ray");
      continue;
    }
    if (st.trace_source != s.frame || st.trace_x != x || st.trace_y != y) {
      st.trace_source = s.frame;
      st.trace_x = x;
      st.trace_y = y;
      st.trace.reset();
      st.trace_error.clear();
      auto t = rc::trace_pixel(*s.job.scene, s.job.camera, s.job.settings, x, y);
      if (t) st.trace = std::move(*t);
      else st.trace_error = t.error();
    }
    if (!st.trace) {
      ImGui::TextColored(kErr, "%s", st.trace_error.c_str());
      continue;
    }
    const rc::PixelTrace& t = *st.trace;
    ImGui::TextColored(kDim, "o (%.3f %.3f %.3f) d (%.4f %.4f %.4f)", t.ray.origin.x, t.ray.origin.y,
                       t.ray.origin.z, t.ray.direction.x, t.ray.direction.y, t.ray.direction.z);
    if (t.hit.valid()) {
      ImGui::Text("hit triangle %u  t = %.7g", t.hit.triangle, double(t.hit.t));
      ImGui::Text("bary (%.4f, %.4f, %.4f)  d = %.7g", 1.0 - double(t.hit.b1) - double(t.hit.b2), double(t.hit.b1),
                  double(t.hit.b2), double(t.depth));
      ImGui::TextColored(kDim, "at (%.4f %.4f %.4f)", t.position.x, t.position.y, t.position.z);
      if (!t.light_visible.empty()) {
        std::string lv;
        for (size_t l = 0; l < t.light_visible.size(); ++l) {
          lv += 'L';
          lv += std::to_string(l);
          lv += t.light_visible[l] ? " lit  " : " shadow  ";
        }
        ImGui::TextColored(kDim, "lights: %s", lv.c_str());
      }
    } else {
      ImGui::Text("miss (background)");
    }
    auto list = [](const char* what, const std::vector<uint32_t>& v) {
      std::string s;
      for (size_t j = 0; j < v.size() && j < 24; ++j) {
        if (j) s += ' ';
        s += std::to_string(v[j]);
      }
      if (v.size() > 24) s += " ...";
      ImGui::Text("%zu %s tested", v.size(), what);
      if (!v.empty()) ImGui::TextWrapped("  %s", s.c_str());
    };
    if (s.algorithm != "raycast") list("nodes", t.record.nodes);
    list("triangles", t.record.triangles);
    ImGui::TextColored(kDim, "(primary ray only; the frame's tests/nodes maps add shadow rays)");
  }
}

}  // namespace rlab::ui
