#!/usr/bin/python3
"""Evaluations per second from Python, by route: the module's Evaluator against one `tuner
simulate` process per evaluation, and against the tuner command's own evaluator in a tuning run.

Every route costs ISMC candidates on the 10 s step (dt = 1 ms) drawn within 1 % of the
controller's default gains, so every episode runs its full 10,000 steps (none falls early):

  evaluator-batch   tuner.Evaluator called with the whole batch, on T threads (GIL released),
                    in lane groups as the command's evaluator runs them;
  evaluator-scalar  the same with lanes=False (--lanes off): one candidate at a time;
  evaluator-row     tuner.Evaluator called with one row at a time on 1 thread (a SciPy
                    minimize or a non-vectorized differential_evolution does this);
  evaluate-oneshot  tuner.evaluate per batch: the problem (plugins, plant, scenarios) built
                    again for every call;
  subprocess        one `tuner simulate --gains` process per candidate, reading back its
                    summary file (what tools/independent_tuning did before the module);
  cli-tune          the tuner command tuning with PSO in the same 1 % box, its report's
                    timing.episodes_per_s: the command's evaluator on its own candidates.

    PYTHONPATH=build/python /usr/bin/python3 bench/peers/python_module.py [--build build]
        [--batch 60] [--repeats 5] [--subprocess 20] [--threads 2]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

from python_evaluator import ismc_batch, timed


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(os.path.dirname(__file__), "..", "..", "build"))
    ap.add_argument("--batch", type=int, default=60)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--subprocess", type=int, default=20, help="candidates run as processes")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import tuner

    binary = os.path.join(args.build, "bin", "tuner")
    params, low, high, gains = ismc_batch(tuner, args.batch)

    batch = tuner.Evaluator(controller="ismc", threads=args.threads)
    costs = batch(gains)
    if np.any(costs >= 1e9):
        sys.exit("python_module.py: a candidate near the default gains falls; no full episodes")
    row = tuner.Evaluator(controller="ismc", threads=1)
    rows = []  # (route, threads, evaluations, seconds)
    rows.append(("evaluator-batch", args.threads, args.batch,
                 timed(lambda: batch(gains), args.repeats)))
    single = tuner.Evaluator(controller="ismc", threads=1)
    rows.append(("evaluator-batch", 1, args.batch, timed(lambda: single(gains), args.repeats)))
    scalar = tuner.Evaluator(controller="ismc", threads=args.threads, lanes=False)
    rows.append(("evaluator-scalar", args.threads, args.batch,
                 timed(lambda: scalar(gains), args.repeats)))
    rows.append(("evaluator-row", 1, args.batch,
                 timed(lambda: [row([g]) for g in gains], args.repeats)))
    rows.append(("evaluate-oneshot", args.threads, args.batch,
                 timed(lambda: tuner.evaluate(gains, controller="ismc", threads=args.threads),
                       args.repeats)))

    work = tempfile.mkdtemp(prefix="python-module-bench-")
    summary = os.path.join(work, "s.json")

    def processes():
        for g in gains[:args.subprocess]:
            subprocess.run([binary, "simulate", "--controller", "ismc", "--gains=" +
                            ",".join(repr(float(v)) for v in g), "--summary", summary,
                            "--trajectory", os.path.join(work, "t.csv")],
                           check=True, capture_output=True)
            with open(summary) as f:
                json.load(f)

    rows.append(("subprocess", 1, args.subprocess, timed(processes, 1)))

    report = os.path.join(work, "r.json")
    evaluations = 20 * args.batch
    subprocess.run([binary, "--controller", "ismc", "--optimizer", "pso", "--population",
                    str(args.batch), "--max-evaluations", str(evaluations), "--threads",
                    str(args.threads), "--quiet", "--report", report] +
                   [f"--bounds={p['name']}={lo!r}:{hi!r}" for p, lo, hi in zip(params, low, high)],
                   check=True, capture_output=True)
    with open(report) as f:
        timing = json.load(f)["timing"]
    rows.append(("cli-tune", args.threads, timing["episodes"], timing["wall_s"]))

    reference = rows[0][2] / rows[0][3]
    print(f"| route | threads | evaluations | seconds | evaluations/s | vs evaluator-batch |")
    print(f"|---|---:|---:|---:|---:|---:|")
    for route, threads, n, seconds in rows:
        rate = n / seconds
        print(f"| {route} | {threads} | {n} | {seconds:.3f} | {rate:.0f} | {rate / reference:.3f} |")
    # The one ratio the module promises (docs/python.md): its Evaluator against the command's.
    cli = next(n / s for route, _, n, s in rows if route == "cli-tune")
    print(f"\nevaluator-batch / cli-tune, {args.threads} threads: {reference / cli:.3f} "
          f"(cli-tune's time includes its optimizer and progress)")


if __name__ == "__main__":
    main()
