// Outline of a plane in a view: plane ∩ box, near-plane clip, projection (plane_outline.h).
// Sources: Sutherland and Hodgman 1974, "Reentrant polygon clipping"; Ericson 2005,
// Real-Time Collision Detection, 5.2.3 and 8.3.4.
#include <rlab/painter/plane_outline.h>

#include <algorithm>
#include <cmath>

namespace rlab::painter {

namespace {

// One Sutherland-Hodgman stage: keeps the part of the convex polygon where inside(p) >= 0.
// `inside` is affine along every edge, so an edge from a (s_a >= 0) to b (s_b < 0) leaves
// the half-space at t = s_a / (s_a - s_b); `pin` sets the crossing point exactly on the
// boundary (so a box corner's coordinate is the box's own value, not a rounded one).
template <class P, class Inside, class Pin>
std::vector<P> clip_half_space(const std::vector<P>& poly, Inside inside, Pin pin) {
  std::vector<P> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const P& a = poly[i];
    const P& b = poly[(i + 1) % n];
    const double sa = inside(a), sb = inside(b);
    if (sa >= 0) out.push_back(a);
    if ((sa >= 0) != (sb >= 0)) {
      P c = a + (b - a) * (sa / (sa - sb));
      pin(c);
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

std::vector<glm::dvec3> plane_box_polygon(const Plane& plane, const Aabb& box) {
  const double len = glm::length(plane.n);
  if (!(len > 0.0) || box.empty()) return {};
  const glm::dvec3 lo(box.lo), hi(box.hi);
  const double size = glm::length(hi - lo);
  if (!(size > 0.0)) return {};

  // Start: a square in the plane around the box centre's foot point c. The orthogonal
  // projection onto the plane moves no point farther from c than it was from the centre,
  // so the box's footprint lies within the half-diagonal size / 2 of c, and a square of
  // half-side `size` covers it with margin: clipping it by the box's six faces leaves
  // exactly plane ∩ box (Ericson 8.3.4, one face at a time).
  const glm::dvec3 n = plane.n / len;
  const double d = plane.d / len;
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const glm::dvec3 c = centre - (glm::dot(n, centre) - d) * n;
  // u: perpendicular to n, built from the axis n is least aligned with; v = n x u, so
  // (u, v, n) is right-handed and the corners below run counter-clockwise about n.
  const glm::dvec3 a = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
                           ? glm::dvec3(1, 0, 0)
                           : std::abs(n.y) <= std::abs(n.z) ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
  const glm::dvec3 u = glm::normalize(glm::cross(a, n)) * size;
  const glm::dvec3 v = glm::cross(n, u);
  std::vector<glm::dvec3> poly{c - u - v, c + u - v, c + u + v, c - u + v};

  // Clip by the six slabs' half-spaces: p[k] >= lo[k] and p[k] <= hi[k].
  for (int k = 0; k < 3 && !poly.empty(); ++k) {
    poly = clip_half_space(
        poly, [&](const glm::dvec3& p) { return p[k] - lo[k]; }, [&](glm::dvec3& p) { p[k] = lo[k]; });
    if (poly.empty()) break;
    poly = clip_half_space(
        poly, [&](const glm::dvec3& p) { return hi[k] - p[k]; }, [&](glm::dvec3& p) { p[k] = hi[k]; });
  }

  // Drop repeated corners (a face corner the plane passes through is emitted twice).
  const double tiny = 1e-12 * size;
  std::vector<glm::dvec3> out;
  for (const glm::dvec3& p : poly)
    if (out.empty() || glm::length(p - out.back()) > tiny) out.push_back(p);
  while (out.size() > 1 && glm::length(out.front() - out.back()) <= tiny) out.pop_back();
  // A plane touching a corner or an edge leaves a point or a segment: no area, no outline.
  if (out.size() < 3 || polygon_area(out) <= 1e-12 * size * size) return {};
  return out;
}

double polygon_area(const std::vector<glm::dvec3>& polygon) {
  glm::dvec3 sum(0.0);
  for (size_t i = 1; i + 1 < polygon.size(); ++i)
    sum += glm::cross(polygon[i] - polygon[0], polygon[i + 1] - polygon[0]);
  return 0.5 * glm::length(sum);
}

std::vector<glm::dvec4> clip_to_near(const std::vector<glm::dvec3>& polygon, const Camera& camera,
                                     const RenderSettings& settings, double guard) {
  // The rasterizer's matrices (raster/setup.cpp); x and y rows do not depend on the depth
  // convention, so the standard one serves for both.
  const float aspect = float(settings.width) / float(settings.height);
  const glm::dmat4 vp(projection_matrix(camera, aspect, DepthConvention::standard) * view_matrix(camera));
  std::vector<glm::dvec4> clip;
  clip.reserve(polygon.size());
  for (const glm::dvec3& p : polygon) clip.push_back(vp * glm::dvec4(p, 1.0));
  // Clip space is where the projection is linear: w >= near is one half-space there.
  const double near_w = double(camera.near_plane);
  clip = clip_half_space(
      clip, [&](const glm::dvec4& p) { return p.w - near_w; }, [&](glm::dvec4& p) { p.w = near_w; });
  if (guard > 0.0)
    for (int axis = 0; axis < 2 && !clip.empty(); ++axis)
      for (double sign : {1.0, -1.0})
        clip = clip_half_space(
            clip, [&](const glm::dvec4& p) { return guard * p.w - sign * p[axis]; }, [](glm::dvec4&) {});
  return clip;
}

std::vector<Vec2> to_window(const std::vector<glm::dvec4>& clip, const RenderSettings& settings) {
  std::vector<Vec2> out;
  out.reserve(clip.size());
  for (const glm::dvec4& p : clip) {
    const double x = (p.x / p.w + 1.0) * 0.5 * double(settings.width) - double(settings.subpixel_offset.x);
    const double y = (1.0 - p.y / p.w) * 0.5 * double(settings.height) - double(settings.subpixel_offset.y);
    out.emplace_back(float(x), float(y));
  }
  return out;
}

}  // namespace rlab::painter
