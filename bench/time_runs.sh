#!/usr/bin/env bash
# Wall time of the default tuning run (`tuner --quiet`: MCS on MISMC, 1,025 evaluations, all
# cores) over N runs, min and median, and timing.steps_per_s of the report of the single-thread
# MPSO/ISMC run; the figures of docs/benchmarks.md's episode-cost section.
#
#   bash bench/time_runs.sh [--build DIR] [--runs N] [--json FILE]     (defaults: build, 7)
#
# --json FILE also writes the figures there (bench/run_benchmarks.sh passes it on to summarize.py).
set -euo pipefail
build="build"
runs=7
json=""
while [ $# -gt 0 ]; do
  case "$1" in
    --json) [ $# -ge 2 ] || { echo "time_runs.sh: --json needs a file" >&2; exit 2; }
            json="$2"; shift 2 ;;
    --build) [ $# -ge 2 ] || { echo "time_runs.sh: --build needs a folder" >&2; exit 2; }
             build="$2"; shift 2 ;;
    --runs) [ $# -ge 2 ] && [[ "$2" =~ ^[1-9][0-9]*$ ]] ||
              { echo "time_runs.sh: --runs needs a positive integer" >&2; exit 2; }
            runs="$2"; shift 2 ;;
    *) echo "time_runs.sh: unknown argument '$1' (see the comment at the top)" >&2; exit 2 ;;
  esac
done
tuner="$build/bin/tuner"
[ -x "$tuner" ] || { echo "time_runs.sh: $tuner: not found" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 - "$tuner" "$runs" "$work" "$json" <<'PY'
import json, os, resource, statistics, subprocess, sys, time
tuner, runs, work, out = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
load_start = os.getloadavg()[0]
walls, cpus = [], []
for _ in range(runs):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([tuner, "--quiet", "--report", f"{work}/default.json"], check=True,
                   stdout=subprocess.DEVNULL)
    walls.append(time.perf_counter() - start)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpus.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
# CPU time (all threads) does not grow with other processes' load the way wall time does.
print(f"default run (tuner --quiet), {runs} runs: wall min {min(walls):.3f} s, median "
      f"{statistics.median(walls):.3f} s; CPU min {min(cpus):.3f} s, median "
      f"{statistics.median(cpus):.3f} s; load average {os.getloadavg()[0]:.2f}")
subprocess.run([tuner, "--quiet", "--optimizer", "mpso", "--controller", "ismc", "--threads", "1",
                "--report", f"{work}/mpso.json"], check=True, stdout=subprocess.DEVNULL)
with open(f"{work}/mpso.json") as fh:
    steps = json.load(fh)["timing"]["steps_per_s"]
print(f"tuner --optimizer mpso --controller ismc --threads 1: timing.steps_per_s {steps / 1e6:.2f} M")
if out:
    with open(out, "w") as fh:
        json.dump({"runs": runs, "wall_s_min": min(walls), "wall_s_median": statistics.median(walls),
                   "cpu_s_min": min(cpus), "cpu_s_median": statistics.median(cpus),
                   "load_average_start": load_start, "load_average_end": os.getloadavg()[0],
                   "mpso_ismc_1_thread_steps_per_s": steps}, fh, indent=1)
PY
