// Scene files: glTF 2.0 (.gltf with external or data-URI buffers, .glb) through tinygltf,
// Wavefront OBJ + MTL through tinyobjloader, into the plain rlab::Scene.
//
// Implementation: scene_io.cpp (the extension picks the loader; normals, defaults and
// validate() for every format), gltf_loader.cpp, obj_loader.cpp, image_file.cpp (texture
// images), sharing scene_io_internal.h.
//
// Sources: Khronos glTF 2.0 specification (sec. 3.5 node transforms, 3.6 accessors, 3.9
// materials, 4.4 GLB layout); KHR_lights_punctual extension specification; Wavefront OBJ
// and MTL file formats (Appendix B1 of the Advanced Visualizer manual).
//
// What comes out (the numeric contract):
//  - One rlab::Mesh per glTF primitive (per OBJ shape and material), with the node
//    hierarchy flattened into Mesh::model (parent * child; matrix or T * R * S).
//  - Texture coordinates follow glTF (v down, (0,0) = top-left of the image, see texture.h):
//    OBJ's v-up coordinates are flipped to v' = 1 - v on load.
//  - Missing normals are computed area-weighted (compute_vertex_normals), per mesh.
//  - Scene::name is the file name (no folder); every error is one line starting with the
//    path as given, e.g.
//    "models/bunny.obj: face 12 has vertex index 99, but the file has 50 vertices".
//  - A scene without materials gets one default Material{} named "default"; a scene
//    without lights gets default_light_rig(); ambient and background keep
//    the Scene defaults.
//
// glTF material -> Blinn-Phong (no exact equivalent exists; this mapping is chosen so the
// glTF default material, metallic = roughness = 1, renders as a plain diffuse surface):
//    d = baseColorFactor.rgb (times the baseColorTexture, decoded sRGB -> linear)
//    alpha = roughness^2 (the usual perceptual-roughness remap)
//    x = clamp(2 / alpha^2 - 2, 1, 1000)     (the Beckmann / Blinn-Phong equivalence)
//    s = grey mix(0.04, 0.5, metallic) * (1 - roughness)
//  0.04 is a dielectric's normal-incidence Fresnel reflectance; 0.5 stands in for a metal
//  (without an environment a metal's coloured reflection cannot be shown). The (1 - roughness)
//  factor stops a broad exponent-1 lobe, which this un-normalised Blinn-Phong model would
//  add at full strength everywhere, from washing out rough surfaces.
//  normalTexture -> Material::normal_texture (read as data, not sRGB; its scale is ignored).
//  metallicRoughnessTexture, occlusion/emissive textures and alpha are ignored.
//
// KHR_lights_punctual -> rlab::Light (our lights have no distance falloff):
//    directional: I = color * intensity (lux, used as is), direction = node's world -Z.
//    point:       I = color * intensity / d_c^2 (candela -> the illuminance the light gives
//                 at the scene's bounding-box centre, d_c = distance from the light to that
//                 centre, at least 1% of the scene's bounding radius).
//    spot:        loaded as a point light (same mapping), with a warning.
//  The range property is ignored.
//
// glTF camera: the first perspective camera in the depth-first node traversal, with its
// node's world transform (scale removed); yfov radians -> degrees; a missing zfar (infinite
// projection) becomes 2 * (distance from the camera to the farthest bounding-box corner).
//
// OBJ: polygons are triangulated (quads along the shorter diagonal, larger polygons as a
// fan from their first vertex: convex polygons assumed); (v, vt, vn) triples are
// deduplicated into vertices; MTL Kd -> d, Ks -> s, Ns -> x (clamped to [1, 1000]);
// map_Kd -> a texture read with read_image_linear, relative to the OBJ's folder; norm ->
// a tangent-space normal map and bump / map_Bump -> a height map (bump_scale = -bm), both
// read as data (no sRGB decoding).
#pragma once

#include <string>
#include <vector>

#include <rlab/base/expected.h>
#include <rlab/scene/scene.h>

namespace rlab {

// Loads .gltf, .glb or .obj by extension (case-insensitive). Errors: one line naming the
// file and the problem. Warnings (e.g. a missing texture file: the material falls back to
// its flat colour) are appended to *warnings when given. core never prints. The result
// has passed validate().
Expected<Scene> load_scene_file(const std::string& path,
                                std::vector<std::string>* warnings = nullptr);

// The same from a file's bytes already in memory (the fuzz harnesses in fuzz/ use it):
// `name` stands for the path: its extension picks the format, it starts every message, and
// its folder is where relative resources (external buffers, MTL files, textures) are read.
Expected<Scene> load_scene_memory(const std::string& name, const unsigned char* bytes, size_t size,
                                  std::vector<std::string>* warnings = nullptr);

// The lights a scene without any gets: a key, a fill and a rim directional light, all
// slightly warm/cool white, summing to about 1.35 at most so a d = 0.8 surface facing the
// key stays below 1 (the key alone gives 0.8 * 0.9 = 0.72).
std::vector<Light> default_light_rig();

}  // namespace rlab
