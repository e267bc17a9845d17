#include "lod_panel.h"

#include "ui_style.h"

#include <imgui.h>

#include <rlab/base/render.h>

#include <algorithm>
#include <cstdio>

namespace rlab::ui {

namespace {
bool same_mode(const cli::LodMode& a, const cli::LodMode& b) {
  return a.kind == b.kind && a.level == b.level && a.error_px == b.error_px && a.budget_ms == b.budget_ms;
}
bool same_pose(const Camera& a, const Camera& b) {
  return a.position == b.position && a.orientation == b.orientation && a.fov_y_degrees == b.fov_y_degrees;
}
}  // namespace

void LodPanel::show_beside_full() {
  state_.slots[0].algorithm = "zbuffer";
  state_.slots[1].algorithm = "zbuffer";
  views_.set_panels(Layout::grid, {ViewKind::a_color, ViewKind::b_color, ViewKind::diff, ViewKind::a_depth});
}

void LodPanel::launch(const cli::LodMode& mode) {
  mode_ = mode;
  if (mode.kind != cli::LodMode::off) show_beside_full();
}

void LodPanel::update() {
  if (mode_.kind == cli::LodMode::off || !state_.scene) {
    if (scene_) {
      scene_.reset();
      world_.reset();
      ++version_;
    }
    return;
  }
  const bool need_cost = mode_.kind == cli::LodMode::budget;
  if (!renderer_ || built_for_ != state_.scene_version || (need_cost && !has_cost_)) {
    const RenderSettings settings = state_.slot_settings(state_.slots[0]);
    const Camera camera = state_.camera;
    const cli::FrameTimer timer = [&](const Scene& s) -> Expected<double> {
      auto f = render(s, camera, settings);
      if (!f) return make_error(f.error());
      return f->times.total_ms;
    };
    auto r = cli::make_lod_renderer(*state_.scene, need_cost ? &timer : nullptr);
    built_for_ = state_.scene_version;
    if (!r) {
      error_ = r.error();
      renderer_.reset();
      mode_.kind = cli::LodMode::off;
      return;
    }
    error_.clear();
    renderer_ = std::move(*r);
    has_cost_ = need_cost;
    selected_scene_ = 0;
  }
  if (selected_scene_ == state_.scene_version && same_pose(selected_camera_, state_.camera) &&
      same_mode(selected_mode_, mode_) && scene_)
    return;
  const RenderSettings s = state_.render_settings();
  const std::vector<int> before = renderer_->applied;
  cli::select_lod(*renderer_, *state_.scene, effective_camera(state_.camera, s), s.height, mode_);
  selected_camera_ = state_.camera;
  selected_mode_ = mode_;
  selected_scene_ = state_.scene_version;
  if (scene_ && renderer_->applied == before) return;  // the same levels: the same render input
  scene_ = std::make_shared<const Scene>(renderer_->work);
  world_ = std::make_shared<const WorldGeometry>(flatten(*scene_));
  ++version_;
}

std::shared_ptr<const Scene> LodPanel::scene_for(int slot) const {
  return slot == 0 && scene_ ? scene_ : state_.scene;
}
std::shared_ptr<const WorldGeometry> LodPanel::world_for(int slot) const {
  return slot == 0 && world_ ? world_ : state_.world;
}

void LodPanel::draw_section() {
  if (mode_.kind != cli::LodMode::off) ImGui::SetNextItemOpen(true, ImGuiCond_Once);  // --lod
  if (!ImGui::CollapsingHeader("LOD")) return;
  ImGui::TextColored(kDimColor, "view A: levels of detail, view B: the full scene");
  int kind = int(mode_.kind);
  const int before = kind;
  ImGui::RadioButton("off", &kind, 0);
  ImGui::SameLine();
  ImGui::RadioButton("one level", &kind, 1);
  ImGui::SameLine();
  ImGui::RadioButton("auto", &kind, 2);
  ImGui::SameLine();
  ImGui::RadioButton("budget", &kind, 3);
  mode_.kind = cli::LodMode::Kind(kind);
  if (kind != before && kind != 0) show_beside_full();
  if (mode_.kind == cli::LodMode::fixed) {
    // The ratio of the triangles kept, 100 % .. 0.2 %: level k keeps 2^-k.
    mode_.level = std::clamp(mode_.level, 0, cli::kLodLevels - 1);
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.3g %%", 100.0 / double(1 << mode_.level));
    ImGui::SliderInt("ratio", &mode_.level, 0, cli::kLodLevels - 1, ratio);
  }
  if (mode_.kind == cli::LodMode::by_error) {
    float px = float(mode_.error_px);
    ImGui::SliderFloat("max error (px)", &px, 0.0f, 8.0f, "%.2f");
    mode_.error_px = px;
  }
  if (mode_.kind == cli::LodMode::budget) {
    float ms = float(mode_.budget_ms);
    ImGui::SliderFloat("frame budget (ms)", &ms, 1.0f, 100.0f, "%.1f");
    mode_.budget_ms = ms;
  }
  if (!error_.empty()) ImGui::TextColored(kErrorColor, "%s", error_.c_str());
  if (!renderer_ || mode_.kind == cli::LodMode::off) return;
  const simp::LodSelection& sel = renderer_->selection;
  const size_t full = state_.scene ? triangle_count(*state_.scene) : 0;
  ImGui::Text("triangles %zu of %zu (%.1f %%)", sel.triangles, full, full ? 100.0 * double(sel.triangles) / double(full) : 0.0);
  ImGui::Text("error: max %.2f px, total %.1f px; selection %.2f ms", sel.max_error_px, sel.total_error_px,
              renderer_->select_ms);
  ImGui::TextColored(kDimColor, "chains built in %.0f ms (%zu meshes)", renderer_->set.build_ms, renderer_->set.chains.size());
  if (mode_.kind == cli::LodMode::budget)
    ImGui::Text("predicted %.1f ms%s (%.2f ms + %.3f ms/1k tris)", sel.predicted_ms, sel.over_budget ? ", over budget" : "",
                renderer_->cost.base_ms, renderer_->cost.ms_per_triangle * 1e3);
  // Frame time of A and B against 11.1 ms (90 FPS).
  for (const Slot& slot : state_.slots)
    if (slot.frame) {
      const double ms = slot.frame->times.total_ms;
      ImGui::TextColored(ms <= 1000.0 / 90.0 ? ImVec4(0.5f, 0.85f, 0.5f, 1) : kErrorColor, "%s: %.1f ms (%.0f FPS) %s 11.1 ms",
                         slot.label, ms, 1000.0 / std::max(ms, 1e-3), ms <= 1000.0 / 90.0 ? "<=" : ">");
    }
  // The levels chosen: a histogram, then each object's.
  std::vector<int> histogram;
  for (int l : sel.level) {
    if (size_t(l) >= histogram.size()) histogram.resize(size_t(l) + 1, 0);
    ++histogram[size_t(l)];
  }
  ImGui::TextUnformatted("objects per level:");
  for (size_t k = 0; k < histogram.size(); ++k) {
    ImGui::SameLine();
    ImGui::Text("%zu:%d", k, histogram[k]);
  }
  if (ImGui::TreeNode("each object's level")) {
    for (size_t i = 0; i < sel.level.size() && state_.scene && i < state_.scene->meshes.size(); ++i) {
      const auto& chain = renderer_->set.chains[size_t(renderer_->set.chain_of_object[i])];
      const auto& level = chain.levels[size_t(std::min<int>(sel.level[i], int(chain.levels.size()) - 1))];
      ImGui::Text("%-22s level %d  %6zu tris", state_.scene->meshes[i].name.c_str(), sel.level[i], level.triangles);
    }
    ImGui::TreePop();
  }
}

}  // namespace rlab::ui
