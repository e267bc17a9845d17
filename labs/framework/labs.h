// The labs, one per lecture topic, as the app, `renderlab render --lab`, and the grader see
// them. labs/README.md says how a lab is laid out and how to add one.
#pragma once

#include "implementations.h"

#include <rlab/base/expected.h>
#include <rlab/base/frame.h>
#include <rlab/scene/scene.h>

#include <string>
#include <vector>

namespace rlab::labs {

struct Lab {
  const char* id;     // "01": the number in the lecture's order, and the tag prefix LAB01
  const char* slug;   // "raycast": the folder is labs/01-raycast
  const char* title;  // "Image-order ray casting: the closest hit"
  const char* scene;  // the built-in scene the app and `render --lab` open
  // The lab's readable path (core/rlab/lab/) with the named implementation.
  Expected<Frame> (*render)(const std::string& implementation, const Scene& scene,
                            const Camera& camera, const RenderSettings& settings);
  std::vector<ImplementationInfo> (*implementations)();
};

// Every lab, in the lecture's order. Later labs register in labs.cpp, one line each.
const std::vector<Lab>& all_labs();
// "01", "1", "lab01" or "raycast"; nullptr when none matches.
const Lab* find_lab(const std::string& name);

// The app names a lab implementation as an algorithm of a view: "lab01:student",
// "lab01:mutant:first_hit". True when `algorithm` has that form and names a lab.
bool is_lab_algorithm(const std::string& algorithm);
std::string lab_algorithm(const Lab& lab, const std::string& implementation);
// Renders such an algorithm with the lab's readable path.
Expected<Frame> render_lab_algorithm(const std::string& algorithm, const Scene& scene, const Camera& camera,
                                     const RenderSettings& settings);

// The implementation the lab tests grade (set by `renderlab lab-test --impl`); "student" by default.
const std::string& implementation_under_test();
void set_implementation_under_test(const std::string& name);

}  // namespace rlab::labs
