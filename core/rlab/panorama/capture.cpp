#include <rlab/panorama/capture.h>

#include <rlab/base/parallel.h>
#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/panorama/cubemap.h>
#include <rlab/panorama/equirect.h>
#include <rlab/panorama/photosphere.h>
#include <rlab/raycast/bvh.h>
#include <rlab/raycast/raycast.h>
#include <rlab/shading/shade_pass.h>
#include <rlab/texture/texture.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

namespace rlab::pano {

namespace {

constexpr double kPi = 3.14159265358979323846;

Status check_eye_and_height(Vec3 eye, int height) {
  if (!std::isfinite(eye.x) || !std::isfinite(eye.y) || !std::isfinite(eye.z))
    return make_error("the capture point is not finite");
  if (height < 2 || 2 * height > kMaxImageSide)
    return make_error("panorama height " + std::to_string(height) + " is outside [2, " +
                      std::to_string(kMaxImageSide / 2) + "]");
  return ok_status();
}

}  // namespace

Expected<ScenePanorama> raycast_equirect(const Scene& scene, Vec3 eye, int height, const RenderSettings& settings_in) {
  if (Status s = check_eye_and_height(eye, height); !s.ok()) return make_error(s.error());
  const auto t0 = Clock::now();
  const int width = 2 * height;
  RenderSettings settings = settings_in;
  settings.width = width;
  settings.height = height;
  const WorldGeometry world = flatten(scene);
  const std::vector<rc::TrianglePoints> triangles = rc::triangle_points(world);
  rc::BvhBuildOptions options;
  options.threads = thread_count(settings.threads);
  const rc::Bvh bvh = rc::build_bvh(triangles, options);

  // The shading's texture footprint (shade_pass.h PixelFootprint) is a perspective camera's:
  // each texel is shaded through the cube face its direction falls in, a 90-degree camera at
  // the eye whose pixels (H / 2 across) span about the texel's angle, pi / H.
  const std::array<std::pair<Vec3, Vec3>, 6> axes = {{{{1, 0, 0}, {0, 1, 0}}, {{-1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, 1}},
                                                      {{0, -1, 0}, {0, 0, -1}}, {{0, 0, 1}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}}}};
  RenderSettings face_settings = settings;
  face_settings.width = face_settings.height = std::max(1, height / 2);
  std::array<Camera, 6> face_cameras;
  std::vector<std::unique_ptr<ShadeContext>> shading;
  for (size_t f = 0; f < 6; ++f) {
    face_cameras[f] = look_at(eye, eye + axes[f].first, axes[f].second, 90.0f, 1e-3f, 1e6f);
    shading.push_back(std::make_unique<ShadeContext>(scene, world, face_cameras[f], face_settings));
  }

  ScenePanorama out;
  out.color = ColorImage(width, height, scene.background);
  out.distance = DepthImage(width, height, kInfinity);
  out.ids = IdImage(width, height, kBackgroundId);
#pragma omp parallel for schedule(dynamic, 4) num_threads(options.threads)
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      rc::Ray ray;
      ray.origin = eye;
      ray.direction = equirect_to_direction(Vec2((float(i) + 0.5f) / float(width), (float(j) + 0.5f) / float(height)));
      ray.tmin = 0.0f;
      rc::RayStats stats;
      const rc::Hit hit = rc::bvh_closest<IntersectTest::watertight>(bvh, rc::make_ray_data(ray), stats);
      if (!hit.valid()) continue;
      out.ids.at(i, j) = hit.triangle;
      out.distance.at(i, j) = hit.t;
      if (settings.shade)
        out.color.at(i, j) = shading[size_t(direction_to_cube(ray.direction).face)]->shade(hit.triangle, Vec2(hit.b1, hit.b2));
    }
  out.ms = ms_since(t0);
  out.views = 1;
  return out;
}

Expected<std::vector<Camera>> capture_cameras(const std::string& rig, int views, float fov, Vec3 eye, float radius) {
  if (!(fov > 0.0f && fov < 179.0f)) return make_error("capture field of view " + std::to_string(fov) + " is outside (0, 179) degrees");
  if (!(radius >= 0.0f && radius <= 10.0f)) return make_error("capture rig radius " + std::to_string(radius) + " is outside [0, 10]");
  auto camera = [&](Vec3 forward, Vec3 up) {
    const Vec3 centre = eye + radius * glm::normalize(forward);
    return look_at(centre, centre + forward, up, fov, 0.05f, 100.0f);
  };
  std::vector<Camera> cameras;
  if (rig == "cube") {
    if (fov < 90.0f) return make_error("a cube rig needs a field of view of at least 90 degrees (" + std::to_string(fov) + " leaves holes)");
    cameras = {camera({1, 0, 0}, {0, 1, 0}), camera({-1, 0, 0}, {0, 1, 0}), camera({0, 1, 0}, {0, 0, 1}),
               camera({0, -1, 0}, {0, 0, -1}), camera({0, 0, 1}, {0, 1, 0}), camera({0, 0, -1}, {0, 1, 0})};
  } else if (rig == "ring") {
    if (views < 3 || views > 360) return make_error("a ring rig needs 3 to 360 views, not " + std::to_string(views));
    // Holes: the ring's views must meet around the horizon (360 / views <= fov), and above
    // and below it they must meet the up and down views. Between two ring views of 90
    // degrees the ring reaches elevation atan(cos(180 / views)); the up view's edge comes down
    // to exactly that elevation at some azimuths, so the two only touch and rounding leaves
    // holes (measured: 8 views of 90 degrees, 7904 holes at 2048 x 1024). So a ring asks for
    // more than 90 degrees.
    if (360.0f / float(views) > fov || fov <= 90.0f)
      return make_error("a ring of " + std::to_string(views) + " views of " + std::to_string(fov) +
                        " degrees leaves holes (each view must be wider than 90 and than 360 / views degrees)");
    for (int k = 0; k < views; ++k) {
      const double yaw = 2.0 * kPi * k / views;
      cameras.push_back(camera(Vec3(float(std::sin(yaw)), 0.0f, float(-std::cos(yaw))), {0, 1, 0}));
    }
    cameras.push_back(camera({0, 1, 0}, {0, 0, 1}));
    cameras.push_back(camera({0, -1, 0}, {0, 0, -1}));
  } else {
    return make_error("no capture rig '" + rig + "' (cube, ring)");
  }
  return cameras;
}

ScenePanorama stitch_views(const std::vector<Camera>& cameras, const std::vector<ColorImage>& views, int height) {
  const int width = 2 * height;
  struct ViewFrame {
    Vec3 forward, right, up;
    float tan_half;
  };
  std::vector<ViewFrame> frames;
  for (const Camera& c : cameras)
    frames.push_back({camera_forward(c), camera_right(c), camera_up(c), std::tan(glm::radians(c.fov_y_degrees) * 0.5f)});
  ScenePanorama out;
  out.color = ColorImage(width, height, Vec3(0.0f));
  out.coverage = DepthImage(width, height, 0.0f);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const Vec3 d = equirect_to_direction(Vec2((float(i) + 0.5f) / float(width), (float(j) + 0.5f) / float(height)));
      Vec3 sum(0.0f);
      float weight = 0.0f, seen = 0.0f;
      for (size_t k = 0; k < frames.size(); ++k) {
        const ViewFrame& f = frames[k];
        const float z = glm::dot(d, f.forward);
        if (z <= 0.0f) continue;
        // Position in the view's image, [-1, 1] across (square images: aspect 1).
        const float a = glm::dot(d, f.right) / (z * f.tan_half), b = glm::dot(d, f.up) / (z * f.tan_half);
        if (std::abs(a) > 1.0f || std::abs(b) > 1.0f) continue;
        const float w = std::max(1e-6f, std::min(1.0f - std::abs(a), 1.0f - std::abs(b)));
        const Vec2 st(0.5f * (a + 1.0f), 0.5f * (1.0f - b));  // row 0 at the top
        sum += w * sample_bilinear(views[k], st, Wrap::clamp);
        weight += w;
        seen += 1.0f;
      }
      out.coverage.at(i, j) = seen;
      if (weight > 0.0f) out.color.at(i, j) = sum / weight;
    }
  out.views = int(cameras.size());
  return out;
}

Expected<ScenePanorama> capture_equirect(const Scene& scene, const std::vector<Camera>& cameras, int view_size,
                                         int height, const RenderSettings& settings_in) {
  if (Status s = check_eye_and_height(cameras.empty() ? Vec3(0.0f) : cameras[0].position, height); !s.ok())
    return make_error(s.error());
  if (view_size < 2 || view_size > kMaxImageSide) return make_error("capture view size " + std::to_string(view_size) + " is outside [2, 16384]");
  const auto t0 = Clock::now();
  RenderSettings settings = settings_in;
  settings.width = settings.height = view_size;
  std::vector<ColorImage> views;
  for (const Camera& camera : cameras) {
    Expected<Frame> frame = render(scene, camera, settings);
    if (!frame.ok()) return make_error(frame.error());
    views.push_back(std::move(frame->color));
  }
  ScenePanorama out = stitch_views(cameras, views, height);
  out.ms = ms_since(t0);
  return out;
}

double panorama_rmse(const ColorImage& a, const ColorImage& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.empty()) return kInfinity;
  double sum = 0.0, weight = 0.0;
  for (int j = 0; j < a.height; ++j) {
    const double w = std::sin(kPi * (j + 0.5) / a.height);
    for (int i = 0; i < a.width; ++i) {
      const Vec3 d = glm::clamp(a.at(i, j), 0.0f, 1.0f) - glm::clamp(b.at(i, j), 0.0f, 1.0f);
      sum += w * double(glm::dot(d, d));
      weight += 3.0 * w;
    }
  }
  return std::sqrt(sum / weight);
}

}  // namespace rlab::pano
