#include "labs.h"

#include <string>

namespace rlab::labs {

const Lab& lab01_raycast();  // labs/01-raycast/lab.cpp

const std::vector<Lab>& all_labs() {
  static const std::vector<Lab> kLabs = {
      lab01_raycast(),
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

namespace {
std::string& under_test() {
  static std::string name = "student";
  return name;
}
}  // namespace

const std::string& implementation_under_test() { return under_test(); }
void set_implementation_under_test(const std::string& name) { under_test() = name; }

}  // namespace rlab::labs
