// The moving user (lecture, "Immersive Photos and Videos": a photosphere is seen from where it
// was captured; a user who moves sees no parallax). With depth captured too (the spherical
// ray caster's distance per texel, capture.h), the panorama can be reprojected to an eye
// elsewhere, backward, per pixel of the new view: the pixel's ray x(s) = E' + s q (new eye E',
// unit direction q) meets the captured surface where the panorama's distance r along
// dir = x - E (E the capture point) equals |x - E|. Fixed-point iteration (as in iterative
// image warping, Bowles et al. 2012, "Iterative image warping"):
//   s_0 = r(q);  repeat: x = E' + s_k q, dir = x - E, P = E + r(dir) dir / |dir|,
//                        s_{k+1} = (P - E') . q        until |s_{k+1} - s_k| <= 1e-4 s_k
// then the colour is the panorama's trilinear lookup along dir, its footprint scaled by the
// ratio of the distances. The background (r = infinity) is a direction: looked up along q.
// A pixel whose iteration does not settle in 16 steps lies at a disocclusion (what the capture
// point could not see, or a depth edge the ray straddles): it keeps the last lookup and is
// counted as a hole. At E' = E the result is the plain photosphere view.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/settings.h>
#include <rlab/panorama/equirect.h>

namespace rlab::pano {

// `panorama` holds the colours (and the ids, if captured), `distance` the distance from
// `capture_eye` per level-0 texel (infinity for the background). Frame::color the view,
// Frame::ids the captured ids at the surface found (background for the background);
// maps["holes"] 1 where the iteration did not settle; extra["holes"] their count,
// extra["iterations"] the mean iterations per pixel and extra["reproject_ms"] the time.
Expected<Frame> reproject_panorama(const Panorama& panorama, const DepthImage& distance, Vec3 capture_eye,
                                   const Camera& camera, const RenderSettings& settings);

}  // namespace rlab::pano
