// Mesh simplification by quadric-error edge collapse: Garland & Heckbert 1997, "Surface
// Simplification Using Quadric Error Metrics" (SIGGRAPH 97), with the boundary constraint
// planes of its sec. 6, and attribute seams kept the simple way meshoptimizer's
// meshopt_simplify also takes (Kapoulkine, meshoptimizer/src/simplifier.cpp): a seam is treated
// like a boundary and a vertex on it only collapses along it.
//
// The model (numeric contract):
//  - Vertices with bit-identical positions are one *position* ("welded"); the mesh's vertices
//    are that position's *wedges* (one per set of attributes: normal, uv). Collapses move
//    positions; triangles keep pointing at wedges, so normals and uvs stay per wedge.
//  - Each position's quadric is the area-weighted sum of its triangles' planes plus, for each
//    border edge at it, the plane through the edge perpendicular to each adjacent triangle,
//    weighted by boundary_weight * |edge|^2 (G&H sec. 6).
//  - A *border edge* is a boundary edge (one triangle), a seam edge (two triangles whose
//    wedges differ along it, or whose materials differ) or an edge whose two triangles wind
//    it the same way. A position with two border edges is a border vertex: it collapses only
//    along one of them. A position with 1 or 3+ border edges (a corner of a seam or boundary)
//    or on a non-manifold edge (3+ triangles) is locked: it never moves. Other positions are
//    interior.
//  - An edge (a, b) collapses to one of: both moving to the quadric's optimal point (a, b both
//    interior, or both border on a border edge; the attributes of matching wedges are
//    interpolated), or a onto b / b onto a (half-edge collapse, attributes of the kept
//    wedges). The cost of a candidate at x is the mean quadric error (Qa + Qb)(x) /
//    (Qa + Qb).weight, a squared distance (the boundary planes do not count in the weight:
//    they constrain, they are no surface), plus, for the order only, a normal penalty
//    normal_weight |n_a - n_b|^2 |a - b|^2 (the normals of the positions' first wedges), a
//    much simplified stand-in for G&H 1998's attribute quadrics that keeps a crease's
//    bent normals from being stretched over large triangles (fandisk at 10 % with its normals
//    kept: image RMSE 0.040 -> 0.026).
//  - The order, cheapest first, never on an out-of-date cost; two ways (CollapseOrder):
//    heap (the readable one, G&H's loop): the cheapest candidate of every edge sits in a
//    min-heap with the versions of both endpoints. Lazy invalidation: a collapse pushes
//    nothing; an entry popped with a changed endpoint (its version moved on, or it was merged
//    into another position) is evaluated afresh: it collapses at once if its fresh cost still
//    comes first, else it is pushed back.
//    passes (the default, meshoptimizer's scheme): each pass ranks every live edge by its
//    cheapest candidate (radix sort on the cost's top 22 bits) and collapses them in that
//    order, skipping an edge with an end already touched in the pass (so each cost read is
//    exact), up to 1.5x the cost at which the target would be reached; the new edges wait for
//    the next pass. 2-3x faster than the heap on the course meshes, at image errors within
//    a few per cent of it (docs/simplify.md).
//  - A collapse is refused when it would break manifoldness (the link condition: the two
//    positions share exactly the neighbours of the triangles on the edge), turn any
//    remaining triangle by 90 degrees or more (against its current normal and against the
//    normal of its source triangle) or leave it with (almost) zero area (|cross| below 1e-6 of
//    its longest edge squared).
//  - Stop: when the triangle count reaches the target (or falls below it by one collapse's
//    worth), or before the first collapse whose error (the distance part of the cost, square
//    rooted) exceeds max_error * bounding-box diagonal, or when no legal collapse is left.
//    SimplifiedMesh::error is the largest such error of the collapses done: it measures how
//    far vertices moved from the input's planes, not the triangles' interiors, so it is below
//    the measured Hausdorff distance (mesh_distance.h), by a factor of about 1.5 to 10 on the course
//    meshes.
//  - Input triangles with two vertices at one position are dropped on input.
//  - simplify keeps its working arrays per thread between calls (cleared, not freed; up to
//    ~300 bytes an input triangle, given back after a mesh above 4M triangles): a fresh page costs
//    ~10 us of CPU on a virtual machine, a third of the bunny's time when every call
//    allocated anew. Thread-safe: one set per thread.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace rlab::simp {

// What the output's normals are: the input's (interpolated where both ends of an edge moved),
// or recomputed area-weighted from the simplified triangles (compute_vertex_normals, per
// wedge). automatic: recomputed when the input's normals are themselves the area-weighted
// ones (what the loaders compute for a file without normals: every course mesh but
// suzanne), so a level is shaded as its own file would be.
enum class NormalMode { automatic, keep, recompute };

// The order of the collapses: both cheapest first on up-to-date costs. heap: one global
// min-heap with lazy invalidation (G&H's own loop, the readable one); passes: the edges
// evaluated and sorted once per pass, the non-overlapping cheapest collapsed (meshoptimizer's
// scheme, about 3x faster, a slightly different order; simplify.cpp).
enum class CollapseOrder { passes, heap };

struct SimplifyOptions {
  // The stops; at least one must be given, the first reached ends the simplification.
  std::optional<double> ratio;              // target triangles = ratio * input, in (0, 1]
  std::optional<size_t> target_triangles;   // >= 1
  std::optional<double> max_error;          // relative to the bounding-box diagonal, >= 0
  double boundary_weight = 100.0;           // G&H sec. 6 constraint planes, relative to area
  // Added to the order (not to the error): normal_weight |n_a - n_b|^2 |a - b|^2, so edges
  // across a change of normal collapse late (0: geometry only; ignored without normals).
  // 0.03: with the passes' order, 0.05 left suzanne at 10 % at 1.04x meshoptimizer's image
  // RMSE, 0.03 at 0.98x (every other course mesh stays below meshoptimizer's).
  double normal_weight = 0.03;
  NormalMode normals = NormalMode::automatic;
  CollapseOrder order = CollapseOrder::passes;
};

struct SimplifiedMesh {
  Mesh mesh;                             // same name, model and material as the input
  std::vector<int> triangle_material;    // per output triangle
  std::vector<uint32_t> source_triangle;  // per output triangle: the input triangle it was
  size_t triangles_in = 0;
  double error = 0;           // largest sqrt(cost) of the collapses done / diagonal
  double diagonal = 0;        // the input's bounding-box diagonal (model space)
  size_t collapses = 0;
  size_t locked_positions = 0;   // corners of borders and seams, non-manifold edges' ends
  size_t nonmanifold_edges = 0;  // edges with 3 or more triangles (their ends are locked)
  size_t dropped_degenerate = 0; // input triangles with a repeated position
  bool normals_recomputed = false;
};

// Errors (one line naming the mesh): no triangles, indices not a multiple of 3 or out of
// range, a non-finite position, normals/uvs/triangle_material of the wrong length, no stop or
// a stop out of range. triangle_material: one per input triangle, or null (mesh.material for
// every triangle). A mesh can be simplified again (a chain of levels): the result's mesh is
// valid input.
Expected<SimplifiedMesh> simplify(const Mesh& mesh, const SimplifyOptions& options,
                                  const std::vector<int>* triangle_material = nullptr);

// Every mesh of the scene in world space (model matrices applied, normals by the inverse
// transpose) as one mesh with identity model and a material per triangle, for simplifying a
// whole model file.
Mesh merge_meshes(const Scene& scene, std::vector<int>& triangle_material);

// The simplified mesh as one Mesh per material (in order of first use), model and name kept,
// unused vertices dropped; source ids, when asked for, per output mesh's triangle.
std::vector<Mesh> split_by_material(const SimplifiedMesh& s,
                                    std::vector<std::vector<uint32_t>>* source_triangle = nullptr);

}  // namespace rlab::simp
