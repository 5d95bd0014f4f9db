#!/usr/bin/python3
"""Tune a controller, then plot its convergence and its time response with matplotlib.

  PYTHONPATH=build/python examples/python/tune_and_plot.py -o tuned.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt

import tuner


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controller", default="ismc")
    ap.add_argument("--optimizer", default="pso")
    ap.add_argument("--max-evaluations", type=int, default=600)
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("-o", "--output", default="tuned.png")
    args = ap.parse_args()

    report = tuner.tune(controller=args.controller, optimizer=args.optimizer,
                        max_evaluations=args.max_evaluations, seed=args.seed, quiet=True)
    best = report["result"]["best"]
    gains = [best["gains"][p["name"]] for p in report["parameters"]]
    episode = tuner.simulate(controller=args.controller, gains=gains, scenario="step")
    r = episode["trajectory"]

    fig, (conv, pos, tilt) = plt.subplots(3, 1, figsize=(7, 8))
    history = report["history"]
    conv.semilogy([h["evaluations"] for h in history], [h["best_cost"] for h in history], "o-")
    conv.set(xlabel="evaluations", ylabel="best cost (ISE, m$^2$ s)",
             title=f"{args.optimizer} on {args.controller}, seed {args.seed}: "
                   f"best {best['cost']:.4g}")
    pos.plot(r["t"], r["x_ref"], "k--", label="reference")
    pos.plot(r["t"], r["x"], label="x")
    pos.set(xlabel="t (s)", ylabel="position (m)")
    pos.legend()
    tilt.plot(r["t"], r["theta"])
    tilt.set(xlabel="t (s)", ylabel="tilt theta (rad)")
    for ax in (conv, pos, tilt):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)
    print(f"best cost {best['cost']!r}; wrote {args.output}")


if __name__ == "__main__":
    main()
