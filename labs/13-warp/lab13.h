// LAB13 warp: the lab's table, its implementations and the readable path
// (core/rlab/lab/warp_lab.h). Included by student.cpp, reference.cpp, mutants/*.cpp, tests.
#pragma once

#include "../framework/implementations.h"

#include <rlab/base/expected.h>
#include <rlab/lab/warp_lab.h>

#include <string>

namespace rlab::labs::lab13 {

using Table = lab::WarpLab;
using lab::DMat3;
using lab::DVec2;
using lab::DVec3;
using lab::View;
using lab::WarpedPixel;

// The table of `implementation` ("reference", "student", "mutant:NAME"), with the
// reference's function wherever it has none; an error naming the implementation when no
// such implementation is registered.
Expected<Table> table(const std::string& implementation);

}  // namespace rlab::labs::lab13
