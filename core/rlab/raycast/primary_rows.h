// Primary rays a chunk of a row at a time, for the render path's trace loop: the same rays
// as rc::primary_ray followed by make_ray_data (raycast.h, ray.h), bit for bit, computed
// with the per-pixel divisions and square root vectorised (4 doubles an instruction in the
// AVX2 clone, simd_dispatch.h) and the per-column and per-row parts of the unprojection
// computed once per frame and once per row.
//
// Why it is exact: primary_ray evaluates, in double,
//   q = (m0 nx + m1 ny) + (m2 0 + m3 1)            (glm's mat4 * vec4, in that order)
//   p = q.xyz / q.w - eye,  d = p (1 / sqrt((px px + py py) + pz pz))   (glm::normalize)
//   tmin = float(near / dot(d, f)), tmax = float(far / dot(d, f))
// and make_ray_data the float reciprocals and shear. m0 nx depends on the column alone and
// m1 ny on the row alone, so they are tabulated as the same products; every other step is
// the same IEEE operation on the same operands in the same order, lane by lane (core builds
// with -ffp-contract=off, so nothing is fused). tests/test_primary_rows.cpp compares every
// field of every ray with the scalar path on several cameras and sub-pixel offsets.
//
// Lecture 8, "Ray Tracing": computeRayPassingThroughPixel(x, y).
#pragma once

#include <rlab/raycast/raycast.h>
#include <rlab/raycast/ray.h>

#include <vector>

namespace rlab::rc {

// Rays per call of primary_ray_chunk (a multiple of the vector width).
inline constexpr int kPrimaryChunk = 64;

struct PrimaryRowTables {
  PrimaryRays rays;
  Vec2 offset{0.0f};        // the sub-pixel offset added to every pixel centre
  std::vector<double> m0x;  // m0 nx per column, 4 values (x, y, z, w of the product) a column
  double m1[4], c[4];       // the columns m1 and (m2 0 + m3 1) of inverse(projection view)
  double eye[3], forward[3];
};

// The tables of a frame of width x height pixels sampled at (x + 0.5 + offset.x, y + 0.5 + offset.y).
PrimaryRowTables primary_row_tables(const PrimaryRays& rays, Vec2 offset);

// make_ray_data(primary_ray(rays, x + 0.5 + offset.x, y + 0.5 + offset.y)) for x in
// [x0, x0 + n), 0 < n <= kPrimaryChunk, into out[0 .. n).
void primary_ray_chunk(const PrimaryRowTables& tables, int y, int x0, int n, RayData* out);

}  // namespace rlab::rc
