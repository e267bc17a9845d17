// Rotation-only warp by the homography (sources and contract in rotation_warp.h).
#include <rlab/warp/rotation_warp.h>

#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>

#include <algorithm>
#include <cmath>

namespace rlab::warp {

const char* to_string(WarpMethod m) { return m == WarpMethod::rotation ? "rotation" : "depth"; }

Expected<WarpMethod> parse_warp_method(const std::string& s) {
  if (s == "rotation") return WarpMethod::rotation;
  if (s == "depth") return WarpMethod::depth;
  return make_error("--warp: unknown method '" + s + "' (expected rotation|depth)");
}

Status validate_warp_input(const Frame& source, const View& a, const View& b) {
  if (Status st = validate_view(a, "warp source camera"); !st) return st;
  if (Status st = validate_view(b, "warp target camera"); !st) return st;
  const size_t n = size_t(a.width) * size_t(a.height);
  if (source.width != a.width || source.height != a.height || source.color.pixels.size() != n ||
      source.depth.pixels.size() != n || source.ids.pixels.size() != n)
    return make_error("warp source frame: its buffers are not " + std::to_string(a.width) + "x" +
                      std::to_string(a.height) + " as its camera's view says");
  return ok_status();
}

namespace {

constexpr double kSnap = 1e-4;  // pixels: closer than this to a pixel centre reads it exactly

// x - 0.5 split into an integer and a fraction in [0, 1), snapped to the pixel centre.
void split(double coordinate, int& i, double& frac) {
  double c = coordinate - 0.5;
  double r = std::round(c);
  if (std::abs(c - r) < kSnap) c = r;
  i = int(std::floor(c));
  frac = c - double(i);
}

}  // namespace

// camera.h's window depth of eye depth w (standard: f (w - n) / (w (f - n)); reversed:
// n (f - w) / (w (f - n))).
float window_depth_of(double w, const Camera& c, DepthConvention depth) {
  const double n = c.near_plane, f = c.far_plane;
  return depth == DepthConvention::standard ? float(f * (w - n) / (w * (f - n))) : float(n * (f - w) / (w * (f - n)));
}

Expected<Frame> warp_rotation(const Frame& source, const View& a, DepthConvention depth, const View& b,
                              const WarpOptions& options) {
  if (Status st = validate_warp_input(source, a, b); !st) return make_error(st.error());
  const auto t0 = Clock::now();
  const int w = b.width, h = b.height, wa = a.width, ha = a.height;
  const DMat3 back = intrinsics(a) * glm::transpose(rotation(a.camera)) * rotation(b.camera) *
                     glm::inverse(intrinsics(b));
  const DMat3 a_to_b = glm::transpose(rotation(b.camera)) * rotation(a.camera);  // camera A -> camera B
  // w_B of the point at eye depth w_A seen through A's pixel centre q: the camera-A point is
  // K_A^-1 (q, 1) w_A (K_A^-1 (q, 1) has z = -1), so w_B = w_A (g . (q, 1)) with g the third
  // row of -(a_to_b K_A^-1).
  const DMat3 g_m = a_to_b * glm::inverse(intrinsics(a));
  const DVec3 g(-g_m[0][2], -g_m[1][2], -g_m[2][2]);
  const float clear = depth == DepthConvention::standard ? 1.0f : 0.0f;
  // The same orientation, near and far: the source's stored depth is B's (no round trip).
  const bool same_depth = a.camera.orientation == b.camera.orientation && a.camera.near_plane == b.camera.near_plane &&
                          a.camera.far_plane == b.camera.far_plane;

  Frame out;
  out.width = w;
  out.height = h;
  out.color = ColorImage::uninitialized(w, h);
  out.depth = DepthImage::uninitialized(w, h);
  out.ids = IdImage::uninitialized(w, h);
  out.bary = Image<Vec2>::uninitialized(w, h);
  out.depth_clear = clear;
  DepthImage holes = DepthImage::uninitialized(w, h);
  uint64_t hole_count = 0;

#pragma omp parallel for num_threads(thread_count(options.threads)) schedule(static) reduction(+ : hole_count)
  for (int y = 0; y < h; ++y) {
    // p = back (x + 0.5, y + 0.5, 1): affine in x, stepped by back's first column.
    DVec3 p = back * DVec3(0.5, double(y) + 0.5, 1.0);
    const DVec3 step = back[0];
    for (int x = 0; x < w; ++x, p += step) {
      const size_t o = size_t(y) * size_t(w) + size_t(x);
      out.bary.pixels[o] = Vec2(0.0f);
      // p.z = -Z_A times a positive factor: the ray is in front of A when p.z > 0.
      const double inv = 1.0 / p.z;
      const double u = p.x * inv, v = p.y * inv;
      if (!(p.z > 0.0) || !(u >= 0.0 && u <= double(wa) && v >= 0.0 && v <= double(ha))) {
        out.color.pixels[o] = options.hole_color;
        out.depth.pixels[o] = clear;
        out.ids.pixels[o] = kBackgroundId;
        holes.pixels[o] = 1.0f;
        ++hole_count;
        continue;
      }
      holes.pixels[o] = 0.0f;
      int i, j;
      double fx, fy;
      split(u, i, fx);
      split(v, j, fy);
      const int i0 = std::clamp(i, 0, wa - 1), i1 = std::clamp(i + 1, 0, wa - 1);
      const int j0 = std::clamp(j, 0, ha - 1), j1 = std::clamp(j + 1, 0, ha - 1);
      const float ax = float(fx), ay = float(fy);
      Vec3 c = source.color.at(i0, j0);
      if (ax != 0.0f) c = c * (1.0f - ax) + source.color.at(i1, j0) * ax;
      if (ay != 0.0f) {
        Vec3 c1 = source.color.at(i0, j1);
        if (ax != 0.0f) c1 = c1 * (1.0f - ax) + source.color.at(i1, j1) * ax;
        c = c * (1.0f - ay) + c1 * ay;
      }
      out.color.pixels[o] = c;
      // Nearest source pixel: ids, and the depth of the point it sees, as seen from B.
      const int ni = std::clamp(fx < 0.5 ? i : i + 1, 0, wa - 1), nj = std::clamp(fy < 0.5 ? j : j + 1, 0, ha - 1);
      const uint32_t id = source.ids.at(ni, nj);
      out.ids.pixels[o] = id;
      if (id == kBackgroundId) {
        out.depth.pixels[o] = clear;
      } else if (same_depth) {
        out.depth.pixels[o] = source.depth.at(ni, nj);
      } else {
        const double wa_eye = eye_depth_from_window(source.depth.at(ni, nj), a.camera, depth);
        const double wb = wa_eye * glm::dot(g, DVec3(double(ni) + 0.5, double(nj) + 0.5, 1.0));
        out.depth.pixels[o] = wb > 0.0 ? window_depth_of(wb, b.camera, depth) : clear;
      }
    }
  }
  out.maps["holes"] = std::move(holes);
  out.extra["holes"] = double(hole_count);
  out.extra["warp_ms"] = ms_since(t0);
  out.times.total_ms = out.extra["warp_ms"];
  return out;
}

}  // namespace rlab::warp

namespace rlab::warp {

Expected<uint64_t> warp_rotation_color(const Frame& source, const View& a, const View& b, ColorImage& out,
                                       const WarpOptions& options) {
  if (Status st = validate_warp_input(source, a, b); !st) return make_error(st.error());
  const int w = b.width, h = b.height, wa = a.width, ha = a.height;
  const DMat3 back = intrinsics(a) * glm::transpose(rotation(a.camera)) * rotation(b.camera) *
                     glm::inverse(intrinsics(b));
  if (out.width != w || out.height != h) out = ColorImage::uninitialized(w, h);
  const Vec3 step = Vec3(back[0]);
  const float max_u = float(wa), max_v = float(ha);
  const Vec3* src = source.color.pixels.data();
  uint64_t hole_count = 0;
#pragma omp parallel for num_threads(thread_count(options.threads)) schedule(static) reduction(+ : hole_count)
  for (int y = 0; y < h; ++y) {
    const Vec3 p0 = Vec3(back * DVec3(0.5, double(y) + 0.5, 1.0));
    Vec3* row = &out.pixels[size_t(y) * size_t(w)];
    for (int x = 0; x < w; ++x) {
      const Vec3 p = p0 + float(x) * step;
      const float inv = 1.0f / p.z;
      const float u = p.x * inv, v = p.y * inv;
      if (!(p.z > 0.0f) || !(u >= 0.0f && u <= max_u && v >= 0.0f && v <= max_v)) {
        row[x] = options.hole_color;
        ++hole_count;
        continue;
      }
      // cu, cv >= -0.5 here, so truncating cu + 1 floors cu (no call to floor()).
      const float cu = u - 0.5f, cv = v - 0.5f;
      const int i = int(cu + 1.0f) - 1, j = int(cv + 1.0f) - 1;
      const float ax = cu - float(i), ay = cv - float(j);
      const int i0 = std::max(i, 0), i1 = std::min(i + 1, wa - 1), j0 = std::max(j, 0), j1 = std::min(j + 1, ha - 1);
      const Vec3* r0 = src + size_t(j0) * size_t(wa);
      const Vec3* r1 = src + size_t(j1) * size_t(wa);
      const Vec3 top = r0[i0] * (1.0f - ax) + r0[std::max(i1, 0)] * ax;
      const Vec3 bottom = r1[i0] * (1.0f - ax) + r1[std::max(i1, 0)] * ax;
      row[x] = top * (1.0f - ay) + bottom * ay;
    }
  }
  return hole_count;
}

}  // namespace rlab::warp
