#include "stats_panel.h"

#include "ui_style.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rlab::ui {

namespace {

constexpr float kVrFps = 90.0f;

struct RateRow {
  int fps;
  const char* occurrence;
};
// The lecture's frame-rate table.
constexpr RateRow kRates[] = {
    {2, "stroboscopic apparent motion starts"},
    {10, "individual frames no longer distinguished"},
    {16, "old home movies; early silent films"},
    {24, "Hollywood classic standard"},
    {25, "PAL television before interlacing"},
    {30, "NTSC television before interlacing"},
    {48, "two-blade shutter; proposed Hollywood standard"},
    {50, "interlaced PAL television"},
    {60, "interlaced NTSC television"},
    {72, "three-blade shutter; minimum CRT refresh for comfort"},
    {90, "modern VR headsets; no more discomfort from flicker"},
};

float mean_recent(const std::deque<float>& h, size_t n) {
  if (h.empty()) return 0.0f;
  n = std::min(n, h.size());
  // Mean frame time, not mean rate: the rate of the recent frames taken together.
  double t = 0;
  for (size_t i = h.size() - n; i < h.size(); ++i) t += 1.0 / std::max(1e-6, double(h[i]));
  return float(double(n) / t);
}

}  // namespace

void StatsPanel::record_frame(float seconds) { push_history(ui_fps_history_, 1.0f / std::max(seconds, 1e-6f)); }

double StatsPanel::recent_fps() const {
  // The mean frame time of the last (up to) 240 frames.
  double recent = 0;
  for (float fps : ui_fps_history_) recent += 1.0 / std::max(1e-6, double(fps));
  return ui_fps_history_.empty() ? 0.0 : double(ui_fps_history_.size()) / recent;
}

void StatsPanel::draw() {
  ImGuiIO& io = ImGui::GetIO();
  float w = kSideWidth * state_.ui_scale;
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - w, 0));
  ImGui::SetNextWindowSize(ImVec2(w, io.DisplaySize.y));
  ImGui::Begin("Inspector and stats", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  if (ImGui::CollapsingHeader("Pixel inspector", ImGuiTreeNodeFlags_DefaultOpen)) inspector_.draw();
  if (ImGui::CollapsingHeader("Frame rate", ImGuiTreeNodeFlags_DefaultOpen)) draw_frame_rates();
  if (ImGui::CollapsingHeader("Frame stats", ImGuiTreeNodeFlags_DefaultOpen)) draw_frame_stats();
  ImGui::End();
}

void StatsPanel::draw_fps_plot(const char* label, const std::deque<float>& history, float height) {
  std::vector<float> v(history.begin(), history.end());
  float top = 120.0f;
  for (float x : v) top = std::max(top, x);
  top = std::min(top * 1.1f, 2000.0f);
  ImVec2 size(ImGui::GetContentRegionAvail().x, height);
  ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::PlotLines(label, v.empty() ? nullptr : v.data(), int(v.size()), 0, nullptr, 0.0f, top, size);
  // The 90 FPS line across the plot's frame.
  ImGuiStyle& st = ImGui::GetStyle();
  float y = p.y + st.FramePadding.y + (size.y - 2 * st.FramePadding.y) * (1.0f - kVrFps / top);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddLine(ImVec2(p.x, y), ImVec2(p.x + size.x, y), IM_COL32(255, 80, 80, 220), 1.5f);
  dl->AddText(ImVec2(p.x + size.x - 70, y - 14), IM_COL32(255, 120, 120, 255), "90 FPS (VR)");
}

void StatsPanel::draw_frame_rates() {
  // The UI loop's and each slot's rate, with their plots.
  float ui_fps = mean_recent(ui_fps_history_, 60);
  ImGui::Text("UI loop %.1f FPS (%.2f ms)", ui_fps, ui_fps > 0 ? 1000.0 / ui_fps : 0.0);
  draw_fps_plot("##ui", ui_fps_history_, 50.0f);
  for (const Slot& slot : state_.slots) {
    float fps = mean_recent(slot.fps_history, 10);
    ImGui::Text("%s %s: %.1f FPS from its frame time", slot.label, slot.algorithm.c_str(), fps);
    ImGui::PushID(slot.label);
    draw_fps_plot("##slot", slot.fps_history, 40.0f);
    ImGui::PopID();
  }
  // The lecture's table, the rates view A reaches in green.
  float a_fps = mean_recent(state_.slots[0].fps_history, 10);
  if (!ImGui::TreeNode("the lecture's frame-rate table")) return;
  if (ImGui::BeginTable("rates", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    for (const RateRow& r : kRates) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImVec4 c = a_fps >= float(r.fps) ? ImVec4(0.5f, 0.9f, 0.5f, 1.0f) : kDimColor;
      ImGui::TextColored(c, "%d", r.fps);
      ImGui::TableNextColumn();
      ImGui::TextColored(c, "%s", r.occurrence);
    }
    ImGui::EndTable();
  }
  ImGui::TextColored(kDimColor, "green: rates view A's algorithm reaches");
  ImGui::TreePop();
}

void StatsPanel::draw_frame_stats() {
  RenderSettings rs = state_.render_settings();
  ImGui::Text("scene %s: %zu triangles, %zu lights", state_.scene_name.c_str(), state_.world->triangles.size(),
              state_.scene->lights.size());
  ImGui::Text("%dx%d = %d pixels", rs.width, rs.height, rs.width * rs.height);
  for (const Slot& slot : state_.slots) {
    ImGui::Separator();
    draw_slot_stats(slot);
  }
}

void StatsPanel::draw_slot_stats(const Slot& slot) {
  const bool needed = views_.slot_needed(int(&slot - state_.slots.data()));
  ImGui::Text("%s: %s%s", slot.label, slot.algorithm.c_str(),
              !needed                              ? "  (in no visible view: not rendered)"
              : slot.shown != state_.generation ? "  (rendering...)"
                                                   : "");
  if (!slot.frame) return;
  const Frame& f = *slot.frame;
  ImGui::PushID(slot.label);
  if (slot.is_gpu()) {
    ImGui::Text("GPU frame %.2f ms (clear + draw, glFinish)", f.times.total_ms);
    auto it = f.extra.find("gl_min_ms");
    if (it != f.extra.end()) ImGui::TextColored(kDimColor, "fastest %.2f ms", it->second);
    ImGui::TextColored(kDimColor, "with readback, on its worker thread: %.2f ms", slot.wall_ms);
    ImGui::Text("fragments passing depth: %llu", static_cast<unsigned long long>(f.counters.depth_passed));
  } else {
    draw_cpu_times(slot);
    const Counters& k = f.counters;
    if (ImGui::TreeNode("counters")) {
      auto line = [](const char* name, uint64_t v) {
        ImGui::Text("%-22s %12llu", name, static_cast<unsigned long long>(v));
      };
      line("triangles in", k.triangles_in);
      line("  culled", k.triangles_culled);
      line("  degenerate", k.triangles_degenerate);
      line("  outside", k.triangles_outside);
      line("  clipped", k.triangles_clipped);
      line("  rasterized", k.triangles_rasterized);
      line("pixels tested (bbox)", k.pixels_tested);
      line("pixels inside", k.pixels_inside);
      line("depth test passed", k.depth_passed);
      line("depth test failed", k.depth_failed);
      for (const auto& [name, v] : f.extra) ImGui::Text("%-22s %12.6g", name.c_str(), v);
      ImGui::TreePop();
    }
  }
  ImGui::PopID();
}

void StatsPanel::draw_cpu_times(const Slot& slot) {
  // One row per stage with a bar of its share of the total.
  // Fixed widths: proportional stretching took its weights from the first frame's contents,
  // and a slot whose first frame came late kept a one-letter stage column.
  if (!ImGui::BeginTable("times", 2, ImGuiTableFlags_SizingFixedFit)) return;
  ImGui::TableSetupColumn("stage", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("render() wall  ").x);
  ImGui::TableSetupColumn("time", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("00000.00 ms").x + 90.0f);
  auto row = [](const char* name, double ms, double total) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text("%8.2f ms", ms);
    if (total > 0 && ms <= total) {
      ImGui::SameLine();
      ImVec2 p = ImGui::GetCursorScreenPos();
      float w = 80.0f * float(ms / total);
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 3), ImVec2(p.x + w, p.y + 12),
                                                IM_COL32(90, 140, 220, 255));
      ImGui::Dummy(ImVec2(80, 12));
    }
  };
  const StageTimes& t = slot.frame->times;
  row("vertex", t.vertex_ms, t.total_ms);
  row("setup", t.setup_ms, t.total_ms);
  row("raster", t.raster_ms, t.total_ms);
  row("shade", t.shade_ms, t.total_ms);
  row("total", t.total_ms, 0);
  row("render() wall", slot.wall_ms, 0);
  ImGui::EndTable();
}

}  // namespace rlab::ui
