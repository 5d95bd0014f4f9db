"""tools/push_recovery, the bound on the payloads a 24 V twsb can catch after the disturbance's
push (docs/tuning.md), checked against the independent nonlinear model of independent_twsb.py:

- its linearization equals central differences of the independent equations (1e-6 relative), and
  its unstable eigenvalue is docs/plant.md's (9.8869 nominal, 12.10 with 10 kg at y = 2);
- the bound means what it says, in nonlinear simulation: just below the lightest payload it
  reports, the robot at rest pushed by 30 N for 0.1 s falls even with the full 24 V held against
  its unstable mode all the time; just above, the same bang-bang law on the mode catches it.

    /usr/bin/python3 tests/independent/push_recovery_test.py -v
"""
import importlib.machinery
import importlib.util
import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import independent_twsb as twsb  # noqa: E402

TOOL = os.path.join(HERE, "..", "..", "tools", "push_recovery")
loader = importlib.machinery.SourceFileLoader("push_recovery", TOOL)
spec = importlib.util.spec_from_loader(loader.name, loader)
push_recovery = importlib.util.module_from_spec(spec)
loader.exec_module(push_recovery)


class Args:
    vmax, force, duration, height, y = 24.0, 30.0, 0.1, 0.4, 2.0


def independent_linearization(M, y, Z):
    params = twsb.model(M, y)
    f = lambda s, u, F: np.array(twsb.deriv(list(s), u, F, Z, params))  # noqa: E731
    h, zero = 1e-6, np.zeros(4)
    A = np.zeros((4, 4))
    for j in range(4):
        e = np.zeros(4)
        e[j] = h
        A[:, j] = (f(e, 0.0, 0.0) - f(-e, 0.0, 0.0)) / (2 * h)
    B = (f(zero, h, 0.0) - f(zero, -h, 0.0)) / (2 * h)
    G = (f(zero, 0.0, h) - f(zero, 0.0, -h)) / (2 * h)
    return A, B, G


def falls_under_full_voltage_on_the_mode(M, args, duration=3.0, dt=1e-3):
    """The robot at rest, pushed by args.force for args.duration, with Va = -Vmax sign(beta z)
    (the most the supply can do against the unstable mode z = w.s) at every step: True if
    |theta| reaches 0.5 rad."""
    A, B, _ = push_recovery.linearization(M, args.y, args.height)
    values, vectors = np.linalg.eig(A.T)
    w = vectors[:, int(np.argmax(values.real))].real
    beta = w @ B
    params = twsb.model(M, args.y)
    s = [0.0, 0.0, 0.0, 0.0]
    for k in range(int(round(duration / dt))):
        force = args.force if k * dt < args.duration - 1e-9 else 0.0
        va = -args.vmax * np.sign(beta * (w @ s))
        s = twsb.rk4(s, va, force, args.height, params, dt)
        if abs(s[2]) >= 0.5:
            return True
    return False


class PushRecovery(unittest.TestCase):
    def test_linearization_is_the_independent_models(self):
        for M, y in ((0.0, 0.0), (4.0, 1.7), (10.0, 2.0)):
            mine = push_recovery.linearization(M, y, 0.4)
            for a, b in zip(mine, independent_linearization(M, y, 0.4)):
                np.testing.assert_allclose(a, b, rtol=1e-6, atol=1e-9)

    def test_unstable_eigenvalue_is_docs_plant(self):
        self.assertAlmostEqual(push_recovery.unstable_mode(0.0, 0.0, 0.4)[0], 9.8869, places=4)
        self.assertAlmostEqual(push_recovery.unstable_mode(10.0, 2.0, 0.4)[0], 12.10, places=2)

    def test_a_lighter_robot_catches_less(self):
        pushes = [push_recovery.largest_push(M, Args) for M in (0.0, 2.0, 5.0, 10.0)]
        self.assertEqual(pushes, sorted(pushes))
        self.assertLess(pushes[0], Args.force)
        self.assertGreater(pushes[-1], Args.force)

    def test_bound_separates_falls_in_simulation(self):
        lightest = push_recovery.lightest_payload(Args)
        self.assertTrue(1.0 < lightest < 4.0, lightest)
        self.assertTrue(falls_under_full_voltage_on_the_mode(lightest - 0.3, Args))
        self.assertFalse(falls_under_full_voltage_on_the_mode(lightest + 0.3, Args))


if __name__ == "__main__":
    unittest.main()
