// The error against the reference in the anti-aliasing controls (reference_error.h has the
// reference and the measure, no ImGui): the z-buffer at 16 x 16 grid samples renders on
// its own worker thread (never on the UI thread), the last few are cached by their inputs,
// and each view's frame is measured against the reference of its own inputs once per
// (frame, reference) pair.
#pragma once

#include "app_state.h"
#include "gl_texture.h"
#include "reference_error.h"

#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace rlab::ui {

class ReferencePanel {
 public:
  // on: --error-vs-reference.
  ReferencePanel(const AppState& state, bool on) : state_(state), on_(on) {}
  // Once per UI frame: submit the reference of the current inputs, collect it, measure.
  void update();
  // Off, or the shown reference is of the current inputs (or failed).
  bool current() const;
  void draw();                      // the checkbox, the progress, the errors and the thumbnail
  void print_summary() const;       // the summary lines of a scripted run

 private:
  struct SlotError {
    std::shared_ptr<const Frame> frame;
    std::shared_ptr<const ReferenceFrame> reference;
    FrameError error;
  };
  void submit();
  void collect();
  void measure();
  void draw_image();

  const AppState& state_;
  bool on_ = false;
  std::unique_ptr<ReferenceWorker> worker_;
  std::optional<ReferenceJob> requested_;  // the inputs last submitted
  ReferenceJob job_;                       // the inputs of reference_
  std::shared_ptr<const ReferenceFrame> reference_;
  std::deque<std::pair<ReferenceJob, std::shared_ptr<const ReferenceFrame>>> cache_;
  std::string error_;
  std::array<SlotError, 2> slot_errors_;
  bool image_on_ = true;  // the thumbnail of |frame - reference| x16
  int image_slot_ = -1;
  std::shared_ptr<const Frame> image_frame_;
  std::shared_ptr<const ReferenceFrame> image_ref_;
  GlTexture tex_;
};

}  // namespace rlab::ui
