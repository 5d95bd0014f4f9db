#!/usr/bin/env bash
# The one command behind docs/benchmarks.md: runs the whole tuner_bench suite (JSON), then the
# Python peer of the same episode, the default tuner run (bench/time_runs.sh) and, when the
# Python module is built, its Evaluator against the engine's evaluator on one batch
# (bench/peers/python_evaluator.py), one after the other on the same machine, and prints the
# tables with the ratios (bench/summarize.py).
# Everything is kept in the output folder.
#
#   bash bench/run_benchmarks.sh [--build DIR] [--out DIR] [--smoke]
#
#   --build DIR  the build tree holding bin/tuner_bench and its plugins (default: build)
#   --out DIR    where tuner_bench.json, scipy.json, default_run.json, python_evaluator.json and
#                summary.md go
#                (default: DIR/bench-results)
#   --smoke      a quick pass that checks that everything runs (CI): tiny minimum time, 2 seeds,
#                2 iterations, 0.2 s Python episodes; its numbers mean nothing
# PYTHON overrides the interpreter (default /usr/bin/python3, the one Debian's python3-scipy serves).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="build"
out=""
smoke=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build) [ $# -ge 2 ] || { echo "run_benchmarks.sh: --build needs a folder" >&2; exit 2; }
             build="$2"; shift 2 ;;
    --out) [ $# -ge 2 ] || { echo "run_benchmarks.sh: --out needs a folder" >&2; exit 2; }
           out="$2"; shift 2 ;;
    --smoke) smoke=1; shift ;;
    *) echo "run_benchmarks.sh: unknown argument '$1' (see the comment at the top)" >&2; exit 2 ;;
  esac
done
bench="$build/bin/tuner_bench"
if [ ! -x "$bench" ]; then
  echo "run_benchmarks.sh: $bench: not found; build it with cmake --build $build --target tuner_bench" >&2
  exit 2
fi
python="${PYTHON:-/usr/bin/python3}"
if ! "$python" -c "import scipy" 2>/dev/null; then
  echo "run_benchmarks.sh: $python cannot import scipy (install python3-scipy or set PYTHON)" >&2
  exit 2
fi
[ -n "$out" ] || out="$build/bench-results"
mkdir -p "$out"

if [ "$smoke" = 1 ]; then
  bench_args=(--tuner_smoke --benchmark_min_time=0.001)
  peer_args=(--repeats 1 --duration 0.2)
  evaluator_args=(--batch 8 --repeats 1)
  default_runs=1
else
  bench_args=()
  peer_args=(--repeats 3)
  evaluator_args=(--repeats 5)
  default_runs=7
fi

load_start="$(cut -d' ' -f1-3 /proc/loadavg)"
echo "run_benchmarks.sh: load average $load_start; tuner_bench ..." >&2
"$bench" "${bench_args[@]}" --benchmark_format=json --benchmark_out_format=console \
  --benchmark_out="$out/tuner_bench.txt" >"$out/tuner_bench.json"
echo "run_benchmarks.sh: the Python peer ..." >&2
"$python" "$here/peers/twsb_scipy.py" "${peer_args[@]}" --json >"$out/scipy.json"
echo "run_benchmarks.sh: the default tuner run, $default_runs times ..." >&2
bash "$here/time_runs.sh" --build "$build" --runs "$default_runs" --json "$out/default_run.json" >&2
if [ -d "$build/python/tuner" ]; then
  echo "run_benchmarks.sh: the Python Evaluator against the engine's, same batch ..." >&2
  "$python" "$here/peers/python_evaluator.py" --build "$build" "${evaluator_args[@]}" --json \
    >"$out/python_evaluator.json"
else
  echo "run_benchmarks.sh: no Python module in $build: the Evaluator benchmark is skipped" >&2
fi
load_end="$(cut -d' ' -f1-3 /proc/loadavg)"

"$python" "$here/summarize.py" --bench "$out/tuner_bench.json" --peer "$out/scipy.json" \
  --default-run "$out/default_run.json" --load-start "$load_start" --load-end "$load_end" |
  tee "$out/summary.md"
