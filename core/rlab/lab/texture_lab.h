// LAB05 texture mapping: the lecture's "Texture Mapping" slide (a 2-D texture map wrapped
// around the 3-D object: colour, bump, displacement, normal maps), with the sampling of the
// OpenGL 4.6 core specification sec. 8.14 (GL_NEAREST, GL_LINEAR, the level of detail
// lambda = log2 rho, GL_LINEAR_MIPMAP_LINEAR) and Williams 1983, "Pyramidal parametrics"
// (the mip map), written to be read, serial, with the lab's functions called through a table
// so that a student's sampler renders the picture the student sees in the app:
//
//   visibility (which triangle, where on it)           render_zbuffer, settings.shade = false
//   for (each pixel in image) {                        render_texture_readable
//     p, n, v, uv, d of the visible point, untextured    ShadeContext::surface_point, textures off
//     (uv: perspective-correct barycentrics of the rasterizer, settings.interpolation)
//     d uv/dx, d uv/dy: uv at the next pixels' rays      ShadeContext::footprint (trilinear only)
//     lambda = log2(rho)                                 table.mip_lambda        (LAB05.3)
//     texel = nearest  | bilinear  | trilinear          table.sample_nearest    (LAB05.1)
//                                                       table.sample_bilinear   (LAB05.2)
//                                                       table.sample_trilinear  (LAB05.4)
//     d = d * texel (colour map); n from a normal or bump map, read with the same sampler
//     imageAtPixel(x, y) = L(p, n, v, d, s, x)           ShadeContext::light (the shade pass's)
//   }
//
// Conventions (texture.h): uv (0, 0) is the image's top-left corner, u right, v down; texel
// (i, j) of a W x H level has its centre at ((i + 0.5) / W, (j + 0.5) / H); Wrap::repeat
// takes indices modulo the size (also below 0), Wrap::clamp the border texel (wrap_index).
// Texels are linear RGB (ColorImage), so filtering averages light, not sRGB codes.
//
// Contract: with the reference table, the frame equals render_zbuffer's (settings.shade =
// true) bit for bit, colour included, for every filter, wrap and normal mode
// (tests/test_lab_paths.cpp): the reference performs texture.h's operations in their order
// (glm::mix for every blend), and the fast span shader's batch sampler is bit-equal to
// texture.h's scalar one (core's own test). The lab's tests compare a student's frame with the
// reference's within 1e-5 per channel, since an equivalent lerp a + t (b - a) may differ from
// glm::mix's a (1 - t) + b t in the last bit.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/image/image.h>
#include <rlab/scene/scene.h>
#include <rlab/texture/texture.h>

namespace rlab::lab {

// LAB05.1 nearest (GL_NEAREST): the texel whose square contains uv, i = floor(u W),
// j = floor(v H) (floor, not truncation toward zero, not rounding), then wrap_index(i, W, wrap).
using SampleNearestFunction = Vec3 (*)(const ColorImage& texture, Vec2 uv, Wrap wrap);
// LAB05.2 bilinear (GL_LINEAR): the four texel centres around uv blended by the distances to
// them: x = u W - 0.5, i0 = floor(x), a = x - i0 (the same for y), i1 = i0 + 1, both wrapped;
// (1 - a)(1 - b) T(i0, j0) + a (1 - b) T(i1, j0) + (1 - a) b T(i0, j1) + a b T(i1, j1).
using SampleBilinearFunction = Vec3 (*)(const ColorImage& texture, Vec2 uv, Wrap wrap);
// LAB05.3 level of detail: lambda = log2(rho), rho = max(|du/dx W, dv/dx H|, |du/dy W, dv/dy H|),
// the longer of the pixel's two footprint vectors measured in level-0 texels (-infinity for a
// zero footprint).
using MipLambdaFunction = float (*)(Vec2 duv_dx, Vec2 duv_dy, int width, int height);
// LAB05.4 trilinear (GL_LINEAR_MIPMAP_LINEAR): lambda <= 0 (or NaN) -> bilinear in level 0;
// lambda >= the last level -> bilinear in the last level; otherwise d = floor(lambda),
// f = lambda - d, (1 - f) bilinear(level d) + f bilinear(level d + 1). `bilinear` is the
// bilinear sampler to use (the readable path passes the table's own; the tests of LAB05.4 the
// reference's, so that a bilinear bug costs points only in LAB05.2's tests).
using SampleTrilinearFunction = Vec3 (*)(const TextureView& texture, Vec2 uv, float lambda,
                                         SampleBilinearFunction bilinear);

struct TextureLab {
  SampleNearestFunction sample_nearest = nullptr;      // LAB05.1
  SampleBilinearFunction sample_bilinear = nullptr;    // LAB05.2
  MipLambdaFunction mip_lambda = nullptr;              // LAB05.3
  SampleTrilinearFunction sample_trilinear = nullptr;  // LAB05.4
};

// The texel value the filter gives at uv with the table's functions (texture.h
// sample_texture): nearest and bilinear read level 0 and ignore lambda.
Vec3 sample_with(const TextureLab& table, const TextureView& texture, Vec2 uv, float lambda, TextureFilter filter);

// Visibility with the z-buffer (settings.algorithm is ignored), then the lecture's loop over
// pixels with every texture lookup (colour, normal and bump maps) made by the table's
// functions; one sample per pixel (settings.aa is ignored), no shadow rays.
Expected<Frame> render_texture_readable(const Scene& scene, const Camera& camera,
                                        const RenderSettings& settings, const TextureLab& table);

}  // namespace rlab::lab
