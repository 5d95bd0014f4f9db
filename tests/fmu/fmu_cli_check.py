#!/usr/bin/env python3
"""The FMU and linear-model plants through the tuner command, against independent models.

- A 2-state linear model (--plant model.json) tuned by lqr: the gain the tuner applies (fitted
  from its trajectory, u = -K s) equals SciPy's solve_continuous_are gain for the best weights.
- The mass-spring-damper Model Exchange FMU (tests/fmu/models/msd.c), its parameters set with
  --set, under state feedback: its trajectory equals the exact zero-order-hold solution of the
  equations (matrix exponential) to 1e-6.
- The twsb FMU tuned with the same seed at 1 and 2 threads gives the same result.
- No run leaves a folder in TMPDIR, refused or not.

Usage: fmu_cli_check.py --tuner BUILD/bin/tuner --fmus BUILD/tests/fmu
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import scipy.linalg

FAILURES = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        FAILURES.append(what)


def run(tuner, args, cwd, tmp, expect=0):
    p = subprocess.run([tuner] + args, cwd=cwd, capture_output=True, text=True,
                       env=dict(os.environ, TMPDIR=tmp))
    check(p.returncode == expect, f"tuner {' '.join(args)} exits {expect} (got {p.returncode}: "
          f"{p.stderr.strip()[:300]})")
    check(os.listdir(tmp) == [], f"tuner {' '.join(args[:2])} leaves TMPDIR empty")
    return p


def trajectory(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return {name: data[:, i] for i, name in enumerate(header)}


def linear_model_lqr(tuner, work, tmp):
    A = np.array([[0.0, 1.0], [-2.0, -0.5]])
    B = np.array([[0.0], [1.0]])
    model = {"A": A.tolist(), "B": B.tolist(), "C": [[1.0, 0.0]], "D": [[0.0]],
             "states": [{"name": "x", "unit": "m"}, {"name": "v", "unit": "m/s"}],
             "inputs": [{"name": "F", "unit": "N"}], "outputs": ["x"]}
    with open(os.path.join(work, "model.json"), "w") as f:
        json.dump(model, f)
    run(tuner, ["--plant", "model.json", "--controller", "lqr", "--iterations", "3",
                "--population", "6", "--duration", "5", "--report", "lin-report.json"], work, tmp)
    with open(os.path.join(work, "lin-report.json")) as f:
        w = json.load(f)["result"]["best"]["gains"]
    gains = ",".join(repr(w[k]) for k in ("q_x", "q_v", "r"))
    run(tuner, ["simulate", "--plant", "model.json", "--controller", "lqr", "--gains=" + gains,
                "--set", "amplitude=0", "--set", "x0=1", "--duration", "2",
                "--trajectory", "lin.csv", "--summary", "lin-summary.json"], work, tmp)
    t = trajectory(os.path.join(work, "lin.csv"))
    S = np.column_stack([t["x"], t["v"]])[:500]
    u = t["u"][:500]
    K_applied = -np.linalg.lstsq(S, u, rcond=None)[0]
    Q = np.diag([w["q_x"], w["q_v"]])
    R = np.array([[w["r"]]])
    X = scipy.linalg.solve_continuous_are(A, B, Q, R)
    K_scipy = (np.linalg.solve(R, B.T @ X)).ravel()
    rel = np.max(np.abs(K_applied - K_scipy)) / np.max(np.abs(K_scipy))
    print(f"     lqr gain {K_applied} vs SciPy {K_scipy}: relative difference {rel:.2e}")
    check(rel < 1e-8, "the linear model's lqr gain is SciPy's solve_continuous_are gain")


def linear_model_away_from_zero(tuner, work, tmp):
    """A model that rests at x = 1 (held by F = 2), with an asymmetric window and a default step
    of 0.5: it tunes with no scenario file and no --set, the step settles at 1.5 without offset,
    and a --set of the window's bound moves it so that the step leaves the window."""
    model = {"A": [[0.0, 1.0], [-2.0, -0.5]], "B": [[0.0], [1.0]],
             "states": [{"name": "x", "unit": "m"}, {"name": "v", "unit": "m/s"}],
             "inputs": [{"name": "F", "unit": "N"}], "input_limit": 50,
             "operating_point": {"state": {"x": 1.0}, "input": 2.0},
             "terminal_windows": [{"state": "x", "lower": 0.2, "upper": 3.0,
                                   "verb": "left its range"}],
             "default_step": 0.5}
    with open(os.path.join(work, "rest-at-one.json"), "w") as f:
        json.dump(model, f)
    for controller in ("lqr", "state-feedback"):
        report = f"rest-{controller}.json"
        run(tuner, ["--plant", "rest-at-one.json", "--controller", controller, "--iterations", "3",
                    "--population", "6", "--duration", "5", "--report", report], work, tmp)
        with open(os.path.join(work, report)) as f:
            r = json.load(f)
        step = r["result"]["metrics"]["step"]
        check(r["status"] == "completed" and step["status"] == "completed",
              f"{controller} on a model resting at x = 1 completes its step")
        check(step["final_abs_error"] < 0.005,
              f"{controller}: the step to 1.5 settles within 1 % of the default step "
              f"(final |e| {step['final_abs_error']:.3g})")
    run(tuner, ["simulate", "--plant", "rest-at-one.json", "--controller", "lqr",
                "--trajectory", "rest.csv", "--summary", "rest-summary.json"], work, tmp)
    t = trajectory(os.path.join(work, "rest.csv"))
    check(t["x"][0] == 1.0 and abs(t["x"][-1] - 1.5) < 0.005,
          f"the episode starts at the operating point x = 1 and ends at 1.5 (x: {t['x'][0]} to "
          f"{t['x'][-1]:.4f})")
    run(tuner, ["simulate", "--plant", "rest-at-one.json", "--controller", "lqr", "--set",
                "x_max=1.2", "--trajectory", "rest2.csv", "--summary", "rest2-summary.json"],
        work, tmp)
    with open(os.path.join(work, "rest2-summary.json")) as f:
        episode = json.load(f)["episode"]
    check(episode["status"] == "fell" and episode.get("ended") == "left its range",
          f"--set x_max=1.2 moves the window: the step leaves it ({episode['status']}, "
          f"{episode.get('ended')})")


def msd_against_exact(tuner, fmus, work, tmp):
    m, k, c, dt = 2.0, 9.0, 0.6, 1e-3
    k1, k2 = 5.0, 2.0
    k_model = 4.0  # the msd FMU's default spring constant
    run(tuner, ["simulate", "--plant", os.path.join(fmus, "msd-me.fmu"),
                "--plant-card", "msd-card.json", "--controller", "state-feedback",
                f"--gains={k1},{k2}", "--set", f"m={m}", "--set", f"k={k}", "--set", f"c={c}",
                "--duration", "15", "--dt", repr(dt), "--trajectory", "msd.csv",
                "--summary", "msd-summary.json"], work, tmp)
    t = trajectory(os.path.join(work, "msd.csv"))
    A = np.array([[0.0, 1.0], [-k / m, -c / m]])
    B = np.array([0.0, 1.0 / m])
    # Zero-order hold, exactly: [x; u] evolves by the exponential of the augmented matrix.
    M = np.zeros((3, 3))
    M[:2, :2] = A
    M[:2, 2] = B
    E = scipy.linalg.expm(M * dt)
    s = np.zeros(2)
    worst = 0.0
    for i in range(len(t["t"]) - 1):
        # State feedback toward the unit step, with the steady-state input of the controller's
        # model fed forward: the model is the FMU at its defaults (--set moves the simulated
        # plant only), where A [1, 0] + B u_ss = 0 gives u_ss = k_model.
        u = k_model * 1.0 - (k1 * (s[0] - 1.0) + k2 * s[1])
        worst = max(worst, abs(s[0] - t["x"][i]), abs(s[1] - t["v"][i]), abs(u - t["u"][i]))
        s = E[:2, :2] @ s + E[:2, 2] * u
    print(f"     msd FMU vs exact: max difference {worst:.2e} over {len(t['t'])} samples")
    check(worst < 1e-6, "the msd ME FMU's trajectory matches the exact solution to 1e-6")
    # The model's spring (4 N/m, not the plant's 9) leaves the offset the equations give.
    check(abs(t["x"][-1] - (k_model + k1) / (k + k1)) < 1e-2,
          "and settles where the equations say, (k_model + k1) / (k + k1)")


def threads_same_report(tuner, fmus, work, tmp):
    shutil.copy(os.path.join(fmus, "twsb-me.fmu"), os.path.join(work, "twsb-me.fmu"))
    with open(os.path.join(work, "twsb-me.fmu.json"), "w") as f:
        json.dump({"input": "Va", "tracked": "x", "terminal_windows": [
            {"state": "theta", "lower": -0.5, "upper": 0.5, "verb": "fell"}]}, f)
    results = []
    for threads in ("1", "2"):
        out = f"twsb-{threads}.json"
        run(tuner, ["--plant", "twsb-me.fmu", "--controller", "lqr", "--iterations", "3",
                    "--population", "8", "--duration", "3", "--seed", "11",
                    "--threads", threads, "--report", out], work, tmp)
        with open(os.path.join(work, out)) as f:
            results.append(json.load(f)["result"]["best"])
    check(results[0] == results[1], f"the same seed gives the same best at 1 and 2 threads "
          f"({results[0]['cost']})")


def refused_leaves_nothing(tuner, fmus, work, tmp):
    for bad in ("msd-no-binary.fmu", "msd-fmi3.fmu", "msd-no-xml.fmu"):
        run(tuner, ["simulate", "--plant", os.path.join(fmus, bad)], work, tmp, expect=2)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tuner", required=True)
    ap.add_argument("--fmus", required=True)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as work, tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(work, "msd-card.json"), "w") as f:
            json.dump({"input": "F", "tracked": "x"}, f)
        linear_model_lqr(a.tuner, work, tmp)
        linear_model_away_from_zero(a.tuner, work, tmp)
        msd_against_exact(a.tuner, a.fmus, work, tmp)
        threads_same_report(a.tuner, a.fmus, work, tmp)
        refused_leaves_nothing(a.tuner, a.fmus, work, tmp)
    if FAILURES:
        sys.exit(f"{len(FAILURES)} check(s) failed")


if __name__ == "__main__":
    main()
