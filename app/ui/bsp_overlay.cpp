// painter-bsp step-through: splitting-plane outlines and their panel (bsp_overlay.h).
// Source: Fuchs, Kedem and Naylor 1980, "On visible surface generation by a priori tree
// structures" (the walk: far side, node, near side).
#include "bsp_overlay.h"

#include <rlab/painter/plane_outline.h>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rlab::ui {

namespace {

// Outlines are clipped to |x|, |y| <= 4 w in clip space (plane_outline.h): a view shows
// |x|, |y| <= w, so window coordinates stay within 1.5 view sizes of it.
constexpr double kOutlineGuard = 4.0;

const ImVec4 kDim{0.65f, 0.65f, 0.65f, 1.0f};

ImU32 to_u32(Vec3 c, int a = 255) {
  auto b = [](float v) { return int(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return IM_COL32(b(c.x), b(c.y), b(c.z), a);
}

// "0.7071 x + 0.0000 y - 0.7071 z = 0.3536"
std::string plane_text(const painter::Plane& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.4f x %c %.4f y %c %.4f z = %.4f", p.n.x, p.n.y < 0 ? '-' : '+', std::abs(p.n.y),
                p.n.z < 0 ? '-' : '+', std::abs(p.n.z), p.d);
  return buf;
}

}  // namespace

Vec3 depth_color(int depth) {
  // No yellow (the current triangle) and no magenta / pink (cycle 0 of the cycle overlay).
  static const Vec3 kColors[8] = {{0.20f, 0.85f, 1.00f}, {1.00f, 0.55f, 0.10f}, {0.45f, 1.00f, 0.35f},
                                  {0.62f, 0.55f, 1.00f}, {0.95f, 0.95f, 0.95f}, {1.00f, 0.25f, 0.20f},
                                  {0.85f, 0.65f, 0.40f}, {0.10f, 0.55f, 0.45f}};
  return kColors[size_t(std::max(depth - 1, 0)) % 8];
}

painter::PainterPlan set_bsp_plan(BspStepView& view, painter::BspPlan plan, const Camera& camera,
                                  const RenderSettings& settings) {
  view.tree = std::move(plan.tree);
  view.layout = painter::bsp_layout(view.tree);
  view.piece_of_triangle = std::move(plan.piece_of_triangle);
  view.bounds = plan.bounds;
  view.camera = camera;
  view.settings = settings;
  view.for_triangle = -1;
  view.path.clear();
  view.valid = true;
  return std::move(plan.plan);
}

void update_outlines(BspStepView& view, uint32_t screen_triangle) {
  if (!view.valid || view.for_triangle == int64_t(screen_triangle)) return;
  view.for_triangle = int64_t(screen_triangle);
  view.path.clear();
  if (screen_triangle >= view.piece_of_triangle.size()) return;
  const int32_t node = view.layout.node_of_piece[view.piece_of_triangle[screen_triangle]];
  const std::vector<int32_t> nodes = painter::bsp_path(view.layout, node);
  for (size_t i = 0; i < nodes.size(); ++i) {
    const painter::BspNode& n = view.tree.nodes[size_t(nodes[i])];
    PlaneOutline o;
    o.node = nodes[i];
    o.depth = view.layout.depth[size_t(o.node)];
    // The walk's test (bsp.cpp, back_to_front): distance >= 0 counts as in front.
    o.eye_in_front = n.plane.distance(view.camera.position) >= 0.0;
    if (i + 1 < nodes.size()) o.piece_side = nodes[i + 1] == n.front ? +1 : -1;
    const std::vector<glm::dvec3> world = painter::plane_box_polygon(n.plane, view.bounds);
    o.window = painter::to_window(painter::clip_to_near(world, view.camera, view.settings, kOutlineGuard),
                                  view.settings);
    view.path.push_back(std::move(o));
  }
}

void draw_plane_outlines(const BspStepView& view, ImDrawList* dl, float ox, float oy, float z) {
  if (!view.valid || view.path.empty()) return;
  auto screen = [&](const PlaneOutline& o) {
    std::vector<ImVec2> pts(o.window.size());
    for (size_t j = 0; j < pts.size(); ++j) pts[j] = ImVec2(ox + o.window[j].x * z, oy + o.window[j].y * z);
    return pts;
  };
  // Only over the image: a plane's outline reaches past it (to the guard band).
  dl->PushClipRect(ImVec2(ox, oy), ImVec2(ox + float(view.settings.width) * z, oy + float(view.settings.height) * z),
                   true);
  // The current node's faint fill first, so that every outline stays its own colour.
  const PlaneOutline& x = view.path.back();
  if (x.window.size() >= 3) {
    const std::vector<ImVec2> pts = screen(x);
    dl->AddConvexPolyFilled(pts.data(), int(pts.size()), to_u32(depth_color(x.depth), 45));
  }
  const size_t first = view.ancestors ? 0 : view.path.size() - 1;
  for (size_t i = first; i < view.path.size(); ++i) {
    const PlaneOutline& o = view.path[i];
    if (o.window.size() < 3) continue;
    const std::vector<ImVec2> pts = screen(o);
    const bool current = i + 1 == view.path.size();
    const ImU32 colour = to_u32(depth_color(o.depth));
    dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(0, 0, 0, 200), ImDrawFlags_Closed, current ? 5.0f : 3.5f);
    dl->AddPolyline(pts.data(), int(pts.size()), colour, ImDrawFlags_Closed, current ? 3.0f : 1.5f);
  }
  dl->PopClipRect();
}

void draw_plane_legend(const BspStepView& view, ImDrawList* dl, float px, float py, float ph) {
  if (!view.valid || view.path.empty()) return;
  std::vector<std::string> lines;
  // At most kLegendLines planes, the deepest (nearest the piece); a deep tree's full path
  // (the bunny's is ~175 nodes) is in the panel.
  constexpr size_t kLegendLines = 8;
  const size_t shown_from = view.ancestors ? 0 : view.path.size() - 1;
  const size_t first = std::max(shown_from, view.path.size() > kLegendLines ? view.path.size() - kLegendLines : 0);
  if (first > shown_from) lines.push_back("... " + std::to_string(first - shown_from) + " planes above (the panel lists them)");
  for (size_t i = first; i < view.path.size(); ++i) {
    const PlaneOutline& o = view.path[i];
    char buf[160];
    if (o.piece_side == 0)
      std::snprintf(buf, sizeof buf, "depth %d node %d: the piece's plane, eye %s%s", o.depth, o.node,
                    o.eye_in_front ? "in front" : "behind", o.window.empty() ? " (not in view)" : "");
    else
      std::snprintf(buf, sizeof buf, "depth %d node %d: eye %s, piece %s -> drawn %s node %d's own%s", o.depth,
                    o.node, o.eye_in_front ? "in front" : "behind", o.piece_side > 0 ? "in front" : "behind",
                    (o.piece_side > 0) == o.eye_in_front ? "after" : "before", o.node,
                    o.window.empty() ? " (not in view)" : "");
    lines.push_back(buf);
  }
  const float lh = ImGui::GetTextLineHeight() + 2.0f, sw = 12.0f;
  float w = 0;
  for (const std::string& l : lines) w = std::max(w, ImGui::CalcTextSize(l.c_str()).x);
  const ImVec2 b0(px + 4.0f, py + ph - 6.0f - lh * float(lines.size()));
  dl->AddRectFilled(ImVec2(b0.x, b0.y - 4.0f), ImVec2(b0.x + sw + 16.0f + w, py + ph - 4.0f), IM_COL32(0, 0, 0, 180));
  const size_t skipped = first > shown_from ? 1 : 0;  // the "... above" line has no swatch
  for (size_t i = 0; i < lines.size(); ++i) {
    const ImVec2 at(b0.x + 6.0f, b0.y + lh * float(i));
    if (i < skipped) {
      dl->AddText(ImVec2(at.x + sw + 6.0f, at.y), IM_COL32(165, 165, 165, 255), lines[i].c_str());
      continue;
    }
    const PlaneOutline& o = view.path[first + i - skipped];
    const float th = o.piece_side == 0 ? 3.0f : 1.5f;
    dl->AddLine(ImVec2(at.x, at.y + lh * 0.5f), ImVec2(at.x + sw, at.y + lh * 0.5f), to_u32(depth_color(o.depth)), th);
    dl->AddText(ImVec2(at.x + sw + 6.0f, at.y), IM_COL32(235, 235, 235, 255), lines[i].c_str());
  }
}

void draw_bsp_step_panel(BspStepView& view) {
  if (!view.valid) return;
  ImGui::Checkbox("outline the ancestors' planes", &view.ancestors);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("on: the planes from the root down to the current piece's node (they decide where it comes "
                      "in the order); off: this node's plane only");
  if (view.path.empty()) {
    ImGui::TextColored(kDim, "step 0: no piece drawn yet");
    return;
  }
  const PlaneOutline& x = view.path.back();
  const painter::BspNode& n = view.tree.nodes[size_t(x.node)];
  auto pieces = [&](int32_t child) { return child >= 0 ? view.layout.subtree_pieces[size_t(child)] : 0u; };
  ImGui::Text("node %d, depth %d of %d; pieces on its plane: %u", x.node, x.depth, view.tree.depth, n.count);
  ImGui::Text("plane %s", plane_text(n.plane).c_str());
  ImGui::Text("subtrees: %u pieces in front, %u behind", pieces(n.front), pieces(n.back));
  ImGui::Text("eye %s the plane (distance %.4g)", x.eye_in_front ? "in front of" : "behind",
              n.plane.distance(view.camera.position));
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(kDim, "so the walk draws the %s subtree, this node, then the %s subtree",
                     x.eye_in_front ? "back" : "front", x.eye_in_front ? "front" : "back");
  if (x.window.empty()) ImGui::TextColored(kDim, "(its plane is not in view)");
  ImGui::PopTextWrapPos();

  // Legend: one row per depth on the path (one node per depth), root first.
  if (!ImGui::BeginTable("bsp_path", 5, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("depth");
  ImGui::TableSetupColumn("node");
  ImGui::TableSetupColumn("eye");
  ImGui::TableSetupColumn("piece");
  ImGui::TableSetupColumn("drawn");
  ImGui::TableHeadersRow();
  for (const PlaneOutline& o : view.path) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const Vec3 c = depth_color(o.depth);
    ImGui::ColorButton("##dc", ImVec4(c.x, c.y, c.z, 1.0f), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    ImGui::Text("%d", o.depth);
    ImGui::TableNextColumn();
    ImGui::Text("%d", o.node);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", plane_text(view.tree.nodes[size_t(o.node)].plane).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(o.eye_in_front ? "front" : "behind");
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(o.piece_side == 0 ? "on it" : o.piece_side > 0 ? "front" : "behind");
    ImGui::TableNextColumn();
    if (o.piece_side != 0) {
      const bool after = (o.piece_side > 0) == o.eye_in_front;
      ImGui::TextUnformatted(after ? "after" : "before");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the piece is on the %s side of node %d's plane: drawn %s that node's own pieces",
                          after ? "eye's" : "far", o.node, after ? "after" : "before");
    }
  }
  ImGui::EndTable();
  if (view.tree.depth > 8) ImGui::TextColored(kDim, "colours repeat every 8 depths");
}

}  // namespace rlab::ui
