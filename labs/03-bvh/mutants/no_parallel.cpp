// LAB03 mutant 'no_parallel': treats an axis the ray is parallel to (inv_dir 0) like any
// other, so both slab distances are 0 and a box in front of an axis-parallel ray is missed
#include "../lab03.h"

#include <algorithm>

namespace rlab::labs::lab03 {
namespace {

float ray_box(const rc::RayData& ray, Vec3 lo, Vec3 hi, float tmax) {
  float tn = ray.tmin, tf = tmax;
  for (int a = 0; a < 3; ++a) {  // the mistake: no branch for inv_dir[a] == 0
    const float t0 = (lo[a] - ray.origin[a]) * ray.inv_dir[a];
    const float t1 = (hi[a] - ray.origin[a]) * ray.inv_dir[a];
    tn = std::max(tn, std::min(t0, t1));
    tf = std::min(tf, std::max(t0, t1));
  }
  tf *= lab::kSlabRobust;
  return tn <= tf ? tn : kInfinity;
}

Table make() { return Table{ray_box, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab03

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab03::Table, "mutant:no_parallel",
                        "no special case for an axis the ray is parallel to (inv_dir 0): an axis-parallel ray misses the boxes ahead",
                        rlab::labs::lab03::make);
