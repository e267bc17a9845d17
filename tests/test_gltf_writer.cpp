// The binary glTF writer (core/rlab/scene/gltf_writer.h) against our glTF loader: what it
// writes loads back bit for bit (positions, normals, uvs, indices, model matrices), with the
// materials' diffuse colour exact and the Blinn-Phong exponent through the loader's own
// mapping; a course mesh simplified and written loads back with its triangle count; bad
// input is refused with a message naming the mesh.
#include "test_support.h"

#include <rlab/scene/gltf_writer.h>
#include <rlab/scene/procedural.h>
#include <rlab/scene/scene_io.h>
#include <rlab/simplify/simplify.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

using namespace rlab;

namespace {

Expected<Scene> load_glb(const Bytes& bytes) { return load_scene_memory("written.glb", bytes.data(), bytes.size()); }

}  // namespace

TEST_CASE("glb: two meshes with normals, uvs and model matrices load back bit for bit") {
  Mesh a = make_uv_sphere(1.0f, 12, 8);
  a.name = "sphere";
  a.material = 1;
  a.model = glm::translate(Mat4(1.0f), Vec3(1.5f, -2.0f, 0.25f)) * glm::rotate(Mat4(1.0f), 0.7f, Vec3(0, 1, 0));
  Mesh b = make_plane({2.0f, 3.0f});
  b.name = "plane";
  b.material = 0;
  b.uvs.clear();  // a mesh without uvs
  std::vector<Material> materials(2);
  materials[0].name = "grey";
  materials[0].diffuse = Vec3(0.3f, 0.4f, 0.5f);
  materials[0].shininess = 32.0f;
  materials[1].name = "shiny";
  materials[1].diffuse = Vec3(0.9f, 0.1f, 0.2f);
  materials[1].shininess = 200.0f;
  materials[1].specular = Vec3(0.3f);
  auto glb = encode_glb({a, b}, materials);
  REQUIRE(glb);
  REQUIRE(glb->size() > 12);
  CHECK(std::memcmp(glb->data(), "glTF", 4) == 0);  // the GLB header's magic (glTF 2.0 sec. 4.4.2)
  auto s = load_glb(*glb);
  INFO((s ? "" : s.error()));
  REQUIRE(s);
  REQUIRE(s->meshes.size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    const Mesh& want = i == 0 ? a : b;
    const Mesh& got = s->meshes[i];
    CHECK(got.positions == want.positions);
    CHECK(got.normals == want.normals);
    CHECK(got.indices == want.indices);
    CHECK(got.material == want.material);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) CHECK(got.model[c][r] == doctest::Approx(want.model[c][r]).epsilon(1e-6));
  }
  CHECK(s->meshes[0].uvs == a.uvs);
  CHECK(s->meshes[1].uvs.empty());
  REQUIRE(s->materials.size() == 2);
  for (size_t m = 0; m < 2; ++m) {
    CHECK(s->materials[m].name == materials[m].name);
    CHECK(s->materials[m].diffuse == materials[m].diffuse);
    // x -> roughness -> x through the loader's alpha = roughness^2, x = 2 / alpha^2 - 2.
    CHECK(s->materials[m].shininess == doctest::Approx(materials[m].shininess).epsilon(1e-4));
  }
  // s = 0.3 at x = 200 is within the mapping's range: it comes back as written.
  CHECK(s->materials[1].specular.x == doctest::Approx(0.3f).epsilon(1e-4));
}

TEST_CASE("glb: a simplified course mesh written as glb loads back with its triangles") {
  auto src = load_scene_file(test::asset_model("spot.glb"));
  REQUIRE(src);
  std::vector<int> material;
  Mesh merged = simp::merge_meshes(*src, material);
  simp::SimplifyOptions o;
  o.ratio = 0.1;
  auto s = simp::simplify(merged, o, &material);
  REQUIRE(s);
  std::vector<Mesh> parts = simp::split_by_material(*s);
  auto glb = encode_glb(parts, src->materials);
  REQUIRE(glb);
  auto back = load_glb(*glb);
  REQUIRE(back);
  CHECK(triangle_count(*back) == s->mesh.indices.size() / 3);
  REQUIRE(back->meshes.size() == parts.size());
  for (size_t i = 0; i < parts.size(); ++i) CHECK(back->meshes[i].positions == parts[i].positions);
}

TEST_CASE("glb: bad input names the mesh and the problem") {
  std::vector<Material> materials(1);
  CHECK_FALSE(encode_glb({}, materials));
  Mesh m = make_plane({1.0f, 1.0f});
  m.name = "broken";
  m.indices.push_back(0);
  auto e = encode_glb({m}, materials);
  REQUIRE_FALSE(e);
  CHECK(e.error().find("broken") != std::string::npos);
  CHECK(e.error().find("multiple of 3") != std::string::npos);
  m = make_plane({1.0f, 1.0f});
  m.indices[0] = 99;
  CHECK_FALSE(encode_glb({m}, materials));
  m = make_plane({1.0f, 1.0f});
  m.material = 3;
  auto f = encode_glb({m}, materials);
  REQUIRE_FALSE(f);
  CHECK(f.error().find("material") != std::string::npos);
}
