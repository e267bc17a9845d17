// The doctest main of every suite, with skips that show (test_support.h): a case that calls
// rlab::test::skip() is counted, its reason printed, and a run whose every case skipped
// exits with kSkipExitCode so that ctest reports it as skipped.
#define DOCTEST_CONFIG_IMPLEMENT
#include "test_support.h"

#include <cstdio>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace rlab::test {
namespace {

struct SkipLog {
  std::mutex mutex;
  std::set<std::string> skipped_cases;
  std::vector<std::string> lines;  // "case: reason"
  int cases_started = 0;
};

SkipLog& skip_log() {
  static SkipLog log;
  return log;
}

// Counts the test cases that start (a listener sees every case, subcases included once).
struct CaseCounter : doctest::IReporter {
  explicit CaseCounter(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats&) override {}
  void test_case_start(const doctest::TestCaseData&) override { skip_log().cases_started++; }
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData&) override {}
};
DOCTEST_REGISTER_LISTENER("rlab_case_counter", 1, CaseCounter);

}  // namespace

void skip(const std::string& reason) {
  SkipLog& log = skip_log();
  std::lock_guard<std::mutex> lock(log.mutex);
  const doctest::ContextOptions* options = doctest::getContextOptions();
  std::string name = options && options->currentTest ? options->currentTest->m_name : "?";
  log.skipped_cases.insert(name);
  log.lines.push_back(name + ": " + reason);
  MESSAGE("SKIPPED: " << reason);
}

}  // namespace rlab::test

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int result = context.run();
  if (context.shouldExit()) return result;
  rlab::test::SkipLog& log = rlab::test::skip_log();
  for (const std::string& line : log.lines) std::printf("SKIPPED %s\n", line.c_str());
  if (!log.skipped_cases.empty())
    std::printf("%zu of %d test cases skipped (not passed)\n", log.skipped_cases.size(), log.cases_started);
  if (result == 0 && !log.skipped_cases.empty() && int(log.skipped_cases.size()) == log.cases_started)
    return rlab::test::kSkipExitCode;
  return result;
}
