// The lab tests as the grader sees them: doctest cases compiled into the executable, listed
// and run in-process (doctest's Context), reported compactly for students.
#pragma once

#include <string>
#include <vector>

namespace rlab::labs {

struct LabTestCase {
  std::string name;   // "LAB01.1 one triangle: ..."
  std::string lab;    // "01", from the suite "lab01 visible"
  bool hidden = false;
  int points = 0;     // from the description "points=N"
};

// Every lab test case linked into this executable, in name order within each suite.
std::vector<LabTestCase> list_lab_tests();

// Runs the case named `name` (exactly) with the given implementation under test; prints
// what failed to stdout. 0: passed, 1: failed, 3: no such case.
int run_one_lab_test(const std::string& name, const std::string& implementation);

}  // namespace rlab::labs
