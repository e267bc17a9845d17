// The sample view of the pixel inspector (sample_view.h): the inspected pixel magnified,
// the triangles that reach into it, the current pattern's sample positions coloured by what
// each sees, the pixel centre, the resolved colour next to the frame's, and the coverage
// count per triangle. Drawn with the window's draw list (ImDrawList).
//
// Square mapping: window position (x + u, y + v), u, v in [0, 1], is drawn at
// p0 + (u, v) S with S the square's side in screen pixels; the sample at offset o is at
// p0 + (0.5 + o) S, the pixel centre at p0 + 0.5 S.
#include "lab_app.h"

#include <imgui.h>

#include <rlab/base/render.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rlab::ui {

namespace {

const ImVec4 kDim{0.65f, 0.65f, 0.65f, 1.0f};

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

}  // namespace

const Slot* LabApp::sample_view_slot() const {
  // The first CPU view with a frame: the GPU reference has no supersampling.
  for (const Slot& s : slots_)
    if (!s.is_gpu() && s.frame && s.job.world && s.job.scene) return &s;
  return nullptr;
}

bool LabApp::sample_view_settled() const {
  const Slot* slot = sample_view_slot();
  return !pin_valid_ || !slot || (sample_tracer_ && sample_tracer_->world() == slot->job.world.get());
}

void LabApp::draw_sample_view(int x, int y) {
  const Slot* slot = sample_view_slot();
  if (!slot) {
    ImGui::TextColored(kDim, "sample view: needs a CPU view with a frame");
    return;
  }
  const Frame& frame = *slot->frame;
  const RenderSettings& settings = slot->job.settings;

  // The tracer's BVH: built once per scene, on a thread of its own (131k triangles of
  // `dense` would stall the UI for a moment).
  const WorldGeometry* world_now = slot->job.world.get();
  if (!sample_tracer_ || sample_tracer_->world() != world_now) {
    if (sample_tracer_build_.valid()) {  // never replaced while it runs (that would block)
      if (sample_tracer_build_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        ImGui::TextColored(kDim, "sample view: building the scene's BVH...");
        return;
      }
      std::unique_ptr<SampleTracer> built = sample_tracer_build_.get();
      if (built->world() == world_now) {
        sampler_.reset();  // it refers to the old tracer
        sample_tracer_ = std::move(built);
        samples_.reset();
      }
    }
    if (!sample_tracer_ || sample_tracer_->world() != world_now) {
      sample_tracer_build_ = std::async(std::launch::async, [w = slot->job.world] { return std::make_unique<SampleTracer>(w); });
      ImGui::TextColored(kDim, "sample view: building the scene's BVH...");
      return;
    }
  }
  if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return;
  // Trace the pixel's samples when the pixel or the frame changes.
  if (!sampler_ || samples_source_ != slot->frame) {
    sampler_ = std::make_unique<FrameSampler>(*sample_tracer_, slot->job.scene, slot->camera(), settings);
    samples_source_ = slot->frame;
    samples_.reset();
  }
  if (!samples_ || samples_->x != x || samples_->y != y) samples_ = sampler_->pixel(x, y);
  const PixelSamples& ps = *samples_;
  const int n = int(ps.samples.size());

  ImGui::Text("%s samples: %s, %d per pixel", slot->label,
              settings.aa == AntiAliasing::none ? "no AA (the centre)" : to_string(settings.aa), n);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float side = 150.0f * ui_scale_;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 p1(p0.x + side, p0.y + side);
  ImGui::Dummy(ImVec2(side, side));
  auto at = [&](Vec2 uv) { return ImVec2(p0.x + uv.x * side, p0.y + uv.y * side); };

  // 1. The pixel: dark, the n x n cells of grid and jittered patterns.
  dl->AddRectFilled(p0, p1, IM_COL32(28, 28, 32, 255));
  dl->PushClipRect(p0, p1, true);
  if (settings.aa == AntiAliasing::grid || settings.aa == AntiAliasing::jittered ||
      (settings.aa == AntiAliasing::msaa && n != 4)) {
    const int cells = int(std::lround(std::sqrt(double(n))));
    for (int i = 1; i < cells; ++i) {
      const float t = float(i) / float(cells);
      dl->AddLine(at({t, 0}), at({t, 1}), IM_COL32(70, 70, 78, 255));
      dl->AddLine(at({0, t}), at({1, t}), IM_COL32(70, 70, 78, 255));
    }
  }

  // 2. The triangles near the pixel (those its samples see, filled, and those the frame
  //    shows in the 3 x 3 neighbourhood, outlined), projected with the frame's camera to
  //    window coordinates relative to the pixel's corner, in their id colours.
  const Camera cam = slot->camera();
  const Mat4 vp = projection_matrix(cam, float(frame.width) / float(frame.height), DepthConvention::standard) *
                  view_matrix(cam);
  const WorldGeometry& world = *slot->job.world;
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
      corner[k] = at(win - Vec2(float(x), float(y)));
    }
    if (!in_front) continue;
    if (seen) dl->AddTriangleFilled(corner[0], corner[1], corner[2], id_u32(id, 45));
    dl->AddTriangle(corner[0], corner[1], corner[2], id_u32(id, seen ? 220 : 150), seen ? 2.0f : 1.0f);
  }

  // 3. The pixel centre (+); with msaa the one shading point (a diamond).
  const ImVec2 centre = at({0.5f, 0.5f});
  const float arm = 6.0f * ui_scale_;
  if (ps.shaded_once) {
    dl->AddQuadFilled(ImVec2(centre.x, centre.y - arm), ImVec2(centre.x + arm, centre.y),
                      ImVec2(centre.x, centre.y + arm), ImVec2(centre.x - arm, centre.y), IM_COL32(255, 220, 0, 230));
  } else {
    dl->AddLine(ImVec2(centre.x - arm, centre.y), ImVec2(centre.x + arm, centre.y), IM_COL32(255, 220, 0, 230), 1.5f);
    dl->AddLine(ImVec2(centre.x, centre.y - arm), ImVec2(centre.x, centre.y + arm), IM_COL32(255, 220, 0, 230), 1.5f);
  }

  // 4. The samples: filled with the colour each contributes, ringed in its id colour;
  //    background samples hollow.
  const float radius = std::clamp(side / (5.0f * std::sqrt(float(std::max(n, 1)))), 2.5f, 9.0f * ui_scale_);
  for (const SampleHit& s : ps.samples) {
    const ImVec2 q = at(Vec2(0.5f) + s.offset);
    dl->AddCircleFilled(q, radius, srgb_u32(s.color));
    dl->AddCircle(q, radius + 1.0f, id_u32(s.triangle), 0, s.triangle == kBackgroundId ? 1.0f : 2.0f);
  }
  dl->PopClipRect();
  dl->AddRect(p0, p1, IM_COL32(200, 200, 200, 255));

  // 5. Beside it: the resolve (mean of the sample colours) and the frame's pixel.
  const Vec3 in_frame = frame.color.empty() ? Vec3(0.0f) : frame.color.at(x, y);
  const float sw = 40.0f * ui_scale_, gap = 10.0f * ui_scale_;
  const ImVec2 r0(p1.x + gap, p0.y), f0(p1.x + gap, p0.y + sw + 2.5f * ImGui::GetTextLineHeight());
  dl->AddRectFilled(r0, ImVec2(r0.x + sw, r0.y + sw), srgb_u32(ps.resolved));
  dl->AddRect(r0, ImVec2(r0.x + sw, r0.y + sw), IM_COL32(200, 200, 200, 255));
  dl->AddText(ImVec2(r0.x, r0.y + sw + 2), IM_COL32(220, 220, 220, 255), "resolved");
  dl->AddRectFilled(f0, ImVec2(f0.x + sw, f0.y + sw), srgb_u32(in_frame));
  dl->AddRect(f0, ImVec2(f0.x + sw, f0.y + sw), IM_COL32(200, 200, 200, 255));
  dl->AddText(ImVec2(f0.x, f0.y + sw + 2), IM_COL32(220, 220, 220, 255), "in the frame");

  // 6. The coverage count per id: the staircase in numbers.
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
  ImGui::TextColored(kDim, "resolved %.4f %.4f %.4f   frame %.4f %.4f %.4f", ps.resolved.x, ps.resolved.y,
                     ps.resolved.z, in_frame.x, in_frame.y, in_frame.z);
  ImGui::PushTextWrapPos(0.0f);
  int code_diff = 0;  // largest sRGB code difference between the resolve and the frame
  for (int c = 0; c < 3; ++c)
    code_diff = std::max(code_diff, std::abs(int(encode_srgb8(ps.resolved[c])) - int(encode_srgb8(in_frame[c]))));
  if (code_diff > 1)
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f),
                       "the frame differs by %d/255: these samples are ray cast (nearest surface, "
                       "perspective-correct); %s drew this pixel otherwise (a painter's order, depth precision, affine "
                       "interpolation, a ray leak or snapping)",
                       code_diff, slot->algorithm.c_str());
  if (ps.shaded_once)
    ImGui::TextColored(kDim, "msaa: coverage and depth per sample; each triangle shaded once, at the "
                             "pixel centre (diamond), its colour copied to the samples it covers");
  else if (settings.aa != AntiAliasing::none)
    ImGui::TextColored(kDim, "supersampling: every sample shaded where it lands");
  ImGui::PopTextWrapPos();
}

}  // namespace rlab::ui
