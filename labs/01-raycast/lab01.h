// LAB01 image-order ray casting: the lab's table, its implementations and the readable path
// (core/rlab/lab/raycast_lab.h). Included by student.cpp, reference.cpp, mutants/*.cpp, tests.
#pragma once

#include "../framework/implementations.h"

#include <rlab/base/expected.h>
#include <rlab/lab/raycast_lab.h>

#include <string>

namespace rlab::labs::lab01 {

using Table = lab::RaycastLab;

// The table of `implementation` ("reference", "student", "mutant:NAME"), with the
// reference's function wherever it has none; an error naming the implementation when no
// such implementation is registered.
Expected<Table> table(const std::string& implementation);

// The reference's closest_hit (for the grader's own crash and hang checks in mutants/).
rc::Hit reference_closest_hit(const std::vector<rc::TrianglePoints>& triangles, const rc::Ray& ray,
                              lab::IntersectFunction intersect);

}  // namespace rlab::labs::lab01
