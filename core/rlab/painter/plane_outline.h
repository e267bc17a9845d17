// The visible outline of an infinite plane (a BSP splitting plane) in a view: the plane cut
// by the scene's bounding box, clipped to the camera's near plane and projected to window
// pixels. Used by the app's step-through of painter-bsp (docs/painter.md) and its tests.
//
// Sources: Sutherland and Hodgman 1974, "Reentrant polygon clipping", CACM 17(1) (clipping
// a convex polygon by one half-space at a time); Ericson 2005, Real-Time Collision
// Detection, 5.2.3 (plane against box) and 8.3.4 (splitting a polygon by a plane).
//
// Contract:
// - plane_box_polygon(): the convex polygon plane ∩ box, 3..6 corners counter-clockwise
//   about the plane's normal, or empty when the plane misses the box or only touches it
//   (a corner or an edge: no area). Every corner lies on the plane (within rounding of
//   doubles) and on the box's boundary. A plane equal to a face's plane gives that face.
// - clip_to_near() and to_window() follow the rasterizer exactly (raster/setup.cpp): clip
//   space of projection_matrix(camera, W / H) * view_matrix(camera), near plane w >= near,
//   window x = (x_ndc + 1) W / 2, y = (1 - y_ndc) H / 2 (row 0 at the top) minus
//   settings.subpixel_offset. So a projected corner lands where a ScreenTriangle's 24.8
//   coordinate / 256 would put it, to float rounding.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/math.h>
#include <rlab/base/settings.h>
#include <rlab/painter/pieces.h>

#include <vector>

namespace rlab::painter {

// plane ∩ box (see the contract). plane.n need not be unit; n = 0 gives empty.
std::vector<glm::dvec3> plane_box_polygon(const Plane& plane, const Aabb& box);

// Area of a planar polygon (any winding), in world units squared.
double polygon_area(const std::vector<glm::dvec3>& polygon);

// The convex world polygon in clip space, clipped to w >= camera.near_plane; empty when it
// lies wholly nearer than the near plane. guard > 0 also clips to |x|, |y| <= guard * w (a
// guard band: the view is |x|, |y| <= w, so what shows is unchanged, and window
// coordinates stay within (guard - 1) / 2 view sizes of the view instead of growing
// without bound as a plane passes close to the eye).
std::vector<glm::dvec4> clip_to_near(const std::vector<glm::dvec3>& polygon, const Camera& camera,
                                     const RenderSettings& settings, double guard = 0.0);

// Clip-space points with w > 0 to window pixels (the rasterizer's viewport, see above).
std::vector<Vec2> to_window(const std::vector<glm::dvec4>& clip, const RenderSettings& settings);

}  // namespace rlab::painter
