#include "reference_panel.h"

#include "ui_style.h"
#include "view_image.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace rlab::ui {

namespace {

constexpr float kErrorAmplify = 16.0f;    // the error thumbnail's gain (as the difference view's default)
constexpr size_t kCachedReferences = 4;  // ~8 MB each at 960x540 (colour 12 B + id 4 B + edge 1 B per pixel)

bool same_camera_exactly(const Camera& a, const Camera& b) {
  return a.position == b.position && a.orientation == b.orientation && a.fov_y_degrees == b.fov_y_degrees &&
         a.near_plane == b.near_plane && a.far_plane == b.far_plane;
}

// Same scene object (light edits make a new one), camera and reference settings.
bool same_inputs(const ReferenceJob& a, const ReferenceJob& b) {
  return a.scene == b.scene && same_camera_exactly(a.camera, b.camera) &&
         same_reference_inputs(a.settings, b.settings);
}

// The slot's frame was rendered from the reference's inputs.
bool frame_matches(const Slot& slot, const ReferenceJob& ref) {
  return slot.frame && slot.job.scene == ref.scene && same_camera_exactly(slot.job.camera, ref.camera) &&
         same_reference_inputs(slot.job.settings, ref.settings);
}

std::string pattern_text(const Slot& slot) {
  const RenderSettings& s = slot.job.settings;
  // The GPU takes the same patterns: msaa through GL multisampling, the others as passes.
  const std::string gpu = slot.is_gpu() ? " (GPU)" : "";
  if (s.aa == AntiAliasing::none) return "no AA" + gpu;
  return std::string(to_string(s.aa)) + " " + std::to_string(s.samples) + gpu;
}

}  // namespace

void ReferencePanel::update() {
  if (!on_) {
    if (worker_) worker_->cancel();
    requested_.reset();
    return;
  }
  submit();
  collect();
  measure();
}

void ReferencePanel::submit() {
  // The reference of the current inputs, unless it is cached or already asked for.
  ReferenceJob want{state_.scene, state_.camera, reference_settings(state_.render_settings())};
  if (requested_ && same_inputs(*requested_, want)) return;
  requested_ = want;
  auto cached = std::find_if(cache_.begin(), cache_.end(), [&](const auto& e) { return same_inputs(e.first, want); });
  if (cached != cache_.end()) {
    job_ = cached->first;
    reference_ = cached->second;
    if (worker_) worker_->cancel();
  } else {
    if (!worker_) worker_ = std::make_unique<ReferenceWorker>([] { glfwPostEmptyEvent(); });
    worker_->submit(want);
  }
}

void ReferencePanel::collect() {
  if (!worker_) return;
  auto r = worker_->take_result();
  if (!r) return;
  if (r->frame) {
    job_ = r->job;
    reference_ = r->frame;
    error_.clear();
    cache_.push_front({r->job, r->frame});
    if (cache_.size() > kCachedReferences) cache_.pop_back();
  } else {
    error_ = r->error;
  }
}

void ReferencePanel::measure() {
  // Each view's frame against its reference, once per pair.
  for (size_t i = 0; i < state_.slots.size(); ++i) {
    const Slot& slot = state_.slots[i];
    SlotError& e = slot_errors_[i];
    if (!reference_ || !frame_matches(slot, job_)) {
      e = {};
      continue;
    }
    if (e.frame == slot.frame && e.reference == reference_) continue;
    e.frame = slot.frame;
    e.reference = reference_;
    e.error = frame_error(e.frame->color, *reference_);
  }
}

bool ReferencePanel::current() const {
  return !on_ || (reference_ && requested_ && same_inputs(job_, *requested_)) || !error_.empty();
}

void ReferencePanel::draw() {
  ImGui::Checkbox("error vs reference", &on_);
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("RMSE and PSNR (linear colour clamped to [0, 1]) of each view's frame against\n"
                      "the z-buffer with the 16x16 grid (256 passes) and bilinear filtering, over the\n"
                      "whole image and over edge pixels (3x3 neighbourhoods with more than one id).\n"
                      "Rendered in the background; cached for the last %zu inputs.",
                      kCachedReferences);
  if (!on_) return;
  // The reference's progress, or what it is.
  const bool is_current = reference_ && requested_ && same_inputs(job_, *requested_);
  if (!error_.empty()) ImGui::TextColored(kErrorColor, "reference: %s", error_.c_str());
  if (!is_current && worker_ && worker_->busy()) {
    const int done = worker_->passes_done();
    char text[64];
    std::snprintf(text, sizeof text, "computing reference... (%d/%d)", done, kMaxSamples);
    ImGui::ProgressBar(float(done) / float(kMaxSamples), ImVec2(-1, 0), text);
  }
  if (!reference_) return;
  ImGui::TextColored(kDimColor, "reference %dx%d, 256 samples, %.1f s%s", reference_->color.width,
                     reference_->color.height, reference_->ms / 1000.0, is_current ? "" : " (previous inputs)");
  // Per view: what it renders, its frame time, then its error (whole image | edges).
  for (size_t i = 0; i < state_.slots.size(); ++i) {
    const Slot& slot = state_.slots[i];
    const SlotError& e = slot_errors_[i];
    if (!e.frame) {
      const bool frame_current = requested_ && frame_matches(slot, *requested_);
      ImGui::TextColored(kDimColor, "%s %s: waiting for %s", slot.label, slot.algorithm.c_str(),
                         frame_current ? "the reference of its inputs" : "a frame of these inputs");
      continue;
    }
    ImGui::Text("%s %s, %s: %.1f ms", slot.label, slot.algorithm.c_str(), pattern_text(slot).c_str(),
                e.frame->times.total_ms);
    ImGui::Text("  RMSE %.5f  %.1f dB | edges %.5f  %.1f dB", e.error.whole.rmse, e.error.whole.psnr,
                e.error.edges.rmse, e.error.edges.psnr);
  }
  draw_image();
}

void ReferencePanel::draw_image() {
  // The first view with a measured frame: |frame - reference| per channel in sRGB codes x16
  // (the difference view's formula, view_image.h), rebuilt once per (frame, reference).
  int shown = -1;
  for (size_t i = 0; i < state_.slots.size() && shown < 0; ++i)
    if (slot_errors_[i].frame) shown = int(i);
  if (shown < 0) return;
  const SlotError& e = slot_errors_[size_t(shown)];
  char label[64];
  std::snprintf(label, sizeof label, "show |%s - reference| x%.0f", state_.slots[size_t(shown)].label,
                double(kErrorAmplify));
  ImGui::Checkbox(label, &image_on_);
  if (!image_on_) return;
  if (image_slot_ != shown || image_frame_ != e.frame || image_ref_ != e.reference) {
    Frame ref;
    ref.width = e.reference->color.width;
    ref.height = e.reference->color.height;
    ref.color = e.reference->color;
    ref.ids = e.reference->ids;
    DiffResult d = diff_frames(*e.frame, ref, kErrorAmplify, 2, false);
    if (!d.image.empty()) tex_.upload(d.image);
    image_slot_ = shown;
    image_frame_ = e.frame;
    image_ref_ = e.reference;
  }
  if (!tex_.valid()) return;
  const float w = ImGui::GetContentRegionAvail().x;
  const float h = w * float(tex_.height()) / float(std::max(tex_.width(), 1));
  ImGui::Image(tex_id(tex_.id()), ImVec2(w, h));
}

void ReferencePanel::print_summary() const {
  if (!on_) return;
  if (!reference_) {
    std::printf("renderlab app: error vs reference: no reference%s%s\n", error_.empty() ? "" : ": ", error_.c_str());
    return;
  }
  for (size_t i = 0; i < state_.slots.size(); ++i) {
    const Slot& slot = state_.slots[i];
    const SlotError& e = slot_errors_[i];
    if (!e.frame) continue;
    std::printf("renderlab app: slot %s %s %s vs reference (zbuffer grid 256, %dx%d): RMSE %.6f PSNR %.2f dB, "
                "edges RMSE %.6f PSNR %.2f dB (%llu px), %.2f ms\n",
                slot.label, slot.algorithm.c_str(), pattern_text(slot).c_str(), reference_->color.width,
                reference_->color.height, e.error.whole.rmse, e.error.whole.psnr, e.error.edges.rmse,
                e.error.edges.psnr, static_cast<unsigned long long>(e.error.edges.pixels), e.frame->times.total_ms);
  }
}

}  // namespace rlab::ui
