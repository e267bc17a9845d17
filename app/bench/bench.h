// `renderlab bench <case> [options]`: benchmarks that print medians of several runs and
// ratios measured in the same run (timing on a shared 2-core machine is noisy).
#pragma once

#include <string>
#include <vector>

namespace rlab::bench {

struct BenchCase {
  const char* name;
  const char* description;  // one line, for `renderlab bench --help`
  int (*run)(const std::vector<std::string>& args);  // returns the exit code
};

// Every case, in the order `renderlab bench` lists them (cases.cpp: one line each).
const std::vector<BenchCase>& bench_cases();

// Median of the samples (sorted copy); 0 for none.
double median(std::vector<double> samples);

}  // namespace rlab::bench
