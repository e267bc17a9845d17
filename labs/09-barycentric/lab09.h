// LAB09 bounding boxes and barycentric coordinates: the lab's table, its implementations and
// the readable path (core/rlab/lab/barycentric_lab.h: the lecture's z-buffer loop over triangles
// and bounding-box pixels). Included by student.cpp, reference.cpp, mutants/*.cpp, tests.
#pragma once

#include "../framework/implementations.h"

#include <rlab/base/expected.h>
#include <rlab/lab/barycentric_lab.h>

#include <string>

namespace rlab::labs::lab09 {

using Table = lab::BarycentricLab;

// The table of `implementation` ("reference", "student", "mutant:NAME"), with the
// reference's function wherever it has none; an error naming the implementation when no
// such implementation is registered.
Expected<Table> table(const std::string& implementation);

}  // namespace rlab::labs::lab09
