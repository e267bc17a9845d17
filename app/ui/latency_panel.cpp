#include "latency_panel.h"

#include "gpu_backend.h"
#include "ui_style.h"

#include <rlab/base/render.h>
#include <rlab/warp/depth_warp.h>
#include <rlab/base/timing.h>
#include <rlab/warp/display_warp.h>
#include <rlab/warp/rotation_warp_fast.h>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rlab::ui {

namespace {

using namespace rlab::latency;

constexpr const char* kMouse = "mouse";
constexpr double kMouseWindowS = 3.0;  // the mouse trace keeps this much history

// The stages' colours (the order of FrameRecord's stage fields, the warp's before vsync), as
// in the latency charts.
constexpr ImU32 kStageColors[] = {IM_COL32(120, 120, 220, 255), IM_COL32(220, 170, 60, 255),
                                  IM_COL32(90, 190, 90, 255),   IM_COL32(230, 110, 230, 255),
                                  IM_COL32(200, 90, 90, 255),   IM_COL32(160, 160, 160, 255)};
constexpr const char* kStageNames[] = {"tracker", "VWG/wait", "render", "warp", "vsync", "scan-out"};
constexpr int kStages = 6;

Quat to_float(const DQuat& q) { return glm::normalize(Quat(float(q.w), float(q.x), float(q.y), float(q.z))); }

// yaw about +Y then pitch about the head's +X, as the built-in traces compose them.
DQuat yaw_pitch(double yaw_deg, double pitch_deg) {
  return from_rotation_vector(DVec3(0, radians(yaw_deg), 0)) * from_rotation_vector(DVec3(radians(pitch_deg), 0, 0));
}

}  // namespace

Status LatencyPanel::start(const std::string& spec, const std::string& warp, const std::string& predict) {
  if (!warp.empty()) {
    Expected<WarpKind> w = parse_warp_kind(warp);
    if (!w) return make_error("--latency-" + w.error());
    settings_.warp.kind = *w;
  }
  if (!predict.empty()) {
    Expected<PredictorKind> p = parse_predictor(predict);
    if (!p) return make_error("--latency-predict: " + p.error());
    settings_.prediction.predictor = *p;
  }
  // TRACE, or TRACE@SECONDS: paused at that playback time (for screenshots and tests).
  std::string trace = spec;
  std::optional<double> at;
  if (const size_t k = spec.rfind('@'); k != std::string::npos) {
    trace = spec.substr(0, k);
    const std::string t = spec.substr(k + 1);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v) || v < 0)
      return make_error("--latency: '" + t + "' after @ is not a time in seconds >= 0");
    at = v;
  }
  Status st = trace == kMouse ? load(Source::mouse, trace)
              : trace.size() > 4 && trace.substr(trace.size() - 4) == ".csv" ? load(Source::file, trace)
                                                                              : load(Source::builtin, trace);
  if (!st) return st;
  if (at && source_ != Source::mouse) {
    t_ = std::fmod(*at, loop_s_);
    playing_ = false;
  }
  return ok_status();
}

Status LatencyPanel::load(Source source, const std::string& name) {
  if (source == Source::mouse) {
    trace_ = HeadTrace{};
    trace_.name = kMouse;
    mouse_samples_.clear();
    mouse_clock_ = 0;
  } else {
    Expected<HeadTrace> t = load_trace(name);
    if (!t) {
      error_ = t.error();
      return make_error("--latency: " + t.error());
    }
    trace_ = std::move(t).value();
    loop_s_ = std::isfinite(trace_.end_s) ? std::max(0.1, trace_.end_s - trace_.start_s) : 10.0;
  }
  error_.clear();
  source_ = source;
  trace_name_ = name;
  t_ = 0;
  result_.reset();
  simulated_key_.clear();
  active_ = playing_ = true;
  frozen_ = false;
  // Both views the same algorithm (view A's), so their difference is the pose alone.
  if (state_.slots[1].algorithm != state_.slots[0].algorithm) state_.slots[1].algorithm = state_.slots[0].algorithm;
  views_.set_panels(Layout::grid, {ViewKind::a_color, ViewKind::b_color, ViewKind::diff, ViewKind::a_depth});
  return ok_status();
}

void LatencyPanel::stop() {
  active_ = false;
  for (Slot& s : state_.slots) s.head.reset();
  release_view_a();
}

void LatencyPanel::release_view_a() {
  Slot& a = state_.slots[0];
  if (!a.external) return;
  a.external = false;
  a.requested = 0;  // its own worker renders it again
  warped_key_.clear();
}

void LatencyPanel::update_warp(const FrameRecord& rec) {
  Slot& a = state_.slots[0];
  if (settings_.warp.kind == WarpKind::none || !state_.scene) return release_view_a();
  a.external = true;
  // The cameras as LabApp::schedule_renders turns them: the scene camera times the head.
  const RenderSettings rs = state_.slot_settings(a);
  Camera rendered = state_.camera, target = state_.camera;
  rendered.orientation = glm::normalize(rendered.orientation * to_float(rec.rendered));
  target.orientation = glm::normalize(target.orientation * to_float(rec.shown));
  Expected<warp::Overscan> over = warp::overscan_view({effective_camera(rendered, rs), rs.width, rs.height}, overscan_);
  if (!over) {
    error_ = over.error();
    return;
  }
  // The source: rendered off the UI thread, re-submitted when its inputs change.
  char key[256];
  std::snprintf(key, sizeof key, "%llu %s %.9g %.9g %.9g %.9g %g", (unsigned long long)state_.generation,
                a.algorithm.c_str(), double(rendered.orientation.w), double(rendered.orientation.x),
                double(rendered.orientation.y), double(rendered.orientation.z), double(overscan_));
  if (!source_worker_ || source_gpu_ != a.is_gpu()) {
    source_worker_ = std::make_unique<RenderWorker>([] { glfwPostEmptyEvent(); },
                                                    a.is_gpu() ? BackendFactory(make_gpu_backend) : nullptr);
    source_gpu_ = a.is_gpu();
    source_key_.clear();
  }
  if (source_key_ != key) {
    RenderSettings so = rs;
    so.width = over->view.width;
    so.height = over->view.height;
    source_worker_->submit(RenderJob{++source_jobs_, state_.scene, state_.world, over->view.camera, so, state_.photosphere});
    source_key_ = key;
  }
  if (auto r = source_worker_->take_result()) {
    if (r->frame) {
      src_frame_ = std::move(r->frame);
      source_job_ = std::move(r->job);
    } else {
      a.error = r->error;
    }
  }
  if (!src_frame_) return;
  // The warp, when the source or the target changed.
  const warp::View sv{effective_camera(source_job_.camera, source_job_.settings), source_job_.settings.width,
                      source_job_.settings.height};
  const warp::View tv{effective_camera(target, rs), rs.width, rs.height};
  char wkey[256];
  std::snprintf(wkey, sizeof wkey, "%llu %d %.9g %.9g %.9g %.9g %d %d", (unsigned long long)source_job_.generation,
                int(settings_.warp.kind), double(target.orientation.w), double(target.orientation.x),
                double(target.orientation.y), double(target.orientation.z), rs.width, rs.height);
  if (warped_key_ != wkey) {
    const DepthConvention conv = depth_is_reversed(rs.depth) ? DepthConvention::reversed : DepthConvention::standard;
    warp::WarpOptions wo;
    wo.threads = rs.threads;
    Expected<Frame> out = settings_.warp.kind == WarpKind::rotation
                              ? warp::warp_rotation_fast(*src_frame_, sv, conv, tv, wo)
                              : warp::warp_depth(*src_frame_, sv, conv, tv, wo);
    if (!out) {
      a.error = out.error();
      return;
    }
    last_warp_ms_ = out->extra.at("warp_ms");
    if (settings_.warp.kind == WarpKind::rotation) {
      fast_warp_ms_ = last_warp_ms_;
      if (eye_buffer_generation_ != source_job_.generation) {  // once a source frame, as a renderer would
        const auto c0 = Clock::now();
        encode_srgb8_image(src_frame_->color, eye_buffer_, rs.threads);
        eye_buffer_ms_ = ms_since(c0);
        eye_buffer_generation_ = source_job_.generation;
      }
      const auto t0 = Clock::now();
      auto shown = warp::warp_rotation_display(eye_buffer_, sv, tv, display_out_, wo);
      if (!shown) {
        a.error = shown.error();
        return;
      }
      last_warp_ms_ = ms_since(t0);
      out->extra["display_warp_ms"] = last_warp_ms_;
    }
    out->extra["source_render_ms"] = src_frame_->times.total_ms;
    a.frame = std::make_shared<const Frame>(std::move(*out));
    a.job = RenderJob{state_.generation, state_.scene, state_.world, target, rs, state_.photosphere};
    a.error.clear();
    ++a.finished;
    warped_key_ = wkey;
  }
  // Current when its source was rendered for the newest inputs.
  if (source_job_.generation == source_jobs_) a.shown = state_.generation;
}

void LatencyPanel::update_mouse_trace(double now_s) {
  // The head's yaw and pitch from the pointer over the views (the middle column): +-60
  // degrees across it, +-30 up and down; outside the views the head holds still.
  const ImGuiIO& io = ImGui::GetIO();
  const float x0 = kControlsWidth * state_.ui_scale, x1 = io.DisplaySize.x - kSideWidth * state_.ui_scale;
  DQuat q = mouse_samples_.empty() ? DQuat(1, 0, 0, 0) : mouse_samples_.back().orientation;
  if (x1 > x0 && io.MousePos.x >= x0 && io.MousePos.x <= x1 && io.MousePos.y >= 0 && io.MousePos.y <= io.DisplaySize.y) {
    const double u = (io.MousePos.x - x0) / (x1 - x0) - 0.5, v = io.MousePos.y / std::max(1.0f, io.DisplaySize.y) - 0.5;
    q = yaw_pitch(-120.0 * u, -60.0 * v);
  }
  if (!mouse_samples_.empty() && now_s <= mouse_samples_.back().t) return;
  mouse_samples_.push_back(HeadSample{now_s, q});
  while (mouse_samples_.size() > 2 && mouse_samples_.front().t < now_s - kMouseWindowS)
    mouse_samples_.erase(mouse_samples_.begin());
  trace_.samples = mouse_samples_;
  trace_.start_s = mouse_samples_.front().t;
  trace_.end_s = mouse_samples_.back().t;
}

void LatencyPanel::resimulate() {
  LatencySettings s = settings_;
  if (measured_cost_ && state_.slots[0].frame) {
    const Frame& f = *state_.slots[0].frame;
    const double ms = f.extra.count("source_render_ms") ? f.extra.at("source_render_ms") : f.times.total_ms;
    s.render_ms = std::max(0.1, std::round(ms * 10.0) / 10.0);
  }
  if (measured_warp_ && last_warp_ms_ > 0)
    s.warp.warp_ms = std::clamp(std::round(last_warp_ms_ * 100.0) / 100.0, 0.01, 0.9e3 / s.display.refresh_hz);
  char key[256];
  std::snprintf(key, sizeof key, "%g %g %g %d %g %g %g %d %d %d %g %g %d %g", s.tracker.rate_hz, s.tracker.delay_ms,
                s.tracker.noise_deg, int(s.vwg.synchronized), s.vwg.rate_hz, s.render_ms, s.display.refresh_hz,
                int(s.display.vsync), int(s.prediction.predictor), int(s.prediction.auto_horizon),
                s.prediction.horizon_ms, s.display.photon_point, int(s.warp.kind), s.warp.warp_ms);
  if (source_ != Source::mouse && result_ && simulated_key_ == key) return;
  simulated_key_ = key;
  if (source_ == Source::mouse) {
    if (trace_.samples.size() < 2) return;
    s.duration_s = std::max(1e-3, trace_.end_s - trace_.start_s);
  } else {
    s.duration_s = loop_s_;
  }
  Expected<LatencyResult> r = simulate(trace_, s);
  if (!r) {
    error_ = r.error();
    if (source_ != Source::mouse) result_.reset();
    return;
  }
  error_.clear();
  result_ = std::move(r).value();
}

const latency::FrameRecord* LatencyPanel::current() const {
  if (!result_ || result_->frames.empty()) return nullptr;
  const std::vector<FrameRecord>& f = result_->frames;
  if (source_ == Source::mouse) return &f.back();
  const double t = trace_.start_s + t_;
  auto it = std::upper_bound(f.begin(), f.end(), t, [](double x, const FrameRecord& r) { return x < r.photon_s; });
  return it == f.begin() ? &f.front() : &*(it - 1);
}

void LatencyPanel::update(double dt_s) {
  if (!active_) return;
  if (!frozen_ && playing_) {
    if (source_ == Source::mouse) {
      mouse_clock_ += dt_s;
    } else {
      t_ += std::min(dt_s, 0.1) * double(speed_);
      if (t_ >= loop_s_) t_ = std::fmod(t_, loop_s_);
    }
  }
  if (source_ == Source::mouse && !frozen_) update_mouse_trace(mouse_clock_);
  if (!frozen_ || !result_) resimulate();
  const FrameRecord* rec = current();
  if (!rec) return;
  // View A: what the pipeline shows; view B: the truth at that refresh's photon time.
  state_.slots[0].head = to_float(rec->shown);
  state_.slots[1].head = to_float(rec->truth);
  update_warp(*rec);
}

void LatencyPanel::draw_section() {
  if (!ImGui::CollapsingHeader("Latency", active_ ? ImGuiTreeNodeFlags_DefaultOpen : 0)) return;
  ImGui::PushID("latency");
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(kDimColor, "A head trace through tracker, VWG, renderer and display. View A shows the "
                                "pose the pipeline puts on screen, view B the true pose at its photons.");
  ImGui::PopTextWrapPos();

  // The head: a built-in trace, a CSV file, or the mouse.
  const std::string shown_name = source_ == Source::file ? "file" : trace_name_;
  if (ImGui::BeginCombo("head", shown_name.c_str())) {
    for (const std::string& n : builtin_trace_names()) {
      if (ImGui::Selectable(n.c_str(), source_ == Source::builtin && n == trace_name_)) (void)load(Source::builtin, n);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", builtin_trace_description(n).c_str());
    }
    if (ImGui::Selectable("mouse as the head", source_ == Source::mouse)) (void)load(Source::mouse, kMouse);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("yaw and pitch from the pointer over the views");
    ImGui::EndCombo();
  }
  ImGui::InputText("trace CSV", &path_box_);
  ImGui::SameLine();
  if (ImGui::Button("Load##csv") && !path_box_.empty()) (void)load(Source::file, path_box_);
  if (!active_) {
    if (ImGui::Button("Play")) (void)load(source_, trace_name_);
  } else {
    if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
    ImGui::SameLine();
    if (ImGui::Button("Stop")) stop();
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90.0f * state_.ui_scale);
    ImGui::SliderFloat("speed", &speed_, 0.05f, 2.0f, "%.2fx", ImGuiSliderFlags_Logarithmic);
    if (source_ != Source::mouse) {
      float t = float(t_);
      if (ImGui::SliderFloat("time s", &t, 0.0f, float(loop_s_), "%.3f")) t_ = t;
    }
  }
  if (!error_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColor, "%s", error_.c_str());
    ImGui::PopTextWrapPos();
  }

  // The model's settings.
  LatencySettings& s = settings_;
  if (ImGui::BeginCombo("display Hz", (std::to_string(int(s.display.refresh_hz))).c_str())) {
    for (double hz : kDisplayRates)
      if (ImGui::Selectable(std::to_string(int(hz)).c_str(), hz == s.display.refresh_hz)) s.display.refresh_hz = hz;
    ImGui::EndCombo();
  }
  ImGui::Checkbox("vsync", &s.display.vsync);
  ImGui::SameLine();
  ImGui::Checkbox("VWG synchronised", &s.vwg.synchronized);
  if (!s.vwg.synchronized) {
    float v = float(s.vwg.rate_hz);
    if (ImGui::SliderFloat("VWG Hz", &v, 10.0f, 240.0f, "%.0f")) s.vwg.rate_hz = v;
  }
  float tr = float(s.tracker.rate_hz), td = float(s.tracker.delay_ms);
  if (ImGui::SliderFloat("tracker Hz", &tr, 30.0f, 2000.0f, "%.0f", ImGuiSliderFlags_Logarithmic)) s.tracker.rate_hz = tr;
  if (ImGui::SliderFloat("tracker delay ms", &td, 0.0f, 30.0f, "%.1f")) s.tracker.delay_ms = td;
  ImGui::Checkbox("render cost = view A's frame time", &measured_cost_);
  if (measured_cost_) {
    const Frame* f = state_.slots[0].frame.get();
    const double ms = !f ? 0.0 : f->extra.count("source_render_ms") ? f->extra.at("source_render_ms") : f->times.total_ms;
    ImGui::TextColored(kDimColor, "view A (%s) measured: %.2f ms", state_.slots[0].algorithm.c_str(), ms);
  } else {
    float rc = float(s.render_ms);
    if (ImGui::SliderFloat("render ms", &rc, 0.5f, 50.0f, "%.1f", ImGuiSliderFlags_Logarithmic)) s.render_ms = rc;
  }
  int pk = int(s.prediction.predictor);
  if (ImGui::BeginCombo("predictor", predictor_name(s.prediction.predictor))) {
    for (PredictorKind k : all_predictors())
      if (ImGui::Selectable(predictor_name(k), int(k) == pk)) s.prediction.predictor = k;
    ImGui::EndCombo();
  }
  if (s.prediction.predictor != PredictorKind::none) {
    ImGui::Checkbox("horizon = expected photon time", &s.prediction.auto_horizon);
    if (!s.prediction.auto_horizon) {
      float h = float(s.prediction.horizon_ms);
      if (ImGui::SliderFloat("horizon ms", &h, 0.0f, 50.0f, "%.1f")) s.prediction.horizon_ms = h;
    }
  }
  draw_warp_settings();
  if (active_) {
    const FrameRecord* rec = current();
    draw_numbers(rec);
    draw_timeline(rec);
  }
  ImGui::PopID();
}

void LatencyPanel::draw_warp_settings() {
  LatencySettings& s = settings_;
  ImGui::TextUnformatted("warp");
  for (WarpKind k : {WarpKind::none, WarpKind::rotation, WarpKind::depth}) {
    ImGui::SameLine();
    if (ImGui::RadioButton(warp_kind_name(k), s.warp.kind == k)) s.warp.kind = k;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("view A rendered at the render's pose with an overscan, warped just before vsync to the newest pose");
  if (s.warp.kind == WarpKind::none) return;
  if (!s.display.vsync) ImGui::TextColored(kErrorColor, "the warp runs before each vsync: turn vsync on");
  ImGui::SliderFloat("overscan", &overscan_, 0.0f, 0.5f, "%.2f");
  ImGui::Checkbox("warp cost = the app's warp time", &measured_warp_);
  if (measured_warp_) {
    if (s.warp.kind == WarpKind::rotation) {
      ImGui::TextColored(kDimColor, "measured: %.2f ms (warp_rotation_display)", last_warp_ms_);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("what a display runs before each vsync: the 8-bit sRGB eye buffer warped to the 8-bit\n"
                          "display image, colour only (its conversion from the float frame, %.2f ms, once a render).\n"
                          "View A shows the float warp with ids and depth (warp_rotation_fast, %.2f ms).",
                          eye_buffer_ms_, fast_warp_ms_);
    } else {
      ImGui::TextColored(kDimColor, "measured: %.2f ms (warp_depth)", last_warp_ms_);
    }
  } else {
    float wm = float(s.warp.warp_ms);
    if (ImGui::SliderFloat("warp ms", &wm, 0.05f, 5.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) s.warp.warp_ms = wm;
  }
}

void LatencyPanel::draw_numbers(const FrameRecord* rec) {
  if (!rec || !result_) return;
  // Mean and p99 over the refreshes of the last second up to the one on screen.
  std::vector<double> lat, err;
  for (const FrameRecord& r : result_->frames)
    if (r.photon_s <= rec->photon_s && r.photon_s > rec->photon_s - 1.0) {
      lat.push_back(r.latency_ms);
      err.push_back(r.error_deg);
    }
  const Stats ls = stats_of(lat), es = stats_of(err);
  ImGui::Text("t %.3f s, refresh %d, render %d%s", rec->photon_s - trace_.start_s, rec->refresh, rec->frame,
              rec->repeated ? " (repeated)" : "");
  if (ImGui::BeginTable("latency_numbers", 4, ImGuiTableFlags_SizingStretchSame | ImGuiTableFlags_RowBg)) {
    auto row = [](const char* label, const char* fmt, double now, const Stats& st) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(label);
      for (double v : {now, st.mean, st.p99}) {
        ImGui::TableNextColumn();
        ImGui::Text(fmt, v);
      }
    };
    ImGui::TableNextRow();
    for (const char* h : {"last 1 s", "now", "mean", "p99"}) {
      ImGui::TableNextColumn();
      ImGui::TextColored(kDimColor, "%s", h);
    }
    row("latency ms", "%.2f", rec->latency_ms, ls);
    row("error deg", "%.3f", rec->error_deg, es);
    if (rec->warped) {
      std::vector<double> rerr;
      for (const FrameRecord& r : result_->frames)
        if (r.photon_s <= rec->photon_s && r.photon_s > rec->photon_s - 1.0) rerr.push_back(r.render_error_deg);
      row("unwarped deg", "%.3f", rec->render_error_deg, stats_of(rerr));
    }
    ImGui::EndTable();
  }
  if (rec->horizon_ms != 0) ImGui::TextColored(kDimColor, "predicted %.1f ms ahead", rec->horizon_ms);
  if (rec->warped)
    ImGui::TextColored(kDimColor, "warped %.2f ms before vsync to the sample %.1f ms before the photons%s",
                       rec->warp_ms, (rec->photon_s - rec->warp_sample_s) * 1e3,
                       rec->warp_horizon_ms != 0 ? ", predicted to them" : "");
}

void LatencyPanel::draw_timeline(const FrameRecord* rec) {
  if (!rec || !result_) return;
  // The last refreshes up to the one on screen, one row each (newest at the bottom): its
  // sample's stages from the sample time to its photons, on a shared time axis.
  const std::vector<FrameRecord>& f = result_->frames;
  const size_t last = size_t(rec - f.data());
  const size_t rows = std::min<size_t>(8, last + 1);
  const double t_left = f[last + 1 - rows].sample_s, t_right = f[last].photon_s;
  const float row_h = 11.0f * state_.ui_scale, gap = 2.0f;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  const float h = float(rows) * (row_h + gap) + 16.0f * state_.ui_scale;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p, ImVec2(p.x + w, p.y + h), IM_COL32(24, 24, 28, 255));
  auto x_of = [&](double t) { return p.x + 2.0f + float((t - t_left) / std::max(1e-9, t_right - t_left)) * (w - 4.0f); };
  for (size_t i = 0; i < rows; ++i) {
    const FrameRecord& r = f[last + 1 - rows + i];
    const float y0 = p.y + float(i) * (row_h + gap), y1 = y0 + row_h;
    const double stages[] = {r.tracker_delay_ms, r.vwg_wait_ms, r.render_ms, r.warp_ms, r.vsync_wait_ms, r.scanout_ms};
    double t = r.warped ? r.warp_sample_s : r.sample_s;
    for (int k = 0; k < kStages; ++k) {
      const double t1 = t + stages[k] * 1e-3;
      if (stages[k] > 0) dl->AddRectFilled(ImVec2(x_of(t), y0), ImVec2(std::max(x_of(t1), x_of(t) + 1.0f), y1), kStageColors[k]);
      t = t1;
    }
    if (r.warped)  // the render the warp re-maps: a thin bar from its sample to its end
      dl->AddRectFilled(ImVec2(x_of(r.sample_s), y1 - 3.0f), ImVec2(x_of(r.render_end_s), y1), IM_COL32(90, 190, 90, 140));
    if (r.repeated) dl->AddText(ImVec2(x_of(r.sample_s) - 1.0f, y0 - 2.0f), IM_COL32(255, 255, 255, 200), "r");
  }
  char axis[64];
  std::snprintf(axis, sizeof axis, "%.1f ms", (t_right - t_left) * 1e3);
  dl->AddText(ImVec2(p.x + w - ImGui::CalcTextSize(axis).x - 2.0f, p.y + h - 14.0f * state_.ui_scale),
              IM_COL32(170, 170, 170, 255), axis);
  dl->AddText(ImVec2(p.x + 2.0f, p.y + h - 14.0f * state_.ui_scale), IM_COL32(170, 170, 170, 255), "sample -> photons");
  ImGui::Dummy(ImVec2(w, h));
  // The legend.
  for (int k = 0; k < kStages; ++k) {
    if (k == 3 && !(rec->warped)) continue;
    if (k) ImGui::SameLine();
    const ImVec2 q = ImGui::GetCursorScreenPos();
    dl->AddRectFilled(ImVec2(q.x, q.y + 3), ImVec2(q.x + 8, q.y + 11), kStageColors[k]);
    ImGui::Dummy(ImVec2(9, 10));
    ImGui::SameLine(0, 2);
    ImGui::TextColored(kDimColor, "%s", kStageNames[k]);
  }
}

void LatencyPanel::print_summary() const {
  if (!active_) return;
  const FrameRecord* rec = current();
  if (!rec) {
    std::printf("renderlab app: latency %s: no displayed frame yet%s%s\n", trace_name_.c_str(),
                error_.empty() ? "" : ", error: ", error_.c_str());
    return;
  }
  std::printf("renderlab app: latency %s at t %.6f s: refresh %d, latency %.6f ms, error %.6f deg, "
              "display %g Hz, render %g ms, predictor %s, warp %s",
              trace_name_.c_str(), rec->photon_s - trace_.start_s, rec->refresh, rec->latency_ms, rec->error_deg,
              result_->settings.display.refresh_hz, result_->settings.render_ms,
              predictor_name(result_->settings.prediction.predictor), warp_kind_name(result_->settings.warp.kind));
  if (rec->warped)
    std::printf(" %g ms (app's warp %.3f ms), unwarped error %.6f deg, overscan %g", result_->settings.warp.warp_ms,
                last_warp_ms_, rec->render_error_deg, double(overscan_));
  std::printf("\n");
}

}  // namespace rlab::ui
