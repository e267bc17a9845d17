// Pinhole intrinsics, the rotation homography and the overscan view (sources in view.h).
#include <rlab/warp/view.h>

#include <rlab/base/settings.h>

#include <cmath>
#include <string>

namespace rlab::warp {

Status validate_view(const View& view, const char* what) {
  const Quat q = view.camera.orientation;
  if (!(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)))
    return make_error(std::string(what) + ": orientation is NaN or infinite");
  if (!(glm::length(q) > 1e-6f)) return make_error(std::string(what) + ": orientation quaternion is zero");
  if (Status st = validate(view.camera); !st) return make_error(std::string(what) + ": " + st.error());
  if (view.width < 1 || view.height < 1 || view.width > kMaxResolution || view.height > kMaxResolution)
    return make_error(std::string(what) + ": image size " + std::to_string(view.width) + "x" +
                      std::to_string(view.height) + " is out of range [1, " + std::to_string(kMaxResolution) + "]");
  return ok_status();
}

DMat3 intrinsics(const View& v) {
  const double f = 0.5 * double(v.height) / std::tan(0.5 * glm::radians(double(v.camera.fov_y_degrees)));
  const double cx = 0.5 * double(v.width), cy = 0.5 * double(v.height);
  DMat3 k(0.0);  // column-major: k[column][row]
  k[0][0] = f;
  k[1][1] = -f;
  k[2][0] = -cx;
  k[2][1] = -cy;
  k[2][2] = -1.0;
  return k;
}

DMat3 rotation(const Camera& camera) {
  const glm::dquat q = glm::normalize(glm::dquat(camera.orientation.w, camera.orientation.x, camera.orientation.y,
                                                 camera.orientation.z));
  return glm::mat3_cast(q);
}

bool pixel_of_direction(const View& view, DVec3 d, double& u, double& v) {
  if (!(d.z < 0.0)) return false;
  const DVec3 p = intrinsics(view) * d;
  u = p.x / p.z;
  v = p.y / p.z;
  return true;
}

DMat3 rotation_homography(const View& a, const View& b) {
  return intrinsics(b) * glm::transpose(rotation(b.camera)) * rotation(a.camera) * glm::inverse(intrinsics(a));
}

Expected<Overscan> overscan_view(const View& target, float margin) {
  if (!(std::isfinite(margin) && margin >= 0.0f && margin <= 2.0f))
    return make_error("--overscan: " + std::to_string(margin) + " must be a number in [0, 2]");
  Overscan o;
  o.margin_x = int(std::lround(double(margin) * target.width));
  o.margin_y = int(std::lround(double(margin) * target.height));
  o.view = target;
  o.view.width = target.width + 2 * o.margin_x;
  o.view.height = target.height + 2 * o.margin_y;
  if (o.view.width > kMaxResolution || o.view.height > kMaxResolution)
    return make_error("--overscan: the enlarged image " + std::to_string(o.view.width) + "x" +
                      std::to_string(o.view.height) + " exceeds " + std::to_string(kMaxResolution) + " pixels a side");
  const double t = std::tan(0.5 * glm::radians(double(target.camera.fov_y_degrees)));
  const double fov = 2.0 * glm::degrees(std::atan(t * double(o.view.height) / double(target.height)));
  if (!(fov < 179.0))
    return make_error("--overscan: the widened field of view " + std::to_string(fov) + " degrees reaches 179");
  o.view.camera.fov_y_degrees = float(fov);
  return o;
}

}  // namespace rlab::warp
