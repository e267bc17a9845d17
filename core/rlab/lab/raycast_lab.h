// LAB01 image-order ray casting: the lecture's loop (slide "Image-Order Rendering
// Pseudo-Code"), written to be read, serial, with the lab's function called through a table
// so that a student's closest_hit() renders the picture the student sees in the app.
//
//   for (each pixel in image) {                             render_raycast_readable
//     Ray R = computeRayPassingThroughPixel(x, y);            rc::primary_ray
//     ... the closest triangle R hits ...                    table.closest_hit   (LAB01.1)
//     if (settings.shadows) for (each light)                  line_of_sight       (LAB02)
//       the shadow ray from the hit toward the light            table.shadow_origin (LAB02.2)
//       blocked when any triangle crosses it                    table.intersect     (LAB02.1)
//     imageAtPixel(x, y) = triangleColorAtHitPoint(...);     shade_frame (the shared pass)
//   }
//
// Lab 02 (ray-triangle intersection and line of sight) renders through the same loop: its
// table (IntersectLab) supplies intersect and shadow_origin, lab 01's reference supplies
// closest_hit, and its lab entry turns the shadow rays on.
// Lab 03 (the BVH) renders through the same pixel loop and shading pass
// (render_primary_hits) with its tree traversal in place of the loop over every triangle.
//
// Contract: with the reference table, the frame equals render_raycast's (the fast brute
// force, settings.intersect = watertight) bit for bit: ids, barycentrics, depth and colour,
// with and without settings.shadows (tests/test_lab_paths.cpp).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/raycast/intersect.h>
#include <rlab/raycast/ray.h>
#include <rlab/scene/scene.h>

#include <functional>
#include <vector>

namespace rlab::lab {

// LAB02.1's signature: does `ray` hit `tri` at a t in [ray.tmin, tmax]? On a hit, t and the
// barycentrics (b1, b2) of p1 and p2 (b0 = 1 - b1 - b2) are written.
using IntersectFunction = bool (*)(const rc::Ray& ray, const rc::TrianglePoints& tri, float tmax,
                                   float& t, float& b1, float& b2);

// LAB01.1's signature: the closest hit of `ray` among `triangles`, found with `intersect`:
// the smallest t in [ray.tmin, ray.tmax]; between two hits at exactly the same t the lower
// triangle index wins (ray.h's tie rule, rc::closer). A miss is rc::Hit{} (triangle =
// 0xFFFFFFFF, t = infinity).
using ClosestHitFunction = rc::Hit (*)(const std::vector<rc::TrianglePoints>& triangles,
                                       const rc::Ray& ray, IntersectFunction intersect);

// LAB02.2's signature: the origin of a shadow ray leaving the surface point `p` (computed
// from a hit's barycentrics, so within a few ulps of its triangle's plane, on either side)
// on the side of the unit geometric normal `n`. Contract: a ray from the result in any
// direction d with dot(d, n) > 0 never hits the triangle p lies on (no shadow acne), and the
// result is within 1e-4 * max(1, max_i |p_i|) of p (contact shadows stay).
using ShadowOriginFunction = Vec3 (*)(Vec3 p, Vec3 n);

struct RaycastLab {
  ClosestHitFunction closest_hit = nullptr;    // LAB01.1
  IntersectFunction intersect = nullptr;       // LAB02.1 (the reference when lab 01 is graded)
  ShadowOriginFunction shadow_origin = nullptr;  // LAB02.2; null: the reference's
};

// Lab 02's table: its own type (the lab registry is keyed by the table's type), rendered by
// building a RaycastLab with lab 01's reference closest_hit.
struct IntersectLab {
  IntersectFunction intersect = nullptr;         // LAB02.1
  ShadowOriginFunction shadow_origin = nullptr;  // LAB02.2
};

// The reference intersection: Woop, Benthin and Wald's watertight test (intersect.h).
bool reference_intersect(const rc::Ray& ray, const rc::TrianglePoints& tri, float tmax, float& t,
                         float& b1, float& b2);

// The reference shadow-ray origin: Wachter and Binder's offset by float ulps
// (rc::offset_ray_origin, intersect.h).
Vec3 reference_shadow_origin(Vec3 p, Vec3 n);

// The lecture's loop over pixels with the table's functions; one ray per pixel through
// (x + 0.5, y + 0.5) + settings.subpixel_offset; with settings.shadows the line-of-sight
// test toward each light (raycast.h, "Shadow rays"); then the shared shading pass.
Expected<Frame> render_raycast_readable(const Scene& scene, const Camera& camera,
                                        const RenderSettings& settings, const RaycastLab& table);

// The closest hit of pixel (x, y)'s primary ray (the tie rule of ray.h; a miss is rc::Hit{}).
using PrimaryHitSearch = std::function<rc::Hit(const rc::Ray& ray, int x, int y)>;

// render_raycast_readable's pixel loop and shading pass with another search for the closest
// hit: `prepare` gets the scene's world-space triangles (indexed by triangle id) once and
// returns the search (lab 03 builds its BVH there). Shadow rays (settings.shadows) use
// `table`'s intersect and shadow_origin, as render_raycast_readable does.
Expected<Frame> render_primary_hits(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                    const std::function<PrimaryHitSearch(const std::vector<rc::TrianglePoints>&)>& prepare,
                                    const RaycastLab& table);

}  // namespace rlab::lab
