#!/usr/bin/env python3
"""Independent models of the cartpole, dc-motor and double-cartpole plants, against which the
plugins' derivatives and linearizations are checked.

Each mechanical model is derived here by sympy from its Lagrangian: the positions of the bodies'
centres of mass and their kinetic and potential energies, with the generalized forces of the
motor, the push (from the virtual work of a force at a point) and a Rayleigh dissipation
function, as docs/plant.md describes them; nothing is transcribed from the C++ (whose equations
are in Bogdanov's closed form, solved by Cramer's rule or an adjugate). The dc-motor is its
circuit and rotor equations.

The plugins are queried through plant_probe (built with the tests), which prints a plant's
derivative for given parameter overrides, states and inputs. Checked, for the defaults and with
every friction on:
- the derivative at random states and inputs, to 1e-10 of its scale;
- the Jacobians A = df/ds and B = df/du at the plant's operating point (upright, at rest), the
  probe's by central differences against this model's exact ones, and their eigenvalues.

    /usr/bin/python3 tests/independent/independent_plants.py --probe build/bin/plant_probe
"""
import argparse
import subprocess
import sys

import numpy as np
import sympy as sp

t = sp.symbols("t")


def lagrangian_model(coords, kinetic, potential, forces, inputs):
    """M(q) q_dd = rhs(q, q_dot, u) from d/dt dL/dq_dot - dL/dq = Q, as numeric functions, with
    the exact partial derivatives of rhs (at rest M^-1 rhs = 0, so they give the Jacobian)."""
    q = [c(t) for c in coords]
    qd = [sp.diff(c, t) for c in q]
    n = len(q)
    Q, Qd, Qdd = sp.symbols(f"q0:{n}"), sp.symbols(f"qd0:{n}"), sp.symbols(f"qdd0:{n}")
    L = kinetic(q, qd) - potential(q)
    generalized = forces(q, qd)
    equations = []
    for c, d, f in zip(q, qd, generalized):
        e = sp.diff(sp.diff(L, d), t) - sp.diff(L, c) - f
        e = e.subs({sp.diff(a, t, 2): s for a, s in zip(q, Qdd)})
        e = e.subs({a: s for a, s in zip(qd, Qd)}).subs({a: s for a, s in zip(q, Q)})
        equations.append(sp.expand(e))
    M = sp.Matrix([[sp.diff(e, a) for a in Qdd] for e in equations])
    rhs = sp.Matrix([-e.subs({a: 0 for a in Qdd}) for e in equations])
    args = list(Q) + list(Qd) + list(inputs)
    f = lambda expr: sp.lambdify(args, expr, "numpy")
    return {"n": n, "M": f(M), "rhs": f(rhs), "drhs_dq": f(rhs.jacobian(Q)),
            "drhs_dqd": f(rhs.jacobian(Qd)), "drhs_du": f(rhs.jacobian(sp.Matrix(inputs)))}


def speed2(point):
    return sp.diff(point[0], t) ** 2 + sp.diff(point[1], t) ** 2


def push_force(push, point_x, q):
    """Generalized forces of a horizontal force at a point: F d(point_x)/dq_i."""
    return [push * sp.diff(point_x, c) for c in q]


def rayleigh(dissipation, qd):
    return [-sp.diff(dissipation, d) for d in qd]


def cartpole(p):
    """A cart at x pulled by a belt over a motor's pulley of radius r; a uniform rod pole, pivot
    to centre l (length 2l), angle theta from upright positive toward +x; the motor's current
    i = (Va - K omega)/R at omega = x_dot/r, its torque K i; a push at the tip."""
    va, push = sp.symbols("va push")
    M, m, l, g, K, R, r, Jm, bc, bp = (p[k] for k in
                                       ("M", "m", "l", "g", "K", "R", "r", "Jm", "bc", "bp"))

    def kinetic(q, qd):
        centre = (q[0] + l * sp.sin(q[1]), l * sp.cos(q[1]))
        rod = m * (2 * l) ** 2 / 12
        return (M * qd[0] ** 2 + m * speed2(centre) + rod * qd[1] ** 2 +
                Jm * (qd[0] / r) ** 2) / 2

    def forces(q, qd):
        current = (va - K * qd[0] / r) / R
        motor = [K * current / r, 0]  # the torque K i on the pulley: belt force K i / r
        tip = push_force(push, q[0] + 2 * l * sp.sin(q[1]), q)
        friction = rayleigh((bc * qd[0] ** 2 + bp * qd[1] ** 2) / 2, qd)
        return [a + b + c for a, b, c in zip(motor, tip, friction)]

    return lagrangian_model([sp.Function("x"), sp.Function("theta")], kinetic,
                            lambda q: m * g * l * sp.cos(q[1]), forces, [va, push])


def double_cartpole(p):
    """A force-driven cart and two uniform rods, absolute angles from upright positive toward +x;
    viscous friction on the cart, the lower joint's rate and the upper joint's relative rate; a
    push at the upper tip."""
    fc, push = sp.symbols("fc push")
    m0, m1, m2, L1, L2, g, b0, b1, b2 = (p[k] for k in
                                         ("m0", "m1", "m2", "L1", "L2", "g", "b0", "b1", "b2"))

    def centres(q):
        lower = (q[0] + L1 / 2 * sp.sin(q[1]), L1 / 2 * sp.cos(q[1]))
        upper = (q[0] + L1 * sp.sin(q[1]) + L2 / 2 * sp.sin(q[2]),
                 L1 * sp.cos(q[1]) + L2 / 2 * sp.cos(q[2]))
        return lower, upper

    def kinetic(q, qd):
        lower, upper = centres(q)
        return (m0 * qd[0] ** 2 + m1 * speed2(lower) + m2 * speed2(upper) +
                m1 * L1 ** 2 / 12 * qd[1] ** 2 + m2 * L2 ** 2 / 12 * qd[2] ** 2) / 2

    def potential(q):
        lower, upper = centres(q)
        return g * (m1 * lower[1] + m2 * upper[1])

    def forces(q, qd):
        tip = push_force(push, q[0] + L1 * sp.sin(q[1]) + L2 * sp.sin(q[2]), q)
        friction = rayleigh((b0 * qd[0] ** 2 + b1 * qd[1] ** 2 + b2 * (qd[2] - qd[1]) ** 2) / 2,
                            qd)
        return [(fc if i == 0 else 0) + a + b for i, (a, b) in enumerate(zip(tip, friction))]

    return lagrangian_model([sp.Function("x"), sp.Function("a"), sp.Function("b")], kinetic,
                            potential, forces, [fc, push])


class Mechanical:
    """The plant's state [x, x_dot, a, a_dot, ...] (positions and rates interleaved) over a
    Lagrangian model's q, q_dot."""

    def __init__(self, model):
        self.m = model
        self.n = model["n"]

    def split(self, s):
        return list(s[0::2]), list(s[1::2])

    def derivative(self, s, u, d):
        q, qd = self.split(s)
        args = q + qd + [u, d]
        qdd = np.linalg.solve(np.array(self.m["M"](*args), float),
                              np.array(self.m["rhs"](*args), float).ravel())
        out = np.empty(2 * self.n)
        out[0::2], out[1::2] = qd, qdd
        return out

    def jacobians(self, s, u):
        """Exact A, B at a state of rest (where the accelerations vanish)."""
        q, qd = self.split(s)
        args = q + qd + [u, 0.0]
        Minv = np.linalg.inv(np.array(self.m["M"](*args), float))
        dq = Minv @ np.array(self.m["drhs_dq"](*args), float)
        dqd = Minv @ np.array(self.m["drhs_dqd"](*args), float)
        du = Minv @ np.array(self.m["drhs_du"](*args), float)[:, 0]
        n = self.n
        A, B = np.zeros((2 * n, 2 * n)), np.zeros(2 * n)
        for i in range(n):
            A[2 * i, 2 * i + 1] = 1.0
            A[2 * i + 1, 0::2], A[2 * i + 1, 1::2] = dq[i], dqd[i]
            B[2 * i + 1] = du[i]
        return A, B


class Motor:
    """s = [theta, omega, i]: L di/dt = Va - R i - K omega (the circuit, back-EMF K omega);
    J domega/dt = K i - b omega - T_load (the rotor)."""

    def __init__(self, p):
        self.p = p

    def derivative(self, s, u, d):
        p = self.p
        _, omega, i = s
        return np.array([omega, (p["K"] * i - p["b"] * omega - d) / p["J"],
                         (u - p["R"] * i - p["K"] * omega) / p["L"]])

    def jacobians(self, s, u):
        p = self.p
        A = np.array([[0, 1, 0], [0, -p["b"] / p["J"], p["K"] / p["J"]],
                      [0, -p["K"] / p["L"], -p["R"] / p["L"]]], float)
        return A, np.array([0, 0, 1 / p["L"]])


# The defaults of docs/plant.md; `lossy` turns on what the defaults leave at zero.
PLANTS = {
    "cartpole": {
        "defaults": dict(M=0.5, m=0.2, l=0.3, g=9.81, K=0.05, R=1.0, r=0.02, Jm=1e-5, bc=0.1,
                         bp=0.0),
        "lossy": dict(bp=0.003),
        "build": lambda p: Mechanical(cartpole(p)),
        "scale": [2.0, 3.0, 0.6, 8.0],  # random states: +- these
        "inputs": (12.0, 5.0),           # random input, push: +- these
    },
    "double-cartpole": {
        "defaults": dict(m0=1.5, m1=0.5, m2=0.75, L1=0.5, L2=0.75, g=9.81, b0=0.0, b1=0.0,
                         b2=0.0),
        "lossy": dict(b0=0.3, b1=0.02, b2=0.015),
        "build": lambda p: Mechanical(double_cartpole(p)),
        "scale": [2.0, 3.0, 0.6, 8.0, 0.6, 8.0],
        "inputs": (40.0, 5.0),
    },
    "dc-motor": {
        "defaults": dict(R=2.0, L=5e-3, K=0.1, J=5e-4, b=1e-4),
        "lossy": dict(b=3e-3),
        "build": Motor,
        "scale": [10.0, 200.0, 15.0],
        "inputs": (24.0, 0.2),
    },
}


class Probe:
    """The plugin's derivative through plant_probe: one line per query,
    `u d s0 s1 ...` in, the derivative out."""

    def __init__(self, exe, plant, overrides):
        self.cmd = [exe, plant] + [f"{k}={v!r}" for k, v in overrides.items()]

    def derivatives(self, queries):
        text = "".join(" ".join(repr(float(v)) for v in [u, d, *s]) + "\n"
                       for s, u, d in queries)
        out = subprocess.run(self.cmd, input=text, capture_output=True, text=True, check=True)
        return [np.array([float(v) for v in line.split()]) for line in out.stdout.splitlines()]

    def jacobians(self, s0, u0):
        """Central differences, step 1e-6 max(1, |value|)."""
        n = len(s0)
        queries = []
        for j in range(n + 1):
            value = s0[j] if j < n else u0
            h = 1e-6 * max(1.0, abs(value))
            for sign in (1, -1):
                s, u = np.array(s0, float), u0
                if j < n:
                    s[j] += sign * h
                else:
                    u += sign * h
                queries.append((s, u, 0.0))
        rows = self.derivatives(queries)
        cols = []
        for j in range(n + 1):
            value = s0[j] if j < n else u0
            h = 1e-6 * max(1.0, abs(value))
            cols.append((rows[2 * j] - rows[2 * j + 1]) / (2 * h))
        return np.column_stack(cols[:n]), cols[n]


def check(exe, name, spec, lossy, rng):
    params = dict(spec["defaults"])
    overrides = dict(spec["lossy"]) if lossy else {}
    params.update(overrides)
    model = spec["build"](params)
    probe = Probe(exe, name, overrides)
    label = f"{name}{' (friction on)' if lossy else ''}"
    failures = []

    scale, (umax, dmax) = np.array(spec["scale"]), spec["inputs"]
    queries = [(rng.uniform(-1, 1, len(scale)) * scale, rng.uniform(-umax, umax),
                rng.uniform(-dmax, dmax)) for _ in range(200)]
    got = probe.derivatives(queries)
    worst = 0.0
    for (s, u, d), g in zip(queries, got):
        want = model.derivative(s, u, d)
        worst = max(worst, np.max(np.abs(g - want)) / max(1.0, np.max(np.abs(want))))
    print(f"{label}: derivative at 200 random states, largest relative difference {worst:.2e}")
    if worst > 1e-10:
        failures.append(f"{label}: derivative differs by {worst:.2e}")

    s0 = np.zeros(len(scale))
    A_model, B_model = model.jacobians(s0, 0.0)
    A_probe, B_probe = probe.jacobians(s0, 0.0)
    jac = max(np.max(np.abs(A_probe - A_model)) / np.max(np.abs(A_model)),
              np.max(np.abs(B_probe - B_model)) / np.max(np.abs(B_model)))
    eig_model = np.sort_complex(np.linalg.eigvals(A_model))
    eig_probe = np.sort_complex(np.linalg.eigvals(A_probe))
    eig = np.max(np.abs(eig_model - eig_probe)) / np.max(np.abs(eig_model))
    print(f"{label}: upright/rest Jacobians differ by {jac:.2e}, eigenvalues by {eig:.2e}: "
          + ", ".join(f"{z.real:.6g}{z.imag:+.6g}j" if abs(z.imag) > 1e-9 else f"{z.real:.6g}"
                      for z in eig_model))
    if jac > 1e-6:
        failures.append(f"{label}: Jacobians differ by {jac:.2e}")
    if eig > 1e-5:
        failures.append(f"{label}: eigenvalues differ by {eig:.2e}")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--probe", required=True, help="the plant_probe executable")
    parser.add_argument("--plant", action="append", help="only these plants")
    args = parser.parse_args()
    rng = np.random.default_rng(14)
    failures = []
    for name, spec in PLANTS.items():
        if args.plant and name not in args.plant:
            continue
        for lossy in (False, True):
            failures += check(args.probe, name, spec, lossy, rng)
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
