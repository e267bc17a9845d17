#include "ray_inspector.h"

#include "ui_style.h"

#include <imgui.h>

#include <string>
#include <vector>

namespace rlab::ui {

namespace {

// "N what tested" and the first 24 of them.
void tested_list(const char* what, const std::vector<uint32_t>& v) {
  std::string s;
  for (size_t j = 0; j < v.size() && j < 24; ++j) {
    if (j) s += ' ';
    s += std::to_string(v[j]);
  }
  if (v.size() > 24) s += " ...";
  ImGui::Text("%zu %s tested", v.size(), what);
  if (!v.empty()) ImGui::TextWrapped("  %s", s.c_str());
}

}  // namespace

void RayInspector::draw(int x, int y) {
  for (int i = 0; i < 2; ++i) {
    const Slot& s = state_.slots[size_t(i)];
    if (!is_raycast(s.algorithm) || !s.frame || !s.job.scene) continue;
    Trace& tr = traces_[size_t(i)];
    ImGui::Separator();
    ImGui::Text("%s ray: %s", s.label, s.algorithm.c_str());
    if (!state_.pick.pin_valid) {
      ImGui::TextColored(kDimColor, "click a pixel to trace its ray");
      continue;
    }
    if (tr.source != s.frame || tr.x != x || tr.y != y) {
      tr.source = s.frame;
      tr.x = x;
      tr.y = y;
      tr.trace.reset();
      tr.error.clear();
      auto t = rc::trace_pixel(*s.job.scene, s.job.camera, s.job.settings, x, y);
      if (t) tr.trace = std::move(*t);
      else tr.error = t.error();
    }
    if (!tr.trace) {
      ImGui::TextColored(kErrorColor, "%s", tr.error.c_str());
      continue;
    }
    draw_trace(s, *tr.trace);
  }
}

void RayInspector::draw_trace(const Slot& s, const rc::PixelTrace& t) {
  ImGui::TextColored(kDimColor, "o (%.3f %.3f %.3f) d (%.4f %.4f %.4f)", t.ray.origin.x, t.ray.origin.y,
                     t.ray.origin.z, t.ray.direction.x, t.ray.direction.y, t.ray.direction.z);
  if (t.hit.valid()) {
    ImGui::Text("hit triangle %u  t = %.7g", t.hit.triangle, double(t.hit.t));
    ImGui::Text("bary (%.4f, %.4f, %.4f)  d = %.7g", 1.0 - double(t.hit.b1) - double(t.hit.b2), double(t.hit.b1),
                double(t.hit.b2), double(t.depth));
    ImGui::TextColored(kDimColor, "at (%.4f %.4f %.4f)", t.position.x, t.position.y, t.position.z);
    if (!t.light_visible.empty()) {
      std::string lv;
      for (size_t l = 0; l < t.light_visible.size(); ++l) {
        lv += 'L';
        lv += std::to_string(l);
        lv += t.light_visible[l] ? " lit  " : " shadow  ";
      }
      ImGui::TextColored(kDimColor, "lights: %s", lv.c_str());
    }
  } else {
    ImGui::Text("miss (background)");
  }
  if (s.algorithm != "raycast") tested_list("nodes", t.record.nodes);
  tested_list("triangles", t.record.triangles);
  ImGui::TextColored(kDimColor, "(primary ray only; the frame's tests/nodes maps add shadow rays)");
}

}  // namespace rlab::ui
