// The suite's main: Google Benchmark's, plus the suite's own flags, taken off the command line
// before Google Benchmark sees it.
//   --tuner_smoke          a quick pass for CI: 2 seeds and 2 iterations in the tuning benchmarks,
//                          2 pairs in the paired comparisons
//   --tuner_seeds=N        seeds per convergence benchmark (default 10)
//   --tuner_iterations=N   optimizer iterations / pagmo generations (default: 20, the paper's)
//   --tuner_max_evaluations=N  an evaluation budget per convergence run, which also sets the
//                          iterations and generations (default: $TUNER_BENCH_MAX_EVALUATIONS, or
//                          none); the smoke pass ignores the environment variable
//   --tuner_threads=N      threads of the convergence runs, ours and pagmo2's (default 2)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "bench_support.hpp"

namespace {

bool take_count(const char* arg, const char* prefix, std::size_t& out) {
  const std::size_t n = std::strlen(prefix);
  if (std::strncmp(arg, prefix, n) != 0) return false;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(arg + n, &end, 10);
  if (end == arg + n || *end != '\0' || v == 0) {
    std::cerr << "tuner_bench: " << arg << ": expected a positive integer\n";
    std::exit(2);
  }
  out = static_cast<std::size_t>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  auto& s = tuner::bench::settings();
  std::vector<char*> rest{argv[0]};
  std::size_t seeds = 0, iterations = 0, max_evaluations = 0, threads = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--tuner_smoke") == 0) {
      s.smoke = true;
    } else if (!take_count(argv[i], "--tuner_seeds=", seeds) &&
               !take_count(argv[i], "--tuner_iterations=", iterations) &&
               !take_count(argv[i], "--tuner_max_evaluations=", max_evaluations) &&
               !take_count(argv[i], "--tuner_threads=", threads)) {
      rest.push_back(argv[i]);
    }
  }
  if (const char* env = std::getenv("TUNER_BENCH_MAX_EVALUATIONS"); env && !s.smoke) {
    const std::string arg = std::string("TUNER_BENCH_MAX_EVALUATIONS=") + env;
    take_count(arg.c_str(), "TUNER_BENCH_MAX_EVALUATIONS=", s.max_evaluations);
  }
  if (s.smoke) {
    s.seeds = 2;
    s.iterations = 2;
    s.pairs = 2;
  }
  if (max_evaluations) s.max_evaluations = max_evaluations;
  if (seeds) s.seeds = seeds;
  if (iterations) s.iterations = iterations;
  if (threads) s.convergence_threads = static_cast<int>(threads);
  int rest_count = static_cast<int>(rest.size());
  rest.push_back(nullptr);

  benchmark::AddCustomContext("tuner_build_type", TUNER_BENCH_BUILD_TYPE);
  benchmark::AddCustomContext("tuner_seeds", std::to_string(s.seeds));
  benchmark::AddCustomContext("tuner_iterations",
                              s.iterations ? std::to_string(s.iterations) : "optimizer default");
  benchmark::AddCustomContext("tuner_max_evaluations",
                              s.max_evaluations ? std::to_string(s.max_evaluations) : "none");
  benchmark::AddCustomContext("tuner_threads", std::to_string(s.convergence_threads));
  benchmark::Initialize(&rest_count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_count, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
