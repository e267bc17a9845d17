// Cube-map panoramas and their conversion to and from the equirectangular form.
//
// Face order and orientation are OpenGL's (OpenGL 4.6 core specification sec. 8.13, table
// 8.19): faces +X, -X, +Y, -Y, +Z, -Z; for direction d the face is that of its major axis
// ma, and (s, t) = ((sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2) with
//   +X: sc = -z, tc = -y    -X: sc = +z, tc = -y
//   +Y: sc = +x, tc = +z    -Y: sc = +x, tc = -z
//   +Z: sc = +x, tc = -y    -Z: sc = -x, tc = -y
// s runs along a face's row (left to right) and t down its rows (row 0 at the top, as the
// image is on disk), the layout in which skybox images are usually stored. Texel (i, j) of an
// N x N face has its centre at ((i + 0.5) / N, (j + 0.5) / N). A lookup is bilinear within a
// face, clamped at its edges (not filtered across faces: at a face edge the error is at most
// half a texel's blend).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/panorama/equirect.h>

#include <array>
#include <string>

namespace rlab::pano {

enum CubeFace { kPosX = 0, kNegX, kPosY, kNegY, kPosZ, kNegZ };
inline constexpr const char* kCubeFaceNames[6] = {"px", "nx", "py", "ny", "pz", "nz"};

struct CubeMap {
  std::array<ColorImage, 6> faces;  // each N x N
  int size() const { return faces[0].width; }
};

// Checks that the six faces are square, non-empty and of one size; `names` name them in the error.
Expected<CubeMap> make_cube_map(std::array<ColorImage, 6> faces, const std::array<std::string, 6>& names);

struct CubeCoord {
  int face;
  Vec2 st;
};
CubeCoord direction_to_cube(Vec3 d);  // |d| > 0
Vec3 cube_to_direction(int face, Vec2 st);  // unit

Vec3 sample_cube(const CubeMap& cube, Vec3 d);  // bilinear in the face

// Each face texel's centre looked up in the panorama, trilinear with the face texel's angle.
CubeMap equirect_to_cube(const Panorama& pano, int face_size);
// Each equirectangular texel's centre looked up in the cube map (bilinear); width = 2 height.
ColorImage cube_to_equirect(const CubeMap& cube, int height);

}  // namespace rlab::pano
