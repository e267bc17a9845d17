// LAB02 ray-triangle intersection and line of sight: the lab's table, its implementations and
// the readable path (core/rlab/lab/raycast_lab.h: lab 01's ray caster, here with shadow rays).
// Included by student.cpp, reference.cpp, mutants/*.cpp, tests.
#pragma once

#include "../framework/implementations.h"

#include <rlab/base/expected.h>
#include <rlab/lab/raycast_lab.h>

#include <string>

namespace rlab::labs::lab02 {

using Table = lab::IntersectLab;

// The table of `implementation` ("reference", "student", "mutant:NAME"), with the
// reference's function wherever it has none; an error naming the implementation when no
// such implementation is registered.
Expected<Table> table(const std::string& implementation);

// What the readable path runs: lab 01's reference closest_hit with this lab's intersect
// and shadow_origin (so a lab 01 bug never shows in lab 02).
Expected<lab::RaycastLab> raycast_table(const Table& table);

// The lab's render settings: `settings` with the shadow rays on (the line of sight is half
// of the lab).
RenderSettings lab_settings(const RenderSettings& settings);

}  // namespace rlab::labs::lab02
