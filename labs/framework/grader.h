// The auto-grader: `renderlab grade` (and `renderlab-grade`, the same without the window, for
// the sanitizer build and Gradescope) runs each lab test in a child process of its own under a
// wall-clock and a CPU limit, and writes Gradescope's results.json. `lab-test` is the child.
//
// Gradescope's autograder specification (results.json): top level score, execution_time,
// output, stdout_visibility, tests[]; each test name, number, score, max_score, status
// ("passed" | "failed"), output, tags, visibility (visible | hidden | after_due_date |
// after_published). Visible tests are "visible", hidden ones "after_published".
#pragma once

#include <string>
#include <vector>

namespace rlab::labs {

// `grade [--lab NN|all] [--impl student|reference|mutant:NAME] [--tests visible|all]
//        [--out results.json] [--timeout SECONDS] [--quiet]`: exit 0 whenever it graded,
// whatever the score; 2 on bad usage, 1 when it could not grade (no such lab, output not
// writable).
int run_grade(const std::vector<std::string>& args);

// `lab-test --impl NAME --case "TEST NAME"`: one test case in this process (the grader's
// child); `lab-test --list`: every lab test, one per line (suite, points, name);
// `lab-test --impls`: every lab's implementations, mutants with their mistakes.
int run_lab_test(const std::vector<std::string>& args);

}  // namespace rlab::labs
