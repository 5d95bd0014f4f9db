#!/usr/bin/env python3
"""An independent model of the maglev plant and its LQR loop (docs/plant.md, docs/controllers.md),
written from the equations alone, against which `tuner simulate --plant maglev --controller lqr`
is checked row by row.

    m z_dd = m g - k i^2 / z^2 + F,   L di/dt = V - R i

The LQR gain comes from scipy's Riccati solver on the exact Jacobians at the operating point
(z0 = 10 mm, i0 = 1 A, V0 = 10 V) for the derived default weights (every q and r = 1); the
reference enters through the linearization's steady state (Nx, Nu) with A Nx + B Nu = 0,
Nx[z] = 1, and z_dot's target is the reference's rate; the voltage is clamped to +-Vmax and held over each 1 ms step, which scipy's
solve_ivp (an adaptive Runge-Kutta of another order and tight tolerances, not the engine's RK4)
integrates. The episodes start at the operating point; the generic step is 2 mm toward the
magnet, the sine half of it. Every sample of z, z_dot and i must agree to --tolerance.

    /usr/bin/python3 tests/independent/independent_maglev.py --tuner build/bin/tuner
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import solve_continuous_are

M, G, L, R, K, VMAX = 0.02, 9.81, 0.5, 10.0, 1.962e-5, 30.0
Z0, I0, V0 = 0.01, 1.0, 10.0
STEP = -0.002


def rates(_t, s, v, force):
    z, z_dot, i = s
    return [z_dot, G - K * i * i / (M * z * z) + force / M, (v - R * i) / L]


def loop_matrices():
    A = np.array([[0.0, 1.0, 0.0],
                  [2.0 * K * I0 ** 2 / (M * Z0 ** 3), 0.0, -2.0 * K * I0 / (M * Z0 ** 2)],
                  [0.0, 0.0, -R / L]])
    B = np.array([[0.0], [0.0], [1.0 / L]])
    X = solve_continuous_are(A, B, np.eye(3), np.eye(1))
    gain = (B.T @ X).ravel()
    bordered = np.block([[A, B], [np.array([[1.0, 0.0, 0.0, 0.0]])]])
    steady = np.linalg.solve(bordered, np.array([0.0, 0.0, 0.0, 1.0]))
    return A, gain, steady[:3], steady[3]


def reference(kind, t):
    """r(t) and its rate (the step's jump is not differentiated)."""
    if kind == "step":
        return Z0 + STEP, 0.0
    w = math.pi / 2.0
    return 0.5 * STEP * math.sin(w * t) + Z0, 0.5 * STEP * w * math.cos(w * t)


def simulate(kind, dt=1e-3, duration=10.0):
    _, gain, nx, nu = loop_matrices()
    s = np.array([Z0, 0.0, I0])
    op = np.array([Z0, 0.0, I0])
    rows = []
    for k in range(int(round(duration / dt)) + 1):
        t = k * dt
        r, r_dot = reference(kind, t)
        target = op + nx * (r - Z0)
        target[1] = r_dot  # z_dot is the rate of z: its target is the reference's rate
        v = V0 + nu * (r - Z0) - gain @ (s - target)
        v = min(max(v, -VMAX), VMAX)
        rows.append((t, *s))
        if k == int(round(duration / dt)):
            break
        sol = solve_ivp(rates, (t, t + dt), s, args=(v, 0.0), method="DOP853", rtol=1e-12,
                        atol=1e-14)
        s = sol.y[:, -1]
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tuner", required=True)
    ap.add_argument("--tolerance", type=float, default=1e-6)
    args = ap.parse_args()
    A, gain, nx, nu = loop_matrices()
    poles = sorted(np.linalg.eigvals(A).real)
    print(f"open-loop poles {poles[0]:.4g} {poles[1]:.4g} {poles[2]:.4g} rad/s; K = {gain}; "
          f"Nx = {nx}, Nu = {nu:.6g}")
    worst_all = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for kind in ("step", "sine"):
            path = os.path.join(tmp, f"{kind}.csv")
            subprocess.run([args.tuner, "simulate", "--plant", "maglev", "--controller", "lqr",
                            "--scenario", kind, "--trajectory", path,
                            "--summary", os.path.join(tmp, f"{kind}.json")],
                           check=True, stdout=subprocess.DEVNULL)
            with open(path) as fh:
                engine = [(float(r["t"]), float(r["z"]), float(r["z_dot"]), float(r["i"]))
                          for r in csv.DictReader(fh)]
            ours = simulate(kind)
            if len(engine) != len(ours):
                print(f"{kind}: {len(engine)} rows from tuner, {len(ours)} expected")
                return 1
            worst = max(abs(a[j] - b[j]) for a, b in zip(engine, ours) for j in range(4))
            final = abs(engine[-1][1] - reference(kind, engine[-1][0])[0])
            print(f"{kind}: {len(ours)} rows, largest |difference| of t, z, z_dot, i = {worst:.3g}"
                  f"; final |z - r| = {final:.3g} m")
            worst_all = max(worst_all, worst)
    if worst_all > args.tolerance:
        print(f"FAILED: difference {worst_all:.3g} above {args.tolerance:g}")
        return 1
    print("1 passed, 0 failed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
