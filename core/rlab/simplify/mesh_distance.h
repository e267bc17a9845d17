// The distance between two surfaces, sampled: the symmetric Hausdorff distance
//   H(A, B) = max( max_{a in A} d(a, B), max_{b in B} d(b, A) )
// and the mean distance (the average of d over the samples of both directions), the
// geometric error measure of Cignon, Rocchini, Scopigno 1998, "Metro: measuring error on
// simplified surfaces" (Computer Graphics Forum 17(2)).
//
// Numeric contract:
//  - Samples on a surface: every vertex, plus `samples` points spread by area (stratified:
//    the i-th falls at cumulative area (i + u) / samples, u uniform, then a uniform point in
//    that triangle), from a fixed seed: the same inputs give the same numbers.
//  - d(x, S): the exact distance from x to the nearest triangle of S (Ericson, "Real-Time
//    Collision Detection", sec. 5.1.5, the closest point on a triangle), found through a
//    uniform grid over S's triangles, searched in rings of cells until no nearer cell can
//    hold a closer triangle.
//  - Positions are taken as stored (model space); compare meshes in one space.
//  - Sampling misses what lies between samples: the sampled Hausdorff distance is a lower
//    bound of the true one, close to it when the samples are dense against the detail.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <vector>

namespace rlab::simp {

struct MeshDistance {
  double hausdorff = 0;        // symmetric, absolute (model units)
  double mean = 0;             // over the samples of both directions
  double a_to_b = 0, b_to_a = 0;  // the one-sided maxima
  double diagonal = 0;         // A's bounding-box diagonal, to make the figures relative
  size_t samples = 0;          // distances measured, both directions
};

// Errors: a mesh without triangles, non-finite positions.
Expected<MeshDistance> mesh_distance(const Mesh& a, const Mesh& b, size_t samples_per_mesh = 100000, int threads = 0);

// Closest point on triangle (a, b, c) to p (Ericson sec. 5.1.5); exposed for the tests.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace rlab::simp
