// The scene model, no more than the lecture's algorithms use: meshes with separate
// position / normal / texture-coordinate / index arrays, Lambert + Blinn-Phong materials,
// point and directional lights with RGB intensity, an ambient term and a camera.
#pragma once

#include <rlab/base/camera.h>
#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/base/math.h>
#include <rlab/image/image.h>
#include <rlab/texture/texture.h>

#include <optional>
#include <string>
#include <vector>

namespace rlab {

struct Texture {
  std::string name;  // file path or procedural name, for messages
  ColorImage texels;  // linear RGB (normal and bump maps: the stored values, not decoded)
  std::vector<ColorImage> mips;  // levels 1.. of the box-filtered chain (build_mipmaps); empty: built per frame
  Wrap wrap = Wrap::repeat;
};

// Fills texture.mips (texture.h build_mip_chain); call after changing texels.
inline void build_mipmaps(Texture& texture) { texture.mips = build_mip_chain(texture.texels); }

struct Material {
  std::string name;
  Vec3 diffuse{0.8f};       // d: spectral diffuse reflectance
  Vec3 specular{0.0f};      // s: spectral specular reflectance
  float shininess = 32.0f;  // x: Blinn-Phong exponent
  int diffuse_texture = -1; // index into Scene::textures, multiplies d; -1 for none
  int normal_texture = -1;  // tangent-space normal map (texture.h apply_normal_map); -1 for none
  int bump_texture = -1;    // height map (texture.h apply_bump), used when there is no normal map
  float bump_scale = 1.0f;  // world units of height per unit of texel height
};

struct Mesh {
  std::string name;
  std::vector<Vec3> positions;  // model space
  std::vector<Vec3> normals;    // empty or one per position
  std::vector<Vec2> uvs;        // empty or one per position
  std::vector<uint32_t> indices;  // three per triangle, counter-clockwise = front
  int material = 0;               // index into Scene::materials
  Mat4 model{1.0f};               // model -> world
};

enum class LightType { point, directional };

struct Light {
  LightType type = LightType::point;
  Vec3 position{0.0f, 5.0f, 5.0f};    // point lights, world space
  Vec3 direction{0.0f, -1.0f, 0.0f};  // directional lights: the way the light travels
  Vec3 intensity{1.0f};               // I: spectral intensity (RGB), no distance falloff
};

// Lights per scene: a shadow mask holds one bit per light, the GPU a uniform array.
inline constexpr size_t kMaxLights = 32;

struct Scene {
  std::string name;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;  // at least one when meshes exist
  std::vector<Texture> textures;
  std::vector<Light> lights;
  Vec3 ambient{0.05f};               // L_a
  Vec3 background{0.02f, 0.025f, 0.035f};  // linear RGB behind everything
  std::optional<Camera> camera;      // the file's or built-in's own camera
};

// The scene flattened to world space: one vertex array and one triangle list for all
// meshes. A triangle id is an index into `triangles` (meshes in order, then their
// triangles in order); every algorithm reports ids in this numbering.
struct WorldGeometry {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // one per position, unit length
  std::vector<Vec2> uvs;      // one per position ({0,0} when the mesh had none)
  std::vector<glm::uvec3> triangles;
  std::vector<uint32_t> triangle_material;
  Aabb bounds;
};

size_t triangle_count(const Scene& scene);

// Area-weighted vertex normals (each face adds its unnormalised cross product).
void compute_vertex_normals(Mesh& mesh);

// Checks what every algorithm relies on: finite positions, normals and uvs, indices in
// range, a multiple of three indices, valid material and texture references.
Status validate(const Scene& scene);

// Triangles with zero area in model space (repeated or collinear vertices). They are valid
// input (every algorithm skips them) but worth a warning.
size_t count_degenerate_triangles(const Scene& scene);

// Applies each mesh's model matrix (normals by the inverse transpose). The scene must
// pass validate().
WorldGeometry flatten(const Scene& scene);

// A model-space point in world space, as flatten computes it (the painter's sort transforms
// positions itself while flatten runs, and must get the same floats).
inline Vec3 world_position(const Mat4& model, Vec3 p) { return Vec3(model * Vec4(p, 1.0f)); }

// A camera that frames the scene's bounds from the front (+Z side, slightly above).
Camera framing_camera(const Scene& scene, float fov_y_degrees = 45.0f);

}  // namespace rlab
