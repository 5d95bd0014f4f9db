#!/usr/bin/python3
"""The Python Evaluator's speed against the engine's evaluator on the same batch, in one run.

One ISMC batch on the 10 s step (dt = 1 ms), its candidates drawn within 1 % of the
controller's default gains so that every episode runs its full 10,000 steps (none falls early),
is costed on T threads by the same evaluator two ways, best of R repeats each:

  evaluator  tuner.Evaluator called with the whole batch from Python (the array checked and
             copied, the GIL released, the costs returned as an array);
  engine     the same Evaluator's engine evaluator on the same batch, timed inside the engine
             (Evaluation.engine_seconds: the batch made once in C++, no Python in the loop).

The ratio evaluator/engine in evaluations per second is the one docs/python.md promises
(within 10 %, issue 27). Prints a line; with --json, JSON on stdout and the line on stderr
(bench/run_benchmarks.sh).

    /usr/bin/python3 bench/peers/python_evaluator.py [--build build] [--batch 60] [--repeats 5]
        [--threads 2] [--json]
"""
import argparse
import json
import os
import sys
import time

import numpy as np


def timed(f, repeats):
    """The best of `repeats` wall times of f() (the least disturbed by other load)."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - start)
    return best


def ismc_batch(tuner, count, seed=1):
    """`count` ISMC gain vectors within 1 % of the defaults, and the 1 % box (low, high)."""
    params = next(p for p in tuner.plugins()["plugins"] if p["name"] == "ismc")["parameters"]
    defaults = np.array([p["default"] for p in params])
    low = np.minimum(defaults * 0.99, defaults * 1.01)
    high = np.maximum(defaults * 0.99, defaults * 1.01)
    gains = np.random.default_rng(seed).uniform(low, high, size=(count, len(params)))
    return params, low, high, gains


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(os.path.dirname(__file__), "..", "..", "build"))
    ap.add_argument("--batch", type=int, default=60)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import tuner

    _, _, _, gains = ismc_batch(tuner, args.batch)
    evaluator = tuner.Evaluator(controller="ismc", threads=args.threads)
    if np.any(evaluator(gains) >= 1e9):
        sys.exit("python_evaluator.py: a candidate near the default gains falls; no full episodes")
    # Alternated, so that a change of load on the machine falls on both alike.
    python_s, engine_s = float("inf"), float("inf")
    for _ in range(args.repeats):
        python_s = min(python_s, timed(lambda: evaluator(gains), 1))
        engine_s = min(engine_s, evaluator._evaluation.engine_seconds(gains, 1))
    result = {
        "batch": args.batch, "threads": evaluator.threads, "repeats": args.repeats,
        "evaluator_per_s": args.batch / python_s, "engine_per_s": args.batch / engine_s,
        "ratio": engine_s / python_s,
        "load_average": os.getloadavg()[0],
    }
    if args.json:
        print(json.dumps(result, indent=2))
    print(f"ISMC batch of {args.batch}, {evaluator.threads} threads, best of {args.repeats}: "
              f"Evaluator {result['evaluator_per_s']:.0f} evaluations/s, engine "
              f"{result['engine_per_s']:.0f} evaluations/s, ratio {result['ratio']:.3f} "
              f"(load average {result['load_average']:.1f})",
              file=sys.stderr if args.json else sys.stdout)


if __name__ == "__main__":
    main()
