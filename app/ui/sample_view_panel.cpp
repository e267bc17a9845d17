// Square mapping: window position (x + u, y + v), u, v in [0, 1], is drawn at
// p0 + (u, v) S with S the square's side in screen pixels; the sample at offset o is at
// p0 + (0.5 + o) S, the pixel centre at p0 + 0.5 S.
#include "sample_view_panel.h"

#include "map_view.h"
#include "ui_style.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

namespace rlab::ui {

namespace {

ImU32 srgb_u32(Vec3 linear, int alpha = 255) {
  return IM_COL32(encode_srgb8(linear.x), encode_srgb8(linear.y), encode_srgb8(linear.z), alpha);
}

ImU32 plain_u32(Vec3 c, int alpha = 255) {
  auto b = [](float v) { return int(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return IM_COL32(b(c.x), b(c.y), b(c.z), alpha);
}

// The id colour of a triangle in the sample view (the cycle colours: distinct hues).
ImU32 id_u32(uint32_t id, int alpha = 255) {
  return id == kBackgroundId ? IM_COL32(150, 150, 150, alpha) : plain_u32(cycle_color(id), alpha);
}

// The magnified pixel on screen.
struct Square {
  ImDrawList* dl;
  ImVec2 p0, p1;
  float side;
  ImVec2 at(Vec2 uv) const { return ImVec2(p0.x + uv.x * side, p0.y + uv.y * side); }
};

// The n x n cells of grid and jittered patterns (and of msaa other than 4x).
void draw_cells(const Square& sq, AntiAliasing aa, int n) {
  if (!(aa == AntiAliasing::grid || aa == AntiAliasing::jittered || (aa == AntiAliasing::msaa && n != 4))) return;
  const int cells = int(std::lround(std::sqrt(double(n))));
  for (int i = 1; i < cells; ++i) {
    const float t = float(i) / float(cells);
    sq.dl->AddLine(sq.at({t, 0}), sq.at({t, 1}), IM_COL32(70, 70, 78, 255));
    sq.dl->AddLine(sq.at({0, t}), sq.at({1, t}), IM_COL32(70, 70, 78, 255));
  }
}

// The triangles near the pixel (those its samples see, filled, and those the frame shows
// in the 3 x 3 neighbourhood, outlined), projected with the frame's camera to window
// coordinates relative to the pixel's corner, in their id colours.
void draw_near_triangles(const Square& sq, const Slot& slot, const PixelSamples& ps, int x, int y) {
  const Frame& frame = *slot.frame;
  const Camera cam = slot.camera();
  const Mat4 vp = projection_matrix(cam, float(frame.width) / float(frame.height), DepthConvention::standard) *
                  view_matrix(cam);
  const WorldGeometry& world = *slot.job.world;
  std::vector<std::pair<uint32_t, bool>> near;  // (triangle, seen by a sample)
  for (const TriangleCoverage& c : ps.coverage) near.push_back({c.triangle, true});
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= frame.width || ny >= frame.height || frame.ids.empty()) continue;
      const uint32_t id = frame.ids.at(nx, ny);
      if (std::none_of(near.begin(), near.end(), [&](auto& p) { return p.first == id; })) near.push_back({id, false});
    }
  for (const auto& [id, seen] : near) {
    if (id == kBackgroundId || id >= world.triangles.size()) continue;
    const glm::uvec3 t = world.triangles[id];
    ImVec2 corner[3];
    bool in_front = true;
    for (int k = 0; k < 3; ++k) {
      const Vec4 clip = vp * Vec4(world.positions[t[k]], 1.0f);
      if (!(clip.w > cam.near_plane * 0.5f)) in_front = false;  // behind the eye: no 2D picture
      const Vec2 win = ndc_to_window(Vec2(clip) / clip.w, frame.width, frame.height);
      corner[k] = sq.at(win - Vec2(float(x), float(y)));
    }
    if (!in_front) continue;
    if (seen) sq.dl->AddTriangleFilled(corner[0], corner[1], corner[2], id_u32(id, 45));
    sq.dl->AddTriangle(corner[0], corner[1], corner[2], id_u32(id, seen ? 220 : 150), seen ? 2.0f : 1.0f);
  }
}

// The pixel centre (+); with msaa the one shading point (a diamond).
void draw_centre(const Square& sq, bool shaded_once, float ui_scale) {
  const ImVec2 c = sq.at({0.5f, 0.5f});
  const float arm = 6.0f * ui_scale;
  if (shaded_once) {
    sq.dl->AddQuadFilled(ImVec2(c.x, c.y - arm), ImVec2(c.x + arm, c.y), ImVec2(c.x, c.y + arm),
                         ImVec2(c.x - arm, c.y), IM_COL32(255, 220, 0, 230));
  } else {
    sq.dl->AddLine(ImVec2(c.x - arm, c.y), ImVec2(c.x + arm, c.y), IM_COL32(255, 220, 0, 230), 1.5f);
    sq.dl->AddLine(ImVec2(c.x, c.y - arm), ImVec2(c.x, c.y + arm), IM_COL32(255, 220, 0, 230), 1.5f);
  }
}

// The samples: filled with the colour each contributes, ringed in its id colour;
// background samples hollow.
void draw_samples(const Square& sq, const PixelSamples& ps, float ui_scale) {
  const int n = int(ps.samples.size());
  const float radius = std::clamp(sq.side / (5.0f * std::sqrt(float(std::max(n, 1)))), 2.5f, 9.0f * ui_scale);
  for (const SampleHit& s : ps.samples) {
    const ImVec2 q = sq.at(Vec2(0.5f) + s.offset);
    sq.dl->AddCircleFilled(q, radius, srgb_u32(s.color));
    sq.dl->AddCircle(q, radius + 1.0f, id_u32(s.triangle), 0, s.triangle == kBackgroundId ? 1.0f : 2.0f);
  }
}

// Beside the square: the resolve (mean of the sample colours) and the frame's pixel.
void draw_swatches(const Square& sq, Vec3 resolved, Vec3 in_frame, float ui_scale) {
  const float sw = 40.0f * ui_scale, gap = 10.0f * ui_scale;
  const ImVec2 r0(sq.p1.x + gap, sq.p0.y), f0(sq.p1.x + gap, sq.p0.y + sw + 2.5f * ImGui::GetTextLineHeight());
  sq.dl->AddRectFilled(r0, ImVec2(r0.x + sw, r0.y + sw), srgb_u32(resolved));
  sq.dl->AddRect(r0, ImVec2(r0.x + sw, r0.y + sw), IM_COL32(200, 200, 200, 255));
  sq.dl->AddText(ImVec2(r0.x, r0.y + sw + 2), IM_COL32(220, 220, 220, 255), "resolved");
  sq.dl->AddRectFilled(f0, ImVec2(f0.x + sw, f0.y + sw), srgb_u32(in_frame));
  sq.dl->AddRect(f0, ImVec2(f0.x + sw, f0.y + sw), IM_COL32(200, 200, 200, 255));
  sq.dl->AddText(ImVec2(f0.x, f0.y + sw + 2), IM_COL32(220, 220, 220, 255), "in the frame");
}

// The coverage count per id: the staircase in numbers.
void draw_coverage(ImDrawList* dl, const PixelSamples& ps) {
  const int n = int(ps.samples.size());
  for (const TriangleCoverage& c : ps.coverage) {
    const ImVec2 b = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetTextLineHeight();
    dl->AddCircleFilled(ImVec2(b.x + h * 0.5f, b.y + h * 0.5f), h * 0.35f, id_u32(c.triangle));
    ImGui::Dummy(ImVec2(h, h));
    ImGui::SameLine();
    if (c.triangle == kBackgroundId)
      ImGui::Text("%d of %d samples: background", c.samples, n);
    else
      ImGui::Text("%d of %d samples covered by triangle %u", c.samples, n, c.triangle);
  }
}

// The resolve against the frame in numbers, and what the pattern does.
void draw_notes(const PixelSamples& ps, Vec3 in_frame, AntiAliasing aa, const std::string& algorithm) {
  ImGui::TextColored(kDimColor, "resolved %.4f %.4f %.4f   frame %.4f %.4f %.4f", ps.resolved.x, ps.resolved.y,
                     ps.resolved.z, in_frame.x, in_frame.y, in_frame.z);
  ImGui::PushTextWrapPos(0.0f);
  int code_diff = 0;  // largest sRGB code difference between the resolve and the frame
  for (int c = 0; c < 3; ++c)
    code_diff = std::max(code_diff, std::abs(int(encode_srgb8(ps.resolved[c])) - int(encode_srgb8(in_frame[c]))));
  if (code_diff > 1)
    ImGui::TextColored(kWarningColor,
                       "the frame differs by %d/255: these samples are ray cast (nearest surface, "
                       "perspective-correct); %s drew this pixel otherwise (a painter's order, depth precision, affine "
                       "interpolation, a ray leak or snapping)",
                       code_diff, algorithm.c_str());
  if (ps.shaded_once)
    ImGui::TextColored(kDimColor, "msaa: coverage and depth per sample; each triangle shaded once, at the "
                                  "pixel centre (diamond), its colour copied to the samples it covers");
  else if (aa != AntiAliasing::none)
    ImGui::TextColored(kDimColor, "supersampling: every sample shaded where it lands");
  ImGui::PopTextWrapPos();
}

}  // namespace

const Slot* SampleViewPanel::source_slot() const {
  for (const Slot& s : state_.slots)
    if (!s.is_gpu() && s.frame && s.job.world && s.job.scene) return &s;
  return nullptr;
}

bool SampleViewPanel::settled() const {
  const Slot* slot = source_slot();
  return !state_.pick.pin_valid || !slot || (tracer_ && tracer_->world() == slot->job.world.get());
}

bool SampleViewPanel::tracer_ready(const Slot& slot) {
  // Built once per scene, on a thread of its own (131k triangles of `dense` would stall
  // the UI for a moment).
  const WorldGeometry* world_now = slot.job.world.get();
  if (tracer_ && tracer_->world() == world_now) return true;
  if (tracer_build_.valid()) {  // never replaced while it runs (that would block)
    if (tracer_build_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      ImGui::TextColored(kDimColor, "sample view: building the scene's BVH...");
      return false;
    }
    std::unique_ptr<SampleTracer> built = tracer_build_.get();
    if (built->world() == world_now) {
      sampler_.reset();  // it refers to the old tracer
      tracer_ = std::move(built);
      samples_.reset();
    }
  }
  if (tracer_ && tracer_->world() == world_now) return true;
  tracer_build_ = std::async(std::launch::async, [w = slot.job.world] { return std::make_unique<SampleTracer>(w); });
  ImGui::TextColored(kDimColor, "sample view: building the scene's BVH...");
  return false;
}

void SampleViewPanel::trace(const Slot& slot, int x, int y) {
  if (!sampler_ || samples_source_ != slot.frame) {
    sampler_ = std::make_unique<FrameSampler>(*tracer_, slot.job.scene, slot.camera(), slot.job.settings);
    samples_source_ = slot.frame;
    samples_.reset();
  }
  if (!samples_ || samples_->x != x || samples_->y != y) samples_ = sampler_->pixel(x, y);
}

void SampleViewPanel::draw(int x, int y) {
  const Slot* slot = source_slot();
  if (!slot) {
    ImGui::TextColored(kDimColor, "sample view: needs a CPU view with a frame");
    return;
  }
  const Frame& frame = *slot->frame;
  const RenderSettings& settings = slot->job.settings;
  if (!tracer_ready(*slot)) return;
  if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return;
  // Trace the pixel's samples when the pixel or the frame changes.
  trace(*slot, x, y);
  const PixelSamples& ps = *samples_;

  ImGui::Text("%s samples: %s, %d per pixel", slot->label,
              settings.aa == AntiAliasing::none ? "no AA (the centre)" : to_string(settings.aa),
              int(ps.samples.size()));
  const float side = 150.0f * state_.ui_scale;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const Square sq{ImGui::GetWindowDrawList(), p0, ImVec2(p0.x + side, p0.y + side), side};
  ImGui::Dummy(ImVec2(side, side));

  // Draw the pixel, its cells, the triangles near it, its centre and its samples.
  sq.dl->AddRectFilled(sq.p0, sq.p1, IM_COL32(28, 28, 32, 255));
  sq.dl->PushClipRect(sq.p0, sq.p1, true);
  draw_cells(sq, settings.aa, int(ps.samples.size()));
  draw_near_triangles(sq, *slot, ps, x, y);
  draw_centre(sq, ps.shaded_once, state_.ui_scale);
  draw_samples(sq, ps, state_.ui_scale);
  sq.dl->PopClipRect();
  sq.dl->AddRect(sq.p0, sq.p1, IM_COL32(200, 200, 200, 255));

  // Compare the resolve with the frame, and count the coverage per triangle.
  const Vec3 in_frame = frame.color.empty() ? Vec3(0.0f) : frame.color.at(x, y);
  draw_swatches(sq, ps.resolved, in_frame, state_.ui_scale);
  draw_coverage(sq.dl, ps);
  draw_notes(ps, in_frame, settings.aa, slot->algorithm);
}

}  // namespace rlab::ui
