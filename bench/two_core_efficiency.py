#!/usr/bin/python3
"""1 against 2 threads on a machine whose two cores may not run at the same speed.

    bench/two_core_efficiency.py [--tuner build/bin/tuner] [--repeats 8]

Runs the paper-size ISMC tuning (mpso, step, seed 1) and the default run pinned to core 0 on one
thread, pinned to core 1 on one thread, and on both cores with two threads, each `--repeats`
times, and prints the medians of the whole command (process wall time) and of the search (the
report's timing.wall_s), the speedup over the faster core alone, and the efficiency against both
cores as they are: the two-thread time a perfect split would take, 1 / (1/t0 + 1/t1), over the
measured one. On a virtual machine whose second core is shared with another guest the speedup
over one core is bounded by (v0 + v1) / v0, not 2; the efficiency is the engine's own share.
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

RUNS = {"mpso on ismc, step, seed 1": ["--optimizer", "mpso", "--controller", "ismc",
                                       "--scenario", "step", "--seed", "1"],
        "default (mcs on mismc)": []}


def medians(tuner, args, pin, threads, repeats, report):
    wall, search = [], []
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(pin + [tuner] + args + ["--threads", threads, "--quiet", "--report", report],
                       capture_output=True, check=True)
        wall.append(time.perf_counter() - start)
        with open(report) as f:
            search.append(json.load(f)["timing"]["wall_s"])
    return statistics.median(wall), statistics.median(search)


def main():
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser()
    parser.add_argument("--tuner", default=os.path.join(repo, "build", "bin", "tuner"))
    parser.add_argument("--repeats", type=int, default=8)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        report = os.path.join(work, "r.json")
        print("| run | part | core 0, 1 thread (ms) | core 1, 1 thread (ms) | both, 2 threads (ms) "
              "| speedup over core 0 | efficiency on both cores |")
        print("|---|---|---|---|---|---|---|")
        for name, run in RUNS.items():
            t = {label: medians(args.tuner, run, pin, threads, args.repeats, report)
                 for label, pin, threads in (("core0", ["taskset", "-c", "0"], "1"),
                                             ("core1", ["taskset", "-c", "1"], "1"),
                                             ("both", [], "2"))}
            for k, part in enumerate(("command", "search")):
                ideal = 1.0 / (1.0 / t["core0"][k] + 1.0 / t["core1"][k])
                print(f"| {name} | {part} | {t['core0'][k] * 1e3:.1f} | {t['core1'][k] * 1e3:.1f} "
                      f"| {t['both'][k] * 1e3:.1f} | {t['core0'][k] / t['both'][k]:.3f} "
                      f"| {ideal / t['both'][k]:.3f} |")


if __name__ == "__main__":
    main()
