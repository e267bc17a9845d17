// LAB14 photospheres: the lab's table, its implementations and the readable path
// (core/rlab/lab/photosphere_lab.h). Included by student.cpp, reference.cpp, mutants/*.cpp, tests.
#pragma once

#include "../framework/implementations.h"

#include <rlab/base/expected.h>
#include <rlab/lab/photosphere_lab.h>

#include <string>

namespace rlab::labs::lab14 {

using Table = lab::PhotosphereLab;

// The table of `implementation` ("reference", "student", "mutant:NAME"), with the
// reference's function wherever it has none; an error naming the implementation when no
// such implementation is registered.
Expected<Table> table(const std::string& implementation);

}  // namespace rlab::labs::lab14
