#!/usr/bin/env python3
"""An independent implementation of the plant of docs/plant.md, written from its equations alone (no
code shared with the engine), against which `tuner simulate` is checked row by row.

It integrates the robot under state feedback Va = -K (s - s_ref) with classic RK4, a zero-order
hold of the voltage and the force, and the scenarios of docs/scenarios.md, then compares x and
theta with the CSV of `tuner simulate --controller state-feedback` at every step.

    python3 tests/independent/independent_twsb.py --tuner build/bin/tuner
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

MP, MW, KE, KM, L, R, RW, G, IW = 6.0, 0.3, 0.0458, 0.0458, 0.2, 2.49, 0.077, 9.81, 0.0017


def model(payload, y):
    m = MP + payload
    q = y * L
    lg = (MP * L + payload * q) / m
    ig = MP * (2 * L) ** 2 / 12 + MP * (lg - L) ** 2 + payload * (q - lg) ** 2
    a11 = 2 * MW + 2 * IW / RW ** 2 + m
    a22 = ig + m * lg ** 2
    return m, lg, a11, a22


def accelerations(s, va, force, z, params):
    m, lg, a11, a22 = params
    _, x_dot, th, th_dot = s
    tau = (2 * KM / R) * (va - KE * x_dot / RW)
    c, sn = math.cos(th), math.sin(th)
    # [a11, m lg c; m lg c, a22] [x_dd; th_dd] = [r1; r2], by Cramer's rule.
    r1 = tau / RW + m * lg * th_dot ** 2 * sn + force
    r2 = -tau + m * G * lg * sn + force * z * c
    det = a11 * a22 - (m * lg * c) ** 2
    return (r1 * a22 - m * lg * c * r2) / det, (a11 * r2 - m * lg * c * r1) / det


def deriv(s, va, force, z, params):
    x_dd, th_dd = accelerations(s, va, force, z, params)
    return [s[1], x_dd, s[3], th_dd]


def rk4(s, va, force, z, params, h):
    k1 = deriv(s, va, force, z, params)
    k2 = deriv([a + 0.5 * h * b for a, b in zip(s, k1)], va, force, z, params)
    k3 = deriv([a + 0.5 * h * b for a, b in zip(s, k2)], va, force, z, params)
    k4 = deriv([a + h * b for a, b in zip(s, k3)], va, force, z, params)
    return [a + h / 6 * (p + 2 * q + 2 * r + w) for a, p, q, r, w in zip(s, k1, k2, k3, k4)]


def reference(kind, t):
    if kind == "sine":
        w = math.pi / 2
        return 0.5 * math.sin(w * t), 0.5 * w * math.cos(w * t)
    return 1.0, 0.0


def simulate(kind, gains, dt=1e-3, duration=10.0):
    payload, y, force, z, t0, d = (10.0, 2.0, 30.0, 0.4, 2.0, 0.1) if kind == "disturbance" else (
        0.0, 0.0, 0.0, 0.4, 0.0, 0.0)
    params = model(payload, y)
    first, last = round(t0 / dt), round((t0 + d) / dt)  # the pulse acts on steps first..last-1
    s = [0.0, 0.0, 0.0, 0.0]
    rows = []
    for k in range(round(duration / dt) + 1):
        t = k * dt
        xd, xd_dot = reference(kind, t)
        err = [s[0] - xd, s[1] - xd_dot, s[2], s[3]]
        va = -sum(g * e for g, e in zip(gains, err))
        rows.append((t, s[0], s[2]))
        f = force if first <= k < last else 0.0
        s = rk4(s, va, f, z, params, dt)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tuner", required=True)
    ap.add_argument("--tolerance", type=float, default=1e-6)
    args = ap.parse_args()
    # The nominal LQR gain for step and sine; a stiffer one that survives the payload and the push
    # (the nominal gain falls under the 10 kg payload before the force acts); and the nominal one
    # again on the disturbance, where it falls: the fall must happen on the same step.
    cases = [("step", [-32.0, -40.0, -258.0, -32.0]), ("sine", [-32.0, -40.0, -258.0, -32.0]),
             ("disturbance", [-60.0, -80.0, -500.0, -60.0]),
             ("disturbance", [-32.0, -40.0, -258.0, -32.0])]
    worst_all = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        case = 0
        for kind, gains in cases:
            case += 1
            path = os.path.join(tmp, f"{case}.csv")
            subprocess.run([args.tuner, "simulate", "--controller", "state-feedback",
                            "--gains=" + ",".join(str(g) for g in gains), "--scenario", kind,
                            "--trajectory", path, "--summary", os.path.join(tmp, f"{case}.json")],
                           check=True, stdout=subprocess.DEVNULL)
            with open(path) as fh:
                engine = [(float(r["t"]), float(r["x"]), float(r["theta"]))
                          for r in csv.DictReader(fh)]
            ours = simulate(kind, gains)
            fall = next((i for i, r in enumerate(ours) if abs(r[2]) >= 0.5), None)
            if fall is not None:
                ours = ours[:fall + 1]  # the episode ends on the step that reaches the fall angle
            if len(engine) != len(ours):
                print(f"{kind}: {len(engine)} rows from tuner, {len(ours)} expected")
                return 1
            worst = max(max(abs(a[1] - b[1]), abs(a[2] - b[2])) for a, b in zip(engine, ours))
            worst_t = max(abs(a[0] - b[0]) for a, b in zip(engine, ours))
            print(f"{kind} {gains}: {len(ours)} rows{' (fell)' if fall else ''}, largest |dx|,|dtheta| = {worst:.3g}, "
                  f"largest |dt| = {worst_t:.3g}")
            worst_all = max(worst_all, worst, worst_t)
    if worst_all > args.tolerance:
        print(f"FAILED: difference {worst_all:.3g} above {args.tolerance:g}")
        return 1
    print("1 passed, 0 failed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
