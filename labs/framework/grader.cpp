// `renderlab grade` and `renderlab lab-test`; see grader.h.
#include "grader.h"

#include "lab_tests.h"
#include "labs.h"

#include <nlohmann/json.hpp>

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>

namespace rlab::labs {
namespace {

struct GradeOptions {
  std::string lab = "all";
  std::string implementation = "student";
  bool hidden = false;  // --tests all
  std::string out;      // results.json
  double timeout_s = 20.0;
  bool quiet = false;
};

struct Outcome {
  bool passed = false;
  std::string output;  // what the test printed, and why it stopped when it did not finish
  double seconds = 0;
};

constexpr size_t kMaxOutput = 8192;  // bytes of a test's output kept (Gradescope shows them)

void usage_error(const std::string& message) {
  std::fprintf(stderr, "renderlab: error: grade: %s\n", message.c_str());
}

std::optional<GradeOptions> parse_grade_options(const std::vector<std::string>& args) {
  GradeOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) -> std::optional<std::string> {
      if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) {
        usage_error(std::string(flag) + " needs a value");
        return std::nullopt;
      }
      return args[++i];
    };
    if (a == "--quiet") { o.quiet = true; continue; }
    std::optional<std::string> v;
    if (a == "--lab" || a == "--impl" || a == "--tests" || a == "--out" || a == "--timeout") {
      v = value(a.c_str());
      if (!v) return std::nullopt;
    } else {
      usage_error("unknown option '" + a + "' (--lab --impl --tests --out --timeout --quiet)");
      return std::nullopt;
    }
    if (a == "--lab") o.lab = *v;
    if (a == "--impl") o.implementation = *v;
    if (a == "--out") o.out = *v;
    if (a == "--tests") {
      if (*v != "visible" && *v != "all") {
        usage_error("--tests: '" + *v + "' is neither visible nor all");
        return std::nullopt;
      }
      o.hidden = *v == "all";
    }
    if (a == "--timeout") {
      char* end = nullptr;
      o.timeout_s = std::strtod(v->c_str(), &end);
      if (end == v->c_str() || *end || !(o.timeout_s >= 0.1 && o.timeout_s <= 3600)) {
        usage_error("--timeout: '" + *v + "' is not a number of seconds in [0.1, 3600]");
        return std::nullopt;
      }
    }
  }
  return o;
}

std::string describe_status(int status, bool timed_out, double timeout_s) {
  if (timed_out) return "stopped: no result after " + std::to_string(int(timeout_s)) + " s (an endless loop?)";
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGXCPU) return "stopped: used more than its CPU time limit (an endless loop?)";
    return std::string("crashed: ") + strsignal(sig) + " (signal " + std::to_string(sig) +
           "; a null or out-of-range pointer, or out of memory?)";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3) return "the test does not exist in this build";
  return "";
}

// Runs `lab-test --impl IMPL --case NAME` in a child process of this executable with a CPU
// limit and, outside the sanitizer builds, an address-space limit; kills it at the wall-clock
// limit. Its stdout and stderr are the test's output.
Outcome run_in_child(const LabTestCase& test, const GradeOptions& o) {
  Outcome outcome;
  int fds[2];
  if (pipe(fds) != 0) return {false, "could not create a pipe", 0};
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return {false, "could not start a process", 0};
  if (pid == 0) {
    // The child: limits, output into the pipe, then this executable's lab-test.
    const rlim_t cpu = rlim_t(o.timeout_s) + 1;
    rlimit limit{cpu, cpu + 1};
    setrlimit(RLIMIT_CPU, &limit);
#if !defined(__SANITIZE_ADDRESS__)
    rlimit memory{rlim_t(4) << 30, rlim_t(4) << 30};  // 4 GiB: an allocation gone wild fails fast
    setrlimit(RLIMIT_AS, &memory);
#endif
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    const char* argv[] = {"renderlab", "lab-test", "--impl", o.implementation.c_str(), "--case", test.name.c_str(), nullptr};
    execv("/proc/self/exe", const_cast<char* const*>(argv));
    _exit(127);
  }
  // The parent: read until the pipe closes or the wall-clock limit passes.
  close(fds[1]);
  bool timed_out = false;
  char buffer[4096];
  for (;;) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > o.timeout_s) {
      timed_out = true;
      kill(pid, SIGKILL);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, 100);
    if (ready <= 0) continue;
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    if (outcome.output.size() < kMaxOutput) outcome.output.append(buffer, size_t(n));
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (outcome.output.size() > kMaxOutput) outcome.output.resize(kMaxOutput), outcome.output += "\n[output cut]\n";
  outcome.passed = !timed_out && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::string reason = describe_status(status, timed_out, o.timeout_s);
  // The sanitizer build stops a test at the first memory error or undefined behaviour with
  // exit code 1, after a report that names the line.
  if (reason.empty() && !outcome.passed &&
      (outcome.output.find("ERROR: AddressSanitizer") != std::string::npos ||
       outcome.output.find("runtime error:") != std::string::npos))
    reason = "crashed: stopped by the sanitizer (the report above names the line)";
  if (!reason.empty()) outcome.output += (outcome.output.empty() ? "" : "\n") + reason + "\n";
  return outcome;
}

bool write_results(const std::string& path, const nlohmann::json& results) {
  // All or nothing: a temporary file next to the target, renamed over it.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) return false;
    out << results.dump(2) << "\n";
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

}  // namespace

int run_grade(const std::vector<std::string>& args) {
  std::optional<GradeOptions> o = parse_grade_options(args);
  if (!o) return 2;
  // Which labs, which tests.
  std::vector<const Lab*> labs;
  if (o->lab == "all") {
    for (const Lab& lab : all_labs()) labs.push_back(&lab);
  } else if (const Lab* lab = find_lab(o->lab)) {
    labs.push_back(lab);
  } else {
    usage_error("--lab: no lab '" + o->lab + "' (renderlab grade --lab all, or a number from labs/README.md)");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<LabTestCase> cases = list_lab_tests();
  nlohmann::json tests = nlohmann::json::array();
  double score = 0, max_score = 0;
  if (!o->quiet) std::printf("grading --impl %s, %s tests\n", o->implementation.c_str(), o->hidden ? "all" : "visible");
  for (const Lab* lab : labs) {
    double lab_score = 0, lab_max = 0;
    if (!o->quiet) std::printf("\nlab %s  %s\n", lab->id, lab->title);
    for (const LabTestCase& test : cases) {
      if (test.lab != lab->id || (test.hidden && !o->hidden)) continue;
      const bool selectable = test.name.find_first_of("*?,\\") == std::string::npos;
      const Outcome r = selectable ? run_in_child(test, *o)
                                   : Outcome{false, "the test's name holds * ? , or \\, which doctest's filter cannot select: rename it\n", 0};
      const double got = r.passed ? test.points : 0;
      lab_score += got;
      lab_max += test.points;
      if (!o->quiet) {
        std::printf("  %3g/%-3d %-6s %s\n", got, test.points, r.passed ? "passed" : "FAILED", test.name.c_str());
        if (!r.passed) {
          std::string indented = "           " + r.output;
          for (size_t p = 0; (p = indented.find('\n', p)) != std::string::npos && p + 1 < indented.size(); p += 12)
            indented.insert(p + 1, "           ");
          std::printf("%s", indented.c_str());
        }
      }
      tests.push_back({{"name", test.name},
                       {"number", test.name.substr(0, test.name.find(' '))},
                       {"score", got},
                       {"max_score", test.points},
                       {"status", r.passed ? "passed" : "failed"},
                       {"output", r.output},
                       {"tags", {"lab" + std::string(lab->id)}},
                       {"visibility", test.hidden ? "after_published" : "visible"},
                       {"execution_time", r.seconds}});
    }
    if (!o->quiet) std::printf("  lab %s: %g/%g\n", lab->id, lab_score, lab_max);
    score += lab_score;
    max_score += lab_max;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("score: %g/%g (--impl %s)\n", score, max_score, o->implementation.c_str());
  nlohmann::json results = {{"score", score},
                            {"execution_time", seconds},
                            {"output", "renderlab grade --impl " + o->implementation + ": " + std::to_string(int(score)) +
                                           "/" + std::to_string(int(max_score))},
                            {"stdout_visibility", "visible"},
                            {"tests", tests}};
  if (!o->out.empty() && !write_results(o->out, results)) {
    std::fprintf(stderr, "renderlab: error: grade: cannot write %s\n", o->out.c_str());
    return 1;
  }
  return 0;
}

int run_lab_test(const std::vector<std::string>& args) {
  if (args.size() == 1 && args[0] == "--impls") {
    for (const Lab& lab : all_labs())
      for (const ImplementationInfo& impl : lab.implementations())
        std::printf("lab%s %s  %s\n", lab.id, impl.name.c_str(), impl.mistake.c_str());
    return 0;
  }
  if (args.size() == 1 && args[0] == "--list") {
    for (const LabTestCase& c : list_lab_tests())
      std::printf("lab%s %-7s %3d  %s\n", c.lab.c_str(), c.hidden ? "hidden" : "visible", c.points, c.name.c_str());
    return 0;
  }
  std::string implementation = "student", name;
  for (size_t i = 0; i + 1 < args.size(); i += 2) {
    if (args[i] == "--impl") implementation = args[i + 1];
    else if (args[i] == "--case") name = args[i + 1];
  }
  if (name.empty() || args.size() % 2) {
    std::fprintf(stderr, "renderlab: error: lab-test: usage: lab-test --impl NAME --case \"TEST NAME\" | --list\n");
    return 2;
  }
  return run_one_lab_test(name, implementation);
}

}  // namespace rlab::labs
