// Procedural meshes and textures. Value noise and fbm: Perlin 1985, "An image
// synthesizer" (SIGGRAPH); Musgrave et al., Texturing & Modeling ch. 16 (fbm, ridged
// multifractal); hash: the MurmurHash3 32-bit finaliser (Appleby).
#include <rlab/scene/procedural.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace rlab {

namespace {

// Appends the quad a b c d (counter-clockwise from the front) as triangles (a b c), (a c d).
void push_quad_indices(Mesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

Vec3 face_normal(Vec3 a, Vec3 b, Vec3 c) {
  Vec3 n = glm::cross(b - a, c - a);
  float len = glm::length(n);
  return len > 0.0f ? n / len : Vec3(0, 0, 1);
}

uint32_t mix32(uint32_t h) {
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h;
}

// Lattice value in [-1, 1) from the integer lattice point and a seed.
float lattice_value(int32_t x, int32_t z, uint32_t seed) {
  uint32_t h = mix32(seed * 0x9E3779B9u ^ mix32(uint32_t(x) * 0x27D4EB2Fu ^ mix32(uint32_t(z))));
  return float(h >> 8) * (2.0f / 16777216.0f) - 1.0f;  // 24 bits -> [-1, 1)
}

float quintic(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

float value_noise(float x, float z, uint32_t seed) {
  float fx = std::floor(x), fz = std::floor(z);
  int32_t ix = int32_t(fx), iz = int32_t(fz);
  float tx = quintic(x - fx), tz = quintic(z - fz);
  float v00 = lattice_value(ix, iz, seed), v10 = lattice_value(ix + 1, iz, seed);
  float v01 = lattice_value(ix, iz + 1, seed), v11 = lattice_value(ix + 1, iz + 1, seed);
  float a = v00 + (v10 - v00) * tx;
  float b = v01 + (v11 - v01) * tx;
  return a + (b - a) * tz;
}

}  // namespace

Mesh make_uv_sphere(float radius, int segments, int rings) {
  assert(radius > 0.0f && segments >= 3 && rings >= 2);
  Mesh m;
  m.name = "uv_sphere";
  const int columns = segments + 1;
  // Vertex grid: row i at colatitude theta = pi i / rings, column j at longitude
  // phi = 2 pi j / segments measured from +Z toward +X.
  for (int i = 0; i <= rings; ++i) {
    float theta = kPi * float(i) / float(rings);
    for (int j = 0; j <= segments; ++j) {
      float phi = 2.0f * kPi * float(j) / float(segments);
      Vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      if (i == 0 || i == rings) n = Vec3(0.0f, i == 0 ? 1.0f : -1.0f, 0.0f);  // exact poles
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
      m.uvs.emplace_back(float(j) / float(segments), float(i) / float(rings));
    }
  }
  // Quads (i, j) top-left, (i+1, j) bottom-left, (i+1, j+1) bottom-right, (i, j+1)
  // top-right seen from outside: counter-clockwise. The pole rows keep the one triangle
  // that is not degenerate.
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      uint32_t a = uint32_t(i * columns + j), b = uint32_t((i + 1) * columns + j);
      uint32_t c = b + 1, d = a + 1;
      if (i != 0) m.indices.insert(m.indices.end(), {a, c, d});
      if (i != rings - 1) m.indices.insert(m.indices.end(), {a, b, c});
    }
  }
  return m;
}

Mesh make_plane(Vec2 size, Vec2 uv_repeat, int cells) {
  assert(cells >= 1);
  Mesh m;
  m.name = "plane";
  const int columns = cells + 1;
  for (int k = 0; k <= cells; ++k) {      // along Z, from -Z (uv v = 0) to +Z
    for (int i = 0; i <= cells; ++i) {    // along X
      float s = float(i) / float(cells), t = float(k) / float(cells);
      m.positions.emplace_back((s - 0.5f) * size.x, 0.0f, (t - 0.5f) * size.y);
      m.normals.emplace_back(0.0f, 1.0f, 0.0f);
      m.uvs.emplace_back(s * uv_repeat.x, t * uv_repeat.y);
    }
  }
  // Seen from +Y with +X to the right, -Z is up: (i, k) top-left, (i, k+1) bottom-left,
  // (i+1, k+1) bottom-right, (i+1, k) top-right is counter-clockwise.
  for (int k = 0; k < cells; ++k)
    for (int i = 0; i < cells; ++i) {
      uint32_t a = uint32_t(k * columns + i), b = a + uint32_t(columns);
      push_quad_indices(m, a, b, b + 1, a + 1);
    }
  return m;
}

Mesh make_quad(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3, Vec2 uv_repeat) {
  Mesh m;
  m.name = "quad";
  m.positions = {p0, p1, p2, p3};
  Vec3 n = face_normal(p0, p1, p2);
  m.normals.assign(4, n);
  m.uvs = {{0.0f, uv_repeat.y}, {uv_repeat.x, uv_repeat.y}, {uv_repeat.x, 0.0f}, {0.0f, 0.0f}};
  push_quad_indices(m, 0, 1, 2, 3);
  return m;
}

Mesh make_triangle(Vec3 a, Vec3 b, Vec3 c) {
  Mesh m;
  m.name = "triangle";
  m.positions = {a, b, c};
  m.normals.assign(3, face_normal(a, b, c));
  m.uvs = {{0.0f, 1.0f}, {1.0f, 1.0f}, {0.5f, 0.0f}};
  m.indices = {0, 1, 2};
  return m;
}

Mesh make_box(Vec3 size) {
  Mesh m;
  m.name = "box";
  Vec3 h = 0.5f * size;
  // Each face: outward normal n, texture right t and up b with t x b = n, so the corners
  // c - t - b, c + t - b, c + t + b, c - t + b are counter-clockwise seen from outside.
  struct Face {
    Vec3 n, t, b;
  };
  const Face faces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  for (const Face& f : faces) {
    uint32_t base = uint32_t(m.positions.size());
    Vec3 c = f.n * h, t = f.t * h, b = f.b * h;
    m.positions.insert(m.positions.end(), {c - t - b, c + t - b, c + t + b, c - t + b});
    m.normals.insert(m.normals.end(), 4, f.n);
    m.uvs.insert(m.uvs.end(), {{0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}});
    push_quad_indices(m, base, base + 1, base + 2, base + 3);
  }
  return m;
}

float fbm_noise(float x, float z, uint32_t seed, int octaves) {
  // Octaves 0-1 are plain value noise (the broad landforms); the higher ones are folded
  // into ridges (1 - 2|n|), which gives sharp crests and valleys for the lights to catch.
  // kGain < 0.5 keeps the fine octaves from turning the relief into spikes.
  constexpr int kFirstRidgedOctave = 2;
  constexpr float kGain = 0.42f;
  float sum = 0.0f, norm = 0.0f, amplitude = 1.0f, frequency = 1.0f;
  for (int o = 0; o < octaves; ++o) {
    float n = value_noise(x * frequency, z * frequency, seed + uint32_t(o) * 1013u);
    if (o >= kFirstRidgedOctave) n = 1.0f - 2.0f * std::abs(n);
    sum += amplitude * n;
    norm += amplitude;
    amplitude *= kGain;
    frequency *= 2.0f;
  }
  return norm > 0.0f ? sum / norm : 0.0f;
}

Mesh make_noise_terrain(int cells, float size, float height, uint32_t seed, int octaves) {
  assert(cells >= 1 && size > 0.0f);
  // The lowest octave has 4 lattice cells across the terrain, so 7 octaves reach 256
  // cells: about one mesh cell per finest-octave cell at cells = 256.
  constexpr float kLatticeCellsAcross = 4.0f;
  Mesh m;
  m.name = "noise_terrain";
  const int columns = cells + 1;
  m.positions.reserve(size_t(columns) * size_t(columns));
  m.uvs.reserve(size_t(columns) * size_t(columns));
  for (int k = 0; k <= cells; ++k) {
    for (int i = 0; i <= cells; ++i) {
      float s = float(i) / float(cells), t = float(k) / float(cells);
      float y = height * fbm_noise(s * kLatticeCellsAcross, t * kLatticeCellsAcross, seed, octaves);
      m.positions.emplace_back((s - 0.5f) * size, y, (t - 0.5f) * size);
      m.uvs.emplace_back(s, t);
    }
  }
  m.indices.reserve(size_t(cells) * size_t(cells) * 6);
  for (int k = 0; k < cells; ++k)
    for (int i = 0; i < cells; ++i) {
      uint32_t a = uint32_t(k * columns + i), b = a + uint32_t(columns);
      push_quad_indices(m, a, b, b + 1, a + 1);  // counter-clockwise seen from +Y, as make_plane
    }
  compute_vertex_normals(m);
  return m;
}

Texture make_checkerboard(int size, int squares, Vec3 a, Vec3 b) {
  assert(size > 0 && squares > 0);
  Texture tex;
  tex.name = "checkerboard " + std::to_string(size) + "px " + std::to_string(squares) + "x" +
             std::to_string(squares);
  tex.texels = ColorImage(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      int cx = int(int64_t(x) * squares / size), cy = int(int64_t(y) * squares / size);
      tex.texels.at(x, y) = (cx + cy) % 2 == 0 ? a : b;
    }
  build_mipmaps(tex);
  return tex;
}

Texture make_uv_test_pattern(int size) {
  assert(size > 0);
  constexpr int kCells = 8;
  constexpr float kLine = 0.05f;  // grid line darkness
  Texture tex;
  tex.name = "uv test pattern " + std::to_string(size) + "px";
  tex.texels = ColorImage(size, size);
  int line_width = std::max(1, size / 128);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      float u = (float(x) + 0.5f) / float(size), v = (float(y) + 0.5f) / float(size);
      int cx = x * kCells / size, cy = y * kCells / size;
      int in_x = x - cx * size / kCells, in_y = y - cy * size / kCells;
      Vec3 c(u, v, 0.25f);
      if (cx == 0 && cy == 0) c = Vec3(1.0f);  // the uv (0, 0) corner
      if (in_x < line_width || in_y < line_width) c = Vec3(kLine);
      tex.texels.at(x, y) = c;
    }
  build_mipmaps(tex);
  return tex;
}

Texture make_normal_map(const ColorImage& height, float texel_size, float scale, Wrap wrap) {
  Texture tex;
  tex.name = "normal map from height";
  tex.wrap = wrap;
  tex.texels = ColorImage(height.width, height.height);
  auto h = [&](int x, int y) {
    return texel_height(height.at(wrap_index(x, height.width, wrap), wrap_index(y, height.height, wrap)));
  };
  for (int y = 0; y < height.height; ++y)
    for (int x = 0; x < height.width; ++x) {
      // Slopes along +u (image right) and along the image's up (-v), world units per world unit.
      float su = scale * (h(x + 1, y) - h(x - 1, y)) / (2.0f * texel_size);
      float sup = -scale * (h(x, y + 1) - h(x, y - 1)) / (2.0f * texel_size);
      Vec3 n = glm::normalize(Vec3(-su, -sup, 1.0f));
      tex.texels.at(x, y) = 0.5f * n + 0.5f;
    }
  build_mipmaps(tex);
  return tex;
}

}  // namespace rlab
