// LAB03 ray casting with a BVH: the lab's table, its implementations and the readable path
// (core/rlab/lab/bvh_lab.h). Included by student.cpp, reference.cpp, mutants/*.cpp, tests.
#pragma once

#include "../framework/implementations.h"

#include <rlab/base/expected.h>
#include <rlab/lab/bvh_lab.h>

#include <string>

namespace rlab::labs::lab03 {

using Table = lab::BvhLab;

// The table of `implementation` ("reference", "student", "mutant:NAME"), with the
// reference's function wherever it has none; an error naming the implementation when no
// such implementation is registered.
Expected<Table> table(const std::string& implementation);

}  // namespace rlab::labs::lab03
