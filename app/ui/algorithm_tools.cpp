#include "algorithm_tools.h"

#include "map_view.h"
#include "ui_style.h"

#include <imgui.h>

#include <rlab/painter/bsp.h>
#include <rlab/painter/newell.h>
#include <rlab/painter/painter.h>
#include <rlab/raster/pipeline.h>
#include <rlab/shading/shade_pass.h>

#include <algorithm>
#include <cstdio>

namespace rlab::ui {

namespace {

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

AlgorithmTools::AlgorithmTools(AppState& state, int step) : state_(state) {
  if (step >= 0)
    for (PainterState& p : painters_) p.step = true, p.k = step;
}

// ---------------------------------------------------------------------------------------
// Step-through and overlay

void AlgorithmTools::plan_steps(int i) {
  PainterState& st = painters_[size_t(i)];
  const Slot& s = state_.slots[size_t(i)];
  const RenderSettings& settings = s.job.settings;
  const Camera cam = s.camera();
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

void AlgorithmTools::update_step(int i) {
  PainterState& st = painters_[size_t(i)];
  const Slot& s = state_.slots[size_t(i)];
  if (!s.frame || !s.job.scene || !s.job.world) return;
  // Re-plan with the slot's algorithm when its frame changes.
  if (st.plan_source != s.frame) plan_steps(i);
  if (!st.plan) return;
  // Advance k while playing (and keep the loop polling).
  const int n = int(st.plan->order.size());
  if (st.playing) {
    st.play_accum += double(ImGui::GetIO().DeltaTime) * double(st.speed);
    int adv = int(st.play_accum);
    st.play_accum -= adv;
    if (st.k >= n) st.k = 0;  // play from the start again
    st.k = std::min(n, st.k + adv);
    if (st.k >= n) st.playing = false;
    state_.active_until = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  }
  st.k = std::clamp(st.k, 0, n);
  // Outline the BSP planes that place the current piece.
  if (st.bsp.valid) {
    if (st.k > 0) {
      update_outlines(st.bsp, st.plan->order[size_t(st.k - 1)]);
    } else {
      st.bsp.path.clear();
      st.bsp.for_triangle = -1;
    }
  }
  // Draw the first k triangles of the order, shaded like the frame.
  if (st.drawn_k == st.k) return;
  const RenderSettings& settings = s.job.settings;
  std::vector<uint32_t> prefix(st.plan->order.begin(), st.plan->order.begin() + st.k);
  RenderSettings step_settings = settings;
  step_settings.diagnostic_maps = false;  // a preview: no overdraw map
  Frame f = painter::draw_in_order(st.plan->geometry, prefix, step_settings);
  if (settings.shade) shade_frame(*s.job.scene, *s.job.world, s.camera(), settings, f);
  st.step_img = f.color.empty() ? blank_image(f.width, f.height) : encode_color(f.color);
  st.step_tex.upload(st.step_img);
  st.step_frame = std::make_shared<const Frame>(std::move(f));
  st.drawn_k = st.k;
}

const GlTexture* AlgorithmTools::color_texture(int i, const GlTexture* base, const Rgb8Image& base_img) {
  PainterState& st = painters_[size_t(i)];
  const Slot& s = state_.slots[size_t(i)];
  if (!s.frame || !base || !is_painter(s.algorithm)) return base;
  // The step-through's partial frame replaces the frame.
  const GlTexture* tex = base;
  const Rgb8Image* img = &base_img;
  int k = -1;
  if (st.step) {
    update_step(i);
    if (st.plan && st.step_tex.valid()) {
      tex = &st.step_tex;
      img = &st.step_img;
      k = st.k;
    }
  }
  // Tint the cycles' pixels (with the step-through: only where something is drawn).
  auto mask = s.frame->maps.find("cycles");
  if (!st.overlay || mask == s.frame->maps.end()) return tex;
  if (st.overlay_source != s.frame || st.overlay_k != k || !st.overlay_tex.valid()) {
    st.overlay_img = *img;
    if (k >= 0 && st.step_frame && st.step_frame->ids.width == mask->second.width &&
        st.step_frame->ids.height == mask->second.height) {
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

void AlgorithmTools::draw_step_overlay(int i, ImDrawList* dl, float ox, float oy, float z, float px, float py,
                                       float ph) const {
  const PainterState& st = painters_[size_t(i)];
  if (!st.step || !st.plan || !is_painter(state_.slots[size_t(i)].algorithm)) return;
  char text[128];
  std::snprintf(text, sizeof text, "step %d / %zu", st.k, st.plan->order.size());
  if (st.k > 0) {
    // The current triangle from its 24.8 window coordinates, over its BSP planes.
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
  // The corner line, and the planes' legend.
  ImVec2 ts = ImGui::CalcTextSize(text);
  dl->AddRectFilled(ImVec2(px + 4, py + 4), ImVec2(px + 12 + ts.x, py + 8 + ts.y), IM_COL32(0, 0, 0, 170));
  dl->AddText(ImVec2(px + 8, py + 6), IM_COL32(255, 230, 0, 255), text);
  if (st.bsp.valid && st.k > 0) draw_plane_legend(st.bsp, dl, px, py, ph);
}

// ---------------------------------------------------------------------------------------
// The controls column's "Algorithm tools" section

void AlgorithmTools::draw_section() {
  bool any = false;
  for (const Slot& s : state_.slots) any = any || is_painter(s.algorithm) || is_raycast(s.algorithm);
  if (!any) return;
  if (!ImGui::CollapsingHeader("Algorithm tools", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (int i = 0; i < 2; ++i) {
    const Slot& s = state_.slots[size_t(i)];
    if (!is_painter(s.algorithm) && !is_raycast(s.algorithm)) continue;
    ImGui::PushID(100 + i);
    ImGui::Text("%s: %s", s.label, s.algorithm.c_str());
    if (!s.frame) {
      ImGui::TextColored(kDimColor, "no frame yet");
    } else if (is_painter(s.algorithm)) {
      draw_painter_tools(i);
    } else {
      ImGui::TextWrapped("Click a pixel in a view (pin it): the pixel inspector shows its primary ray, the "
                         "nodes and triangles it tested and the closest hit. Maps: tests, nodes (view combo).");
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(kDimColor, "shadows %s: the rasterizers (zbuffer, painters, gl) draw no shadows; with "
                                    "--shadows the ray casters do, so the images differ there by design.",
                         s.job.settings.shadows ? "on" : "off");
      ImGui::PopTextWrapPos();
    }
    ImGui::PopID();
  }
}

void AlgorithmTools::draw_painter_tools(int i) {
  PainterState& st = painters_[size_t(i)];
  const Frame& f = *state_.slots[size_t(i)].frame;
  draw_counters(f);
  if (f.maps.count("cycles") > 0) {
    ImGui::Checkbox("cycle overlay on the colour view", &st.overlay);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("tint the pixels nearest to a triangle of a depth cycle (maps[\"cycles\"] > 0), one colour per cycle");
  } else {
    ImGui::TextColored(kDimColor, "no cycle mask in this frame");
  }
  draw_cycles(i);
  if (ImGui::Checkbox("step through the draw order", &st.step) && st.step) {
    st.k = 0;
    st.playing = false;
  }
  if (st.step) draw_step_controls(i);
}

void AlgorithmTools::draw_counters(const Frame& f) {
  if (!ImGui::BeginTable("counters", 2, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) return;
  for (const char* key : kPainterKeys) {
    auto it = f.extra.find(key);
    if (it == f.extra.end()) continue;
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(key);
    ImGui::TableNextColumn();
    bool bad = (std::string(key) == "wrong_pixels" || std::string(key) == "cycles") && it->second > 0;
    if (bad) ImGui::TextColored(kErrorColor, "%.6g", it->second);
    else ImGui::Text("%.6g", it->second);
  }
  ImGui::EndTable();
}

void AlgorithmTools::draw_cycles(int i) {
  if (!ImGui::TreeNode("cycles found")) return;
  PainterState& st = painters_[size_t(i)];
  const Slot& s = state_.slots[size_t(i)];
  // The cycles of the scene's own screen triangles, found once per frame.
  if (st.cycles_source != s.frame && s.job.world) {
    raster::ScreenGeometry g = raster::project_triangles(*s.job.world, s.camera(), s.job.settings);
    st.cycles = painter::find_depth_cycles(g, s.job.settings.threads);
    st.cycles_source = s.frame;
  }
  ImGui::Text("%zu cycles, %llu triangles in them, %zu interpenetrating pairs", st.cycles.cycles.size(),
              static_cast<unsigned long long>(st.cycles.triangles_in_cycles), st.cycles.interpenetrating.size());
  // One line per cycle: its colour and ids; hovering shows one drawn-before path.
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
  if (shown < st.cycles.cycles.size())
    ImGui::TextColored(kDimColor, "... %zu more", st.cycles.cycles.size() - shown);
  ImGui::TreePop();
}

void AlgorithmTools::draw_step_controls(int i) {
  PainterState& st = painters_[size_t(i)];
  const Slot& s = state_.slots[size_t(i)];
  update_step(i);
  if (!st.plan_error.empty()) {
    ImGui::TextColored(kErrorColor, "%s", st.plan_error.c_str());
    return;
  }
  if (!st.plan) return;
  // The slider over the order, Play/Pause, one step back and forward, the speed.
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
  ImGui::SetNextItemWidth(100.0f * state_.ui_scale);
  ImGui::SliderFloat("tri/s", &st.speed, 1.0f, 10000.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
  // The current triangle, the plan, and for painter-bsp the planes that place it.
  if (st.k > 0) {
    const raster::ScreenTriangle& t = st.plan->geometry.triangles[st.plan->order[size_t(st.k - 1)]];
    ImGui::Text("current: scene triangle %u (screen triangle %u)", t.id, st.plan->order[size_t(st.k - 1)]);
  }
  ImGui::TextColored(kDimColor, "%zu screen triangles%s, plan %.2f ms", st.plan->geometry.triangles.size(),
                     s.algorithm == "painter" ? "" : " (pieces after splitting)", st.plan->plan_ms);
  if (st.bsp.valid && ImGui::TreeNodeEx("splitting planes", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_bsp_step_panel(st.bsp);
    ImGui::TreePop();
  }
}

}  // namespace rlab::ui
