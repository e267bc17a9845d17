#include "photosphere_panel.h"

#include "ui_style.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <rlab/panorama/moviesphere.h>

#include <algorithm>
#include <cstdio>

namespace rlab::ui {

void PhotospherePanel::show_beside_scene() {
  state_.slots[0].algorithm = "zbuffer";
  state_.slots[1].algorithm = kPhotosphereAlgorithm;
  views_.set_panels(Layout::grid, {ViewKind::a_color, ViewKind::b_color, ViewKind::diff, ViewKind::a_depth});
}

void PhotospherePanel::advance(float dt) {
  PhotosphereSource& source = state_.photosphere;
  if (!playing_ || source.movie_frames <= 0) return;
  movie_time_ += std::min(dt, 0.25f);
  const int frame = int(movie_time_ * source.movie_fps) % source.movie_frames;
  if (frame == source.movie_frame) return;
  source.movie_frame = frame;
  show_scene_at(frame);
}

void PhotospherePanel::show_scene_at(int frame) {
  if (state_.scene_name != "showcase") return;
  static const Expected<pano::AnimatedScene> animated = pano::animated_scene("showcase");
  if (!animated.ok()) return;
  state_.scene = std::make_shared<const Scene>((*animated)(double(frame) / state_.photosphere.movie_fps));
  state_.world = std::make_shared<const WorldGeometry>(flatten(*state_.scene));
  ++state_.scene_version;
}

void PhotospherePanel::start_movie(pano::MovieMethod method) {
  PhotosphereSource& source = state_.photosphere;
  method_box_ = int(method);
  source.file.clear();
  source.eye = state_.camera.position;
  source.movie_frames = movie_frames_box_;
  source.movie_method = method;
  source.movie_frame = 0;
  movie_time_ = 0.0;
  playing_ = true;
  ++source.version;
  show_scene_at(0);
}

// The moviesphere: the animated showcase captured frame by frame (a rig at once, or one
// camera turned over time, which tears what moves), played at its frame rate.
void PhotospherePanel::draw_movie() {
  PhotosphereSource& source = state_.photosphere;
  ImGui::Separator();
  ImGui::TextUnformatted("Moviesphere");
  ImGui::SetNextItemWidth(120.0f);
  ImGui::InputInt("frames", &movie_frames_box_);
  movie_frames_box_ = std::clamp(movie_frames_box_, 1, 240);
  static const char* kMethods[] = {"ray cast (truth)", "rig of 6 at once", "one camera turned"};
  ImGui::SetNextItemWidth(160.0f);
  ImGui::Combo("method", &method_box_, kMethods, 3);
  if (ImGui::Button("Capture the moviesphere")) start_movie(pano::MovieMethod(method_box_));
  if (source.movie_frames > 0) {
    ImGui::SameLine();
    if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
    ImGui::SameLine();
    if (ImGui::Button("Still")) {
      source.movie_frames = 0;
      playing_ = false;
      ++source.version;
    }
    ImGui::Text("frame %d of %d at %.0f fps (%s)", source.movie_frame + 1, source.movie_frames, source.movie_fps,
                kMethods[int(source.movie_method)]);
    if (state_.scene_name != "showcase")
      ImGui::TextColored(kDimColor, "view A stays still: only the showcase is animated");
  }
}

void PhotospherePanel::draw_section() {
  if (!ImGui::CollapsingHeader("Photosphere")) return;
  PhotosphereSource& source = state_.photosphere;
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(kDimColor, "The scene rendered once in every direction from one point, then only "
                                "re-sampled as the view turns. Orbit to turn; walk with the arrow keys and "
                                "Page Up / Down: the further the eye moves from the capture point, the "
                                "larger the parallax error.");
  ImGui::PopTextWrapPos();
  if (ImGui::Button("Show beside the scene")) show_beside_scene();
  ImGui::SameLine();
  if (ImGui::Button("... reprojected with depth")) {
    show_beside_scene();
    state_.slots[1].algorithm = kPhotosphereDepthAlgorithm;
  }
  if (source.file.empty())
    ImGui::Text("source: the scene captured at (%.2f, %.2f, %.2f)", source.eye.x, source.eye.y, source.eye.z);
  else
    ImGui::Text("source: %s", source.file.c_str());
  if (ImGui::Button("Capture at the camera")) {
    source.file.clear();
    source.eye = state_.camera.position;
    ++source.version;
  }
  static constexpr int kHeights[] = {256, 512, 1024, 2048, 4096};
  if (ImGui::BeginCombo("capture height", std::to_string(source.height).c_str())) {
    for (int h : kHeights)
      if (ImGui::Selectable(std::to_string(h).c_str(), h == source.height) && h != source.height) {
        source.height = h;
        if (source.file.empty()) ++source.version;
      }
    ImGui::EndCombo();
  }
  draw_movie();
  ImGui::InputText("panorama file", &path_box_);
  ImGui::SameLine();
  if (ImGui::Button("Load") && !path_box_.empty()) {
    source.file = path_box_;
    ++source.version;
  }
  // What it costs: the lookup against the other view's render.
  for (const Slot& slot : state_.slots) {
    if (slot.algorithm != kPhotosphereAlgorithm && slot.algorithm != kPhotosphereDepthAlgorithm) continue;
    if (!slot.error.empty()) {
      ImGui::TextColored(kErrorColor, "%s", slot.error.c_str());
      continue;
    }
    if (!slot.frame) continue;
    const Frame& f = *slot.frame;
    const Slot& other = state_.slots[&slot == &state_.slots[0] ? 1 : 0];
    ImGui::Text("view %s re-samples in %.2f ms", slot.label, f.times.total_ms);
    if (other.frame && other.algorithm != kPhotosphereAlgorithm && other.algorithm != kPhotosphereDepthAlgorithm)
      ImGui::Text("view %s renders in %.2f ms (%.1fx)", other.label, other.frame->times.total_ms,
                  other.frame->times.total_ms / std::max(1e-3, f.times.total_ms));
    auto extra = [&](const char* key) { auto it = f.extra.find(key); return it == f.extra.end() ? 0.0 : it->second; };
    ImGui::Text("capture: %.0f ms, %dx%d", extra("capture_ms"), 2 * int(extra("panorama_height")), int(extra("panorama_height")));
    ImGui::Text("parallax: the eye is %.3f from the capture point", extra("parallax"));
    if (f.extra.count("holes"))
      ImGui::Text("reprojected with depth: %.0f holes (disocclusions), %.1f iterations a pixel", extra("holes"), extra("iterations"));
  }
}

}  // namespace rlab::ui
