#!/usr/bin/env bash
# CI jobs after the main test suite (docs/reliability.md):
#   asan  the whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan)
#   tsan  the oneTBB evaluator's tests under ThreadSanitizer (build-tsan)
#   fuzz  libFuzzer on config, scenario and campaign files and problem descriptions,
#         TUNER_FUZZ_SECONDS each (build-fuzz)
# Usage: tools/ci/sanitizers.sh [asan|tsan|fuzz|all]   (default: all). Any report fails the job.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
jobs=${TUNER_CI_JOBS:-2}
fuzz_seconds=${TUNER_FUZZ_SECONDS:-30}
which=${1:-all}

# -O1: sanitizer builds compile several times faster than at -O3 and still run the suite in
# minutes; -g1: line tables only, enough for symbolized reports. NDEBUG as in Release, so the
# code checked is the code shipped.
opt_flags="-O1 -DNDEBUG -g1 -fno-omit-frame-pointer"

# configure DIR "SANITIZE FLAGS" [more cmake arguments...]
configure() {
  local dir=$1 flags=$2
  shift 2
  mkdir -p "$dir"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DTUNER_BUILD_BENCHMARKS=OFF \
    -DCMAKE_CXX_FLAGS_RELEASE="$opt_flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" \
    -DCMAKE_MODULE_LINKER_FLAGS="$flags" "$@" > "$dir/configure.log" ||
    { cat "$dir/configure.log"; return 1; }
}

run_asan() {
  echo "== sanitizers: AddressSanitizer + UndefinedBehaviorSanitizer, whole test suite"
  # No Python module: an ASan-instrumented extension cannot load into Debian's uninstrumented
  # python3 (the ASan runtime must come first); its C++ is tuner_engine, checked through the CLI.
  # No MPI either: Open MPI's own libraries (not instrumented) leave allocations LeakSanitizer
  # reports at every exit, and the MPI tests (ctest -L mpi, ~1 min of mpirun jobs) would take some
  # three times as long instrumented, more than this job may grow. The MPI code is what the
  # Release build's tests run under mpirun; the evaluation it calls is checked here.
  configure build-asan "-fsanitize=address,undefined -fno-sanitize-recover=all" \
    -DTUNER_WITH_PYTHON=OFF -DTUNER_WITH_MPI=OFF
  cmake --build build-asan -j"$jobs"
  # The first report ends the process with a non-zero status, so its test fails. Leaks are
  # checked at exit; tools/ci/lsan.supp lists what is suppressed and why.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  export LSAN_OPTIONS="suppressions=$root/tools/ci/lsan.supp:print_suppressions=0"
  # Left out, to keep the whole CI under its 30 minutes (docs/reliability.md; the Release suite
  # runs them all): the Python plotting tests (matplotlib's time, not the tuner's), all but the
  # pso instance of the two tests repeated for every optimizer (the same engine paths seven
  # times), the campaign tests (whole runs, one after another, through the same engine tune) and two
  # of the three interrupt tests (the first covers the signal path). One job more than cores:
  # many of these tests wait on child processes.
  ctest --test-dir build-asan -j"$((jobs + 1))" --output-on-failure \
    -E '^repro_plot|EachOptimizer.*"(mpso|mcs|cs|cmaes|de|random)"|^campaign|Interrupt\.(SecondSignal|TheResumeHint)'
}

run_tsan() {
  echo "== sanitizers: ThreadSanitizer, the evaluator's tests"
  configure build-tsan "-fsanitize=thread" -DTUNER_WITH_MPI=OFF
  cmake --build build-tsan -j"$jobs" --target evaluator_tests
  # history_size=7: enough history to restore both stacks of a report, so tsan.supp can match.
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=7:suppressions=$root/tools/ci/tsan.supp"
  build-tsan/bin/evaluator_tests
}

run_fuzz() {
  # Config, scenario and campaign files; problem descriptions (a checkpoint's "problem").
  local inputs=(config scenario campaign problem plant_file)
  echo "== fuzzing: libFuzzer on ${inputs[*]}, ${fuzz_seconds} s each"
  local cxx cc
  cxx=$(command -v clang++-14 || command -v clang++) ||
    { echo "fuzz: clang++ not found (tools/setup.sh installs clang-14)" >&2; return 1; }
  # The C compiler too: the test FMUs (tests/fmu) are C, and the flags below are clang's.
  cc=$(command -v clang-14 || command -v clang) ||
    { echo "fuzz: clang not found (tools/setup.sh installs clang-14)" >&2; return 1; }
  configure build-fuzz "-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all" \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" -DTUNER_BUILD_FUZZERS=ON \
    -DTUNER_WITH_MPI=OFF
  cmake --build build-fuzz -j"$jobs" --target "${inputs[@]/#/fuzz_}"
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  local input
  for input in "${inputs[@]}"; do
    # New inputs go to the build folder's corpus; the seed corpus in tests/ is only read.
    mkdir -p "build-fuzz/corpus/$input" build-fuzz/artifacts
    local start=$SECONDS
    "build-fuzz/bin/fuzz_$input" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
      -dict=tests/fuzz/json.dict -artifact_prefix=build-fuzz/artifacts/ -print_final_stats=1 \
      "build-fuzz/corpus/$input" "tests/fuzz/corpus/$input"
    echo "== fuzz: fuzz_$input took $((SECONDS - start)) s"
  done
}

case "$which" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  fuzz) run_fuzz ;;
  all) run_asan; run_tsan; run_fuzz ;;
  *) echo "usage: $0 [asan|tsan|fuzz|all]" >&2; exit 2 ;;
esac
