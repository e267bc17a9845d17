// The controls column: scene, algorithms and render settings, materials, lights, and the
// sections of the panels that live here (algorithm tools, the error against the reference,
// the views' options, export). Every widget writes straight into the shared state
// (RenderSettings, the camera, the scene's lights, a slot's algorithm); the frame loop
// sees the difference and starts new renders.
#pragma once

#include "algorithm_tools.h"
#include "app_state.h"
#include "latency_panel.h"
#include "lod_panel.h"
#include "photosphere_panel.h"
#include "reference_panel.h"
#include "views_panel.h"
#include "window_export.h"

#include <string>

namespace rlab::ui {

class SpeedChartPanel;

class ControlsPanel {
 public:
  ControlsPanel(AppState& state, AlgorithmTools& tools, ReferencePanel& reference, ViewsPanel& views,
                PhotospherePanel& photosphere, LatencyPanel& latency, LodPanel& lod, WindowExport& exporter)
      : state_(state), tools_(tools), reference_(reference), views_(views), photosphere_(photosphere),
        latency_(latency), lod_(lod), export_(exporter) {}
  void draw();
  void focus_path_box() { focus_path_box_ = true; }  // Ctrl+O
  void open_dropped(const std::string& path);        // a file dropped onto the window
  void set_speed_chart(SpeedChartPanel* chart) { speed_chart_ = chart; }  // its button, under the AA options

 private:
  void draw_scene_section();
  void draw_scene_picker();
  void draw_camera_controls();
  void draw_render_section();
  void draw_algorithm_pickers();
  void draw_pipeline_options();
  void draw_antialiasing_options();
  void draw_other_options();  // textures, ray casting, painter sort
  void draw_near_far();
  void draw_resolution();
  void draw_material_section();
  void draw_lights_section();
  bool draw_light(Light& light, bool* remove);  // true when it changed
  bool draw_add_lights();
  void draw_export_section();
  void draw_help_section();

  AppState& state_;
  AlgorithmTools& tools_;
  ReferencePanel& reference_;
  ViewsPanel& views_;
  PhotospherePanel& photosphere_;
  LatencyPanel& latency_;
  LodPanel& lod_;
  WindowExport& export_;
  std::string path_box_;
  bool focus_path_box_ = false;
  SpeedChartPanel* speed_chart_ = nullptr;
};

}  // namespace rlab::ui
