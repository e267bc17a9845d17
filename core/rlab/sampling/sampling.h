// Supersampling (lecture 8, "Aliasing", "Super Sampling"): sample patterns inside a pixel and
// the driver that renders one pass per sample position and resolves them with a box filter
// in linear space (the accumulation-buffer method: Haeberli and Akeley 1990, "The
// accumulation buffer: hardware support for high-quality rendering").
//
// Patterns, as offsets from the pixel centre in pixels, each in [-0.5, 0.5):
//   grid n x n   ((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5)
//   rotated      Direct3D's standard 4x pattern: (-1/8, -3/8), (3/8, -1/8), (-3/8, 1/8), (1/8, 3/8)
//   jittered     one uniform random point in each cell of the n x n grid, drawn from the seed
//                (the same pattern in every pixel, as programmable sample positions are)
// Multisampling (msaa) uses the rotated pattern for 4 samples and the grid otherwise: every
// sample has its own coverage and depth test; the colour is shaded once per pixel and
// triangle, at the pixel centre, and copied to the samples that triangle covers.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/math.h>
#include <rlab/base/render.h>
#include <rlab/base/settings.h>

#include <functional>
#include <vector>

namespace rlab {

// LAB10.1 the sample offsets of a pattern (validate() has checked the count).
std::vector<Vec2> sample_positions(AntiAliasing pattern, int samples, uint32_t seed);

// The jittered pattern's random numbers: number `index` of the stream `seed`, uniform in
// [0, 1) (a PCG-style integer hash, O'Neill 2014). Cell k = j n + i of the n x n grid draws
// u = jitter_unit(seed, 2k) and v = jitter_unit(seed, 2k + 1). Lab 10 uses it too.
float jitter_unit(uint32_t seed, uint32_t index);

// Renders settings.aa with algorithm `render_one` (one call per sample position) and resolves.
// The frame's depth, ids and barycentrics are those of the first sample; maps["coverage"]
// holds the fraction of samples that hit geometry; counters and times are summed.
using SampleRenderFunction = std::function<Expected<Frame>(const Scene&, const Camera&, const RenderSettings&)>;
Expected<Frame> render_supersampled(const SampleRenderFunction& render_one, const Scene& scene,
                                    const Camera& camera, const RenderSettings& settings);

}  // namespace rlab
