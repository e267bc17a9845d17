// Fuzz target: a scene file (OBJ, glTF JSON or GLB, by RLAB_FUZZ_NAME's extension) loaded
// from memory with load_scene_memory, as `renderlab --scene FILE` loads it, then flattened.
// The loader must return a Scene or a one-line error naming the file: no crash, no
// undefined behaviour, no leak, no allocation beyond libFuzzer's limit, no hang.
#include <rlab/scene/scene.h>
#include <rlab/scene/scene_io.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#ifndef RLAB_FUZZ_NAME
#define RLAB_FUZZ_NAME "input.obj"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Relative resources (MTL files, external buffers, textures) are looked up next to the
  // name: the current directory, which scripts/fuzz.sh keeps empty.
  const std::string name = RLAB_FUZZ_NAME;
  std::vector<std::string> warnings;
  rlab::Expected<rlab::Scene> scene = rlab::load_scene_memory(name, data, size, &warnings);
  if (!scene) {
    const std::string& e = scene.error();
    // The contract of every loader error: one line, starting with the name.
    if (e.rfind(name + ": ", 0) != 0 || e.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  rlab::WorldGeometry world = rlab::flatten(*scene);
  if (world.triangles.size() != rlab::triangle_count(*scene)) std::abort();
  for (const glm::uvec3& t : world.triangles)
    if (t.x >= world.positions.size() || t.y >= world.positions.size() || t.z >= world.positions.size()) std::abort();
  return 0;
}
