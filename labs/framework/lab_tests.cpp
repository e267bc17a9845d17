#define DOCTEST_CONFIG_IMPLEMENT
#include "lab_tests.h"

#include "labs.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace rlab::labs {
namespace {

std::vector<LabTestCase>& listed() {
  static std::vector<LabTestCase> cases;
  return cases;
}

LabTestCase to_case(const doctest::TestCaseData& tc) {
  LabTestCase c;
  c.name = tc.m_name;
  const std::string suite = tc.m_test_suite ? tc.m_test_suite : "";  // "lab01 visible"
  if (suite.rfind("lab", 0) == 0 && suite.size() >= 5) c.lab = suite.substr(3, 2);
  c.hidden = suite.find("hidden") != std::string::npos;
  const std::string description = tc.m_description ? tc.m_description : "";
  if (description.rfind("points=", 0) == 0) c.points = std::atoi(description.c_str() + 7);
  return c;
}

// A reporter that does nothing but a listing hook; the base of the two below.
struct QuietReporter : doctest::IReporter {
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats&) override {}
  void test_case_start(const doctest::TestCaseData&) override {}
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData&) override {}
};

struct ListReporter : QuietReporter {
  explicit ListReporter(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData& q) override {
    for (unsigned i = 0; i < q.num_data; ++i) listed().push_back(to_case(*q.data[i]));
  }
};

int g_cases_started = 0;

// For students: each failed check with its values and the test's INFO lines (what was called
// with what, what came back, what was expected, the classic mistake), nothing else.
struct CompactReporter : QuietReporter {
  explicit CompactReporter(const doctest::ContextOptions&) {}
  void test_case_start(const doctest::TestCaseData&) override { ++g_cases_started; }
  void log_assert(const doctest::AssertData& a) override {
    if (!a.m_failed) return;
    std::ostringstream out;
    out << "FAILED: " << a.m_expr;
    if (a.m_threw) out << " threw " << a.m_exception.c_str();
    else if (a.m_decomp.size()) out << "  (values: " << a.m_decomp.c_str() << ")";
    out << "\n";
    print_context(out);
    std::fputs(out.str().c_str(), stdout);
  }
  void log_message(const doctest::MessageData& m) override {
    std::ostringstream out;
    out << (m.m_severity & doctest::assertType::is_warn ? "" : "FAILED: ") << m.m_string.c_str() << "\n";
    print_context(out);
    std::fputs(out.str().c_str(), stdout);
  }
  void test_case_exception(const doctest::TestCaseException& e) override {
    std::printf("FAILED: an exception escaped the test: %s\n", e.error_string.c_str());
  }
  static void print_context(std::ostringstream& out) {
    const int n = doctest::IReporter::get_num_active_contexts();
    const doctest::IContextScope* const* contexts = doctest::IReporter::get_active_contexts();
    for (int i = 0; i < n; ++i) {
      std::ostringstream line;
      contexts[i]->stringify(&line);
      if (!line.str().empty()) out << "  " << line.str() << "\n";
    }
  }
};

}  // namespace
}  // namespace rlab::labs

DOCTEST_REGISTER_REPORTER("rlab-list", 0, rlab::labs::ListReporter);
DOCTEST_REGISTER_REPORTER("rlab-compact", 0, rlab::labs::CompactReporter);

namespace rlab::labs {

std::vector<LabTestCase> list_lab_tests() {
  listed().clear();
  // Flags as on a command line: Context::setOption cannot set doctest's query flags.
  const char* argv[] = {"renderlab", "--list-test-cases", "--reporters=rlab-list", "--order-by=name"};
  doctest::Context context(4, argv);
  context.run();
  std::vector<LabTestCase> cases = listed();
  std::stable_sort(cases.begin(), cases.end(), [](const LabTestCase& a, const LabTestCase& b) {
    return a.lab != b.lab ? a.lab < b.lab : a.hidden != b.hidden ? !a.hidden : a.name < b.name;
  });
  return cases;
}

int run_one_lab_test(const std::string& name, const std::string& implementation) {
  set_implementation_under_test(implementation);
  // Names hold no wildcard or comma (the grader refuses such names), so the filter is exact.
  const std::string filter = "--test-case=" + name;
  const char* argv[] = {"renderlab", filter.c_str(), "--reporters=rlab-compact", "--no-intro", "--no-version"};
  doctest::Context context(5, argv);
  g_cases_started = 0;
  const int result = context.run();
  if (g_cases_started == 0) {
    std::printf("no lab test named '%s' (renderlab lab-test --list)\n", name.c_str());
    return 3;
  }
  return result == 0 ? 0 : 1;
}

}  // namespace rlab::labs
