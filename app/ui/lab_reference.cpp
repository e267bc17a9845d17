// The error against the reference in the anti-aliasing controls (reference_error.h): the
// reference renders on its own worker thread (never on the UI thread), a few recent ones
// are cached by their inputs, and each view's frame is measured against the reference of
// its own inputs once per (frame, reference) pair.
#include "lab_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <rlab/base/render.h>

#include <algorithm>
#include <cstdio>

namespace rlab::ui {

namespace {

const ImVec4 kDim{0.65f, 0.65f, 0.65f, 1.0f};
const ImVec4 kErr{1.0f, 0.35f, 0.35f, 1.0f};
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

void LabApp::update_reference() {
  if (!reference_on_) {
    if (reference_worker_) reference_worker_->cancel();
    reference_requested_.reset();
    return;
  }
  // Submit the reference of the current inputs, unless it is cached or already asked for.
  ReferenceJob want{scene_, camera_, reference_settings(render_settings())};
  if (!reference_requested_ || !same_inputs(*reference_requested_, want)) {
    reference_requested_ = want;
    auto cached = std::find_if(reference_cache_.begin(), reference_cache_.end(),
                               [&](const auto& e) { return same_inputs(e.first, want); });
    if (cached != reference_cache_.end()) {
      reference_job_ = cached->first;
      reference_ = cached->second;
      if (reference_worker_) reference_worker_->cancel();
    } else {
      if (!reference_worker_) reference_worker_ = std::make_unique<ReferenceWorker>([] { glfwPostEmptyEvent(); });
      reference_worker_->submit(want);
    }
  }
  if (reference_worker_)
    if (auto r = reference_worker_->take_result()) {
      if (r->frame) {
        reference_job_ = r->job;
        reference_ = r->frame;
        reference_error_.clear();
        reference_cache_.push_front({r->job, r->frame});
        if (reference_cache_.size() > kCachedReferences) reference_cache_.pop_back();
      } else {
        reference_error_ = r->error;
      }
    }
  // Measure each view's frame against its reference (once per pair).
  for (size_t i = 0; i < slots_.size(); ++i) {
    SlotError& e = slot_errors_[i];
    if (!reference_ || !frame_matches(slots_[i], reference_job_)) {
      e = {};
      continue;
    }
    if (e.frame == slots_[i].frame && e.reference == reference_) continue;
    e.frame = slots_[i].frame;
    e.reference = reference_;
    e.error = frame_error(e.frame->color, *reference_);
  }
}

bool LabApp::reference_current() const {
  return !reference_on_ || (reference_ && reference_requested_ && same_inputs(reference_job_, *reference_requested_)) ||
         !reference_error_.empty();
}

void LabApp::draw_reference_error() {
  ImGui::Checkbox("error vs reference", &reference_on_);
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("RMSE and PSNR (linear colour clamped to [0, 1]) of each view's frame against\n"
                      "the z-buffer with the 16x16 grid (256 passes) and bilinear filtering, over the\n"
                      "whole image and over edge pixels (3x3 neighbourhoods with more than one id).\n"
                      "Rendered in the background; cached for the last %zu inputs.",
                      kCachedReferences);
  if (!reference_on_) return;
  const bool current = reference_ && reference_requested_ && same_inputs(reference_job_, *reference_requested_);
  if (!reference_error_.empty()) ImGui::TextColored(kErr, "reference: %s", reference_error_.c_str());
  if (!current && reference_worker_ && reference_worker_->busy()) {
    const int done = reference_worker_->passes_done();
    char text[64];
    std::snprintf(text, sizeof text, "computing reference... (%d/%d)", done, kMaxSamples);
    ImGui::ProgressBar(float(done) / float(kMaxSamples), ImVec2(-1, 0), text);
  }
  if (!reference_) return;
  ImGui::TextColored(kDim, "reference %dx%d, 256 samples, %.1f s%s", reference_->color.width,
                     reference_->color.height, reference_->ms / 1000.0, current ? "" : " (previous inputs)");
  // Per view: what it renders, its frame time, then its error (whole image | edges).
  for (size_t i = 0; i < slots_.size(); ++i) {
    const Slot& slot = slots_[i];
    const SlotError& e = slot_errors_[i];
    if (!e.frame) {
      const bool frame_current = reference_requested_ && frame_matches(slot, *reference_requested_);
      ImGui::TextColored(kDim, "%s %s: waiting for %s", slot.label, slot.algorithm.c_str(),
                         frame_current ? "the reference of its inputs" : "a frame of these inputs");
      continue;
    }
    ImGui::Text("%s %s, %s: %.1f ms", slot.label, slot.algorithm.c_str(), pattern_text(slot).c_str(),
                e.frame->times.total_ms);
    ImGui::Text("  RMSE %.5f  %.1f dB | edges %.5f  %.1f dB", e.error.whole.rmse, e.error.whole.psnr,
                e.error.edges.rmse, e.error.edges.psnr);
  }
  draw_reference_image();
}

void LabApp::draw_reference_image() {
  // The first view with a measured frame: |frame - reference| per channel in sRGB codes x16
  // (the difference view's formula, view_image.h), rebuilt once per (frame, reference).
  int shown = -1;
  for (size_t i = 0; i < slots_.size() && shown < 0; ++i)
    if (slot_errors_[i].frame) shown = int(i);
  if (shown < 0) return;
  const SlotError& e = slot_errors_[size_t(shown)];
  char label[64];
  std::snprintf(label, sizeof label, "show |%s - reference| x%.0f", slots_[size_t(shown)].label, double(kErrorAmplify));
  ImGui::Checkbox(label, &reference_image_on_);
  if (!reference_image_on_) return;
  if (reference_image_slot_ != shown || reference_image_frame_ != e.frame || reference_image_ref_ != e.reference) {
    Frame ref;
    ref.width = e.reference->color.width;
    ref.height = e.reference->color.height;
    ref.color = e.reference->color;
    ref.ids = e.reference->ids;
    DiffResult d = diff_frames(*e.frame, ref, kErrorAmplify, 2, false);
    if (!d.image.empty()) reference_tex_.upload(d.image);
    reference_image_slot_ = shown;
    reference_image_frame_ = e.frame;
    reference_image_ref_ = e.reference;
  }
  if (!reference_tex_.valid()) return;
  const float w = ImGui::GetContentRegionAvail().x;
  const float h = w * float(reference_tex_.height()) / float(std::max(reference_tex_.width(), 1));
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(reference_tex_.id())), ImVec2(w, h));
}

void LabApp::print_reference_summary() const {
  if (!reference_on_) return;
  if (!reference_) {
    std::printf("renderlab app: error vs reference: no reference%s%s\n", reference_error_.empty() ? "" : ": ",
                reference_error_.c_str());
    return;
  }
  for (size_t i = 0; i < slots_.size(); ++i) {
    const SlotError& e = slot_errors_[i];
    if (!e.frame) continue;
    std::printf("renderlab app: slot %s %s %s vs reference (zbuffer grid 256, %dx%d): RMSE %.6f PSNR %.2f dB, "
                "edges RMSE %.6f PSNR %.2f dB (%llu px), %.2f ms\n",
                slots_[i].label, slots_[i].algorithm.c_str(), pattern_text(slots_[i]).c_str(),
                reference_->color.width, reference_->color.height, e.error.whole.rmse, e.error.whole.psnr,
                e.error.edges.rmse, e.error.edges.psnr, static_cast<unsigned long long>(e.error.edges.pixels),
                e.frame->times.total_ms);
  }
}

}  // namespace rlab::ui
