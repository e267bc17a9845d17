// The LOD section of the controls column (issue 15): levels of detail for view A while view B
// renders the full scene, and their difference. Off / one level for all (a ratio slider) /
// auto by projected pixel error / within a frame budget (cli/lod_render.h, core lod.h).
// The chains are built on the first use per scene, on the UI thread (lod-field: seconds);
// the selection runs on every camera change, its time shown apart from the frame's.
#pragma once

#include "app_state.h"
#include "views_panel.h"

#include <cli/lod_render.h>

#include <memory>
#include <optional>

namespace rlab::ui {

class LodPanel {
 public:
  LodPanel(AppState& state, ViewsPanel& views) : state_(state), views_(views) {}
  void draw_section();
  // --lod auto|N / --frame-budget: the mode, and A simplified, B full, |A - B|.
  void launch(const cli::LodMode& mode);
  // Before the renders are scheduled: re-selects when the camera, scene or mode changed.
  void update();
  // The scene slot i renders: A the selected levels when LOD is on, else the scene.
  std::shared_ptr<const Scene> scene_for(int slot) const;
  std::shared_ptr<const WorldGeometry> world_for(int slot) const;
  uint64_t version() const { return version_; }
  const cli::LodMode& mode() const { return mode_; }

 private:
  void show_beside_full();
  AppState& state_;
  ViewsPanel& views_;
  cli::LodMode mode_;
  std::optional<cli::LodRenderer> renderer_;
  uint64_t built_for_ = 0;  // scene_version the chains belong to
  bool has_cost_ = false;
  std::string error_;
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const WorldGeometry> world_;
  Camera selected_camera_;
  cli::LodMode selected_mode_;
  uint64_t selected_scene_ = 0;
  uint64_t version_ = 0;  // bumped when scene_ changes (a new render input)
};

}  // namespace rlab::ui
