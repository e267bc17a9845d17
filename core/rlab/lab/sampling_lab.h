// LAB10 aliasing and supersampling: the sample positions of a pixel and the box resolve.
// Lecture 8, "Aliasing" (the staircase effect: a pixel coloured from one point when only
// part of a triangle is inside it) and "Super Sampling" (colour the pixel from the fraction
// of its area the triangle covers, or blend it from several samples). The method is the
// accumulation buffer's (Haeberli and Akeley 1990, "The accumulation buffer: hardware
// support for high-quality rendering"): render the whole frame once per sample position,
// each pass shifted by that sample's offset inside the pixel, and average the passes.
// Jittering: Cook 1986, "Stochastic sampling in computer graphics". The rotated grid:
// Direct3D's standard 4-sample pattern. sRGB: IEC 61966-2-1.
//
//   offsets = the pattern's positions in the pixel          table.grid_offsets, rotated_offsets,
//                                                            table.jittered_offsets   (LAB10.1)
//   for (each offset o_s)                                    render_supersampled_readable
//     pass_s = render the frame with every pixel sampled at (x + 0.5 + o_s.x, y + 0.5 + o_s.y)
//   for (each pixel)
//     colour = box filter of its samples pass_s(x, y), in LINEAR light   table.resolve_box  (LAB10.2)
//   the display / PNG encodes the linear colour to sRGB once   (LAB10.3 is that curve;
//                                                            table.resolve_srgb8 the 8-bit resolve)
//
// Contract: with the reference table the frame equals core's render_supersampled (what
// `renderlab render --aa grid|rotated|jittered --samples N` runs) bit for bit: colour,
// ids, depth, barycentrics and the coverage map (tests/test_lab_paths.cpp). The passes are
// core's own algorithm (settings.algorithm) with the same per-pass settings; the offsets are
// sample_positions' float expressions; the resolve sums the samples in sample order from
// zero and multiplies by 1.0f / float(count), as core does.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/math.h>
#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <vector>

namespace rlab::lab {

// LAB10.1 the n x n ordered grid, offsets from the pixel centre in pixels: cell (i, j) at its
// centre ((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5), rows j = 0..n-1, i fastest (index j n + i).
using GridOffsetsFunction = std::vector<Vec2> (*)(int n);
// LAB10.1 the 4-sample rotated grid (Direct3D's standard pattern), in this order:
// (-1/8, -3/8), (3/8, -1/8), (-3/8, 1/8), (1/8, 3/8).
using RotatedOffsetsFunction = std::vector<Vec2> (*)();
// LAB10.1 the jittered n x n grid: in cell k = j n + i (same order as the grid) one point
// ((i + u) / n - 0.5, (j + v) / n - 0.5) with u = jitter_unit(seed, 2k), v = jitter_unit(seed,
// 2k + 1) (sampling.h), each in [0, 1): inside its own cell, the same for every pixel.
using JitteredOffsetsFunction = std::vector<Vec2> (*)(int n, uint32_t seed);
// LAB10.2 the box filter of one pixel's samples (linear RGB): their mean, summed in order
// from zero and multiplied by 1.0f / float(count); black for no samples.
using ResolveBoxFunction = Vec3 (*)(const std::vector<Vec3>& samples);
// LAB10.2 the same for samples stored as 8-bit sRGB codes (one channel, as an sRGB render
// target holds them): decode each (srgb_to_linear(code / 255)), average in linear light,
// encode once: round(255 linear_to_srgb(mean)). {0, 255} resolves to 188, not 128. 0 for none.
using ResolveSrgb8Function = uint8_t (*)(const std::vector<uint8_t>& codes);
// LAB10.3 the sRGB transfer function (IEC 61966-2-1), both ways, on values clamped to [0, 1]:
// encode 12.92 c for c <= 0.0031308, else 1.055 c^(1/2.4) - 0.055;
// decode c / 12.92 for c <= 0.04045, else ((c + 0.055) / 1.055)^2.4. Not gamma 2.2.
using TransferFunction = float (*)(float c);

struct SamplingLab {
  GridOffsetsFunction grid_offsets = nullptr;          // LAB10.1
  RotatedOffsetsFunction rotated_offsets = nullptr;    // LAB10.1
  JitteredOffsetsFunction jittered_offsets = nullptr;  // LAB10.1
  ResolveBoxFunction resolve_box = nullptr;            // LAB10.2
  ResolveSrgb8Function resolve_srgb8 = nullptr;        // LAB10.2
  TransferFunction linear_to_srgb = nullptr;           // LAB10.3
  TransferFunction srgb_to_linear = nullptr;           // LAB10.3
};

// The offsets of settings.aa / settings.samples / settings.aa_seed from the table (none: the
// centre alone); the error names the function when it returns the wrong number of them.
Expected<std::vector<Vec2>> lab_sample_offsets(const RenderSettings& settings, const SamplingLab& table);

// Supersampling as the lecture puts it, serial: one pass of settings.algorithm (the z-buffer
// when that names no core algorithm, as in the app's lab views) per offset,
// then table.resolve_box per pixel. grid, rotated, jittered and none (one centred sample);
// msaa is refused (multisampling shares shading between samples: core's, not this lab's).
// It keeps every pass's colour until the resolve (samples x width x height x 12 bytes) and
// refuses more than 1 GiB of them. Depth, ids and barycentrics are the first pass's;
// maps["coverage"] is the fraction of samples that hit geometry, as in core.
Expected<Frame> render_supersampled_readable(const Scene& scene, const Camera& camera,
                                             const RenderSettings& settings, const SamplingLab& table);

}  // namespace rlab::lab
