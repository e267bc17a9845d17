// scene_io: glTF and OBJ loading. Every file is generated here, at test time, into a temp
// folder; the course's meshes in assets/models are checked too.
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include <rlab/scene/scene_io.h>
#include "test_support.h"

namespace {

using namespace rlab;
namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

void write_bytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

std::vector<uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string base64(const std::vector<uint8_t>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    uint32_t v = uint32_t(data[i]) << 16 | uint32_t(data[i + 1]) << 8 | data[i + 2];
    for (int k = 3; k >= 0; --k) out += table[(v >> (6 * k)) & 63];
  }
  if (i + 1 == data.size()) {
    uint32_t v = uint32_t(data[i]) << 16;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == data.size()) {
    uint32_t v = uint32_t(data[i]) << 16 | uint32_t(data[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string data_uri(const std::vector<uint8_t>& data) {
  return "data:application/octet-stream;base64," + base64(data);
}

// Little-endian binary buffer builder.
struct ByteWriter {
  std::vector<uint8_t> data;
  void f32(float v) {
    uint8_t b[4];
    std::memcpy(b, &v, 4);
    data.insert(data.end(), b, b + 4);
  }
  void u16(uint16_t v) {
    data.push_back(uint8_t(v & 0xFF));
    data.push_back(uint8_t(v >> 8));
  }
  void u32(uint32_t v) {
    for (int k = 0; k < 4; ++k) data.push_back(uint8_t(v >> (8 * k)));
  }
  void vec3(Vec3 v) {
    f32(v.x);
    f32(v.y);
    f32(v.z);
  }
  void pad4(uint8_t fill = 0) {
    while (data.size() % 4) data.push_back(fill);
  }
};

// A GLB container: 12-byte header, JSON chunk (padded with spaces), BIN chunk (zeros).
std::vector<uint8_t> make_glb(std::string json, std::vector<uint8_t> bin) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin.push_back(0);
  ByteWriter out;
  uint32_t length = uint32_t(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size()));
  out.data = {'g', 'l', 'T', 'F'};
  out.u32(2);
  out.u32(length);
  out.u32(uint32_t(json.size()));
  out.u32(0x4E4F534Au);  // "JSON"
  out.data.insert(out.data.end(), json.begin(), json.end());
  if (!bin.empty()) {
    out.u32(uint32_t(bin.size()));
    out.u32(0x004E4942u);  // "BIN\0"
    out.data.insert(out.data.end(), bin.begin(), bin.end());
  }
  return out.data;
}

bool near3(Vec3 a, Vec3 b, float eps = 1e-5f) { return glm::length(a - b) <= eps; }

// The error message of a load that must fail; also checks it names the file and is one line.
std::string load_error(const fs::path& path) {
  std::vector<std::string> warnings;
  auto scene = load_scene_file(path.string(), &warnings);
  REQUIRE_MESSAGE(!scene.ok(), path.string() << " loaded but should not have");
  const std::string& msg = scene.error();
  CHECK_MESSAGE(msg.find(path.filename().string()) != std::string::npos, msg);
  CHECK_MESSAGE(msg.find('\n') == std::string::npos, msg);
  return msg;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// ---- a two-node .gltf with a data-URI buffer --------------------------------------------

// One triangle (0,0,0) (1,0,0) (0,1,0) indexed with unsigned shorts; bytes 0..35 positions,
// 36..41 indices.
std::vector<uint8_t> triangle_buffer() {
  ByteWriter b;
  b.vec3({0, 0, 0});
  b.vec3({1, 0, 0});
  b.vec3({0, 1, 0});
  b.u16(0);
  b.u16(1);
  b.u16(2);
  b.pad4();
  return b.data;
}

// Parent node: matrix = translate(10, 0, 0) * scale(2) (column-major). Child: the mesh,
// rotation 90 degrees about +Z, translation (0, 1, 0).
std::string two_node_gltf(const std::string& buffer_uri, size_t byte_length,
                          const std::string& position_accessor_extra = "",
                          const std::string& primitive_extra = "") {
  return R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [
    {"name": "parent", "children": [1],
     "matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 10,0,0,1]},
    {"name": "child", "mesh": 0, "translation": [0, 1, 0],
     "rotation": [0, 0, 0.70710678, 0.70710678]}
  ],
  "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1,
              "material": 0)" +
         primitive_extra + R"(}]}],
  "materials": [{"name": "blue", "pbrMetallicRoughness": {
      "baseColorFactor": [0.2, 0.4, 0.6, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5}}],
  "buffers": [{"uri": ")" +
         buffer_uri + R"(", "byteLength": )" + std::to_string(byte_length) + R"(}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 36},
    {"buffer": 0, "byteOffset": 36, "byteLength": 6}
  ],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3")" +
         position_accessor_extra + R"(},
    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}
  ]
})";
}

}  // namespace

TEST_CASE("scene_io gltf: node hierarchy, TRS and matrix, material mapping") {
  auto dir = test::temp_dir("io_gltf_nodes");
  auto buf = triangle_buffer();
  fs::path file = dir / "two_nodes.gltf";
  write_text(file, two_node_gltf(data_uri(buf), buf.size()));

  std::vector<std::string> warnings;
  auto scene = load_scene_file(file.string(), &warnings);
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  CHECK(scene->name == "two_nodes.gltf");
  REQUIRE(scene->meshes.size() == 1);
  const Mesh& m = scene->meshes[0];
  REQUIRE(m.positions.size() == 3);
  CHECK(m.indices == std::vector<uint32_t>{0, 1, 2});
  // world = T(10,0,0) S(2) * T(0,1,0) Rz(90):
  //   (0,0,0) -> (10,2,0); (1,0,0) -> Rz (0,1,0) -> (0,2,0) -> (0,4,0) -> (10,4,0);
  //   (0,1,0) -> Rz (-1,0,0) -> (-1,1,0) -> (-2,2,0) -> (8,2,0).
  WorldGeometry world = flatten(*scene);
  CHECK(near3(world.positions[0], {10, 2, 0}));
  CHECK(near3(world.positions[1], {10, 4, 0}));
  CHECK(near3(world.positions[2], {8, 2, 0}));
  // Normals computed (none in the file): the triangle is CCW in the xy plane -> +Z, and
  // the rotation and the uniform scale keep +Z.
  REQUIRE(m.normals.size() == 3);
  CHECK(near3(m.normals[0], {0, 0, 1}));
  CHECK(near3(world.normals[1], {0, 0, 1}));

  // Material: d = baseColorFactor; s = mix(0.04, 0.5, 0) * (1 - 0.5) = 0.02;
  // alpha = 0.25, x = 2 / 0.0625 - 2 = 30.
  REQUIRE(scene->materials.size() == 1);
  const Material& mat = scene->materials[size_t(m.material)];
  CHECK(mat.name == "blue");
  CHECK(near3(mat.diffuse, {0.2f, 0.4f, 0.6f}));
  CHECK(near3(mat.specular, Vec3(0.02f)));
  CHECK(mat.shininess == doctest::Approx(30.0f));
  CHECK(mat.diffuse_texture == -1);
  // No lights in the file: the default rig (3 directional lights).
  CHECK(scene->lights.size() == 3);
  CHECK(!scene->camera.has_value());
  CHECK(warnings.empty());
}

TEST_CASE("scene_io gltf: default material values for metallic = roughness = 1 and mirrors") {
  auto dir = test::temp_dir("io_gltf_mat");
  auto buf = triangle_buffer();
  std::string json = two_node_gltf(data_uri(buf), buf.size());
  // glTF defaults (metallic 1, roughness 1): s = 0.5 * 0 = 0, x = clamp(0) = 1.
  std::string defaults = json;
  defaults.replace(defaults.find("\"metallicFactor\": 0.0, \"roughnessFactor\": 0.5"),
                   std::strlen("\"metallicFactor\": 0.0, \"roughnessFactor\": 0.5"),
                   "\"metallicFactor\": 1.0");
  write_text(dir / "defaults.gltf", defaults);
  auto a = load_scene_file((dir / "defaults.gltf").string());
  REQUIRE_MESSAGE(a.ok(), a.error());
  CHECK(near3(a->materials[0].specular, Vec3(0.0f)));
  CHECK(a->materials[0].shininess == doctest::Approx(1.0f));
  // A metallic mirror (roughness 0): s = 0.5, x clamped to 1000.
  std::string mirror = json;
  mirror.replace(mirror.find("\"metallicFactor\": 0.0, \"roughnessFactor\": 0.5"),
                 std::strlen("\"metallicFactor\": 0.0, \"roughnessFactor\": 0.5"),
                 "\"metallicFactor\": 1.0, \"roughnessFactor\": 0.0");
  write_text(dir / "mirror.gltf", mirror);
  auto b = load_scene_file((dir / "mirror.gltf").string());
  REQUIRE_MESSAGE(b.ok(), b.error());
  CHECK(near3(b->materials[0].specular, Vec3(0.5f)));
  CHECK(b->materials[0].shininess == doctest::Approx(1000.0f));
}

TEST_CASE("scene_io gltf: external buffer file, and no default scene (all root nodes)") {
  auto dir = test::temp_dir("io_gltf_external");
  auto buf = triangle_buffer();
  write_bytes(dir / "tri.bin", buf);
  std::string json = two_node_gltf("tri.bin", buf.size());
  json.erase(json.find("\"scene\": 0,"), std::strlen("\"scene\": 0,"));
  write_text(dir / "external.gltf", json);
  auto scene = load_scene_file((dir / "external.gltf").string());
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  REQUIRE(scene->meshes.size() == 1);  // node 1 is a child, so only node 0 is a root
  CHECK(near3(flatten(*scene).positions[1], {10, 4, 0}));
}

namespace {

// A .glb: two non-indexed triangles (a 2x2 square in z = 0, centred at the origin) with
// normals, a camera, a directional light pointing down, a point light and a spot light.
std::vector<uint8_t> square_glb(bool with_spot = true) {
  ByteWriter bin;
  Vec3 p[6] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  for (Vec3 v : p) bin.vec3(v);
  for (int i = 0; i < 6; ++i) bin.vec3({0, 0, 1});
  std::string json = R"({
  "asset": {"version": "2.0"},
  "extensionsUsed": ["KHR_lights_punctual"],
  "extensions": {"KHR_lights_punctual": {"lights": [
    {"type": "directional", "color": [1.0, 0.5, 0.25], "intensity": 2.0},
    {"type": "point", "intensity": 9.0},
    {"type": "spot", "intensity": 4.0, "spot": {"outerConeAngle": 0.5}}
  ]}},
  "scene": 0,
  "scenes": [{"nodes": [0, 1, 2, 3, 4)" +
                     std::string(with_spot ? ", 5" : "") + R"(]}],
  "nodes": [
    {"mesh": 0},
    {"name": "cam", "camera": 0, "translation": [0, 0, 10]},
    {"name": "cam2", "camera": 1, "translation": [5, 5, 5]},
    {"name": "sun", "rotation": [-0.70710678, 0, 0, 0.70710678],
     "extensions": {"KHR_lights_punctual": {"light": 0}}},
    {"name": "bulb", "translation": [0, 3, 0], "extensions": {"KHR_lights_punctual": {"light": 1}}},
    {"name": "spot", "translation": [0, 0, 2], "extensions": {"KHR_lights_punctual": {"light": 2}}}
  ],
  "cameras": [
    {"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}},
    {"type": "perspective", "perspective": {"yfov": 0.3, "znear": 0.5, "zfar": 50}}
  ],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "mode": 4}]}],
  "buffers": [{"byteLength": 144}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 144, "byteStride": 12}],
  "accessors": [
    {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 6, "type": "VEC3",
     "min": [-1, -1, 0], "max": [1, 1, 0]},
    {"bufferView": 0, "byteOffset": 72, "componentType": 5126, "count": 6, "type": "VEC3"}
  ]
})";
  return make_glb(json, bin.data);
}

}  // namespace

TEST_CASE("scene_io glb: hand-written GLB, non-indexed primitive, camera, punctual lights") {
  auto dir = test::temp_dir("io_glb");
  fs::path file = dir / "square.glb";
  write_bytes(file, square_glb());
  std::vector<std::string> warnings;
  auto scene = load_scene_file(file.string(), &warnings);
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  REQUIRE(scene->meshes.size() == 1);
  const Mesh& m = scene->meshes[0];
  CHECK(m.positions.size() == 6);
  CHECK(m.indices == std::vector<uint32_t>{0, 1, 2, 3, 4, 5});
  CHECK(triangle_count(*scene) == 2);
  CHECK(near3(m.positions[4], {1, 1, 0}));
  CHECK(near3(m.normals[5], {0, 0, 1}));
  // No material in the file: one default material.
  REQUIRE(scene->materials.size() == 1);
  CHECK(m.material == 0);

  // The first perspective camera in traversal order: node 1, yfov 0.8 rad = 45.837 deg,
  // no zfar -> 2 * distance to the farthest box corner = 2 * sqrt(1 + 1 + 100).
  REQUIRE(scene->camera.has_value());
  const Camera& cam = *scene->camera;
  CHECK(near3(cam.position, {0, 0, 10}));
  CHECK(cam.fov_y_degrees == doctest::Approx(0.8 * 180.0 / 3.14159265358979).epsilon(1e-5));
  CHECK(cam.near_plane == doctest::Approx(0.1f));
  CHECK(cam.far_plane == doctest::Approx(2.0 * std::sqrt(102.0)).epsilon(1e-5));
  CHECK(near3(camera_forward(cam), {0, 0, -1}));

  // Lights in node order: the sun (node rotated -90 degrees about X: -Z -> -Y), the
  // point light 3 from the box centre (9 cd / 3^2 = 1), the spot as a point (4 / 2^2 = 1).
  REQUIRE(scene->lights.size() == 3);
  const Light& sun = scene->lights[0];
  CHECK(sun.type == LightType::directional);
  CHECK(near3(sun.direction, {0, -1, 0}));
  CHECK(near3(sun.intensity, {2.0f, 1.0f, 0.5f}));
  const Light& bulb = scene->lights[1];
  CHECK(bulb.type == LightType::point);
  CHECK(near3(bulb.position, {0, 3, 0}));
  CHECK(near3(bulb.intensity, Vec3(1.0f)));
  const Light& spot = scene->lights[2];
  CHECK(spot.type == LightType::point);
  CHECK(near3(spot.intensity, Vec3(1.0f)));
  bool spot_warned = false;
  for (const auto& w : warnings) spot_warned |= contains(w, "spot") && contains(w, "square.glb");
  CHECK_MESSAGE(spot_warned, "expected a warning about the spot light");
}

TEST_CASE("scene_io gltf: baseColorTexture decoded sRGB -> linear; missing image -> warning") {
  auto dir = test::temp_dir("io_gltf_texture");
  // A 2x1 PNG: sRGB codes 188 (linear ~0.5) and 255.
  REQUIRE(write_png_rgb8((dir / "tex.png").string(), 2, 1, {188, 188, 188, 255, 0, 0}).ok());
  auto png = read_bytes(dir / "tex.png");
  REQUIRE(!png.empty());
  auto buf = triangle_buffer();
  std::string json = two_node_gltf(data_uri(buf), buf.size());
  std::string material_tex = R"("pbrMetallicRoughness": {"baseColorTexture": {"index": 0},)";
  json.replace(json.find(R"("pbrMetallicRoughness": {)"),
               std::strlen(R"("pbrMetallicRoughness": {)"), material_tex);
  std::string with_images =
      json.substr(0, json.rfind('}')) +
      R"(, "textures": [{"source": 0}], "images": [{"uri": "data:image/png;base64,)" + base64(png) +
      R"("}]})";
  write_text(dir / "textured.gltf", with_images);
  std::vector<std::string> warnings;
  auto scene = load_scene_file((dir / "textured.gltf").string(), &warnings);
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  REQUIRE(scene->textures.size() == 1);
  const Material& mat = scene->materials[0];
  REQUIRE(mat.diffuse_texture == 0);
  const ColorImage& t = scene->textures[0].texels;
  REQUIRE(t.width == 2);
  REQUIRE(t.height == 1);
  CHECK(t.at(0, 0).x == doctest::Approx(srgb_to_linear(188.0f / 255.0f)));
  CHECK(t.at(0, 0).x == doctest::Approx(0.5).epsilon(0.01));
  CHECK(near3(t.at(1, 0), {1, 0, 0}));
  CHECK(warnings.empty());

  // The same with an image file that does not exist: a warning, flat colour.
  std::string missing = json.substr(0, json.rfind('}')) +
                        R"(, "textures": [{"source": 0}], "images": [{"uri": "nope.png"}]})";
  write_text(dir / "missing_image.gltf", missing);
  warnings.clear();
  auto flat = load_scene_file((dir / "missing_image.gltf").string(), &warnings);
  REQUIRE_MESSAGE(flat.ok(), flat.error());
  CHECK(flat->materials[0].diffuse_texture == -1);
  CHECK(flat->textures.empty());
  CHECK(!warnings.empty());
  for (const auto& w : warnings) CHECK_MESSAGE(contains(w, "missing_image.gltf"), w);

  // A corrupt embedded image: a warning, flat colour.
  std::string corrupt =
      json.substr(0, json.rfind('}')) +
      R"(, "textures": [{"source": 0}], "images": [{"uri": "data:image/png;base64,AAAAAAAA"}]})";
  write_text(dir / "corrupt_image.gltf", corrupt);
  warnings.clear();
  auto flat2 = load_scene_file((dir / "corrupt_image.gltf").string(), &warnings);
  REQUIRE_MESSAGE(flat2.ok(), flat2.error());
  CHECK(flat2->materials[0].diffuse_texture == -1);
  CHECK(!warnings.empty());
}

TEST_CASE("scene_io gltf: TEXCOORD_0 as normalized unsigned bytes, unsigned byte indices") {
  auto dir = test::temp_dir("io_gltf_uv");
  ByteWriter b;
  b.vec3({0, 0, 0});
  b.vec3({1, 0, 0});
  b.vec3({0, 1, 0});                                         // 0..35
  b.data.insert(b.data.end(), {0, 0, 255, 0, 0, 51, 0, 0});  // 36..43: uv u8 (+ padding)
  b.data.insert(b.data.end(), {2, 1, 0, 0});  // 44..47: indices u8 (reversed winding)
  std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "scene": 0,
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2}]}],
  "buffers": [{"uri": ")" +
                     data_uri(b.data) + R"(", "byteLength": 48}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 8},
                  {"buffer": 0, "byteOffset": 44, "byteLength": 3}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
    {"bufferView": 1, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC2"},
    {"bufferView": 2, "componentType": 5121, "count": 3, "type": "SCALAR"}]})";
  write_text(dir / "uv.gltf", json);
  auto scene = load_scene_file((dir / "uv.gltf").string());
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  const Mesh& m = scene->meshes[0];
  CHECK(m.indices == std::vector<uint32_t>{2, 1, 0});
  REQUIRE(m.uvs.size() == 3);
  CHECK(m.uvs[1].x == doctest::Approx(1.0f));
  CHECK(m.uvs[2].y == doctest::Approx(0.2f));
  CHECK(near3(m.normals[0], {0, 0, -1}));  // clockwise seen from +Z
}

// ---- OBJ ------------------------------------------------------------------------------------

TEST_CASE("scene_io obj: quad -> 2 triangles, (v, vt, vn) dedup, MTL Kd/Ks/Ns, v flipped") {
  auto dir = test::temp_dir("io_obj_quad");
  write_text(dir / "quad.mtl",
             "newmtl red\nKd 0.8 0.1 0.2\nKs 0.3 0.25 0.2\nNs 50\n"
             "newmtl shiny\nKd 0.1 0.1 0.1\nKs 1 1 1\nNs 5000\n");
  write_text(dir / "quad.obj",
             "mtllib quad.mtl\n"
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
             "vn 0 0 1\n"
             "usemtl red\n"
             "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
             "usemtl shiny\n"
             "f 1/1/1 3/3/1 4/4/1\n");
  std::vector<std::string> warnings;
  auto scene = load_scene_file((dir / "quad.obj").string(), &warnings);
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  CHECK(scene->name == "quad.obj");
  CHECK(triangle_count(*scene) == 3);
  REQUIRE(scene->materials.size() == 2);
  const Material& red = scene->materials[0];
  CHECK(red.name == "red");
  CHECK(near3(red.diffuse, {0.8f, 0.1f, 0.2f}));
  CHECK(near3(red.specular, {0.3f, 0.25f, 0.2f}));
  CHECK(red.shininess == doctest::Approx(50.0f));
  CHECK(red.diffuse_texture == -1);
  CHECK(scene->materials[1].shininess == doctest::Approx(1000.0f));  // Ns clamped
  REQUIRE(scene->meshes.size() == 2);                                // split by material
  const Mesh& quad = scene->meshes[0];
  CHECK(quad.material == 0);
  CHECK(scene->meshes[1].material == 1);
  CHECK(quad.indices.size() == 6);
  CHECK(quad.positions.size() == 4);  // 6 corners, 4 unique (v, vt, vn) triples
  // Both diagonals have the same length: split along 0-2, both triangles CCW from +Z.
  for (size_t t = 0; t < 2; ++t) {
    Vec3 a = quad.positions[quad.indices[3 * t]], b = quad.positions[quad.indices[3 * t + 1]],
         c = quad.positions[quad.indices[3 * t + 2]];
    CHECK(glm::cross(b - a, c - a).z == doctest::Approx(1.0f));
  }
  // OBJ v up -> ours down: vt (0, 0) at vertex 1 becomes (0, 1).
  REQUIRE(quad.uvs.size() == 4);
  for (size_t i = 0; i < quad.positions.size(); ++i) {
    Vec3 p = quad.positions[i];
    CHECK(quad.uvs[i].x == doctest::Approx(p.x));
    CHECK(quad.uvs[i].y == doctest::Approx(1.0f - p.y));
    CHECK(near3(quad.normals[i], {0, 0, 1}));
  }
}

TEST_CASE("scene_io obj: no normals -> area-weighted computed normals; polygons as fans") {
  auto dir = test::temp_dir("io_obj_normals");
  // A flat quad in z = 2 and a pentagon in the plane x = 5, facing +X.
  write_text(dir / "flat.obj",
             "v 0 0 2\nv 2 0 2\nv 2 1 2\nv 0 1 2\n"
             "v 5 0 0\nv 5 1 0\nv 5 1.5 1\nv 5 1 2\nv 5 0 2\n"
             "f 1 2 3 4\n"
             "o penta\n"
             "f 5 6 7 8 9\n");
  std::vector<std::string> warnings;
  auto scene = load_scene_file((dir / "flat.obj").string(), &warnings);
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  REQUIRE(scene->meshes.size() == 2);
  const Mesh& quad = scene->meshes[0];
  CHECK(quad.indices.size() == 6);
  REQUIRE(quad.normals.size() == 4);
  for (Vec3 n : quad.normals) CHECK(near3(n, {0, 0, 1}));
  CHECK(quad.uvs.empty());
  const Mesh& penta = scene->meshes[1];
  CHECK(penta.name == "penta");
  CHECK(penta.indices.size() == 9);  // 5-gon -> 3 triangles
  // y from 0 up to 1.5 and z from 0 to 2: (0,1,0) x (0,0.5,1) = +X.
  for (Vec3 n : penta.normals) CHECK(near3(n, {1, 0, 0}));
  // No MTL: one default material; no lights: the default rig.
  REQUIRE(scene->materials.size() == 1);
  CHECK(scene->materials[0].name == "default");
  CHECK(scene->lights.size() == default_light_rig().size());
  CHECK(warnings.empty());
}

TEST_CASE("scene_io obj: map_Kd loaded relative to the OBJ; missing map_Kd -> warning, no error") {
  auto dir = test::temp_dir("io_obj_textures");
  fs::create_directories(dir / "tex");
  REQUIRE(write_png_rgb8((dir / "tex" / "wood.png").string(), 1, 1, {188, 0, 255}).ok());
  write_text(dir / "m.mtl",
             "newmtl wood\nKd 1 1 1\nmap_Kd tex/wood.png\n"
             "newmtl ghost\nKd 0.5 0.6 0.7\nmap_Kd tex/does_not_exist.png\n");
  write_text(dir / "m.obj",
             "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
             "usemtl wood\nf 1/1 2/2 3/3\nusemtl ghost\nf 1/1 3/3 2/2\n");
  // Load from another working directory: the texture path must not depend on it.
  std::vector<std::string> warnings;
  auto scene = load_scene_file((dir / "m.obj").string(), &warnings);
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  REQUIRE(scene->materials.size() == 2);
  REQUIRE(scene->textures.size() == 1);
  CHECK(scene->materials[0].diffuse_texture == 0);
  CHECK(scene->textures[0].texels.at(0, 0).x == doctest::Approx(0.5).epsilon(0.01));
  CHECK(scene->textures[0].texels.at(0, 0).z == doctest::Approx(1.0f));
  const Material& ghost = scene->materials[1];
  CHECK(ghost.diffuse_texture == -1);
  CHECK(near3(ghost.diffuse, {0.5f, 0.6f, 0.7f}));
  REQUIRE(warnings.size() == 1);
  CHECK_MESSAGE(contains(warnings[0], "m.obj"), warnings[0]);
  CHECK_MESSAGE(contains(warnings[0], "does_not_exist.png"), warnings[0]);

  // A corrupt texture file: also a warning.
  write_text(dir / "tex" / "wood.png", "not a png");
  warnings.clear();
  auto again = load_scene_file((dir / "m.obj").string(), &warnings);
  REQUIRE_MESSAGE(again.ok(), again.error());
  CHECK(again->textures.empty());
  CHECK(warnings.size() == 2);

  // A missing .mtl: a warning, default material.
  write_text(dir / "nomtl.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  warnings.clear();
  auto nomtl = load_scene_file((dir / "nomtl.obj").string(), &warnings);
  REQUIRE_MESSAGE(nomtl.ok(), nomtl.error());
  CHECK(nomtl->materials.size() == 1);
  CHECK(!warnings.empty());
}

// ---- the real meshes ------------------------------------------------------------------------

TEST_CASE("scene_io the course's meshes: triangle counts, the .glb files and spot.obj") {
  struct Model {
    const char* name;
    size_t triangles;
  };
  const Model models[] = {{"stanford-bunny", 69451}, {"spot", 5856}, {"teapot", 6320},
                          {"suzanne", 968},          {"cow", 5804},  {"fandisk", 12946}};
  for (const Model& m : models) {
    for (const char* ext : {".glb", ".obj"}) {
      // assets/ ships every mesh as .glb and spot also as .obj (its texture coordinates).
      if (std::string(ext) == ".obj" && std::string(m.name) != "spot") continue;
      std::string file = test::asset_model(std::string(m.name) + ext);
      CAPTURE(file);
      std::vector<std::string> warnings;
      auto scene = load_scene_file(file, &warnings);
      REQUIRE_MESSAGE(scene.ok(), scene.error());
      CHECK(triangle_count(*scene) == m.triangles);
      CHECK(!scene->materials.empty());
      CHECK(!scene->lights.empty());
      for (const Mesh& mesh : scene->meshes) CHECK(mesh.normals.size() == mesh.positions.size());
      WorldGeometry world = flatten(*scene);
      CHECK(!world.bounds.empty());
      // spot.obj has texture coordinates (the .glb files hold positions and indices only).
      if (std::string(m.name) == "spot" && std::string(ext) == ".obj")
        for (const Mesh& mesh : scene->meshes) CHECK(mesh.uvs.size() == mesh.positions.size());
    }
  }
}

// ---- bad input: an error naming the file, never a crash ---------------------------------------

TEST_CASE("scene_io bad input: missing, empty, unknown extension, directory") {
  auto dir = test::temp_dir("io_bad_basic");
  CHECK(contains(load_error(dir / "absent.obj"), "no such file"));
  CHECK(contains(load_error(dir / "absent.glb"), "no such file"));
  for (const char* name : {"empty.obj", "empty.gltf", "empty.glb"}) {
    write_text(dir / name, "");
    CHECK(contains(load_error(dir / name), "empty"));
  }
  write_text(dir / "mesh.stl", "solid x\nendsolid x\n");
  CHECK(contains(load_error(dir / "mesh.stl"), ".stl"));
  write_text(dir / "noext", "v 0 0 0\n");
  load_error(dir / "noext");
  fs::create_directories(dir / "folder.obj");
  load_error(dir / "folder.obj");
  // An OBJ with no faces, a glTF with no meshes.
  write_text(dir / "points.obj", "v 0 0 0\nv 1 0 0\n");
  CHECK(contains(load_error(dir / "points.obj"), "no triangles"));
  write_text(dir / "nomesh.gltf", R"({"asset": {"version": "2.0"}, "nodes": [{}]})");
  CHECK(contains(load_error(dir / "nomesh.gltf"), "no triangles"));
}

TEST_CASE("scene_io bad input: glTF files") {
  auto dir = test::temp_dir("io_bad_gltf");
  auto buf = triangle_buffer();

  SUBCASE("malformed JSON") {
    write_text(dir / "broken.gltf", R"({"asset": {"version": "2.0"}, "nodes": [ {"mesh": 0 )");
    load_error(dir / "broken.gltf");
    write_text(dir / "binary.gltf", std::string("\x01\x02\x03\xff garbage", 12));
    load_error(dir / "binary.gltf");
  }
  SUBCASE("JSON nested deep enough to overflow a recursive parser") {
    std::string deep = R"({"asset": {"version": "2.0"}, "extras": )" + std::string(100000, '[') +
                       std::string(100000, ']') + "}";
    write_text(dir / "deep.gltf", deep);
    CHECK(contains(load_error(dir / "deep.gltf"), "nested"));
    write_bytes(dir / "deep.glb", make_glb(deep, {}));
    CHECK(contains(load_error(dir / "deep.glb"), "nested"));
  }
  SUBCASE("buffer file missing") {
    write_text(dir / "nobuffer.gltf", two_node_gltf("missing.bin", buf.size()));
    load_error(dir / "nobuffer.gltf");
  }
  SUBCASE("accessor past the end of its buffer (truncated buffer)") {
    // The buffer holds 42 bytes, the position accessor claims 4 vertices (48 bytes) and its
    // bufferView 36: both must be caught before reading.
    write_text(dir / "overrun.gltf",
               two_node_gltf(data_uri(buf), buf.size(), "")
                   .replace(two_node_gltf(data_uri(buf), buf.size(), "").find("\"count\": 3"), 10,
                            "\"count\": 4"));
    CHECK(contains(load_error(dir / "overrun.gltf"), "truncated"));
    std::string view_past = two_node_gltf(data_uri(buf), buf.size());
    view_past.replace(view_past.find("\"byteOffset\": 36, \"byteLength\": 6"),
                      std::strlen("\"byteOffset\": 36, \"byteLength\": 6"),
                      "\"byteOffset\": 36, \"byteLength\": 600");
    write_text(dir / "view_past.gltf", view_past);
    CHECK(contains(load_error(dir / "view_past.gltf"), "truncated"));
    // A huge count must not overflow the bounds arithmetic.
    std::string huge = two_node_gltf(data_uri(buf), buf.size());
    huge.replace(huge.find("\"count\": 3"), 10, "\"count\": 4611686018427387904");
    write_text(dir / "huge_count.gltf", huge);
    load_error(dir / "huge_count.gltf");
  }
  SUBCASE("index out of range") {
    ByteWriter b;
    b.data = triangle_buffer();
    b.data[40] = 7;  // third index: 7 >= 3 vertices
    write_text(dir / "bad_index.gltf", two_node_gltf(data_uri(b.data), b.data.size()));
    CHECK(contains(load_error(dir / "bad_index.gltf"), "index"));
  }
  SUBCASE("NaN vertex") {
    ByteWriter b;
    b.data = triangle_buffer();
    float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(b.data.data() + 16, &nan, 4);  // vertex 1, y
    write_text(dir / "nan.gltf", two_node_gltf(data_uri(b.data), b.data.size()));
    CHECK(contains(load_error(dir / "nan.gltf"), "NaN"));
    // A mesh name with a line break in it still gives a one-line message.
    std::string json = two_node_gltf(data_uri(b.data), b.data.size());
    json.replace(json.find(R"("name": "tri")"), 13, R"("name": "tri\nangle")");
    write_text(dir / "nan_name.gltf", json);
    CHECK(contains(load_error(dir / "nan_name.gltf"), "tri angle"));
  }
  SUBCASE("unsupported features: lines, sparse, component types, extensions") {
    write_text(dir / "lines.gltf", two_node_gltf(data_uri(buf), buf.size(), "", ", \"mode\": 1"));
    CHECK(contains(load_error(dir / "lines.gltf"), "mode 1"));
    write_text(dir / "strip.gltf", two_node_gltf(data_uri(buf), buf.size(), "", ", \"mode\": 5"));
    CHECK(contains(load_error(dir / "strip.gltf"), "triangle strip"));
    write_text(dir / "sparse.gltf",
               two_node_gltf(
                   data_uri(buf), buf.size(),
                   R"(, "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                                 "values": {"bufferView": 0}})"));
    CHECK(contains(load_error(dir / "sparse.gltf"), "sparse"));
    std::string short_pos = two_node_gltf(data_uri(buf), buf.size());
    short_pos.replace(short_pos.find("\"componentType\": 5126"), 21, "\"componentType\": 5123");
    write_text(dir / "ushort_positions.gltf", short_pos);
    CHECK(contains(load_error(dir / "ushort_positions.gltf"), "POSITION"));
    std::string float_idx = two_node_gltf(data_uri(buf), buf.size());
    float_idx.replace(float_idx.find("\"componentType\": 5123"), 21, "\"componentType\": 5126");
    write_text(dir / "float_indices.gltf", float_idx);
    CHECK(contains(load_error(dir / "float_indices.gltf"), "indices"));
    std::string draco = two_node_gltf(data_uri(buf), buf.size());
    draco.insert(
        1,
        R"("extensionsRequired": ["KHR_draco_mesh_compression"], "extensionsUsed": ["KHR_draco_mesh_compression"],)");
    write_text(dir / "draco.gltf", draco);
    CHECK(contains(load_error(dir / "draco.gltf"), "KHR_draco_mesh_compression"));
  }
  SUBCASE("bad references and a node cycle") {
    std::string bad_mesh = two_node_gltf(data_uri(buf), buf.size());
    bad_mesh.replace(bad_mesh.find("\"mesh\": 0"), 9, "\"mesh\": 9");
    write_text(dir / "bad_mesh.gltf", bad_mesh);
    load_error(dir / "bad_mesh.gltf");
    std::string cycle = two_node_gltf(data_uri(buf), buf.size());
    cycle.replace(cycle.find("\"mesh\": 0,"), 10, "\"mesh\": 0, \"children\": [0],");
    write_text(dir / "cycle.gltf", cycle);
    CHECK(contains(load_error(dir / "cycle.gltf"), "cycle"));
  }
}

TEST_CASE("scene_io bad input: truncated and damaged .glb") {
  auto dir = test::temp_dir("io_bad_glb");
  auto glb = square_glb();
  // Every truncation point: the header, the JSON chunk, the BIN chunk.
  for (size_t keep : {size_t(3), size_t(12), size_t(19), size_t(100), glb.size() - 100,
                      glb.size() - 4, glb.size() - 1}) {
    CAPTURE(keep);
    std::vector<uint8_t> cut(glb.begin(), glb.begin() + std::ptrdiff_t(keep));
    write_bytes(dir / "cut.glb", cut);
    CHECK(contains(load_error(dir / "cut.glb"), "truncated"));
  }
  // Header length fixed up to match the cut file: then the BIN chunk length lies.
  {
    std::vector<uint8_t> cut(glb.begin(), glb.end() - 8);
    uint32_t len = uint32_t(cut.size());
    std::memcpy(cut.data() + 8, &len, 4);
    write_bytes(dir / "relabelled.glb", cut);
    load_error(dir / "relabelled.glb");
  }
  // Bad magic and version.
  {
    auto bad = glb;
    bad[0] = 'x';
    write_bytes(dir / "magic.glb", bad);
    load_error(dir / "magic.glb");
    bad = glb;
    bad[4] = 1;
    write_bytes(dir / "version.glb", bad);
    CHECK(contains(load_error(dir / "version.glb"), "version"));
  }
  // A BIN chunk shorter than the buffer's byteLength (accessor data missing).
  {
    std::string json = R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "buffers": [{"byteLength": 36}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]})";
    write_bytes(dir / "short_bin.glb", make_glb(json, std::vector<uint8_t>(12, 0)));
    load_error(dir / "short_bin.glb");
  }
  // An image whose bufferView lies outside its buffer: a warning, never a read.
  {
    ByteWriter bin;
    bin.vec3({0, 0, 0});
    bin.vec3({1, 0, 0});
    bin.vec3({0, 1, 0});
    std::string json = R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
      "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
      "textures": [{"source": 0}],
      "images": [{"bufferView": 1, "mimeType": "image/png"}],
      "buffers": [{"byteLength": 36}],
      "bufferViews": [{"buffer": 0, "byteLength": 36},
                      {"buffer": 0, "byteOffset": 1000000, "byteLength": 5000}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]})";
    write_bytes(dir / "image_view.glb", make_glb(json, bin.data));
    std::vector<std::string> warnings;
    auto scene = load_scene_file((dir / "image_view.glb").string(), &warnings);
    REQUIRE_MESSAGE(scene.ok(), scene.error());
    CHECK(scene->materials[0].diffuse_texture == -1);
    CHECK(!warnings.empty());
  }
}

TEST_CASE("scene_io bad input: OBJ face indices (tinyobjloader only warns)") {
  auto dir = test::temp_dir("io_bad_obj");
  const std::string verts = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  struct Case {
    const char* file;
    std::string text;
    const char* expect;
  };
  const Case cases[] = {
      {"big.obj", verts + "f 1 2 3\nf 1 3 9\n",
       "face 2 has vertex index 9, but the file has 4 vertices"},  // triangle, 9 > 4
      {"bigquad.obj", verts + "f 1 2 3 5\n", "face 1"},            // quad (tinyobj drops it)
      {"negative.obj", verts + "f 1 2 3\nf -1 -2 -9\n",
       "face 2 has a vertex index outside 1..4"},  // relative, before vertex 1
      {"badvt.obj", verts + "vt 0 0\nf 1/1 2/2 3/1\n", "texture coordinate"},
      {"badvn.obj", verts + "vn 0 0 1\nf 1//1 2//1 3//4\n", "normal"},
      {"zero.obj", verts + "f 0 1 2\n", "line 5"},  // tinyobj: parse error
  };
  for (const Case& c : cases) {
    CAPTURE(c.file);
    write_text(dir / c.file, c.text);
    std::string msg = load_error(dir / c.file);
    CHECK_MESSAGE(contains(msg, c.expect), msg);
  }
  // An overflowing literal parses to infinity: validate() rejects it, naming the file.
  write_text(dir / "inf.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  CHECK(contains(load_error(dir / "inf.obj"), "NaN or infinite"));
  // tinyobjloader would read the word "nan" (or "inf") as 0: the loader scans vertex lines
  // first and names the line.
  write_text(dir / "nan.obj", "v 0 0 0\nv 1 0 0 # a comment with n and i\nv nan 1 0\nf 1 2 3\n");
  std::string nan_msg = load_error(dir / "nan.obj");
  CHECK_MESSAGE(contains(nan_msg, "line 3: vertex has a NaN or infinite coordinate"), nan_msg);
  write_text(dir / "inf.obj", "v 0 0 0\nv -INF 1 0\nv 0 1 0\nf 1 2 3\n");
  CHECK(contains(load_error(dir / "inf.obj"), "line 2"));
  // Garbage bytes: no crash, and an error of one line naming the file (load_error checks
  // both); these bytes hold no face line, so it is the empty-scene error.
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += char((i * 2654435761u) >> 13);
  write_text(dir / "garbage.obj", garbage);
  std::string garbage_msg = load_error(dir / "garbage.obj");
  CHECK_MESSAGE(contains(garbage_msg, "no triangles"), garbage_msg);
}

// ---- bounded resources: declared sizes checked before anything that large is allocated ----

namespace {

// The first 33 bytes of a PNG: signature and an IHDR chunk declaring w x h 8-bit RGB (stb_image
// reads the header without checking the CRC). No pixel data follows.
std::vector<uint8_t> png_header(uint32_t w, uint32_t h) {
  std::vector<uint8_t> b = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (uint32_t v : {w, h})
    for (int k = 3; k >= 0; --k) b.push_back(uint8_t(v >> (8 * k)));
  b.insert(b.end(), {8, 2, 0, 0, 0, 0, 0, 0, 0});  // depth 8, RGB, deflate, no filter, no interlace, CRC
  return b;
}

// two_node_gltf with a baseColorTexture whose image is these bytes (a data URI).
std::string gltf_with_image(const std::vector<uint8_t>& image) {
  auto buf = triangle_buffer();
  std::string json = two_node_gltf(data_uri(buf), buf.size());
  json.replace(json.find(R"("pbrMetallicRoughness": {)"), std::strlen(R"("pbrMetallicRoughness": {)"),
               R"("pbrMetallicRoughness": {"baseColorTexture": {"index": 0},)");
  return json.substr(0, json.rfind('}')) + R"(, "textures": [{"source": 0}], "images": [{"uri": "data:image/png;base64,)" +
         base64(image) + R"("}]})";
}

}  // namespace

TEST_CASE("scene_io bounded resources: absurd counts and sizes are refused before allocation, in one line") {
  auto dir = test::temp_dir("io_bounded");
  auto buf = triangle_buffer();

  SUBCASE("an accessor of 2^31 elements in a 36-byte bufferView") {
    std::string json = two_node_gltf(data_uri(buf), buf.size());
    json.replace(json.find("\"count\": 3"), 10, "\"count\": 2147483648");
    write_text(dir / "count31.gltf", json);
    std::string e = load_error(dir / "count31.gltf");
    CHECK_MESSAGE(contains(e, "2147483648 elements of 12 bytes"), e);
    CHECK_MESSAGE(contains(e, "do not fit in bufferView 0 of 36 bytes"), e);
  }
  SUBCASE("a buffer whose byteLength runs past the file") {
    // GLB: the buffer claims 1 GB, the BIN chunk holds 44 bytes.
    std::string json = two_node_gltf("", 1000000000);
    json.replace(json.find(R"("uri": "", )"), std::strlen(R"("uri": "", )"), "");
    write_bytes(dir / "bytelength.glb", make_glb(json, buf));
    std::string e = load_error(dir / "bytelength.glb");
    CHECK_MESSAGE(contains(e, "byteLength"), e);
    // .gltf with a data URI: 2^40 declared, 44 bytes encoded.
    write_text(dir / "bytelength.gltf", two_node_gltf(data_uri(buf), size_t(1) << 40));
    load_error(dir / "bytelength.gltf");
    // .gltf with an external file shorter than its byteLength.
    write_bytes(dir / "short.bin", buf);
    write_text(dir / "external_short.gltf", two_node_gltf("short.bin", size_t(1) << 33));
    load_error(dir / "external_short.gltf");
  }
  SUBCASE("a texture whose header declares 100000 x 100000, 17000 x 17000, or 16384 x 16384 in 33 bytes") {
    // stb_image itself refuses more than 2^30 bytes of pixels (100000^2 x 3); below that the
    // loader's side limit and its pixels-per-byte bound (image_decode.h) do.
    for (auto [file, w, what] : {std::tuple{"huge_texture.gltf", 100000u, "not an image stb_image can read"},
                                 std::tuple{"wide_texture.gltf", 17000u, "17000x17000 image exceeds 16384 pixels per side"},
                                 std::tuple{"dense_texture.gltf", 16384u, "header declares 16384x16384 pixels, more than 33 bytes can hold"}}) {
      write_text(dir / file, gltf_with_image(png_header(w, w)));
      std::vector<std::string> warnings;
      auto scene = load_scene_file((dir / file).string(), &warnings);
      REQUIRE_MESSAGE(scene.ok(), scene.error());  // a bad texture falls back to the flat colour
      CHECK(scene->textures.empty());
      REQUIRE(warnings.size() == 1);
      CHECK_MESSAGE(contains(warnings[0], file), warnings[0]);
      CHECK_MESSAGE(contains(warnings[0], what), warnings[0]);
    }
    // OBJ map_Kd reads through read_image_linear: the same header check, before stb_image.
    write_bytes(dir / "huge.png", png_header(17000, 17000));
    write_text(dir / "huge.mtl", "newmtl m\nKd 1 1 1\nmap_Kd huge.png\n");
    write_text(dir / "huge_map.obj", "mtllib huge.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n");
    std::vector<std::string> warnings;
    auto scene = load_scene_file((dir / "huge_map.obj").string(), &warnings);
    REQUIRE_MESSAGE(scene.ok(), scene.error());
    CHECK(scene->textures.empty());
    REQUIRE(warnings.size() == 1);
    CHECK_MESSAGE(contains(warnings[0], "huge.png: 17000x17000 image exceeds 16384 pixels per side"), warnings[0]);
  }
  SUBCASE("an OBJ face index far out of range") {
    write_text(dir / "far_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2000000000\n");
    std::string e = load_error(dir / "far_index.obj");
    CHECK_MESSAGE(contains(e, "face 1 has vertex index 2000000000, but the file has 3 vertices"), e);
  }
  SUBCASE("a hierarchy that instances one mesh past 2^25 triangles") {
    // 3300 triangles over 3 vertices (ushort indices), instanced 128 x 128 = 16384 times:
    // 54 million triangles from a 20 KB file. Refused by the counting pass, before a copy.
    ByteWriter b;
    b.vec3({0, 0, 0});
    b.vec3({1, 0, 0});
    b.vec3({0, 1, 0});
    for (int i = 0; i < 3300 * 3; ++i) b.u16(uint16_t(i % 3));
    b.pad4();
    std::string children;
    for (int i = 0; i < 128; ++i) children += std::string(i ? "," : "") + "%";
    auto list = [&](int node) {
      std::string c = children;
      for (size_t at; (at = c.find('%')) != std::string::npos;) c.replace(at, 1, std::to_string(node));
      return c;
    };
    std::string json = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"children": [)" + list(1) + R"(]}, {"children": [)" + list(2) + R"(]}, {"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "buffers": [{"uri": ")" + data_uri(b.data) + R"(", "byteLength": )" + std::to_string(b.data.size()) + R"(}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                      {"buffer": 0, "byteOffset": 36, "byteLength": 19800}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5123, "count": 9900, "type": "SCALAR"}]})";
    write_text(dir / "instanced.gltf", json);
    std::string e = load_error(dir / "instanced.gltf");
    CHECK_MESSAGE(contains(e, "the scene instances more than 33554432 triangles (mesh 0 declares 3300 triangles"), e);
    // 128 instances (one level) load: 422400 triangles.
    json.replace(json.find(R"({"children": [)" + list(2) + "]}"), (R"({"children": [)" + list(2) + "]}").size(), R"({"mesh": 0})");
    write_text(dir / "instanced_ok.gltf", json);
    auto scene = load_scene_file((dir / "instanced_ok.gltf").string());
    REQUIRE_MESSAGE(scene.ok(), scene.error());
    CHECK(triangle_count(*scene) == 128u * 3300u);
  }
}

TEST_CASE("scene_io OBJ: skin-weight lines are ignored, not converted (fuzz_obj finding); lines split as tinyobjloader splits them") {
  auto dir = test::temp_dir("io_obj_vw");
  // tinyobjloader converted the joint id 4.7e14 to int: undefined behaviour (UBSan). The
  // weights are not used: the lines are commented out before parsing.
  write_text(dir / "weights.obj", "v 0 0 0\nv 2 0 0\nv 0 3 0\nvw 0 474836147483647 0.5\n\tvw 1 -1e30 1\nf 1 2 3\n");
  auto scene = load_scene_file((dir / "weights.obj").string());
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  REQUIRE(triangle_count(*scene) == 1);
  CHECK(near3(scene->meshes[0].positions[1], {2, 0, 0}));
  CHECK(near3(scene->meshes[0].positions[2], {0, 3, 0}));
  // The fuzzer's input, as committed: no triangle, so one line saying so.
  const fs::path found = fs::path(RLAB_SOURCE_DIR) / "tests/data/fuzz/obj/vw_joint_overflow.obj";
  CHECK_MESSAGE(contains(load_error(found), "contains no triangles"), load_error(found));
  // A NaN vertex after leading blanks, and on a line ended by a lone \r, is still caught and
  // its line (tinyobjloader's count) named.
  write_text(dir / "blank_nan.obj", "v 0 0 0\r  v nan 1 0\r\nv 0 1 0\nf 1 2 3\n");
  CHECK_MESSAGE(contains(load_error(dir / "blank_nan.obj"), "line 2: vertex has a NaN"), load_error(dir / "blank_nan.obj"));
}

TEST_CASE("scene_io OBJ: mtllib names only regular files (a device would be read forever); folders may hold ':'") {
  auto dir = test::temp_dir("io_obj_mtl");
  // "mtllib /dev/zero": tinyobjloader's reader read an endless line. Now a warning.
  write_text(dir / "zero.obj", "mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::vector<std::string> warnings;
  auto scene = load_scene_file((dir / "zero.obj").string(), &warnings);
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  REQUIRE(!warnings.empty());  // and tinyobjloader's "Failed to load material file(s)"
  CHECK_MESSAGE(contains(warnings[0], "/dev/zero not found or not a regular file"), warnings[0]);
  // tinyobjloader split its MTL folder at ':'; the OBJ's folder is used as one path now.
  fs::create_directories(dir / "a:b");
  write_text(dir / "a:b" / "m.mtl", "newmtl red\nKd 1 0 0\n");
  write_text(dir / "a:b" / "m.obj", "mtllib m.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  warnings.clear();
  auto colon = load_scene_file((dir / "a:b" / "m.obj").string(), &warnings);
  REQUIRE_MESSAGE(colon.ok(), colon.error());
  CHECK(warnings.empty());
  REQUIRE(colon->materials.size() == 1);
  CHECK(near3(colon->materials[0].diffuse, {1, 0, 0}));
}

TEST_CASE("scene_io OBJ: an exponent tinyobjloader would overflow is refused, naming the line (fuzz_obj finding)") {
  auto dir = test::temp_dir("io_obj_exponent");
  // tinyobjloader accumulated "-2147483648" into an int exponent: signed overflow (UBSan).
  const fs::path found = fs::path(RLAB_SOURCE_DIR) / "tests/data/fuzz/obj/exponent_overflow.obj";
  CHECK_MESSAGE(contains(load_error(found), "line 1: a number's exponent has 10 or more digits"), load_error(found));
  write_text(dir / "vt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 1e+2147483649\nf 1 2 3\n");
  CHECK(contains(load_error(dir / "vt.obj"), "line 4: a number's exponent has 10 or more digits"));
  // Leading zeros are not significant; nine digits pass (the value is then 0 or infinite,
  // as a float must make it).
  write_text(dir / "zeros.obj", "v 0 0 0\nv 1e0000000000000 0 0\nv 0 1e-999999999 1\nf 1 2 3\n");
  auto scene = load_scene_file((dir / "zeros.obj").string());
  REQUIRE_MESSAGE(scene.ok(), scene.error());
  CHECK(near3(scene->meshes[0].positions[1], {1, 0, 0}));
  CHECK(near3(scene->meshes[0].positions[2], {0, 0, 1}));
  // In an MTL file: a warning, the material file ignored (a default material), no crash.
  write_text(dir / "e.mtl", "newmtl e1234567890\nKd 1e-2147483648 1 1\n");
  write_text(dir / "e.obj", "mtllib e.mtl\nusemtl e1234567890\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::vector<std::string> warnings;
  auto mtl = load_scene_file((dir / "e.obj").string(), &warnings);
  REQUIRE_MESSAGE(mtl.ok(), mtl.error());
  REQUIRE(!warnings.empty());
  CHECK_MESSAGE(contains(warnings[0], "e.mtl: line 2: a number's exponent has 10 or more digits"), warnings[0]);
}
