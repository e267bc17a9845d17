// Writing meshes as binary glTF 2.0 (.glb) through tinygltf's serializer (Khronos glTF 2.0
// specification, sec. 3.6 accessors, 3.7 meshes, 3.9 materials, 4.4 GLB layout), the
// inverse of gltf_loader for what it reads back:
//  - one glTF mesh with one triangle primitive per Mesh, and one root node per mesh carrying
//    its model matrix (omitted when it is the identity), so the file keeps the model space;
//  - attributes POSITION (with the min/max the specification requires), NORMAL and
//    TEXCOORD_0 when the mesh has them, as float accessors; indices as unsigned int; all in
//    one buffer, the GLB's BIN chunk. uvs are written as they are held (glTF's v points
//    down as ours does: scene_io.h), normals as held (the loader takes them as given);
//  - materials: name, baseColorFactor = d (alpha 1), and the loader's Blinn-Phong mapping
//    (scene_io.h) inverted: roughness = (2 / (x + 2))^(1/4), metallic from
//    s = (0.04 + 0.46 metallic)(1 - roughness), clamped to [0, 1]. Loading gives back d
//    exactly, x up to float rounding (and only within [1, 1000]), and s as the grey level
//    the mapping can express (its red channel's). Textures are not written (a texture may
//    have come from a .glb and be held decoded only);
//  - no lights or camera: the loader gives the file default_light_rig().
// Float data is written bit for bit (a round trip through the loader keeps every position).
#pragma once

#include <rlab/base/expected.h>
#include <rlab/image/image.h>
#include <rlab/scene/scene.h>

#include <vector>

namespace rlab {

// Errors: no meshes, a mesh whose normals/uvs do not match its positions or whose indices
// are out of range or not a multiple of 3 (named), a material index out of range.
Expected<Bytes> encode_glb(const std::vector<Mesh>& meshes, const std::vector<Material>& materials);

}  // namespace rlab
