// LAB03 mutant 'no_swap': takes t0 (lo) as the entry and t1 (hi) as the exit on every axis,
// so a ray with a negative direction component misses every box
#include "../lab03.h"

#include <algorithm>

namespace rlab::labs::lab03 {
namespace {

float ray_box(const rc::RayData& ray, Vec3 lo, Vec3 hi, float tmax) {
  float tn = ray.tmin, tf = tmax;
  for (int a = 0; a < 3; ++a) {
    if (ray.inv_dir[a] == 0.0f) {
      if (!(ray.origin[a] >= lo[a] && ray.origin[a] <= hi[a])) return kInfinity;
      continue;
    }
    tn = std::max(tn, (lo[a] - ray.origin[a]) * ray.inv_dir[a]);  // the mistake: no min/max
    tf = std::min(tf, (hi[a] - ray.origin[a]) * ray.inv_dir[a]);
  }
  tf *= lab::kSlabRobust;
  return tn <= tf ? tn : kInfinity;
}

Table make() { return Table{ray_box, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab03

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab03::Table, "mutant:no_swap",
                        "takes (lo - o) / d as the entry on every axis: a negative direction component misses every box",
                        rlab::labs::lab03::make);
