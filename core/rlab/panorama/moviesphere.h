// Moviespheres: a photosphere per frame of a video of a moving world (lecture, "Immersive
// Photos and Videos"), captured by the two methods of the slide "Two Methods to Capture
// Photospheres":
//   rig      K cameras at once: every view of frame f exposed at its time t_f = f / fps;
//   turned   one camera turned to the K directions in turn, view k exposed at t_f + k dwell:
//            cheaper hardware, but the world moves while the camera turns, so each view shows
//            the world at another time and moving objects tear where the views meet.
//   raycast  the ground truth: the spherical ray caster at t_f (capture.h).
// Each frame's error is its RMSE against the ray-cast panorama at t_f (panorama_rmse): for a
// rig it is the resampling error alone (it does not grow with the motion); for the turned
// camera it grows with the dwell times the scene's speed.
#pragma once

#include <rlab/base/expected.h>
#include <rlab/base/settings.h>
#include <rlab/image/image.h>
#include <rlab/panorama/capture.h>
#include <rlab/scene/scene.h>

#include <functional>
#include <string>
#include <vector>

namespace rlab::pano {

// An animated scene: the scene as it is `seconds` after the start.
using AnimatedScene = std::function<Scene(double seconds)>;

// The built-in animated scenes, by name:
//   "showcase"  the showcase with its bar turning about the cube's vertical axis at
//               kShowcaseBarDegreesPerSecond, and the shininess row gliding left and right
//               (kShowcaseRowAmplitude, one period every kShowcaseRowPeriod seconds).
// An unknown name is an error naming the known ones.
Expected<AnimatedScene> animated_scene(const std::string& name);
inline constexpr double kShowcaseBarDegreesPerSecond = 90.0;
inline constexpr double kShowcaseRowAmplitude = 1.5;  // scene units
inline constexpr double kShowcaseRowPeriod = 4.0;     // seconds

enum class MovieMethod { raycast, rig, turned };
// "raycast", "rig" or "turned"; an error otherwise.
Expected<MovieMethod> parse_movie_method(const std::string& name);

struct MovieSettings {
  int frames = 24;
  double fps = 24.0;
  MovieMethod method = MovieMethod::rig;
  std::string rig = "cube";  // capture_cameras' rigs, for rig and turned
  int views = 8;             // ring only
  float fov = 100.0f;
  int view_size = 0;         // 0: the panorama's height
  int height = 256;          // panorama height (width 2 height)
  // turned: seconds between two views; < 0: 1 / (fps K), one full turn per frame.
  double dwell = -1.0;
  bool measure = true;       // ray cast the truth at each frame's time and report the RMSE
};

struct Moviesphere {
  std::vector<ColorImage> frames;  // equirectangular, linear RGB
  std::vector<double> times;       // t_f, seconds
  std::vector<double> rmse;        // against the ray-cast panorama at t_f (measure only)
  double fps = 24.0;
  double dwell = 0.0;              // turned: the dwell used
  double ms = 0.0;                 // capture time, all frames (without the truth)
};

// An error for frames outside [1, 10000], fps outside (0, 1000], a dwell above 10 s, or what
// capture_cameras and capture_equirect refuse.
Expected<Moviesphere> capture_moviesphere(const AnimatedScene& scene, Vec3 eye, const MovieSettings& movie,
                                          const RenderSettings& settings);

}  // namespace rlab::pano
