// LAB14's readable path; see photosphere_lab.h. Lecture, "Immersive Photos and Videos" and
// "Two Methods to Capture Photospheres"; OpenGL 4.6 sec. 8.14; Williams 1983.
#include <rlab/lab/photosphere_lab.h>

#include <rlab/base/timing.h>
#include <rlab/panorama/capture.h>
#include <rlab/panorama/photosphere.h>
#include <rlab/texture/texture.h>

#include <cmath>
#include <mutex>

namespace rlab::lab {

Vec3 sample_trilinear_with(const PhotosphereLab& table, const pano::Panorama& pano, Vec2 uv, float lambda) {
  const int last = int(pano.levels.size()) - 1;
  if (!(lambda > 0.0f)) return table.sample_bilinear(pano.levels[0], uv);  // magnification (NaN too)
  if (lambda >= float(last)) return table.sample_bilinear(pano.levels[size_t(last)], uv);
  const int k = int(lambda);
  const float f = lambda - float(k);
  const Vec3 fine = table.sample_bilinear(pano.levels[size_t(k)], uv);
  const Vec3 coarse = table.sample_bilinear(pano.levels[size_t(k) + 1], uv);
  return fine * (1.0f - f) + coarse * f;
}

namespace {

// The id of the texel that contains uv (u wraps, v clamps), as core's view reports it.
uint32_t nearest_id(const pano::Panorama& pano, Vec2 uv) {
  const int w = pano.ids.width, h = pano.ids.height;
  const int i = wrap_index(int(std::floor(uv.x * float(w))), w, Wrap::repeat);
  const int j = wrap_index(int(std::floor(uv.y * float(h))), h, Wrap::clamp);
  return pano.ids.at(i, j);
}

}  // namespace

Expected<Frame> render_photosphere_readable(const pano::Panorama& pano, const Camera& camera,
                                            const RenderSettings& settings, const PhotosphereLab& table) {
  if (!table.direction_to_equirect || !table.equirect_to_direction || !table.sample_bilinear || !table.mip_lambda)
    return make_error("lab 14: the implementation lacks one of direction_to_equirect, equirect_to_direction, "
                      "sample_bilinear, mip_lambda");
  if (pano.levels.empty()) return make_error("the panorama is empty");
  if (Status s = validate(camera); !s.ok()) return make_error(s.error());
  if (Status s = validate(settings); !s.ok()) return make_error(s.error());
  const auto start = Clock::now();

  Frame frame;
  frame.width = settings.width;
  frame.height = settings.height;
  frame.depth_clear = depth_is_reversed(settings.depth) ? 0.0f : 1.0f;
  frame.depth = DepthImage(settings.width, settings.height, frame.depth_clear);  // a panorama has no depth
  frame.ids = IdImage(settings.width, settings.height, kBackgroundId);
  frame.bary = Image<Vec2>(settings.width, settings.height, Vec2(0.0f));
  frame.color = ColorImage(settings.width, settings.height, Vec3(0.0f));

  const pano::ViewRays rays = pano::view_rays(camera, settings.width, settings.height);
  for (int y = 0; y < settings.height; ++y)  // for (each pixel)
    for (int x = 0; x < settings.width; ++x) {
      const pano::PixelRay ray = pano::pixel_ray(rays, x, y);      // d = forward + a right + b up, not unit
      const Vec2 uv = table.direction_to_equirect(ray.direction);  // LAB14.1
      const float lambda = table.mip_lambda(ray.angle, pano.height());  // LAB14.4
      frame.color.at(x, y) = sample_trilinear_with(table, pano, uv, lambda);  // LAB14.3 in each level
      if (!pano.ids.empty()) frame.ids.at(x, y) = nearest_id(pano, uv);
    }
  frame.times.total_ms = frame.times.shade_ms = ms_since(start);
  frame.extra["resample_ms"] = frame.times.total_ms;
  return frame;
}

namespace {

// What the capture depends on: the scene, the eye, the size and the shading.
struct CaptureKey {
  const Scene* scene = nullptr;
  size_t triangles = 0;
  Vec3 eye{0.0f};
  int height = 0;
  ShadingModel shading{};
  NormalMode normals{};
  bool ambient = false, shadows = false, textures = false, normal_maps = false;
  TextureFilter filter{};
  bool operator==(const CaptureKey&) const = default;
};

CaptureKey key_of(const Scene& scene, Vec3 eye, int height, const RenderSettings& s) {
  return {&scene, triangle_count(scene), eye, height, s.shading, s.normals, s.ambient, s.shadows, s.textures,
          s.normal_maps, s.texture_filter};
}

}  // namespace

Expected<std::shared_ptr<const pano::Panorama>> capture_photosphere(const Scene& scene, Vec3 eye, int height,
                                                                    const RenderSettings& settings) {
  static std::mutex mutex;  // the app renders its two views on worker threads
  static CaptureKey cached_key;
  static std::shared_ptr<const pano::Panorama> cached;
  const CaptureKey key = key_of(scene, eye, height, settings);
  std::lock_guard<std::mutex> lock(mutex);
  if (cached && key == cached_key) return cached;
  Expected<pano::ScenePanorama> captured = pano::raycast_equirect(scene, eye, height, settings);
  if (!captured) return make_error(captured.error());
  Expected<pano::Panorama> made = pano::make_panorama(std::move(captured->color), "the captured photosphere");
  if (!made) return make_error(made.error());
  made->ids = std::move(captured->ids);
  cached = std::make_shared<const pano::Panorama>(std::move(*made));
  cached_key = key;
  return cached;
}

Vec3 photosphere_eye(const Scene& scene) { return scene.camera ? scene.camera->position : framing_camera(scene).position; }

Expected<Frame> render_scene_photosphere(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                                         const PhotosphereLab& table) {
  const auto start = Clock::now();
  const Vec3 eye = photosphere_eye(scene);
  Expected<std::shared_ptr<const pano::Panorama>> pano = capture_photosphere(scene, eye, kLabPanoramaHeight, settings);
  if (!pano) return make_error(pano.error());
  const double capture_ms = ms_since(start);
  Expected<Frame> frame = render_photosphere_readable(**pano, camera, settings, table);
  if (!frame) return frame;
  frame->extra["capture_ms"] = capture_ms;  // about 0 when the last frame's capture was kept
  frame->extra["panorama_height"] = (*pano)->height();
  frame->extra["parallax"] = double(glm::length(camera.position - eye));  // what the photosphere cannot show
  return frame;
}

}  // namespace rlab::lab
