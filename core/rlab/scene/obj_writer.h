// Writing meshes as Wavefront OBJ + MTL text (the formats of Appendix B1 of the Advanced
// Visualizer manual), the inverse of obj_loader for what it reads back:
//  - one `o` group per mesh, `usemtl` its material; model matrices applied (positions, and
//    normals by the inverse transpose), so the file is in world space;
//  - vt written as (u, 1 - v) (OBJ's v points up, ours down: scene_io.h), vn unit length;
//  - faces as v/vt/vn triples (1-based), so load_scene_file gives back the same triangles;
//  - the MTL holds Kd, Ks and Ns of each material; textures are not written (a texture may
//    have come from inside a .glb and have no file).
// Floats are printed with 9 significant digits (a float round-trips exactly).
#pragma once

#include <rlab/scene/scene.h>

#include <string>
#include <vector>

namespace rlab {

struct ObjText {
  std::string obj, mtl;
};

// mtl_file_name: the name the OBJ's mtllib line gives (the MTL beside the OBJ).
ObjText encode_obj(const std::vector<Mesh>& meshes, const std::vector<Material>& materials,
                   const std::string& mtl_file_name);

}  // namespace rlab
