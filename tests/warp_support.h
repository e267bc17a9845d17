// The scene, views and renders the warp suites share (test_warp, test_warp_fast,
// test_warp_display): the showcase scene, its camera as a view, a head turned by yaw and
// half as much pitch, and a render at a view.
#pragma once

#include <doctest/doctest.h>

#include <rlab/base/render.h>
#include <rlab/scene/builtin_scenes.h>
#include <rlab/warp/view.h>

#include <glm/gtc/quaternion.hpp>

#include <cstring>

namespace rlab::test {

inline const Scene& showcase() {
  static const Scene scene = *make_builtin_scene("showcase");
  return scene;
}

// The showcase rendered by the z-buffer at view v, with the depth format.
inline Frame render_view(const warp::View& v, DepthFormat format = DepthFormat::float32) {
  RenderSettings s;
  s.width = v.width;
  s.height = v.height;
  s.depth = format;
  auto frame = render(showcase(), v.camera, s);
  REQUIRE(frame);
  return std::move(*frame);
}

inline warp::View base_view(int w = 320, int h = 180) { return {*showcase().camera, w, h}; }

// The camera turned by `degrees` about the world's up axis, then tilted about its right axis
// by half as much (a head turning and nodding a little).
inline warp::View turned(const warp::View& v, float degrees) {
  warp::View b = v;
  const Quat yaw = glm::angleAxis(glm::radians(degrees), Vec3(0, 1, 0));
  const Quat pitch = glm::angleAxis(glm::radians(0.5f * degrees), Vec3(1, 0, 0));
  b.camera.orientation = glm::normalize(yaw * v.camera.orientation * pitch);
  return b;
}

inline bool same_bits(const void* a, const void* b, size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

}  // namespace rlab::test
