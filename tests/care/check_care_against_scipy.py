#!/usr/bin/python3
"""Our solve_care against scipy.linalg.solve_continuous_are on every bundled plant.

Runs care_dump (every plant plugin in the build: its operating-point linearization, the lqr
plugin's default weights for it and seeded draws from their box, our solution X) and solves the
same Riccati equations with SciPy. Passes when, for every case, both solutions agree to a relative
1e-8 (Frobenius norm) and our X leaves a relative residual no worse than SciPy's plus 1e-10.
"""
import argparse
import json
import subprocess
import sys

import numpy as np
from scipy.linalg import solve_continuous_are

TOLERANCE = 1e-8


def residual(A, B, Q, R, X):
    G = B @ np.linalg.solve(R, B.T)
    res = A.T @ X + X @ A - X @ G @ X + Q
    scale = np.linalg.norm(Q) + 2 * np.linalg.norm(A) * np.linalg.norm(X) + \
        np.linalg.norm(G) * np.linalg.norm(X) ** 2
    return np.linalg.norm(res) / scale


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--dump", required=True, help="the care_dump executable")
    parser.add_argument("--plugin-dir", required=True)
    parser.add_argument("--expect-plant", action="append", default=[],
                        help="a plant that must be among those checked")
    args = parser.parse_args()
    out = subprocess.run([args.dump, args.plugin_dir], check=True, capture_output=True,
                         text=True).stdout
    cases = json.loads(out)
    failures = []
    plants = sorted({c["plant"] for c in cases})
    for c in cases:
        A, B, Q, R = (np.array(c[k], dtype=float) for k in ("A", "B", "Q", "R"))
        B = B.reshape(A.shape[0], -1)
        where = f"{c['plant']} ({A.shape[0]} states, {c['case']})"
        X_ref = solve_continuous_are(A, B, Q, R)
        if "error" in c:
            failures.append(f"{where}: ours failed: {c['error']}")
            continue
        X = np.array(c["X"], dtype=float)
        difference = np.linalg.norm(X - X_ref) / np.linalg.norm(X_ref)
        ours, theirs = residual(A, B, Q, R, X), residual(A, B, Q, R, X_ref)
        print(f"{where}: |X - X_scipy| / |X_scipy| = {difference:.2e}, "
              f"residual ours {ours:.1e}, scipy {theirs:.1e}")
        if not difference <= TOLERANCE:
            failures.append(f"{where}: relative difference {difference:.3e} > {TOLERANCE}")
        if not ours <= theirs + 1e-10:
            failures.append(f"{where}: our residual {ours:.3e} worse than scipy's {theirs:.3e}")
    for name in args.expect_plant:
        if name not in plants:
            failures.append(f"plant '{name}' was not checked (found: {', '.join(plants)})")
    print(f"{len(cases)} cases on {len(plants)} plants: {', '.join(plants)}")
    for f in failures:
        print("FAIL", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
