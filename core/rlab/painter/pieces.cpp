// Splitting triangles by planes and feeding the pieces to the shared pipeline (pieces.h).
// Sources: Sutherland and Hodgman 1974, "Reentrant polygon clipping"; Fuchs, Kedem and
// Naylor 1980, "On visible surface generation by a priori tree structures".
#include <rlab/painter/pieces.h>

#include <algorithm>

namespace rlab::painter {

Plane piece_plane(const Piece& piece) {
  glm::dvec3 a(piece.p[0]), b(piece.p[1]), c(piece.p[2]);
  glm::dvec3 n = glm::cross(b - a, c - a);
  double longest = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  double len = glm::length(n);
  if (!(len > 1e-12 * longest) || longest == 0.0) return {};
  n /= len;
  return {n, glm::dot(n, a)};
}

std::vector<Piece> pieces_from_world(const WorldGeometry& world) {
  std::vector<Piece> pieces(world.triangles.size());
  for (size_t t = 0; t < world.triangles.size(); ++t) {
    const glm::uvec3 tri = world.triangles[t];
    Piece& p = pieces[t];
    p.p[0] = world.positions[tri.x];
    p.p[1] = world.positions[tri.y];
    p.p[2] = world.positions[tri.z];
    p.bary[0] = {1, 0, 0};
    p.bary[1] = {0, 1, 0};
    p.bary[2] = {0, 0, 1};
    p.source = uint32_t(t);
  }
  return pieces;
}

Side classify(const Piece& piece, const Plane& plane, double eps) {
  bool front = false, back = false;
  for (const Vec3& p : piece.p) {
    double s = plane.distance(p);
    front |= s > eps;
    back |= s < -eps;
  }
  return front && back ? Side::spanning : front ? Side::front : back ? Side::back : Side::on;
}

namespace {

struct Corner {
  glm::dvec3 p;
  glm::dvec3 bary;
};

void emit_fan(const Corner* poly, int n, uint32_t source, std::vector<Piece>& out) {
  for (int i = 1; i + 1 < n; ++i) {
    Piece piece;
    const Corner* c[3] = {&poly[0], &poly[i], &poly[i + 1]};
    for (int k = 0; k < 3; ++k) {
      piece.p[k] = Vec3(c[k]->p);
      piece.bary[k] = Vec3(c[k]->bary);
    }
    piece.source = source;
    out.push_back(piece);
  }
}

}  // namespace

int split_piece(const Piece& piece, const Plane& plane, double eps, std::vector<Piece>& front,
                std::vector<Piece>& back) {
  // Walk the edges in order (Sutherland-Hodgman with both outputs), so each part keeps
  // the winding of the source. A triangle cut by a plane gives at most 4 corners a side.
  Corner f[4], b[4];
  int nf = 0, nb = 0;
  double s[3];
  for (int i = 0; i < 3; ++i) {
    s[i] = plane.distance(piece.p[i]);
    if (std::abs(s[i]) <= eps) s[i] = 0.0;
  }
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3;
    Corner ci{glm::dvec3(piece.p[i]), glm::dvec3(piece.bary[i])};
    if (s[i] >= 0 && nf < 4) f[nf++] = ci;
    if (s[i] <= 0 && nb < 4) b[nb++] = ci;
    if ((s[i] > 0 && s[j] < 0) || (s[i] < 0 && s[j] > 0)) {
      // The edge crosses the plane strictly: one new corner, on both sides.
      double t = s[i] / (s[i] - s[j]);
      Corner cj{glm::dvec3(piece.p[j]), glm::dvec3(piece.bary[j])};
      Corner x{ci.p + t * (cj.p - ci.p), ci.bary + t * (cj.bary - ci.bary)};
      if (nf < 4) f[nf++] = x;
      if (nb < 4) b[nb++] = x;
    }
  }
  size_t before = front.size() + back.size();
  if (nf >= 3) emit_fan(f, nf, piece.source, front);
  if (nb >= 3) emit_fan(b, nb, piece.source, back);
  return int(front.size() + back.size() - before);
}

double piece_area(const Piece& piece) {
  glm::dvec3 a(piece.p[0]), b(piece.p[1]), c(piece.p[2]);
  return 0.5 * glm::length(glm::cross(b - a, c - a));
}

double plane_epsilon(const Aabb& bounds) {
  if (bounds.empty()) return kPlaneEpsilon;
  double diag = glm::length(glm::dvec3(bounds.extent()));
  return kPlaneEpsilon * std::max(diag, 1e-30);
}

PieceGeometry project_pieces(const std::vector<Piece>& pieces, const Camera& camera,
                             const RenderSettings& settings) {
  // The pieces as a world of their own: three unshared vertices each. project_triangles
  // reads positions and triangles only.
  WorldGeometry world;
  world.positions.resize(pieces.size() * 3);
  world.triangles.resize(pieces.size());
  for (size_t k = 0; k < pieces.size(); ++k) {
    for (int i = 0; i < 3; ++i) world.positions[3 * k + size_t(i)] = pieces[k].p[i];
    world.triangles[k] = glm::uvec3(3 * k, 3 * k + 1, 3 * k + 2);
  }
  PieceGeometry out;
  out.screen = raster::project_triangles(world, camera, settings);
  // Screen triangles come in piece order: record where each piece's start, then remap
  // ids and compose barycentrics (linear maps) with the piece's corners.
  out.first.assign(pieces.size() + 1, 0);
  std::vector<uint32_t> count(pieces.size(), 0);
  for (const raster::ScreenTriangle& t : out.screen.triangles) count[t.id]++;
  for (size_t k = 0; k < pieces.size(); ++k) out.first[k + 1] = out.first[k] + count[k];
  for (raster::ScreenTriangle& t : out.screen.triangles) {
    const Piece& piece = pieces[t.id];
    for (int i = 0; i < 3; ++i) {
      Vec3 w = t.bary[i];
      t.bary[i] = w.x * piece.bary[0] + w.y * piece.bary[1] + w.z * piece.bary[2];
    }
    t.id = piece.source;
  }
  return out;
}

std::vector<uint32_t> screen_order(const PieceGeometry& geometry,
                                   const std::vector<uint32_t>& piece_order) {
  std::vector<uint32_t> order;
  order.reserve(geometry.screen.triangles.size());
  for (uint32_t k : piece_order)
    for (uint32_t i = geometry.first[k]; i < geometry.first[k + 1]; ++i) order.push_back(i);
  return order;
}

}  // namespace rlab::painter
