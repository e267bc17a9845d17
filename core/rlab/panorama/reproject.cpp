#include <rlab/panorama/reproject.h>

#include <rlab/base/parallel.h>
#include <rlab/base/timing.h>
#include <rlab/panorama/photosphere.h>

#include <algorithm>
#include <cmath>

namespace rlab::pano {

namespace {

constexpr int kMaxIterations = 16;
constexpr float kSettled = 1e-4f;  // relative change of s that ends the iteration

// The level-0 texel that contains direction d.
TexelIndex texel_of(Vec3 d, int w, int h) { return texel_containing(direction_to_equirect(d), w, h); }

}  // namespace

Expected<Frame> reproject_panorama(const Panorama& panorama, const DepthImage& distance, Vec3 capture_eye,
                                   const Camera& camera, const RenderSettings& settings) {
  if (panorama.levels.empty()) return make_error("the panorama is empty");
  if (distance.width != panorama.width() || distance.height != panorama.height())
    return make_error("the panorama's distances are " + std::to_string(distance.width) + "x" +
                      std::to_string(distance.height) + ", its colours " + std::to_string(panorama.width()) + "x" +
                      std::to_string(panorama.height()));
  if (Status s = validate(camera); !s.ok()) return make_error(s.error());
  if (Status s = validate(settings); !s.ok()) return make_error(s.error());
  const auto t0 = Clock::now();
  const int w = settings.width, h = settings.height, pw = panorama.width(), ph = panorama.height();
  const bool has_ids = !panorama.ids.empty();
  const Vec3 eye = camera.position;
  const ViewRays rays = view_rays(camera, w, h);

  Frame frame;
  frame.width = w;
  frame.height = h;
  frame.color = ColorImage(w, h, Vec3(0.0f));
  frame.ids = IdImage(w, h, kBackgroundId);
  frame.bary = Image<Vec2>(w, h, Vec2(0.0f));
  frame.depth = DepthImage(w, h, 1.0f);
  DepthImage holes(w, h, 0.0f);
  double iterations = 0.0;
  size_t hole_count = 0;
#pragma omp parallel for schedule(dynamic, 4) num_threads(thread_count(settings.threads)) reduction(+ : iterations, hole_count)
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PixelRay ray = pixel_ray(rays, x, y);
      const Vec3 q = glm::normalize(ray.direction);
      TexelIndex t = texel_of(q, pw, ph);
      float s = distance.at(t.i, t.j);
      Vec3 dir = q;
      float r = s;
      bool settled = true;
      if (std::isfinite(s)) {
        settled = false;
        for (int k = 0; k < kMaxIterations && !settled; ++k) {
          ++iterations;
          const Vec3 to_point = eye + s * q - capture_eye;
          const float length = glm::length(to_point);
          if (!(length > 0.0f)) break;
          dir = to_point / length;
          t = texel_of(dir, pw, ph);
          r = distance.at(t.i, t.j);
          if (!std::isfinite(r)) break;  // the ray leaves the captured surfaces: a hole
          const float next = glm::dot(capture_eye + r * dir - eye, q);
          settled = std::abs(next - s) <= kSettled * std::max(s, 1e-6f);
          s = next;
        }
      }
      const bool background = !std::isfinite(r);
      const float angle = background || !(s > 0.0f) ? ray.angle : ray.angle * s / r;
      frame.color.at(x, y) = sample_direction(panorama, background ? q : dir, angle);
      if (has_ids && !background) frame.ids.at(x, y) = panorama.ids.at(t.i, t.j);
      if (!settled) {
        holes.at(x, y) = 1.0f;
        ++hole_count;
      }
    }
  frame.maps["holes"] = std::move(holes);
  frame.extra["holes"] = double(hole_count);
  frame.extra["iterations"] = iterations / double(size_t(w) * size_t(h));
  frame.times.total_ms = ms_since(t0);
  frame.extra["reproject_ms"] = frame.times.total_ms;
  return frame;
}

}  // namespace rlab::pano
