#!/usr/bin/python3
"""Our solve_care against scipy.linalg.solve_continuous_are on every bundled plant.

Runs care_dump (every plant plugin in the build: its operating-point linearization, the lqr
plugin's default weights for it and seeded draws from their box, our solution X) and solves the
same Riccati equations with SciPy. Passes when, for every case, our X stabilizes A - B K, leaves a
relative residual at most 10 times SciPy's plus 1e-14 (both are near the rounding of the data),
and agrees with SciPy's to a relative 1e-8
(Frobenius norm) or, for an ill-conditioned equation, within what the two residuals allow: each
solution lies within |residual| / sep of the true one, sep the smallest singular value of the
closed loop's Lyapunov operator Y -> Ac^T Y + Y Ac, so they may differ by 10 times the sum of
those.
"""
import argparse
import json
import subprocess
import sys

import numpy as np
from scipy.linalg import solve_continuous_are

TOLERANCE = 1e-8


def residual(A, B, Q, R, X):
    """The absolute and relative Frobenius norms of the Riccati residual at X."""
    G = B @ np.linalg.solve(R, B.T)
    res = np.linalg.norm(A.T @ X + X @ A - X @ G @ X + Q)
    scale = np.linalg.norm(Q) + 2 * np.linalg.norm(A) * np.linalg.norm(X) + \
        np.linalg.norm(G) * np.linalg.norm(X) ** 2
    return res, res / scale


def separation(A, B, R, X):
    """sep(Ac^T, -Ac): the smallest singular value of Y -> Ac^T Y + Y Ac, Ac = A - G X."""
    Ac = A - B @ np.linalg.solve(R, B.T) @ X
    n = A.shape[0]
    identity = np.eye(n)
    operator = np.kron(identity, Ac.T) + np.kron(Ac.T, identity)
    return np.linalg.svd(operator, compute_uv=False).min(), Ac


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
        distance = np.linalg.norm(X - X_ref)
        difference = distance / np.linalg.norm(X_ref)
        (ours_abs, ours), (theirs_abs, theirs) = residual(A, B, Q, R, X), residual(A, B, Q, R, X_ref)
        sep, Ac = separation(A, B, R, X)
        allowed = 10 * (ours_abs + theirs_abs) / sep
        print(f"{where}: |X - X_scipy| / |X_scipy| = {difference:.2e}, "
              f"relative residual ours {ours:.1e}, scipy {theirs:.1e}, sep {sep:.1e}")
        if not (difference <= TOLERANCE or distance <= allowed):
            failures.append(f"{where}: relative difference {difference:.3e} > {TOLERANCE} "
                            f"and |X - X_scipy| = {distance:.3e} > {allowed:.3e} (residuals/sep)")
        if not ours <= 10 * theirs + 1e-14:
            failures.append(f"{where}: our residual {ours:.3e} > 10 x scipy's {theirs:.3e} + 1e-14")
        if not np.linalg.eigvals(Ac).real.max() < 0:
            failures.append(f"{where}: our X does not stabilize A - B K")
    for name in args.expect_plant:
        if name not in plants:
            failures.append(f"plant '{name}' was not checked (found: {', '.join(plants)})")
    print(f"{len(cases)} cases on {len(plants)} plants: {', '.join(plants)}")
    for f in failures:
        print("FAIL", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
