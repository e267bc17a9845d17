#include "labs.h"

#include <string>

namespace rlab::labs {

const Lab& lab01_raycast();  // labs/01-raycast/lab.cpp
const Lab& lab02_intersect();  // labs/02-intersect/lab.cpp
const Lab& lab03_bvh();  // labs/03-bvh/lab.cpp
const Lab& lab04_shading();  // labs/04-shading/lab.cpp
const Lab& lab05_texture();  // labs/05-texture/lab.cpp
const Lab& lab06_painter();  // labs/06-painter/lab.cpp
const Lab& lab07_bsp();  // labs/07-bsp/lab.cpp
const Lab& lab08_zbuffer();  // labs/08-zbuffer/lab.cpp
const Lab& lab09_barycentric();  // labs/09-barycentric/lab.cpp
const Lab& lab10_supersampling();  // labs/10-supersampling/lab.cpp
const Lab& lab11_simplify();  // labs/11-simplify/lab.cpp
const Lab& lab12_latency();  // labs/12-latency/lab.cpp
const Lab& lab13_warp();  // labs/13-warp/lab.cpp
const Lab& lab14_photosphere();  // labs/14-photosphere/lab.cpp

const std::vector<Lab>& all_labs() {
  static const std::vector<Lab> kLabs = {
      lab01_raycast(),
      lab02_intersect(),
      lab03_bvh(),
      lab04_shading(),
      lab05_texture(),
      lab06_painter(),
      lab07_bsp(),
      lab08_zbuffer(),
      lab09_barycentric(),
      lab10_supersampling(),
      lab11_simplify(),
      lab12_latency(),
      lab13_warp(),
      lab14_photosphere(),
  };
  return kLabs;
}

const Lab* find_lab(const std::string& name) {
  std::string key = name;
  if (key.rfind("lab", 0) == 0) key = key.substr(3);
  if (key.size() == 1 && key[0] >= '0' && key[0] <= '9') key = "0" + key;
  for (const Lab& lab : all_labs())
    if (key == lab.id || name == lab.slug) return &lab;
  return nullptr;
}

bool is_lab_algorithm(const std::string& algorithm) {
  const size_t colon = algorithm.find(':');
  return algorithm.rfind("lab", 0) == 0 && colon != std::string::npos && find_lab(algorithm.substr(0, colon));
}

std::string lab_algorithm(const Lab& lab, const std::string& implementation) {
  return "lab" + std::string(lab.id) + ":" + implementation;
}

Expected<Frame> render_lab_algorithm(const std::string& algorithm, const Scene& scene, const Camera& camera,
                                     const RenderSettings& settings) {
  const size_t colon = algorithm.find(':');
  const Lab* lab = colon == std::string::npos ? nullptr : find_lab(algorithm.substr(0, colon));
  if (!lab) return make_error("'" + algorithm + "' is not a lab implementation (labNN:student, labNN:reference, ...)");
  return lab->render(algorithm.substr(colon + 1), scene, camera, settings);
}

namespace {
std::string& under_test() {
  static std::string name = "student";
  return name;
}
}  // namespace

const std::string& implementation_under_test() { return under_test(); }
void set_implementation_under_test(const std::string& name) { under_test() = name; }

}  // namespace rlab::labs
