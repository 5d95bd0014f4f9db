#!/usr/bin/python3
"""Polishing a tuned controller with SciPy's Nelder-Mead, one engine evaluation per point.

A short particle-swarm run (tuner.tune) gives a starting point; minimize(method="Nelder-Mead")
then walks from it, costing each point with tuner.Evaluator (the problem is built once, so each
call is one episode, not a process and a plugin load).

  PYTHONPATH=build/python examples/python/nelder_mead.py --controller ismc --maxfev 400
"""
import argparse

from scipy.optimize import minimize

import tuner


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controller", default="ismc")
    ap.add_argument("--tune-evaluations", type=int, default=300,
                    help="evaluation budget of the swarm that gives the starting point")
    ap.add_argument("--maxfev", type=int, default=400, help="Nelder-Mead's evaluations")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()

    report = tuner.tune(controller=args.controller, optimizer="pso", seed=args.seed,
                        max_evaluations=args.tune_evaluations, quiet=True)
    names = [p["name"] for p in report["parameters"]]
    start = [report["result"]["best"]["gains"][n] for n in names]
    costs = tuner.Evaluator(controller=args.controller, threads=1)  # one point at a time

    result = minimize(lambda x: costs([x])[0], start, method="Nelder-Mead",
                      options={"maxfev": args.maxfev, "xatol": 1e-9, "fatol": 1e-12})
    print(f"pso on {args.controller}: best cost {report['result']['best']['cost']!r} after "
          f"{report['evaluations']} evaluations")
    print(f"Nelder-Mead from it: best cost {result.fun!r} after {result.nfev} more evaluations")
    print("  gains " + " ".join(f"{n}={v!r}" for n, v in zip(names, result.x)))


if __name__ == "__main__":
    main()
