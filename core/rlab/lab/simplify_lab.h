// LAB11 mesh simplification: quadric-error edge collapse, Garland & Heckbert 1997, "Surface
// Simplification Using Quadric Error Metrics" (SIGGRAPH 97), sec. 4-6; the lecture's "Simplify
// the Virtual World" / "Mesh Simplification". Written to be read, serial, with the lab's four
// functions called through a table:
//
//   for (each triangle t)  Q_v += K_p(t) for its three corners    table.triangle_quadric (LAB11.1)
//   for (each boundary edge (a, b) of triangle t)                  table.boundary_quadric (LAB11.4)
//     Q_a += K_perp, Q_b += K_perp   (the plane through the edge perpendicular to t)
//   repeat until the triangle count reaches the target:
//     for (each edge (a, b)) candidates: both to the optimal x    table.optimal_position (LAB11.3)
//                                        a onto b, b onto a
//       cost(x) = v^T (Q_a + Q_b) v / weight, v = (x, 1)          table.collapse_cost    (LAB11.2)
//     collapse the cheapest candidate that keeps the mesh manifold and no triangle folded
//     Q_kept = Q_a + Q_b
//
// The rules are core's (simp::simplify, simplify.h) on a mesh without normals or uvs: welded
// positions, border vertices (two boundary edges) collapse only along the boundary, corners
// (one or 3+ boundary edges) are locked, the link condition and the fold checks refuse a
// collapse, normals recomputed area-weighted at the end.
//
// Contract: with the reference table the quadrics are core's bit for bit (same functions,
// summed in the same order), and so is every candidate's cost and position. The ORDER of the
// collapses is not: this loop scans every edge for the cheapest collapse in exact double,
// core keeps float costs in a heap that is updated lazily (an edge whose neighbourhood moved
// keeps its old place until it is popped). On the lab's meshes the two results have the same
// triangle count within one collapse (2 triangles), the same sampled Hausdorff distance to the
// input within 30 % (equal on three of the four test meshes), and two of the four test meshes
// come out the same (3e-7 of the diagonal apart); the sphere's symmetric ties are broken
// another way (tests/test_lab_paths.cpp).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/scene/scene.h>
#include <rlab/simplify/quadric.h>

namespace rlab::lab {

using simp::Quadric;

// LAB11.1's signature: the fundamental quadric of the triangle's plane weighted by its area,
// area * p p^T with p = (a, b, c, d), a^2 + b^2 + c^2 = 1, (a, b, c) the unit normal
// (p1 - p0) x (p2 - p0) / |...| and d = -n . p0; Quadric::weight = the area. A degenerate
// triangle (zero cross product) gives the zero quadric.
using TriangleQuadricFunction = Quadric (*)(Vec3 p0, Vec3 p1, Vec3 p2);

// LAB11.2's signature: the cost of collapsing an edge whose ends have quadrics q1, q2 to x:
// v^T (q1 + q2) v / (q1.weight + q2.weight), v = (x, 1), the mean squared distance of x to the
// planes of both ends (clamped at 0; 0 when the weight is 0).
using CollapseCostFunction = double (*)(const Quadric& q1, const Quadric& q2, const glm::dvec3& x);

// LAB11.3's signature: the x minimising v^T q v: the solution of A x = -b (A the 3x3 block, b
// the last column's top three) when A is invertible (|det A| > 1e-9 max(diag A)^3) and x lies
// within |b - a| of the midpoint; else the one of a, b, (a + b) / 2 with the least v^T q v
// (the first of them on a tie).
using OptimalPositionFunction = glm::dvec3 (*)(const Quadric& q, const glm::dvec3& a, const glm::dvec3& b);

// LAB11.4's signature: the constraint plane of the boundary edge (p0, p1) of a triangle with
// unit normal face_normal: the plane through the edge perpendicular to the triangle, normal
// (p1 - p0) x face_normal normalised, weighted by weight * |p1 - p0|^2; Quadric::weight = 0
// (a constraint, not surface). The zero quadric for a zero-length edge.
using BoundaryQuadricFunction = Quadric (*)(Vec3 p0, Vec3 p1, Vec3 face_normal, double weight);

struct SimplifyLab {
  TriangleQuadricFunction triangle_quadric = nullptr;  // LAB11.1
  CollapseCostFunction collapse_cost = nullptr;        // LAB11.2
  OptimalPositionFunction optimal_position = nullptr;  // LAB11.3
  BoundaryQuadricFunction boundary_quadric = nullptr;  // LAB11.4
};

// The reference functions (core's quadric.h).
Quadric reference_triangle_quadric(Vec3 p0, Vec3 p1, Vec3 p2);
double reference_collapse_cost(const Quadric& q1, const Quadric& q2, const glm::dvec3& x);
glm::dvec3 reference_optimal_position(const Quadric& q, const glm::dvec3& a, const glm::dvec3& b);
Quadric reference_boundary_quadric(Vec3 p0, Vec3 p1, Vec3 face_normal, double weight);

// The ratio the lab's view simplifies every mesh to, and the boundary weight (G&H sec. 6,
// relative to area; core's default).
inline constexpr double kLabSimplifyRatio = 0.1;
inline constexpr double kLabBoundaryWeight = 100.0;

// The mesh as the lab simplifies it: bit-identical positions welded into one vertex (in order
// of first use), normals and uvs dropped, triangles with a repeated vertex dropped; model,
// name and material kept.
Mesh weld_for_simplify(const Mesh& mesh);

struct LabSimplified {
  Mesh mesh;            // welded, area-weighted normals
  size_t collapses = 0;
  double error = 0;     // largest sqrt(cost) of the collapses done (model units)
};

// The loop above on weld_for_simplify(mesh) down to max(1, round(ratio * triangles)).
// Errors: no triangles, a ratio outside (0, 1], a non-finite position.
Expected<LabSimplified> simplify_readable(const Mesh& mesh, double ratio, double boundary_weight,
                                          const SimplifyLab& table);

// The lab's view: every mesh of the scene simplified to kLabSimplifyRatio with the table, then
// drawn by the z-buffer (settings.algorithm is ignored). Frame::extra: "triangles_in",
// "triangles_out", "error" (the largest over the meshes, relative to the scene's diagonal).
Expected<Frame> render_simplify_lab(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                    const SimplifyLab& table);

}  // namespace rlab::lab
