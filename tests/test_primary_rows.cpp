// The chunked primary-ray generator (primary_rows.h) against the readable one: every field
// of every ray equal, bit for bit, to make_ray_data(primary_ray(...)) (ground truth: the
// scalar per-pixel path of raycast.cpp and ray.h), on cameras in general position, looking
// along an axis (directions with exact zero components: the parallel branch), with the
// supersampling offsets and image widths that are not a multiple of the chunk.
#include <rlab/raycast/primary_rows.h>
#include "test_support.h"

#include <cstring>

using namespace rlab;
using namespace rlab::rc;

namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }
bool same_bits(Vec3 a, Vec3 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

bool same(const RayData& a, const RayData& b) {
  return same_bits(a.origin, b.origin) && same_bits(a.direction, b.direction) && same_bits(a.inv_dir, b.inv_dir) &&
         a.parallel == b.parallel && a.kx == b.kx && a.ky == b.ky && a.kz == b.kz && same_bits(a.sx, b.sx) &&
         same_bits(a.sy, b.sy) && same_bits(a.sz, b.sz) && same_bits(a.tmin, b.tmin) && same_bits(a.tmax, b.tmax);
}

struct Count {
  size_t rays = 0, bad = 0, parallel = 0;
};

Count compare(const Camera& camera, int w, int h, Vec2 offset, int chunk) {
  const PrimaryRays pr = primary_rays(camera, w, h);
  const PrimaryRowTables tables = primary_row_tables(pr, offset);
  std::vector<RayData> row(size_t(w) + size_t(kPrimaryChunk));
  Count c;
  for (int y = 0; y < h; ++y) {
    for (int x0 = 0; x0 < w; x0 += chunk) primary_ray_chunk(tables, y, x0, std::min(chunk, w - x0), &row[size_t(x0)]);
    for (int x = 0; x < w; ++x) {
      const RayData want =
          make_ray_data(primary_ray(pr, float(x) + 0.5f + offset.x, float(y) + 0.5f + offset.y));
      c.rays++;
      c.parallel += want.parallel;
      c.bad += !same(row[size_t(x)], want);
    }
  }
  return c;
}

}  // namespace

TEST_CASE("primary_ray_chunk: the rays of primary_ray and make_ray_data, bit for bit") {
  const Camera general = look_at({0.37f, 1.3f, 4.1f}, {-0.2f, 0.1f, 0.05f}, {0, 1, 0}, 50.0f, 0.05f, 80.0f);
  const Camera tilted = look_at({-3.0f, -2.0f, -1.5f}, {0.5f, 0.25f, 0.0f}, {0.3f, 1.0f, 0.1f}, 30.0f, 0.5f, 20.0f);
  Camera axis;  // at (0, 0, 5) looking down -z: the centre column and row have exact zeros
  axis.position = {0.0f, 0.0f, 5.0f};
  for (const Camera& cam : {general, tilted, axis})
    for (Vec2 offset : {Vec2(0.0f), Vec2(-0.25f, 0.375f), Vec2(0.125f, -0.5f)}) {
      for (int chunk : {kPrimaryChunk, 7}) {
        const Count c = compare(cam, 131, 47, offset, chunk);
        CHECK(c.rays == size_t(131 * 47));
        CHECK(c.bad == 0);
      }
    }
  // An odd square image seen along -z: the centre pixel's ray is (0, 0, -1), parallel to two
  // axes, and the centre row and column have one zero component.
  const Count c = compare(axis, 65, 65, Vec2(0.0f), kPrimaryChunk);
  CHECK(c.parallel > 0);
  CHECK(c.bad == 0);
}

TEST_CASE("primary_ray_chunk: a 1280x720 frame equals the per-pixel rays") {
  const Camera cam = look_at({0.1f, 0.15f, 0.45f}, {-0.02f, 0.1f, 0.0f}, {0, 1, 0}, 45.0f, 0.01f, 10.0f);
  const Count c = compare(cam, 1280, 720, Vec2(0.0f), kPrimaryChunk);
  CHECK(c.rays == size_t(1280 * 720));
  CHECK(c.bad == 0);
}
