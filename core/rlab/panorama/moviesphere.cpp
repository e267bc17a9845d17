#include <rlab/panorama/moviesphere.h>

#include <rlab/base/render.h>
#include <rlab/base/timing.h>
#include <rlab/scene/builtin_scenes.h>

#include <cmath>

namespace rlab::pano {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The showcase at time t: the bar's model turned about the vertical axis through the cube's
// centre, the shininess row's spheres shifted along x.
Scene showcase_at(const Scene& base, double t) {
  Scene s = base;
  const Vec3 pair_center(0.0f, 1.0f, -5.0f);  // builtin_scenes.cpp's kPairCenter
  const float angle = float(glm::radians(kShowcaseBarDegreesPerSecond * t));
  const Mat4 turn = glm::translate(Mat4(1.0f), pair_center) * glm::rotate(Mat4(1.0f), angle, Vec3(0, 1, 0)) *
                    glm::translate(Mat4(1.0f), -pair_center);
  const float shift = float(kShowcaseRowAmplitude * std::sin(2.0 * kPi * t / kShowcaseRowPeriod));
  for (Mesh& m : s.meshes) {
    if (m.name == "bar") m.model = turn * m.model;
    else if (m.name.rfind("sphere", 0) == 0) m.model = glm::translate(Mat4(1.0f), Vec3(shift, 0.0f, 0.0f)) * m.model;
  }
  return s;
}

}  // namespace

Expected<AnimatedScene> animated_scene(const std::string& name) {
  if (name != "showcase") return make_error("no animated scene '" + name + "' (showcase)");
  Expected<Scene> base = make_builtin_scene("showcase");
  if (!base.ok()) return make_error(base.error());
  auto shared = std::make_shared<const Scene>(std::move(*base));
  return AnimatedScene([shared](double t) { return showcase_at(*shared, t); });
}

Expected<MovieMethod> parse_movie_method(const std::string& name) {
  if (name == "raycast") return MovieMethod::raycast;
  if (name == "rig") return MovieMethod::rig;
  if (name == "turned") return MovieMethod::turned;
  return make_error("no capture method '" + name + "' (raycast, rig, turned)");
}

Expected<Moviesphere> capture_moviesphere(const AnimatedScene& scene, Vec3 eye, const MovieSettings& movie,
                                          const RenderSettings& settings) {
  if (movie.frames < 1 || movie.frames > 10000)
    return make_error("a moviesphere of " + std::to_string(movie.frames) + " frames (1 to 10000)");
  if (!(movie.fps > 0.0 && movie.fps <= 1000.0)) return make_error("a moviesphere at " + std::to_string(movie.fps) + " fps (above 0, at most 1000)");
  if (!(movie.dwell <= 10.0)) return make_error("a dwell of " + std::to_string(movie.dwell) + " s per view (at most 10)");
  std::vector<Camera> cameras;
  if (movie.method != MovieMethod::raycast) {
    Expected<std::vector<Camera>> c = capture_cameras(movie.rig, movie.views, movie.fov, eye);
    if (!c.ok()) return make_error(c.error());
    cameras = std::move(*c);
  }
  const int view_size = movie.view_size > 0 ? movie.view_size : movie.height;
  Moviesphere out;
  out.fps = movie.fps;
  out.dwell = movie.method != MovieMethod::turned ? 0.0
              : movie.dwell >= 0.0                ? movie.dwell
                                                  : 1.0 / (movie.fps * double(std::max<size_t>(1, cameras.size())));
  double capture_ms = 0.0;
  for (int f = 0; f < movie.frames; ++f) {
    const double t = double(f) / movie.fps;
    const auto t0 = Clock::now();
    Expected<ScenePanorama> frame = make_error("");
    if (movie.method == MovieMethod::raycast) {
      frame = raycast_equirect(scene(t), eye, movie.height, settings);
    } else if (movie.method == MovieMethod::rig) {
      frame = capture_equirect(scene(t), cameras, view_size, movie.height, settings);
    } else {
      // One camera, turned: view k sees the world at t + k dwell.
      RenderSettings view = settings;
      view.width = view.height = view_size;
      std::vector<ColorImage> views;
      for (size_t k = 0; k < cameras.size(); ++k) {
        Expected<Frame> shot = render(scene(t + double(k) * out.dwell), cameras[k], view);
        if (!shot.ok()) return make_error(shot.error());
        views.push_back(std::move(shot->color));
      }
      frame = stitch_views(cameras, views, movie.height);
    }
    if (!frame.ok()) return make_error(frame.error());
    capture_ms += ms_since(t0);
    if (movie.measure && movie.method == MovieMethod::raycast) {
      out.rmse.push_back(0.0);  // the ray cast is its own truth
    } else if (movie.measure) {
      Expected<ScenePanorama> truth = raycast_equirect(scene(t), eye, movie.height, settings);
      if (!truth.ok()) return make_error(truth.error());
      out.rmse.push_back(panorama_rmse(frame->color, truth->color));
    }
    out.frames.push_back(std::move(frame->color));
    out.times.push_back(t);
  }
  out.ms = capture_ms;
  return out;
}

}  // namespace rlab::pano
