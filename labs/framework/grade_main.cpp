// renderlab-grade: the grader without the window (no GL, GLFW or ImGui), for the sanitizer
// build and for Gradescope's autograder. `renderlab-grade [grade options]`; its children run
// as `renderlab-grade lab-test ...`.
#include "grader.h"

#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "lab-test") return rlab::labs::run_lab_test({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "grade") args.erase(args.begin());
  return rlab::labs::run_grade(args);
}
