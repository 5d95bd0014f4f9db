#!/usr/bin/python3
"""SciPy's differential evolution tuning a controller, each generation one batch of the engine.

With vectorized=True SciPy hands the whole population to the cost function at once (an array of
shape (d, S)); tuner.Evaluator simulates those S candidates in parallel on the engine's oneTBB
pool and returns their S costs, exactly as `tuner` itself would cost them.

  PYTHONPATH=build/python examples/python/differential_evolution.py --controller ismc --maxiter 30
"""
import argparse

from scipy.optimize import differential_evolution

import tuner


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controller", default="ismc")
    ap.add_argument("--scenario", action="append", help="repeatable (default: step)")
    ap.add_argument("--maxiter", type=int, default=30, help="generations")
    ap.add_argument("--popsize", type=int, default=5, help="population = popsize * parameters")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, help="default: all cores")
    args = ap.parse_args()

    costs = tuner.Evaluator(controller=args.controller, scenarios=args.scenario or ["step"],
                            threads=args.threads)
    evaluated = [0]

    def population_costs(x):  # x: (parameters, candidates)
        evaluated[0] += x.shape[1]
        return costs(x.T)

    result = differential_evolution(population_costs, costs.bounds, vectorized=True,
                                    updating="deferred", popsize=args.popsize,
                                    maxiter=args.maxiter, seed=args.seed, tol=0, polish=False)
    # (SciPy's nfev counts calls when vectorized, not candidates.)
    print(f"differential evolution on {args.controller}: best cost {result.fun!r} after "
          f"{evaluated[0]} evaluations in {result.nfev} batches")
    print("  gains " + " ".join(f"{n}={v!r}" for n, v in zip(costs.parameters, result.x)))


if __name__ == "__main__":
    main()
