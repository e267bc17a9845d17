// LAB02 mutant 'culls_back_faces': rejects det < 0 (a triangle seen from its back), so triangles seen from behind vanish and shadow rays pass through the back of a blocker
#include "../lab02.h"

namespace rlab::labs::lab02 {
namespace {

// Moller-Trumbore as a student writes it, with the mistake.
bool intersect(const rc::Ray& ray, const rc::TrianglePoints& tri, float tmax, float& t, float& b1,
               float& b2) {
  const Vec3 e1 = tri.p1 - tri.p0, e2 = tri.p2 - tri.p0;
  const Vec3 pvec = glm::cross(ray.direction, e2);
  const float det = glm::dot(e1, pvec);
  if (!(det > 0.0f)) return false;  // the mistake: the back face (det < 0) is a miss
  const float inv_det = 1.0f / det;
  const Vec3 tvec = ray.origin - tri.p0;
  const float u = glm::dot(tvec, pvec) * inv_det;
  if (!(u >= 0.0f && u <= 1.0f)) return false;
  const Vec3 qvec = glm::cross(tvec, e1);
  const float v = glm::dot(ray.direction, qvec) * inv_det;
  if (!(v >= 0.0f && u + v <= 1.0f)) return false;
  const float th = glm::dot(e2, qvec) * inv_det;
  if (!(th >= ray.tmin && th <= tmax)) return false;
  t = th;
  b1 = u;
  b2 = v;
  return true;
}

Table make() { return Table{intersect, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab02

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab02::Table, "mutant:culls_back_faces",
                        "rejects det < 0 (a triangle seen from its back), so triangles seen from behind vanish and shadow rays pass through the back of a blocker", rlab::labs::lab02::make);
