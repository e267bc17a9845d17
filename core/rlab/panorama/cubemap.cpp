#include <rlab/panorama/cubemap.h>

#include <rlab/texture/texture.h>

#include <algorithm>
#include <cmath>

namespace rlab::pano {

Expected<CubeMap> make_cube_map(std::array<ColorImage, 6> faces, const std::array<std::string, 6>& names) {
  const int n = faces[0].width;
  for (int f = 0; f < 6; ++f) {
    const ColorImage& face = faces[size_t(f)];
    if (face.width < 1 || face.width != face.height)
      return make_error(names[size_t(f)] + ": a cube-map face is square, this one is " + std::to_string(face.width) +
                        "x" + std::to_string(face.height));
    if (face.width != n)
      return make_error(names[size_t(f)] + ": the cube map's faces differ in size (" + std::to_string(face.width) +
                        " here, " + std::to_string(n) + " for " + names[0] + ")");
  }
  CubeMap cube;
  cube.faces = std::move(faces);
  return cube;
}

CubeCoord direction_to_cube(Vec3 d) {
  const float ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  int face;
  float sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = d.x >= 0.0f ? kPosX : kNegX;
    sc = d.x >= 0.0f ? -d.z : d.z, tc = -d.y, ma = ax;
  } else if (ay >= az) {
    face = d.y >= 0.0f ? kPosY : kNegY;
    sc = d.x, tc = d.y >= 0.0f ? d.z : -d.z, ma = ay;
  } else {
    face = d.z >= 0.0f ? kPosZ : kNegZ;
    sc = d.z >= 0.0f ? d.x : -d.x, tc = -d.y, ma = az;
  }
  return {face, Vec2(0.5f * (sc / ma + 1.0f), 0.5f * (tc / ma + 1.0f))};
}

Vec3 cube_to_direction(int face, Vec2 st) {
  const float sc = 2.0f * st.x - 1.0f, tc = 2.0f * st.y - 1.0f;
  Vec3 d;
  switch (face) {
    case kPosX: d = {1.0f, -tc, -sc}; break;
    case kNegX: d = {-1.0f, -tc, sc}; break;
    case kPosY: d = {sc, 1.0f, tc}; break;
    case kNegY: d = {sc, -1.0f, -tc}; break;
    case kPosZ: d = {sc, -tc, 1.0f}; break;
    default: d = {-sc, -tc, -1.0f}; break;
  }
  return glm::normalize(d);
}

Vec3 sample_cube(const CubeMap& cube, Vec3 d) {
  const CubeCoord c = direction_to_cube(d);
  const ColorImage& face = cube.faces[size_t(c.face)];
  return sample_bilinear(face, c.st, Wrap::clamp);
}

CubeMap equirect_to_cube(const Panorama& pano, int n) {
  CubeMap cube;
  // A face texel at the face centre spans atan(2 / n) radians; toward the corners less.
  const float texel = std::atan(2.0f / float(n));
  for (int f = 0; f < 6; ++f) {
    ColorImage face(n, n);
#pragma omp parallel for schedule(static)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec2 st((float(i) + 0.5f) / float(n), (float(j) + 0.5f) / float(n));
        face.at(i, j) = sample_direction(pano, cube_to_direction(f, st), texel);
      }
    cube.faces[size_t(f)] = std::move(face);
  }
  return cube;
}

ColorImage cube_to_equirect(const CubeMap& cube, int height) {
  const int width = 2 * height;
  ColorImage image(width, height);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const Vec2 uv((float(i) + 0.5f) / float(width), (float(j) + 0.5f) / float(height));
      image.at(i, j) = sample_cube(cube, equirect_to_direction(uv));
    }
  return image;
}

}  // namespace rlab::pano
