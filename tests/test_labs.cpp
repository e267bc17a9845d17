// The labs and the grader, through renderlab-grade (the grader without the window, built in
// every preset): the reference scores 100 on every lab, the untouched skeleton 0 (and the
// grader still exits 0), every mutant loses points with a message naming its mistake, and a
// crashing or hanging implementation loses only the tests it crashes or hangs in.
#include "test_support.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <sys/wait.h>

namespace {

struct Graded {
  int exit_code = -1;
  std::string out;
  nlohmann::json results;
};

Graded grade(const std::string& args, const std::string& name) {
  const auto dir = rlab::test::temp_dir("labs_" + name);
  const std::string json = (dir / "results.json").string();
  const std::string command = std::string(RLAB_BIN_DIR) + "/renderlab-grade " + args + " --out " + json + " 2>&1";
  Graded g;
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) g.out.append(buffer, n);
  const int status = ::pclose(pipe);
  g.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(json);
  if (in) g.results = nlohmann::json::parse(in, nullptr, false);
  return g;
}

// Score and maximum per lab tag ("lab01"), from results.json.
std::map<std::string, std::pair<double, double>> per_lab(const nlohmann::json& results) {
  std::map<std::string, std::pair<double, double>> labs;
  for (const auto& t : results["tests"]) {
    auto& entry = labs[t["tags"][0].get<std::string>()];
    entry.first += t["score"].get<double>();
    entry.second += t["max_score"].get<double>();
  }
  return labs;
}

std::vector<std::string> mutants() {
  std::vector<std::string> names;
  FILE* pipe = ::popen((std::string(RLAB_BIN_DIR) + "/renderlab-grade lab-test --impls").c_str(), "r");
  REQUIRE(pipe != nullptr);
  char line[1024];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string s(line);  // "lab01 mutant:first_hit  returns the first ..."
    const size_t start = s.find(' ') + 1, end = s.find(' ', start);
    if (s.compare(start, 7, "mutant:") == 0) names.push_back(s.substr(0, start - 1) + " " + s.substr(start, end - start));
  }
  ::pclose(pipe);
  return names;
}

}  // namespace

TEST_CASE("labs: the reference scores 100 on every lab with all tests") {
  const Graded g = grade("--lab all --impl reference --tests all --quiet", "reference");
  INFO(g.out);
  REQUIRE(g.exit_code == 0);
  REQUIRE(g.results.is_object());
  const auto labs = per_lab(g.results);
  CHECK(!labs.empty());
  for (const auto& [lab, score] : labs) {
    INFO(lab);
    CHECK(score.first == 100.0);
    CHECK(score.second == 100.0);
  }
  for (const auto& t : g.results["tests"]) CHECK(t["status"] == "passed");
  // Gradescope's fields.
  CHECK(g.results["score"].get<double>() == 100.0 * double(labs.size()));
  for (const char* key : {"execution_time", "output", "stdout_visibility", "tests"}) CHECK(g.results.contains(key));
  for (const auto& t : g.results["tests"])
    for (const char* key : {"name", "number", "score", "max_score", "status", "output", "tags", "visibility"})
      CHECK(t.contains(key));
}

TEST_CASE("labs: the untouched skeleton scores 0 on every lab and the grader exits 0") {
  const Graded g = grade("--lab all --impl student --tests all", "skeleton");
  INFO(g.out);
  REQUIRE(g.exit_code == 0);
  REQUIRE(g.results.is_object());
  for (const auto& [lab, score] : per_lab(g.results)) {
    INFO(lab);
    CHECK(score.first == 0.0);
    CHECK(score.second == 100.0);
  }
  // Failed, not crashed: the skeleton's stubs return safe values.
  CHECK(g.out.find("crashed") == std::string::npos);
}

// Every mutant of lab `lab` ("03") loses points, and a failing test names its mistake. One case
// per lab, so that ctest runs them side by side (under ASan the whole set takes three minutes).
static void check_mutants(const std::string& lab) {
  std::vector<std::string> names;
  for (const std::string& entry : mutants())
    if (entry.compare(0, 5, "lab" + lab) == 0) names.push_back(entry);
  REQUIRE_MESSAGE(names.size() >= 3, "lab " << lab << " has " << names.size() << " mutants, at least 3 are asked");
  for (const std::string& entry : names) {
    const std::string impl = entry.substr(entry.find(' ') + 1);
    if (impl == "mutant:crash" || impl == "mutant:hang") continue;  // the grader's own checks, below
    const Graded g = grade("--lab " + lab + " --impl " + impl + " --tests all --quiet", "mutant_" + lab);
    INFO(entry << "\n" << g.out);
    REQUIRE(g.exit_code == 0);
    REQUIRE(g.results.is_object());
    CHECK(g.results["score"].get<double>() < 100.0);
    bool named = false;
    for (const auto& t : g.results["tests"])
      named |= t["status"] == "failed" && t["output"].get<std::string>().find("classic mistake") != std::string::npos;
    CHECK_MESSAGE(named, "no failing test names the mistake");
  }
}

// The labs the cases below cover; a lab with mutants that is not listed fails this case.
const char* const kMutantLabs[] = {"01", "02", "03", "04", "05", "06", "07", "08", "09", "10", "11", "12", "13", "14"};

TEST_CASE("labs: every lab with mutants has its mutant case below") {
  for (const std::string& entry : mutants()) {
    const std::string lab = entry.substr(3, 2);
    CHECK_MESSAGE(std::find(std::begin(kMutantLabs), std::end(kMutantLabs), lab) != std::end(kMutantLabs),
                  "lab " << lab << " has mutants but no case in tests/test_labs.cpp");
  }
}

TEST_CASE("labs: lab 01's mutants lose points and name the mistake") { check_mutants("01"); }
TEST_CASE("labs: lab 02's mutants lose points and name the mistake") { check_mutants("02"); }
TEST_CASE("labs: lab 03's mutants lose points and name the mistake") { check_mutants("03"); }
TEST_CASE("labs: lab 04's mutants lose points and name the mistake") { check_mutants("04"); }
TEST_CASE("labs: lab 05's mutants lose points and name the mistake") { check_mutants("05"); }
TEST_CASE("labs: lab 06's mutants lose points and name the mistake") { check_mutants("06"); }
TEST_CASE("labs: lab 07's mutants lose points and name the mistake") { check_mutants("07"); }
TEST_CASE("labs: lab 08's mutants lose points and name the mistake") { check_mutants("08"); }
TEST_CASE("labs: lab 09's mutants lose points and name the mistake") { check_mutants("09"); }
TEST_CASE("labs: lab 10's mutants lose points and name the mistake") { check_mutants("10"); }
TEST_CASE("labs: lab 11's mutants lose points and name the mistake") { check_mutants("11"); }
TEST_CASE("labs: lab 12's mutants lose points and name the mistake") { check_mutants("12"); }
TEST_CASE("labs: lab 13's mutants lose points and name the mistake") { check_mutants("13"); }
TEST_CASE("labs: lab 14's mutants lose points and name the mistake") { check_mutants("14"); }

TEST_CASE("labs: a crash or an endless loop costs only the tests it happens in") {
  for (const char* impl : {"mutant:crash", "mutant:hang"}) {
    const Graded g = grade(std::string("--lab 01 --impl ") + impl + " --tests all --timeout 3 --quiet", "robust");
    INFO(impl << "\n" << g.out);
    REQUIRE(g.exit_code == 0);
    REQUIRE(g.results.is_object());
    int passed = 0, stopped = 0;
    for (const auto& t : g.results["tests"]) {
      const std::string output = t["output"].get<std::string>();
      passed += t["status"] == "passed";
      stopped += output.find(std::string(impl) == "mutant:crash" ? "crashed" : "stopped") != std::string::npos;
    }
    // The one-triangle tests never reach the crash or the loop (they need two triangles).
    CHECK(passed == 2);
    CHECK(stopped == int(g.results["tests"].size()) - 2);
    CHECK(g.results["score"].get<double>() == 25.0);
  }
}

TEST_CASE("labs: bad grader flags get a one-line error and exit 2, before any test runs") {
  struct Bad {
    const char* args;
    const char* says;
  };
  for (const Bad& b : {Bad{"--lab 99", "no lab '99'"}, Bad{"--tests some", "neither visible nor all"},
                       Bad{"--timeout abc", "not a number of seconds"}, Bad{"--timeout 0", "[0.1, 3600]"},
                       Bad{"--frobnicate", "unknown option"}, Bad{"--impl", "needs a value"}}) {
    const Graded g = grade(b.args, "bad");
    INFO(std::string(b.args) << " -> " << g.out);
    CHECK(g.exit_code == 2);
    CHECK(g.out.find(b.says) != std::string::npos);
    CHECK(std::count(g.out.begin(), g.out.end(), '\n') == 1);
    CHECK(!g.results.is_object());  // nothing written
  }
  // An implementation that does not exist: graded (exit 0), every test failed with the reason.
  const Graded g = grade("--lab 01 --impl mutant:nonexistent --quiet", "unknown_impl");
  INFO(g.out);
  CHECK(g.exit_code == 0);
  REQUIRE(g.results.is_object());
  CHECK(g.results["score"].get<double>() == 0.0);
  for (const auto& t : g.results["tests"])
    CHECK(t["output"].get<std::string>().find("no implementation 'mutant:nonexistent'") != std::string::npos);
}
