// LAB08 the z-buffer and its depth formats: the lecture's "Depth-Buffer Algorithm" slide and
// the object-order pseudo-code (Catmull 1974), written to be read, serial, with the lab's
// functions called through a table so that a student's depth buffer renders the picture the
// student sees in the app:
//
//   depthBuff(x, y) = clear for every pixel                 table.clear_depth   (LAB08.1)
//   for (each triangle) {                                    render_zbuffer_readable
//     for (each pixel (x, y) of its bounding box) {
//       if (pixel centre inside the triangle) {               edge functions, top-left rule
//         z = depth at the pixel centre, as stored           table.store_depth   (LAB08.3)
//         if (z is closer than depthBuff(x, y)) {             table.depth_passes  (LAB08.2)
//           depthBuff(x, y) = z; the triangle's id and barycentrics at (x, y)
//   }}}}
//   then the shared shading pass colours each pixel once.
//
// Depth formats (docs/zbuffer.md): window depth d in [0, 1] (camera.h); float32 stores d and
// clears to 1 (far); unorm24 / unorm16 store round(d (2^b - 1)) as an integer-valued float
// and clear to 2^b - 1; reversed-Z stores the reversed window depth (near = 1, far = 0) as a
// float, clears to 0 and passes when z > stored. On a tie the triangle drawn first stays.
//
// Contract: with the reference table, the frame equals render_zbuffer's bit for bit: ids,
// barycentrics, depth (decoded to [0, 1]) and colour, for every depth format and inside
// test (tests/test_lab_paths.cpp). The setup (clipping, snapping to 1/256 pixel, bounding
// boxes) is raster::project_triangles', the fast path's own; the loop here evaluates every
// edge function directly (the fast path steps them, exactly, in integers) and the same float
// operations for lambda, z and the barycentrics.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/scene/scene.h>

namespace rlab::lab {

// LAB08.1 the value every pixel of a depth buffer in `format` starts with, as stored: the
// far end of the depth range (float32 1, unorm24 2^24 - 1, unorm16 2^16 - 1, reversed 0).
using ClearDepthFunction = float (*)(DepthFormat format);
// LAB08.2 the depth test: does a fragment whose depth is z (as stored) replace the stored
// value? Strictly closer only, so that on a tie the triangle drawn first stays: z < stored,
// and for reversed-Z (near = 1) z > stored.
using DepthPassesFunction = bool (*)(float z, float stored, DepthFormat format);
// LAB08.3 window depth d in [0, 1] as stored in `format`: float32 and reversed d itself;
// unorm24 and unorm16 round(d (2^b - 1)) (OpenGL's conversion: rounded, not truncated).
using StoreDepthFunction = float (*)(float d, DepthFormat format);

struct ZbufferLab {
  ClearDepthFunction clear_depth = nullptr;    // LAB08.1
  DepthPassesFunction depth_passes = nullptr;  // LAB08.2
  StoreDepthFunction store_depth = nullptr;    // LAB08.3
};

// The lecture's loop over triangles and the pixels of their bounding boxes with the table's
// functions, one sample per pixel (settings.aa is ignored), then the shared shading pass.
Expected<Frame> render_zbuffer_readable(const Scene& scene, const Camera& camera,
                                        const RenderSettings& settings, const ZbufferLab& table);

}  // namespace rlab::lab
