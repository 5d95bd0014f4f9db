#!/usr/bin/env python3
"""The engine's episode against its yardsticks, as ratios taken round by round on a noisy machine.

Each round is one tuner_bench process that runs the engine benchmark and every yardstick once, in
a random order (--benchmark_enable_random_interleaving), and the round's ratio is the engine's
rate over the yardstick's. A VM whose speed drifts by 20 % within a minute moves both sides of a
round alike; the median of the rounds' ratios is the figure, their range says how far one round
can be trusted.

    interleaved_ratio.py --bench build/bin/tuner_bench [--rounds 15] [--min-time 0.2]
                         [--engine BM_Episode/ismc]
                         [--yardstick BM_ReferenceLoop/ismc --yardstick ...]
                         [--tuner build/bin/tuner]

--tuner adds to each round the scalar path's real run, `tuner --quiet --controller ismc
--optimizer mpso --max-evaluations 10000 --seed 1 --threads 1 --lanes off`, whose rate is its
report's timing.steps / timing.evaluation_s, set against the same round's yardsticks.

Every benchmark named must report the steps/s counter. Pin the process yourself (taskset -c N)
and keep the other CPU idle. Exits 1 if a benchmark is missing or reports an error.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

COUNTER = "steps/s"
TUNING_RUN = "tuning run, --lanes off"
TUNING_ARGS = ["--quiet", "--controller", "ismc", "--optimizer", "mpso", "--max-evaluations",
               "10000", "--seed", "1", "--threads", "1", "--lanes", "off"]


def checked_run(command):
    """The command's standard output; its last line of standard error and exit 1 if it fails."""
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0:
        last = (run.stderr.strip().splitlines() or ["no message"])[-1]
        sys.exit(f"interleaved_ratio.py: {command[0]} exited with {run.returncode}: {last}")
    return run.stdout


def one_round(bench, names, min_time):
    pattern = "^(" + "|".join(re.escape(n) for n in names) + ")$"
    out = checked_run(
        [bench, "--benchmark_filter=" + pattern, "--benchmark_enable_random_interleaving=true",
         "--benchmark_min_time=" + str(min_time), "--benchmark_format=json"])
    rates = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("error_occurred"):
            sys.exit(f"interleaved_ratio.py: {b['name']}: {b.get('error_message', 'error')}")
        if COUNTER in b:
            rates[b["run_name"]] = b[COUNTER]
    missing = [n for n in names if n not in rates]
    if missing:
        sys.exit(f"interleaved_ratio.py: no {COUNTER} from {', '.join(missing)} in {bench}")
    return rates


def tuning_rate(tuner):
    with tempfile.TemporaryDirectory() as work:
        report = work + "/report.json"
        checked_run([tuner] + TUNING_ARGS + ["--report", report])
        with open(report) as fh:
            timing = json.load(fh)["timing"]
    return timing["steps"] / timing["evaluation_s"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", required=True, help="the tuner_bench binary")
    parser.add_argument("--engine", default="BM_Episode/ismc")
    parser.add_argument("--yardstick", action="append",
                        help="repeatable; default BM_ReferenceLoop/ismc and .../ismc_lane_sincos")
    parser.add_argument("--tuner", help="the tuner binary: add the 10k --lanes off run to rounds")
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--min-time", type=float, default=0.2, help="seconds per benchmark")
    args = parser.parse_args()
    if args.rounds < 1:
        sys.exit(f"interleaved_ratio.py: --rounds {args.rounds}: must be >= 1")
    if not args.min_time > 0:
        sys.exit(f"interleaved_ratio.py: --min-time {args.min_time}: must be > 0")
    for flag, path in (("--bench", args.bench), ("--tuner", args.tuner)):
        if path is not None and not os.access(path, os.X_OK):
            sys.exit(f"interleaved_ratio.py: {flag} {path}: not an executable file")
    yardsticks = args.yardstick or ["BM_ReferenceLoop/ismc", "BM_ReferenceLoop/ismc_lane_sincos"]
    names = [args.engine] + yardsticks
    rounds = []
    for _ in range(args.rounds):
        rates = one_round(args.bench, names, args.min_time)
        if args.tuner:
            rates[TUNING_RUN] = tuning_rate(args.tuner)
        rounds.append(rates)
    engines = [args.engine] + ([TUNING_RUN] if args.tuner else [])
    for name in engines + yardsticks:
        rates = [r[name] / 1e6 for r in rounds]
        print(f"{name}: median {statistics.median(rates):.2f} M {COUNTER} "
              f"(rounds {min(rates):.2f}-{max(rates):.2f})")
    for engine in engines:
        for y in yardsticks:
            ratios = [r[engine] / r[y] for r in rounds]
            print(f"{engine} / {y}: median {statistics.median(ratios):.3f} "
                  f"(rounds {min(ratios):.3f}-{max(ratios):.3f}, {len(ratios)} rounds)")


if __name__ == "__main__":
    main()
