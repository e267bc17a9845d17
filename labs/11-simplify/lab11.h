// LAB11 quadric-error mesh simplification: the lab's table, its implementations and the
// readable path (core/rlab/lab/simplify_lab.h: Garland & Heckbert's edge-collapse loop, a
// linear scan for the cheapest edge). Included by student.cpp, reference.cpp, mutants/*.cpp,
// tests.
#pragma once

#include "../framework/implementations.h"

#include <rlab/base/expected.h>
#include <rlab/lab/simplify_lab.h>

#include <string>

namespace rlab::labs::lab11 {

using Table = lab::SimplifyLab;
using lab::Quadric;

// The table of `implementation` ("reference", "student", "mutant:NAME"), with the
// reference's function wherever it has none; an error naming the implementation when no
// such implementation is registered.
Expected<Table> table(const std::string& implementation);

}  // namespace rlab::labs::lab11
