#!/usr/bin/env python3
"""The benchmark episode as a researcher would write it in Python: the twsb robot (docs/plant.md)
under the state-feedback controller with its default gains, on the 1 m step, dt = 1 ms,
10 s, timed three ways:

  rk4          a plain fixed-step RK4 loop with a zero-order hold of the voltage: the engine's
               own discretisation, so its ISE must equal tuner's to rounding;
  ivp_zoh      scipy.integrate.solve_ivp (RK45, max_step = dt) over each 1 ms step with the
               voltage held: the same episode, the integrator SciPy offers;
  ivp_closed   one solve_ivp call (RK45, max_step = dt) on the closed loop with the controller
               inside the right-hand side: the usual way to write it, continuous feedback rather
               than a held voltage, so its ISE differs slightly.

Each variant also integrates the position ISE (trapezoidal rule on the 1 ms grid, as the engine
does), so the work matches the engine's cost function and the results can be compared.
The plant equations are imported from tests/independent/independent_twsb.py, the project's
independent implementation of the plant of docs/plant.md.

    /usr/bin/python3 bench/peers/twsb_scipy.py [--repeats N] [--variants rk4,...] [--json]
"""
import argparse
import json
import math
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests",
                                "independent"))
import independent_twsb as twsb  # noqa: E402

GAINS = [-32.0, -40.0, -258.0, -32.0]  # the state-feedback plugin's defaults
X_REF = 1.0                            # the 1 m step, from t = 0
DT = 1e-3
DURATION = 10.0                        # s; --duration shortens it for the smoke test
THETA_FALL = 0.5
Z = 0.4                                # force height (no force acts in this scenario)
PARAMS = twsb.model(0.0, 0.0)          # nominal robot, no payload


def voltage(s):
    return -(GAINS[0] * (s[0] - X_REF) + GAINS[1] * s[1] + GAINS[2] * s[2] + GAINS[3] * s[3])


def episode_rk4(steps):
    s = [0.0, 0.0, 0.0, 0.0]
    ise, e2_prev = 0.0, (X_REF - s[0]) ** 2
    for _ in range(steps):
        s = twsb.rk4(s, voltage(s), 0.0, Z, PARAMS, DT)
        if abs(s[2]) >= THETA_FALL:
            raise RuntimeError("the robot fell")
        e2 = (X_REF - s[0]) ** 2
        ise += 0.5 * DT * (e2_prev + e2)
        e2_prev = e2
    return ise, s


def episode_ivp_zoh(steps):
    from scipy.integrate import solve_ivp
    s = [0.0, 0.0, 0.0, 0.0]
    ise, e2_prev = 0.0, (X_REF - s[0]) ** 2
    for k in range(steps):
        va = voltage(s)
        sol = solve_ivp(lambda t, y: twsb.deriv(y, va, 0.0, Z, PARAMS), (k * DT, (k + 1) * DT), s,
                        method="RK45", max_step=DT)
        s = list(sol.y[:, -1])
        if abs(s[2]) >= THETA_FALL:
            raise RuntimeError("the robot fell")
        e2 = (X_REF - s[0]) ** 2
        ise += 0.5 * DT * (e2_prev + e2)
        e2_prev = e2
    return ise, s


def episode_ivp_closed(steps):
    import numpy as np
    from scipy.integrate import solve_ivp
    grid = np.arange(steps + 1) * DT
    sol = solve_ivp(lambda t, y: twsb.deriv(y, voltage(y), 0.0, Z, PARAMS), (0.0, grid[-1]),
                    [0.0, 0.0, 0.0, 0.0], method="RK45", max_step=DT, t_eval=grid)
    if np.max(np.abs(sol.y[2])) >= THETA_FALL:
        raise RuntimeError("the robot fell")
    e2 = (X_REF - sol.y[0]) ** 2
    ise = float(np.sum(0.5 * DT * (e2[:-1] + e2[1:])))
    return ise, list(sol.y[:, -1])


VARIANTS = {"rk4": episode_rk4, "ivp_zoh": episode_ivp_zoh, "ivp_closed": episode_ivp_closed}


def time_variant(fn, steps, repeats):
    # SciPy is imported once, outside the timing.
    fn(1)
    walls, cpus, ise, final = [], [], None, None
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), time.process_time()
        ise, final = fn(steps)
        walls.append(time.perf_counter() - start)
        cpus.append(time.process_time() - start_cpu)
    return {"episode_s_median": statistics.median(walls), "episode_s_min": min(walls),
            "episode_cpu_s_median": statistics.median(cpus), "repeats": repeats, "ise": ise,
            "final_x": final[0], "steps": steps}


def positive(text):
    v = int(text)
    if v <= 0:
        raise argparse.ArgumentTypeError(f"{text}: expected a positive integer")
    return v


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=positive, default=3, help="episodes timed per variant")
    ap.add_argument("--variants", default=",".join(VARIANTS),
                    help="comma-separated subset of " + ",".join(VARIANTS))
    ap.add_argument("--duration", type=float, default=DURATION,
                    help="episode length in s (default 10; shorter only for a smoke test)")
    ap.add_argument("--json", action="store_true", help="one JSON object on stdout")
    args = ap.parse_args()
    steps = round(args.duration / DT)
    if not steps >= 1:
        ap.error(f"--duration: {args.duration:g} is shorter than one step of {DT:g} s")
    names = [v for v in args.variants.split(",") if v]
    for v in names:
        if v not in VARIANTS:
            ap.error(f"--variants: unknown variant '{v}' (known: {', '.join(VARIANTS)})")
    results = {v: time_variant(VARIANTS[v], steps, args.repeats) for v in names}
    if args.json:
        json.dump({"python": sys.version.split()[0], "variants": results}, sys.stdout, indent=1)
        print()
        return 0
    for v, r in results.items():
        print(f"{v:11s} {1e3 * r['episode_s_median']:10.1f} ms/episode (median of {r['repeats']}), "
              f"ISE {r['ise']:.12g}, x(10 s) {r['final_x']:.6f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
