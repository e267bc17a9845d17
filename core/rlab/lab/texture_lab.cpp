// LAB05's readable path; see texture_lab.h. Lecture 8, "Texture Mapping"; OpenGL 4.6 sec. 8.14;
// Williams 1983.
#include <rlab/lab/texture_lab.h>

#include <rlab/base/camera.h>
#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/shading/shade_cache.h>
#include <rlab/shading/shade_pass.h>

#include <cmath>

namespace rlab::lab {

Vec3 sample_with(const TextureLab& table, const TextureView& texture, Vec2 uv, float lambda, TextureFilter filter) {
  switch (filter) {
    case TextureFilter::nearest: return table.sample_nearest(*texture.level0, uv, texture.wrap);
    case TextureFilter::bilinear: return table.sample_bilinear(*texture.level0, uv, texture.wrap);
    case TextureFilter::trilinear: break;
  }
  return table.sample_trilinear(texture, uv, lambda, table.sample_bilinear);
}

namespace {

// texture.h's height_gradient with the table's bilinear sampler: dF/du, dF/dv by central
// differences one texel apart, in the mip level the filter reads from.
Vec2 height_gradient_with(const TextureLab& table, const TextureView& t, Vec2 uv, float lambda,
                          TextureFilter filter, float scale) {
  const int k = int(std::floor(mip_level_used(t, lambda, filter)));
  const ColorImage& img = t.level(k);
  const float du = 1.0f / float(img.width), dv = 1.0f / float(img.height);
  const float hu1 = texel_height(table.sample_bilinear(img, uv + Vec2(du, 0.0f), t.wrap));
  const float hu0 = texel_height(table.sample_bilinear(img, uv - Vec2(du, 0.0f), t.wrap));
  const float hv1 = texel_height(table.sample_bilinear(img, uv + Vec2(0.0f, dv), t.wrap));
  const float hv0 = texel_height(table.sample_bilinear(img, uv - Vec2(0.0f, dv), t.wrap));
  return scale * Vec2((hu1 - hu0) / (2.0f * du), (hv1 - hv0) / (2.0f * dv));
}

}  // namespace

Expected<Frame> render_texture_readable(const Scene& scene, const Camera& camera_in,
                                        const RenderSettings& settings, const TextureLab& table) {
  const auto start = Clock::now();
  if (!table.sample_nearest || !table.sample_bilinear || !table.mip_lambda || !table.sample_trilinear)
    return make_error("lab 05: the implementation lacks one of sample_nearest, sample_bilinear, mip_lambda, sample_trilinear");

  // Visibility: which triangle each pixel sees and where on it (ids, barycentrics, depth).
  RenderSettings visibility = settings;
  visibility.algorithm = "zbuffer";
  visibility.aa = AntiAliasing::none;
  visibility.samples = 1;
  visibility.shade = false;
  Expected<Frame> rendered = render(scene, camera_in, visibility);
  if (!rendered) return make_error(rendered.error());
  Frame frame = std::move(*rendered);
  if (!settings.shade) return frame;

  const auto shade_start = Clock::now();
  const Camera camera = effective_camera(camera_in, settings);
  const WorldGeometry world = flatten(scene);
  // `context`: the materials' textures and mip chains, the footprint and the lighting (with
  // Gouraud's vertex sums); `plain`: the same scene with textures off, for the surface point
  // before any texture is read (its p, n, v, uv and the material's own d).
  const ShadeContext context(scene, world, camera, settings);
  RenderSettings untextured = settings;
  untextured.textures = false;
  const ShadeContext plain(scene, world, camera, untextured, false);
  const TextureFilter filter = settings.texture_filter;

  frame.color = ColorImage(frame.width, frame.height, scene.background);
  ShadeContext::TriangleCache cache, plain_cache;
  for (int y = 0; y < frame.height; ++y) {  // for (each pixel in image)
    for (int x = 0; x < frame.width; ++x) {
      const uint32_t id = frame.ids.at(x, y);
      if (id == kBackgroundId) continue;  // the background colour
      context.prepare(cache, id);
      plain.prepare(plain_cache, id);
      const Vec2 bary = frame.bary.at(x, y);
      SurfacePoint sp = plain.surface_point(plain_cache, bary);  // uv = w0 uv0 + w1 uv1 + w2 uv2
      const MaterialParams& m = cache.m;
      if (m.color.level0 || m.normal.level0 || m.bump.level0) {
        // The pixel's footprint in uv, only where a mip level is chosen from it.
        if (filter == TextureFilter::trilinear) context.footprint(cache, sp.position, sp.duv_dx, sp.duv_dy);
        auto lambda = [&](const TextureView& t) {
          return filter == TextureFilter::trilinear
                     ? table.mip_lambda(sp.duv_dx, sp.duv_dy, t.level0->width, t.level0->height)
                     : 0.0f;  // nearest and bilinear read level 0
        };
        // Colour map: the texel multiplies the material's diffuse reflectance d.
        if (m.color.level0) sp.diffuse = m.d * sample_with(table, m.color, sp.uv, lambda(m.color), filter);
        // Normal or bump map: the normal before it was turned toward the eye, changed, turned back.
        Vec3 n = cache.back ? -sp.normal : sp.normal;
        if (m.normal.level0)
          n = apply_normal_map(n, cache.tangents, sample_with(table, m.normal, sp.uv, lambda(m.normal), filter));
        else if (m.bump.level0)
          n = apply_bump(n, cache.tangents,
                         height_gradient_with(table, m.bump, sp.uv, lambda(m.bump), filter, m.bump_scale));
        sp.normal = cache.back ? -n : n;
      }
      frame.color.at(x, y) = context.light(cache, sp, bary);  // L = L_a + the lights' sum
    }
  }
  frame.times.shade_ms = ms_since(shade_start);
  frame.times.total_ms = ms_since(start);
  return frame;
}

}  // namespace rlab::lab
