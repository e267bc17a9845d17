// What LAB11's tests share: the implementation under test, quadrics as text, the test meshes
// (a bumpy open patch, a sphere) and how far a simplified border strays from the outline.
#pragma once

#include "lab11.h"

#include "../framework/lab_test_support.h"

#include <rlab/scene/procedural.h>
#include <rlab/simplify/mesh_distance.h>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rlab::labs::lab11 {

inline Table under_test() { return require_table(table(implementation_under_test())); }

inline Table reference() { return require_table(table("reference")); }

inline std::string d3(const glm::dvec3& v) {
  char text[128];
  std::snprintf(text, sizeof text, "(%.9g %.9g %.9g)", v.x, v.y, v.z);
  return text;
}

inline std::string q_text(const Quadric& q) {
  char text[400];
  std::snprintf(text, sizeof text,
                "{a00 %.6g a01 %.6g a02 %.6g a11 %.6g a12 %.6g a22 %.6g | b0 %.6g b1 %.6g b2 %.6g | c %.6g | weight %.6g}",
                q.a00, q.a01, q.a02, q.a11, q.a12, q.a22, q.b0, q.b1, q.b2, q.c, q.weight);
  return text;
}

// The largest difference of the ten entries and the weight, relative to max(1, the largest entry).
inline double q_difference(const Quadric& a, const Quadric& b) {
  const double x[11] = {a.a00, a.a01, a.a02, a.a11, a.a12, a.a22, a.b0, a.b1, a.b2, a.c, a.weight};
  const double y[11] = {b.a00, b.a01, b.a02, b.a11, b.a12, b.a22, b.b0, b.b1, b.b2, b.c, b.weight};
  double scale = 1, diff = 0;
  for (int i = 0; i < 11; ++i) scale = std::max({scale, std::fabs(y[i])}), diff = std::max(diff, std::fabs(x[i] - y[i]));
  return std::isfinite(diff) ? diff / scale : INFINITY;
}

// A bumpy open patch over [-1, 1]^2 (y up), cells x cells quads: the border must stay on the
// square's outline.
inline Mesh bumpy_patch(int cells) { return make_noise_terrain(cells, 2.0f, 0.35f, 11u, 3); }

inline Mesh lab_sphere() { return make_uv_sphere(1.0f, 20, 10); }

// How far the simplified patch's border strays from the square [-1, 1]^2 (in x, z): the
// largest distance of a border vertex (on an edge with one triangle) from the outline.
inline double border_stray(const Mesh& m) {
  double worst = 0;
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  for (size_t t = 0; t < m.indices.size(); t += 3)
    for (int i = 0; i < 3; ++i) {
      uint32_t a = m.indices[t + i], b = m.indices[t + (i + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size(); ++i) {
    bool single = (i == 0 || edges[i - 1] != edges[i]) && (i + 1 == edges.size() || edges[i + 1] != edges[i]);
    if (!single) continue;
    for (uint32_t v : {edges[i].first, edges[i].second}) {
      const Vec3 p = m.positions[v];
      double d = std::min(std::fabs(1.0 - std::fabs(double(p.x))), std::fabs(1.0 - std::fabs(double(p.z))));
      worst = std::max(worst, std::isfinite(d) ? d : INFINITY);
    }
  }
  return worst;
}

// The sampled Hausdorff distance of the simplified mesh to the input, relative to the input's
// diagonal (infinite when it cannot be measured).
inline double relative_hausdorff(const Mesh& input, const Mesh& simplified) {
  if (simplified.indices.empty()) return INFINITY;
  Expected<simp::MeshDistance> d = simp::mesh_distance(input, simplified, 20000, 1);
  if (!d) return INFINITY;
  return d->hausdorff / d->diagonal;
}

}  // namespace rlab::labs::lab11
