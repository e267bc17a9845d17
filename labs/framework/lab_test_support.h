// What every lab's tests share: the table of the implementation under test (or of the
// reference), failing the test with the registry's message when it cannot be had; numbers and
// vectors printed with a float's 7 significant digits (labs that need more print their own).
#pragma once

#include "labs.h"

#include <rlab/base/expected.h>
#include <rlab/base/math.h>

#include <doctest/doctest.h>

#include <cstdio>
#include <string>

namespace rlab::labs {

template <class Table>
Table require_table(Expected<Table> table) {
  REQUIRE_MESSAGE(table.ok(), (table.ok() ? "" : table.error()));
  return *table;
}

inline std::string text(float f) {
  char s[32];
  std::snprintf(s, sizeof s, "%.7g", double(f));
  return s;
}

inline std::string text(Vec3 v) {
  char s[96];
  std::snprintf(s, sizeof s, "(%.7g %.7g %.7g)", double(v.x), double(v.y), double(v.z));
  return s;
}

inline std::string text(Vec2 v) {
  char s[64];
  std::snprintf(s, sizeof s, "(%.7g %.7g)", double(v.x), double(v.y));
  return s;
}

}  // namespace rlab::labs
