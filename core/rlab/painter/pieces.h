// Pieces of scene triangles, as the splitting painters (Newell-Newell-Sancha, BSP) make
// them, and how they are fed to the shared object-order pipeline.
//
// Sources: Sutherland and Hodgman 1974, "Reentrant polygon clipping" (the splitter is one
// stage of their clipper, keeping both sides); Fuchs, Kedem and Naylor 1980, "On visible
// surface generation by a priori tree structures" (splitting a polygon by a plane).
//
// Contract:
// - A Piece is a planar convex part of scene triangle `source`, stored as a triangle with
//   the same winding (so back-face culling and front-facing agree with the source), and
//   the barycentrics of each of its corners in the source triangle.
// - Feeding pieces to raster:: (the one clean way without touching the pipeline): the
//   pieces become a WorldGeometry of their own (three unshared vertices each), are
//   projected with raster::project_triangles, and then every ScreenTriangle is remapped:
//   its id becomes the source triangle's id and its per-vertex barycentrics are composed
//   with the piece's corner barycentrics. Barycentrics are linear, so the rasterizer's
//   perspective-correct interpolation then yields barycentrics in the *source* triangle,
//   and the deferred shade pass shades a split triangle exactly like the unsplit one.
// - Coverage caveat: a split vertex is rounded to float in world space and snapped to the
//   24.8 grid on screen, so a piece's outer edge can sit up to half a sub-pixel step
//   (1/512 pixel) off its source's edge. A pixel centre inside that sliver is covered by
//   the piece but not by the source (or the reverse). compare_with_zbuffer counts those
//   pixels separately as edge_pixels.
#pragma once

#include <rlab/base/math.h>
#include <rlab/raster/pipeline.h>
#include <rlab/scene/scene.h>

#include <cstdint>
#include <vector>

namespace rlab::painter {

struct Piece {
  Vec3 p[3];       // world positions, same winding as the source
  Vec3 bary[3];    // barycentrics of p[i] in the source triangle
  uint32_t source; // scene triangle id
};

// A plane n . x = d (n need not be unit; distances are then scaled by |n|).
struct Plane {
  glm::dvec3 n{0.0};
  double d = 0.0;
  double distance(Vec3 p) const { return glm::dot(n, glm::dvec3(p)) - d; }
};

// The plane of a piece (unit normal, counter-clockwise front), or n = 0 for a degenerate
// one (|cross| below 1e-12 of the squared longest edge).
Plane piece_plane(const Piece& piece);

// The scene triangles as unsplit pieces.
std::vector<Piece> pieces_from_world(const WorldGeometry& world);

enum class Side { front, back, on, spanning };

// Classifies the piece against the plane: vertices within eps of it count as on it.
Side classify(const Piece& piece, const Plane& plane, double eps);

// Splits the piece by the plane into the parts strictly in front and behind (each a
// convex polygon of at most 4 corners, fan-triangulated into 1 or 2 pieces with the
// original winding). Vertices within eps of the plane go to both sides. Parts with
// fewer than three corners are dropped. Returns the number of pieces appended in total.
int split_piece(const Piece& piece, const Plane& plane, double eps, std::vector<Piece>& front,
                std::vector<Piece>& back);

// Area of a piece in world units.
double piece_area(const Piece& piece);

// Pieces projected by the shared pipeline, ids and barycentrics remapped to their source
// triangles. first[k] .. first[k + 1] are the screen triangles of piece k (none when it
// was outside, culled or degenerate; several when the near plane clipped it).
struct PieceGeometry {
  raster::ScreenGeometry screen;
  std::vector<uint32_t> first;  // pieces.size() + 1 entries
};

PieceGeometry project_pieces(const std::vector<Piece>& pieces, const Camera& camera,
                             const RenderSettings& settings);

// Screen-triangle draw order for a piece draw order.
std::vector<uint32_t> screen_order(const PieceGeometry& geometry,
                                   const std::vector<uint32_t>& piece_order);

// Relative tolerance of the world-space plane tests: eps = kPlaneEpsilon * the diagonal
// of the scene's bounds. Float positions carry a relative error of 6e-8, so 1e-6 is ~16
// float steps: far above rounding, far below any feature a scene would show.
inline constexpr double kPlaneEpsilon = 1e-6;
double plane_epsilon(const Aabb& bounds);

}  // namespace rlab::painter
