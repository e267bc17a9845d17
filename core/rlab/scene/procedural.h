// Procedural meshes and textures for the built-in scenes and the tests.
//
// Mesh conventions (scene.h): separate position / normal / uv / index arrays, three
// indices per triangle, counter-clockwise seen from the front = front face, normals unit
// and pointing out of the front face. Texture coordinates follow glTF: uv (0, 0) is the
// top-left texel (row 0 of the image), u grows to the right, v grows downward; values
// outside [0, 1] repeat (the generators use that for "uv repeat").
//
// Everything here is deterministic: noise takes an explicit seed, never rand().
#pragma once

#include <rlab/scene/scene.h>

#include <cstdint>

namespace rlab {

// UV sphere centred at the origin, poles on +-Y. `segments` slices around Y (>= 3),
// `rings` bands from pole to pole (>= 2). Vertex grid (rings + 1) x (segments + 1) (the seam
// and the poles are duplicated so uvs stay continuous); 2 segments (rings - 1) triangles
// (the pole bands have one triangle per slice, no degenerate ones). u = longitude / 2 pi
// starting at +Z toward +X, v = colatitude / pi (v = 0 at the north pole). Every vertex
// lies on the sphere, so the mesh is inscribed: its area is a little below 4 pi r^2.
Mesh make_uv_sphere(float radius, int segments, int rings);

// Plane y = 0 centred at the origin, size.x along X and size.y along Z, normal +Y,
// cells x cells quads. uv runs from (0, 0) at the (-X, -Z) corner to uv_repeat at the
// (+X, +Z) corner: uv_repeat = (n, n) tiles a texture n times per side.
Mesh make_plane(Vec2 size, Vec2 uv_repeat = {1.0f, 1.0f}, int cells = 1);

// Quad p0 p1 p2 p3 given counter-clockwise seen from its front (p0 bottom-left, p1
// bottom-right, p2 top-right, p3 top-left), flat normal, two triangles (p0 p1 p2),
// (p0 p2 p3). uv: p3 = (0, 0), p2 = (r.x, 0), p1 = (r.x, r.y), p0 = (0, r.y) with
// r = uv_repeat. The four points should be coplanar.
Mesh make_quad(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3, Vec2 uv_repeat = {1.0f, 1.0f});

// One triangle a b c (counter-clockwise seen from its front), flat normal, uvs (0,1),
// (1,1), (0.5,0).
Mesh make_triangle(Vec3 a, Vec3 b, Vec3 c);

// Axis-aligned box centred at the origin with edge lengths `size`: 24 vertices (four per
// face, so normals are flat per face), 12 triangles, each face's uv spans [0, 1]^2.
Mesh make_box(Vec3 size);

// Height field y = height * fbm(x, z) over a size x size square centred at the origin,
// cells x cells quads (2 cells^2 triangles), area-weighted vertex normals, uv in [0,1]^2.
// fbm is `octaves` of value noise (lattice values from an integer hash of the lattice
// point, octave and seed; quintic interpolation), lacunarity 2, gain 0.42, with a ridge
// fold on the upper octaves so the slopes give the shading something to show.
Mesh make_noise_terrain(int cells, float size, float height, uint32_t seed, int octaves = 7);

// The fbm used by make_noise_terrain, roughly in [-1, 1]; (x, z) in lattice units of the
// lowest octave.
float fbm_noise(float x, float z, uint32_t seed, int octaves);

// size x size texels, squares x squares cells (cell of texel (x, y) is
// (x * squares / size, y * squares / size)); cell (0, 0) and every cell whose index sum is
// even is colour a, the others b. Linear RGB.
Texture make_checkerboard(int size, int squares, Vec3 a, Vec3 b);

// A UV test pattern, size x size texels: red = u, green = v at the texel centre, blue 0.25,
// dark grid lines on the borders of an 8 x 8 cell grid, and a white cell at uv (0, 0)
// (top-left) so the orientation of a mapping can be read off the image. Linear RGB.
Texture make_uv_test_pattern(int size);

// Tangent-space normal map (texture.h apply_normal_map) of a height field: height texel
// (x, y) (texel_height, times scale, world units) over square texels texel_size world
// units wide; slopes by central differences (wrapped by `wrap`), n = normalize(-s_u, -s_up,
// 1) with s_up the slope toward the image's top, stored as 0.5 n + 0.5. A flat field gives
// (0.5, 0.5, 1) everywhere. Mip chain built.
Texture make_normal_map(const ColorImage& height, float texel_size, float scale, Wrap wrap = Wrap::repeat);

}  // namespace rlab
