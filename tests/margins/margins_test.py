"""Stability margins of a result (issue 24, point 3) through the built tuner, checked by physics:

- LQR's single-input guarantees (|1 + L(jw)| >= 1: gain margin down to -6 dB and up to infinity,
  phase margin >= 60 degrees) on every bundled plant, for the weights a short search ends with;
- the report's margins for lqr on twsb against a frequency-response computation written here from
  the equations: the plant linearized from tests/independent/independent_twsb.py (not the
  engine's model), the LQR gain from scipy.linalg.solve_continuous_are, and the crossings as roots
  of polynomials in omega (1 + L = det(sI - A + B K) / det(sI - A)), not a frequency grid;
- the same computation from the report's own linearization for ismc (order 1) and mismc;
- a closed loop with a positive spectral abscissa diverges in simulation and one with a negative
  abscissa converges from a small tilt: the state-feedback gains scaled just below and just above
  the lower gain margin the report gives."""
import json
import math
import os
import sys
import unittest

import numpy as np
import scipy.linalg
import scipy.optimize

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
sys.path.insert(0, os.path.join(HERE, "..", "independent"))
import independent_twsb as twsb  # noqa: E402
import tool_test  # noqa: E402

ARGS = None  # --tuner, --work-dir

SHORT_SEARCH = ["--optimizer", "mcs", "--population", "6", "--iterations", "1", "--threads", "1",
                "--verify-horizon", "0"]
PLANTS = ["twsb", "cartpole", "dc-motor", "double-cartpole"]
SIX_DB = 20.0 * math.log10(0.5)


def jw_coefficients(poly):
    """p(j w) as a polynomial in w with complex coefficients (highest power first)."""
    degree = len(poly) - 1
    return np.array([c * (1j) ** (degree - i) for i, c in enumerate(poly)])


def real_positive_roots(poly):
    roots = np.roots(np.trim_zeros(np.real_if_close(poly), "f")) if np.any(poly) else []
    return sorted(r.real for r in roots if abs(r.imag) <= 1e-7 * max(1.0, abs(r)) and r.real > 0)


def margins_from_polynomials(A_loop, B_loop, C_loop):
    """Margins of L(s) = C (sI - A)^-1 B from its characteristic polynomials."""
    closed = A_loop - np.outer(B_loop, C_loop)
    abscissa = max(np.linalg.eigvals(closed).real)
    D = np.poly(A_loop)
    N = np.polysub(np.poly(closed), D)  # 1 + L = det(sI - A + B C) / det(sI - A)
    Nj, Dj = jw_coefficients(N), jw_coefficients(D)
    L = lambda w: np.polyval(N, 1j * w) / np.polyval(D, 1j * w)  # noqa: E731
    # L real: Im(N(jw) conj(D(jw))) = 0; |L| = 1: |N(jw)|^2 - |D(jw)|^2 = 0.
    cross = np.polymul(Nj, np.conj(Dj))
    phase_cross = np.polysub(np.polymul(Nj, np.conj(Nj)), np.polymul(Dj, np.conj(Dj)))
    gains = [-1.0 / L(w).real for w in real_positive_roots(cross.imag)]
    if abs(np.polyval(D, 0.0)) > 1e-9 * np.max(np.abs(D)):
        gains.append(-1.0 / L(0.0).real)
    upper = min([k for k in gains if k > 1.0], default=math.inf)
    lower = max([k for k in gains if 0.0 < k < 1.0], default=0.0)
    phases = [abs(math.remainder(np.angle(L(w)) + math.pi, 2 * math.pi))
              for w in real_positive_roots(phase_cross.real)]
    # The balanced disk margin: 1 / max |S - 1/2| = 1 / max |1 - L| / (2 |1 + L|).
    dist = lambda w: abs(1.0 - L(w)) / (2.0 * abs(1.0 + L(w)))  # noqa: E731
    grid = np.logspace(-5, 5, 20001)
    values = [dist(w) for w in grid]
    i = int(np.argmax(values))
    best = scipy.optimize.minimize_scalar(lambda w: -dist(w), bounds=(grid[max(i - 1, 0)],
                                          grid[min(i + 1, len(grid) - 1)]), method="bounded",
                                          options={"xatol": 1e-12})
    peak = max(0.5, values[i], -best.fun)
    return {"spectral_abscissa": abscissa,
            "upper": 20 * math.log10(upper) if math.isfinite(upper) else None,
            "lower": 20 * math.log10(lower) if lower > 0 else None,
            "phase": math.degrees(min(phases)) if phases else None,
            "disk": 1.0 / peak}


def loop_from_controller(A, B, c):
    """The broken loop [[A, 0], [Bc, Ac]], [B; 0], -[Dc, Cc] of a controller linearization."""
    n, m = A.shape[0], c["order"]
    A_loop = np.zeros((n + m, n + m))
    A_loop[:n, :n] = A
    if m:
        A_loop[n:, :n] = np.reshape(c["Bc"], (m, n))
        A_loop[n:, n:] = np.reshape(c["Ac"], (m, m))
    B_loop = np.concatenate([B, np.zeros(m)])
    C_loop = -np.concatenate([c["Dc"], c["Cc"]])
    return A_loop, B_loop, C_loop


def independent_twsb_linearization():
    params = twsb.model(0.0, 0.0)
    f = lambda s, u: np.array(twsb.deriv(list(s), u, 0.0, 0.4, params))  # noqa: E731
    A, B, h = np.zeros((4, 4)), np.zeros(4), 1e-6
    for j in range(4):
        e = np.zeros(4)
        e[j] = h
        A[:, j] = (f(e, 0.0) - f(-e, 0.0)) / (2 * h)
    B[:] = (f(np.zeros(4), h) - f(np.zeros(4), -h)) / (2 * h)
    return A, B


def independent_ismc_abscissa(g):
    """The spectral abscissa of ISMC on twsb from the law's equations (Karam & Mjeed 2018,
    section III, as docs/controllers.md corrects it) and the independent plant: the Jacobian of
    the continuous closed loop in [x, x_dot, theta, theta_dot, z_x, z_theta] at rest, inside the
    boundary layer, without its structural zero (z_x and z_theta reach Va through one sum)."""
    params = twsb.model(0.0, 0.0)

    def accel(s, va):
        d = twsb.deriv(list(s), va, 0.0, 0.4, params)
        return np.array([d[1], d[3]])

    loops = [(g["lambda_x"], g["k_x"], g["l1_x"], g["l2_x"]),
             (g["lambda_theta"], g["k_theta"], g["l1_theta"], g["l2_theta"])]

    def rate(v):
        s, z = v[:4], v[4:]
        f = accel(s, 0.0)
        b = accel(s, 1.0) - f  # the plant is affine in Va
        errors = [(-s[0], -s[1]), (-s[2], -s[3])]  # x_d = 0, theta_d = 0
        va, z_rate = 0.0, []
        for q, ((lam, k, l1, l2), (e, e_dot)) in enumerate(zip(loops, errors)):
            sliding = lam * e + e_dot + z[q]
            va += (-f[q] + l1 * e + l2 * e_dot) / b[q] + k / b[q] * np.clip(sliding / g["phi"],
                                                                              -1, 1)
            z_rate.append(-lam * e_dot + l1 * e + l2 * e_dot)
        return np.concatenate([twsb.deriv(list(s), va, 0.0, 0.4, params), z_rate])

    h, J = 1e-7, np.zeros((6, 6))
    for j in range(6):
        e = np.zeros(6)
        e[j] = h
        J[:, j] = (rate(e) - rate(-e)) / (2 * h)
    eig = np.linalg.eigvals(J)
    structural = int(np.argmin(np.abs(eig)))
    return max(eig[i].real for i in range(6) if i != structural)


class MarginsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tool_test.fresh_folder(ARGS.work_dir)

    def run_tuner(self, *args, status=0):
        done = tool_test.run_tuner(ARGS.tuner, *args, cwd=self.work)
        self.assertEqual(done.returncode, status, done.stderr)
        return done

    def tune(self, name, *extra, base=SHORT_SEARCH):
        path = os.path.join(self.work, name + ".json")
        done = self.run_tuner(*base, *extra, "--report", path)
        with open(path) as f:
            return json.load(f), done

    def simulate(self, name, *extra):
        summary = os.path.join(self.work, name + "-summary.json")
        csv_path = os.path.join(self.work, name + ".csv")
        self.run_tuner("simulate", *extra, "--trajectory", csv_path, "--summary", summary)
        with open(summary) as f:
            return json.load(f), tool_test.read_csv(csv_path)

    def assert_relative(self, got, want, what):
        self.assertLessEqual(abs(got - want), 1e-3 * abs(want), f"{what}: {got} against {want}")

    def test_lqr_meets_its_guarantees_on_every_bundled_plant(self):
        for plant in PLANTS:
            for seed in ("1", "2"):
                with self.subTest(plant=plant, seed=seed):
                    report, done = self.tune(f"lqr-{plant}-{seed}", "--plant", plant,
                                             "--controller", "lqr", "--seed", seed)
                    s = report["stability"]
                    self.assertTrue(s["offered"])
                    self.assertLess(s["spectral_abscissa"], 0.0)
                    self.assertIsNone(s["gain_margin_db"]["upper"])  # +inf
                    lower = s["gain_margin_db"]["lower"]
                    self.assertTrue(lower is None or lower <= SIX_DB + 1e-6, lower)
                    self.assertGreaterEqual(s["phase_margin_deg"], 60.0 - 1e-6)
                    self.assertIn("stability at the operating point: spectral abscissa",
                                  done.stdout)

    def test_lqr_margins_on_twsb_equal_an_independent_frequency_response(self):
        report, _ = self.tune("lqr-twsb-independent", "--controller", "lqr", "--seed", "3")
        s = report["stability"]
        A, B = independent_twsb_linearization()
        lin = s["linearization"]["plant"]
        np.testing.assert_allclose(np.array(lin["A"]), A, rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(np.array(lin["B"])[:, 0], B, rtol=1e-6, atol=1e-8)
        w = report["result"]["best"]["gains"]
        Q = np.diag([w["q_x"], w["q_x_dot"], w["q_theta"], w["q_theta_dot"]])
        X = scipy.linalg.solve_continuous_are(A, B[:, None], Q, np.array([[w["r"]]]))
        K = (B @ X) / w["r"]
        np.testing.assert_allclose(-np.array(s["linearization"]["controller"]["Dc"]), K,
                                   rtol=1e-5)
        want = margins_from_polynomials(A, B, K)
        self.assert_relative(s["spectral_abscissa"], want["spectral_abscissa"], "abscissa")
        self.assertIsNone(want["upper"])
        self.assertIsNone(s["gain_margin_db"]["upper"])
        self.assert_relative(s["gain_margin_db"]["lower"], want["lower"], "lower gain margin")
        self.assert_relative(s["phase_margin_deg"], want["phase"], "phase margin")
        self.assert_relative(s["disk_margin"], want["disk"], "disk margin")
        self.assertLessEqual(want["lower"], SIX_DB)
        self.assertGreaterEqual(want["phase"], 60.0)

    def test_sliding_mode_margins_equal_the_polynomial_computation(self):
        for controller in ("ismc", "mismc"):
            with self.subTest(controller=controller):
                report, _ = self.tune(f"{controller}-margins", "--controller", controller)
                s = report["stability"]
                c = s["linearization"]["controller"]
                self.assertEqual(c["order"], 1)
                A = np.array(s["linearization"]["plant"]["A"])
                B = np.array(s["linearization"]["plant"]["B"])[:, 0]
                want = margins_from_polynomials(*loop_from_controller(A, B, c))
                self.assert_relative(s["spectral_abscissa"], want["spectral_abscissa"],
                                     "abscissa")
                for got, key in ((s["gain_margin_db"]["upper"], "upper"),
                                 (s["gain_margin_db"]["lower"], "lower"),
                                 (s["phase_margin_deg"], "phase")):
                    if want[key] is None:
                        self.assertIsNone(got, key)
                    else:
                        self.assert_relative(got, want[key], key)
                self.assert_relative(s["disk_margin"], want["disk"], "disk margin")

    def test_a_margin_constraint_steers_the_search(self):
        search = ["--controller", "state-feedback", "--optimizer", "cmaes", "--max-evaluations",
                  "300", "--seed", "1", "--threads", "1", "--verify-horizon", "0"]
        free, _ = self.tune("sf-free", base=search)
        free_margin = -free["stability"]["gain_margin_db"]["lower"]
        bound = math.ceil(free_margin) + 2.0  # more than the unconstrained search reaches
        report, done = self.tune("sf-constrained", "--constraint", f"gain_margin_db>={bound}",
                                 base=search)
        s = report["stability"]
        self.assertGreaterEqual(-s["gain_margin_db"]["lower"], bound)
        self.assertEqual(s["constraints"][0]["metric"], "gain_margin_db")
        self.assertTrue(s["constraints"][0]["holds"])
        self.assertTrue(report["result"]["feasible"])
        self.assertIn(f"stability: gain_margin_db {-s['gain_margin_db']['lower']:.4g} holds "
                      f"gain_margin_db>={bound:g}", done.stdout)

    def test_the_ismc_linearization_equals_the_laws_own_closed_loop(self):
        for controller in ("ismc", "mismc"):
            with self.subTest(controller=controller):
                # Without the warm start: gains away from the defaults (stable or not).
                report, _ = self.tune(f"{controller}-independent", "--controller", controller,
                                      "--seed", "4", "--no-warm-start")
                want = independent_ismc_abscissa(report["result"]["best"]["gains"])
                got = report["stability"]["spectral_abscissa"]
                self.assertLessEqual(abs(got - want), 1e-4 * abs(want), f"{got} against {want}")

    def test_the_spectral_abscissa_says_whether_the_loop_diverges(self):
        gains = [-32.0, -40.0, -258.0, -32.0]  # state-feedback's defaults on twsb
        nominal, _ = self.simulate("sf-nominal", "--controller", "state-feedback")
        lower = nominal["stability"]["gain_margin_db"]["lower"]
        k_low = 10.0 ** (lower / 20.0)
        for factor, stable in ((0.95, False), (1.05, True)):
            with self.subTest(factor=factor):
                scaled = ",".join(repr(g * factor * k_low) for g in gains)
                summary, columns = self.simulate(
                    f"sf-{factor}", "--controller", "state-feedback", f"--gains={scaled}",
                    "--set", "amplitude=0", "--theta0", "0.01", "--duration", "60")
                abscissa = summary["stability"]["spectral_abscissa"]
                theta = [abs(v) for v in columns["theta"]]
                if stable:
                    self.assertLess(abscissa, 0.0)
                    self.assertEqual(summary["episode"]["status"], "completed")
                    self.assertLess(max(theta[-len(theta) // 5:]), 1e-3 * 0.01)
                else:
                    self.assertGreater(abscissa, 0.0)
                    # Diverges: falls, or the tilt ends far above its start.
                    self.assertTrue(summary["episode"]["status"] == "fell" or theta[-1] > 0.1,
                                    summary["episode"]["status"])


if __name__ == "__main__":
    tool_test.run_tests(sys.modules[__name__])
