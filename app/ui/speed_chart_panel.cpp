// The "Speed vs accuracy" window (what it shows: speed_chart_panel.h).
#include "speed_chart_panel.h"

#include "ui_style.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <rlab/image/plot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rlab::ui {

namespace {

constexpr double kFrameBudgetMs = 1000.0 / 90.0;  // 11.1 ms: the lecture's 90 FPS
const char* const kFamilies[] = {"zbuffer", "painter", "painter-bsp", "raycast-bvh", "zbuffer LOD", "reference"};
constexpr int kFamilyCount = int(sizeof kFamilies / sizeof kFamilies[0]);

int family_index(const std::string& family) {
  for (int i = 0; i < kFamilyCount; ++i)
    if (family == kFamilies[i]) return i;
  return kFamilyCount;  // any other algorithm (the current settings' own)
}

ImU32 family_color(int i, int alpha = 255) {
  const plot::Rgb c = i == kFamilyCount - 1 ? plot::Rgb{240, 240, 240} : plot::palette(i == kFamilyCount ? 7 : i);
  return IM_COL32(c.r, c.g, c.b, alpha);
}

// The marker of a pattern, centred at p with "radius" r.
void draw_marker(ImDrawList* dl, ImVec2 p, float r, AntiAliasing aa, ImU32 color) {
  switch (aa) {
    case AntiAliasing::none: dl->AddCircleFilled(p, r, color, 16); break;
    case AntiAliasing::grid: dl->AddRectFilled({p.x - r * 0.85f, p.y - r * 0.85f}, {p.x + r * 0.85f, p.y + r * 0.85f}, color); break;
    case AntiAliasing::rotated:
      dl->AddQuadFilled({p.x, p.y - r * 1.2f}, {p.x + r * 1.2f, p.y}, {p.x, p.y + r * 1.2f}, {p.x - r * 1.2f, p.y}, color);
      break;
    case AntiAliasing::jittered:
      dl->AddTriangleFilled({p.x, p.y - r * 1.2f}, {p.x + r * 1.1f, p.y + r * 0.8f}, {p.x - r * 1.1f, p.y + r * 0.8f}, color);
      break;
    case AntiAliasing::msaa:
      dl->AddLine({p.x - r, p.y - r}, {p.x + r, p.y + r}, color, 3.0f);
      dl->AddLine({p.x - r, p.y + r}, {p.x + r, p.y - r}, color, 3.0f);
      break;
    case AntiAliasing::foveated:
      dl->AddLine({p.x - r, p.y}, {p.x + r, p.y}, color, 3.0f);
      dl->AddLine({p.x, p.y - r}, {p.x, p.y + r}, color, 3.0f);
      break;
  }
}

float marker_radius(int samples) { return 4.0f + 0.6f * std::log2(float(std::max(1, samples))); }

std::string ms_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v >= 10 ? "%.0f" : v >= 1 ? "%.3g" : "%.2g", v);
  return buf;
}

bool same_view(const SweepJob& a, const SweepJob& b) {
  const RenderSettings &s = a.settings, &t = b.settings;
  return a.scene == b.scene && a.camera.position == b.camera.position && a.camera.orientation == b.camera.orientation &&
         a.camera.fov_y_degrees == b.camera.fov_y_degrees && s.width == t.width && s.height == t.height &&
         s.shading == t.shading && s.normals == t.normals && s.ambient == t.ambient && s.textures == t.textures &&
         s.texture_filter == t.texture_filter && s.cull_backfaces == t.cull_backfaces;
}

}  // namespace

int SpeedChartPanel::current_lod_level() const {
  const cli::LodMode& m = lod_.mode();
  return m.kind == cli::LodMode::fixed ? m.level : 0;
}

SweepJob SpeedChartPanel::make_job() const {
  SweepJob job;
  job.scene = state_.scene;
  job.camera = state_.camera;
  job.settings = state_.slot_settings(state_.slots[0]);
  const int div = 1 << scale_index_;
  job.settings.width = std::max(1, job.settings.width / div);
  job.settings.height = std::max(1, job.settings.height / div);
  job.lod_level = current_lod_level();
  job.options.rounds = rounds_;
  job.options.include_lod = lod_on_;
  return job;
}

void SpeedChartPanel::start() {
  if (!state_.scene) return;
  if (!worker_) worker_ = std::make_unique<SpeedSweepWorker>([] { glfwPostEmptyEvent(); });
  SweepJob job = make_job();
  job.id = next_id_++;
  running_ = job;
  error_.clear();
  worker_->submit(std::move(job));
}

void SpeedChartPanel::update() {
  if (autostart_ && state_.scene) {
    autostart_ = false;
    start();
  }
  if (!worker_) return;
  if (auto r = worker_->take_result()) {
    if (running_ && r->job.id == running_->id) running_.reset();
    job_ = r->job;
    sweep_ = r->sweep;
    error_ = r->error;
    return;
  }
  // While it runs, the points measured so far (the chart grows point by point).
  if (running_) {
    std::vector<SweepPoint> partial = worker_->partial();
    if (!partial.empty() && (!sweep_ || job_.id != running_->id || partial.size() != sweep_->points.size())) {
      auto s = std::make_shared<SpeedSweep>();
      s->points = std::move(partial);
      s->width = running_->settings.width;
      s->height = running_->settings.height;
      job_ = *running_;
      sweep_ = std::move(s);
    }
  }
}

bool SpeedChartPanel::settled() const { return !open_ || (!running_ && !autostart_); }

bool SpeedChartPanel::stale() const { return sweep_ && !same_view(job_, make_job()); }

int SpeedChartPanel::current_point() const {
  if (!sweep_) return -1;
  std::vector<SweepCandidate> candidates;
  for (const SweepPoint& p : sweep_->points) candidates.push_back(p.candidate);
  return find_candidate(candidates, state_.slot_settings(state_.slots[0]), current_lod_level());
}

void SpeedChartPanel::apply(const SweepPoint& p) {
  const SweepCandidate& c = p.candidate;
  if (c.lod_level > 0) {
    cli::LodMode mode;
    mode.kind = cli::LodMode::fixed;
    mode.level = c.lod_level;
    lod_.launch(mode);  // view B the full scene, |A - B|
  } else if (lod_.mode().kind != cli::LodMode::off) {
    lod_.launch(cli::LodMode{});
  }
  state_.slots[0].algorithm = c.settings.algorithm;
  state_.settings.aa = c.settings.aa;
  state_.settings.samples = c.settings.samples;
  state_.settings.aa_seed = c.settings.aa_seed;
  if (c.reference) state_.settings.texture_filter = c.settings.texture_filter;
  state_.set_status("speed chart: view A now " + c.label());
}

void SpeedChartPanel::draw_button() {
  if (ImGui::Button(open_ ? "Speed vs accuracy (open)" : "Speed vs accuracy chart...")) {
    open_ = true;
    if (!sweep_ && !running_) start();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("frame time against RMSE vs the 16x16 reference for every algorithm, pattern and LOD level");
}

void SpeedChartPanel::draw_controls() {
  const bool busy = running_.has_value();
  if (ImGui::Button(busy ? "Restart sweep" : "Sweep again")) start();
  ImGui::SameLine();
  if (busy && ImGui::Button("Stop")) {
    worker_->cancel();
    running_.reset();
  }
  if (busy) ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  const char* scales[] = {"full size", "1/2 size", "1/4 size"};
  ImGui::Combo("##scale", &scale_index_, scales, 3);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::SliderInt("rounds", &rounds_, 1, 9);
  ImGui::SameLine();
  ImGui::Checkbox("LOD levels on any scene", &lod_on_);
  if (busy) {
    const int done = worker_->done(), total = std::max(1, worker_->total());
    char text[96];
    std::snprintf(text, sizeof text, done == 0 ? "rendering the 16x16 reference..." : "%d / %d points", done, total);
    ImGui::ProgressBar(worker_->total() > 0 ? float(done) / float(total) : 0.0f, ImVec2(-1, 0), text);
  }
  if (!error_.empty()) ImGui::TextColored(kErrorColor, "sweep failed: %s", error_.c_str());
  if (sweep_) {
    ImGui::TextColored(kDimColor, "%zu points at %dx%d, median of %d round%s each (wall clock, shared cores)%s",
                       sweep_->points.size(), sweep_->width, sweep_->height, job_.options.rounds,
                       job_.options.rounds == 1 ? "" : "s", sweep_->lod_build_ms > 0 ? ", LOD chains built" : "");
    if (stale()) {
      ImGui::SameLine();
      ImGui::TextColored(kWarningColor, "(the view changed since: sweep again)");
    }
  }
}

void SpeedChartPanel::draw() {
  if (!open_) return;
  ImGui::SetNextWindowPos(ImVec2(390, 70), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(900, 640), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Speed vs accuracy", &open_)) {
    ImGui::End();
    return;
  }
  draw_controls();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (sweep_ && avail.x > 200 && avail.y > 150) draw_chart(avail);
  ImGui::End();
  if (!open_ && running_) {  // closed: stop the sweep
    worker_->cancel();
    running_.reset();
  }
}

void SpeedChartPanel::draw_chart(ImVec2 size) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##chart", size);
  const bool hovered_area = ImGui::IsItemHovered();
  const bool clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
  const float legend_w = 190.0f;
  const ImVec2 p0{origin.x + 64, origin.y + 22};                      // plot area, top-left
  const ImVec2 p1{origin.x + size.x - legend_w - 12, origin.y + size.y - 46};  // bottom-right
  dl->AddRectFilled(origin, {origin.x + size.x, origin.y + size.y}, IM_COL32(24, 24, 28, 255));
  if (p1.x - p0.x < 80 || p1.y - p0.y < 60) return;

  // Ranges: x log10(ms) over the points and the 11.1 ms line, y RMSE from 0.
  double lo = kFrameBudgetMs, hi = kFrameBudgetMs, ymax = 0;
  for (const SweepPoint& p : sweep_->points) {
    if (!p.failed.empty() || !(p.ms > 0)) continue;
    lo = std::min(lo, p.ms), hi = std::max(hi, p.ms);
    ymax = std::max(ymax, p.error.rmse);
  }
  const double lx0 = std::log10(lo) - 0.08, lx1 = std::log10(hi) + 0.08;
  if (!(ymax > 0)) ymax = 1e-3;
  const std::vector<double> yticks = plot::nice_ticks(0.0, ymax * 1.05, 6);
  const double y1 = std::max(ymax * 1.05, yticks.empty() ? ymax : yticks.back());
  auto X = [&](double ms) { return float(p0.x + (std::log10(ms) - lx0) / (lx1 - lx0) * (p1.x - p0.x)); };
  auto Y = [&](double e) { return float(p1.y - e / y1 * (p1.y - p0.y)); };

  // Grid, ticks, labels.
  const ImU32 grid = IM_COL32(70, 70, 78, 255), axis = IM_COL32(170, 170, 180, 255), text = IM_COL32(210, 210, 215, 255);
  for (int k = int(std::floor(lx0)); k <= int(std::ceil(lx1)); ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, k);
      if (std::log10(v) < lx0 || std::log10(v) > lx1) continue;
      const float x = X(v);
      dl->AddLine({x, p0.y}, {x, p1.y}, m == 1.0 ? IM_COL32(90, 90, 100, 255) : grid);
      const std::string label = ms_label(v);
      dl->AddText({x - ImGui::CalcTextSize(label.c_str()).x * 0.5f, p1.y + 4}, text, label.c_str());
    }
  const double ystep = yticks.size() > 1 ? yticks[1] - yticks[0] : y1;
  for (double v : yticks) {
    if (v > y1 + 1e-12) continue;
    const float y = Y(v);
    dl->AddLine({p0.x, y}, {p1.x, y}, grid);
    const std::string label = plot::tick_label(v, ystep);
    dl->AddText({p0.x - 6 - ImGui::CalcTextSize(label.c_str()).x, y - 7}, text, label.c_str());
  }
  dl->AddRect(p0, p1, axis);
  const char* xlabel = "median frame time, ms (log scale)";
  dl->AddText({(p0.x + p1.x - ImGui::CalcTextSize(xlabel).x) * 0.5f, p1.y + 22}, text, xlabel);
  dl->AddText({origin.x + 4, origin.y + 3}, text, "RMSE against the 16x16-supersampled reference (linear colour, 0..1)");

  // The 90 FPS line: left of it a frame fits the budget.
  {
    const float x = X(kFrameBudgetMs);
    for (float y = p0.y; y < p1.y; y += 10) dl->AddLine({x, y}, {x, std::min(y + 6, p1.y)}, IM_COL32(230, 70, 70, 255), 2.0f);
    dl->AddText({x + 4, p0.y + 2}, IM_COL32(240, 110, 110, 255), "11.1 ms = 90 FPS");
  }

  // The frontier: by time, each point that lowers the error.
  std::vector<const SweepPoint*> order;
  for (const SweepPoint& p : sweep_->points)
    if (p.failed.empty() && p.ms > 0) order.push_back(&p);
  std::sort(order.begin(), order.end(), [](const SweepPoint* a, const SweepPoint* b) { return a->ms < b->ms; });
  double best = std::numeric_limits<double>::infinity();
  std::vector<ImVec2> front;
  for (const SweepPoint* p : order)
    if (p->error.rmse < best) {
      best = p->error.rmse;
      front.push_back({X(p->ms), Y(p->error.rmse)});
    }
  if (front.size() > 1) dl->AddPolyline(front.data(), int(front.size()), IM_COL32(150, 150, 160, 200), 0, 1.5f);

  // The points; the hovered one is the nearest within 10 px.
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  int hovered = -1;
  float hovered_d2 = 100.0f;
  for (size_t i = 0; i < sweep_->points.size(); ++i) {
    const SweepPoint& p = sweep_->points[i];
    if (!p.failed.empty() || !(p.ms > 0)) continue;
    const ImVec2 at{X(p.ms), Y(p.error.rmse)};
    draw_marker(dl, at, marker_radius(p.candidate.settings.samples), p.candidate.settings.aa,
                family_color(family_index(p.candidate.family), 235));
    const float dx = at.x - mouse.x, dy = at.y - mouse.y;
    if (hovered_area && dx * dx + dy * dy < hovered_d2) hovered = int(i), hovered_d2 = dx * dx + dy * dy;
  }
  const int current = current_point();
  if (current >= 0 && sweep_->points[size_t(current)].failed.empty()) {
    const SweepPoint& p = sweep_->points[size_t(current)];
    const ImVec2 at{X(p.ms), Y(p.error.rmse)};
    dl->AddCircle(at, marker_radius(p.candidate.settings.samples) + 6, IM_COL32(255, 230, 60, 255), 24, 2.5f);
    dl->AddText({at.x + 12, at.y - 20}, IM_COL32(255, 230, 60, 255), "current");
  }
  if (hovered >= 0) {
    const SweepPoint& p = sweep_->points[size_t(hovered)];
    const ImVec2 at{X(p.ms), Y(p.error.rmse)};
    dl->AddCircle(at, marker_radius(p.candidate.settings.samples) + 4, IM_COL32(255, 255, 255, 255), 24, 1.5f);
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(p.candidate.label().c_str());
    ImGui::Text("frame %.2f ms median (%.0f FPS)", p.ms, 1000.0 / p.ms);
    std::string rounds;
    for (double r : p.round_ms) rounds += (rounds.empty() ? "" : ", ") + ms_label(r);
    ImGui::TextColored(kDimColor, "rounds: %s ms", rounds.c_str());
    ImGui::Text("RMSE %.5f  PSNR %.2f dB", p.error.rmse, p.error.psnr);
    ImGui::Text("edges: RMSE %.5f  PSNR %.2f dB", p.edge_error.rmse, p.edge_error.psnr);
    if (p.counters.pixels_inside > 0)  // the rasterizers' counter (the ray casters leave it 0)
      ImGui::Text("%zu triangles; %llu samples inside triangles", p.triangles,
                  static_cast<unsigned long long>(p.counters.pixels_inside));
    else
      ImGui::Text("%zu triangles", p.triangles);
    ImGui::TextColored(kDimColor, hovered == current ? "the current settings" : "click: view A takes these settings");
    ImGui::EndTooltip();
    if (clicked) apply(p);
  }
  draw_legend(dl, {p1.x + 12, p0.y}, legend_w);
  // Failed points (a render error) are listed under the legend.
  float y = p1.y - 4;
  for (const SweepPoint& p : sweep_->points)
    if (!p.failed.empty()) {
      dl->AddText({p1.x + 12, y}, IM_COL32(255, 100, 100, 255), (p.candidate.label() + ": failed").c_str());
      y -= 16;
    }
}

void SpeedChartPanel::draw_legend(ImDrawList* dl, ImVec2 at, float) {
  const ImU32 text = IM_COL32(210, 210, 215, 255);
  float y = at.y;
  dl->AddText({at.x, y}, IM_COL32(150, 150, 160, 255), "colour: family");
  y += 18;
  bool present[kFamilyCount + 1] = {};
  for (const SweepPoint& p : sweep_->points) present[family_index(p.candidate.family)] = true;
  for (int i = 0; i <= kFamilyCount; ++i) {
    if (!present[i]) continue;
    dl->AddCircleFilled({at.x + 7, y + 7}, 5, family_color(i), 16);
    dl->AddText({at.x + 18, y}, text, i < kFamilyCount ? kFamilies[i] : "other");
    y += 17;
  }
  y += 8;
  dl->AddText({at.x, y}, IM_COL32(150, 150, 160, 255), "shape: pattern (size: count)");
  y += 18;
  const AntiAliasing patterns[] = {AntiAliasing::none, AntiAliasing::grid, AntiAliasing::rotated,
                                   AntiAliasing::jittered, AntiAliasing::msaa, AntiAliasing::foveated};
  for (AntiAliasing aa : patterns) {
    bool used = false;
    for (const SweepPoint& p : sweep_->points) used = used || p.candidate.settings.aa == aa;
    if (!used) continue;
    draw_marker(dl, {at.x + 7, y + 7}, 5, aa, IM_COL32(200, 200, 205, 255));
    dl->AddText({at.x + 18, y}, text, aa == AntiAliasing::none ? "none (1 sample)" : to_string(aa));
    y += 17;
  }
  y += 8;
  dl->AddCircle({at.x + 7, y + 7}, 7, IM_COL32(255, 230, 60, 255), 20, 2.5f);
  dl->AddText({at.x + 18, y}, text, "current (view A)");
  y += 17;
  dl->AddLine({at.x, y + 7}, {at.x + 14, y + 7}, IM_COL32(150, 150, 160, 200), 1.5f);
  dl->AddText({at.x + 18, y}, text, "frontier");
  y += 17;
  dl->AddLine({at.x + 7, y}, {at.x + 7, y + 14}, IM_COL32(230, 70, 70, 255), 2.0f);
  dl->AddText({at.x + 18, y}, text, "90 FPS budget");
  y += 24;
  dl->AddText({at.x, y}, IM_COL32(150, 150, 160, 255), "hover: figures");
  dl->AddText({at.x, y + 16}, IM_COL32(150, 150, 160, 255), "click: apply to view A");
}

void SpeedChartPanel::print_summary() const {
  if (!open_) return;
  if (!error_.empty()) std::printf("renderlab app: speed chart: sweep failed: %s\n", error_.c_str());
  if (!sweep_) return;
  std::printf("renderlab app: speed chart: %zu points at %dx%d (median of %d), reference %.1f ms\n",
              sweep_->points.size(), sweep_->width, sweep_->height, job_.options.rounds, sweep_->reference_ms);
  const int current = current_point();
  for (size_t i = 0; i < sweep_->points.size(); ++i) {
    const SweepPoint& p = sweep_->points[i];
    if (!p.failed.empty())
      std::printf("renderlab app: speed chart: %s: failed: %s\n", p.candidate.label().c_str(), p.failed.c_str());
    else
      std::printf("renderlab app: speed chart: %s%s: %.2f ms, RMSE %.5f, edges RMSE %.5f\n", p.candidate.label().c_str(),
                  int(i) == current ? " (current)" : "", p.ms, p.error.rmse, p.edge_error.rmse);
  }
}

}  // namespace rlab::ui
