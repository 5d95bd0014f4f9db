"""tools/plot's figures say what they show (issue 17, point 3), checked on the matplotlib
objects (Agg backend) of figures made from real reports and simulate outputs of the built tuner:
the convergence axis names the run's cost and aggregate, penalties are markers and not costs,
responses mark the fall, the fall angle, the disturbance pulse, the voltage limit and the
constraints."""
import importlib.machinery
import importlib.util
import json
import math
import os
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")
sys.path.insert(0, os.path.join(HERE, "..", "support"))
import tool_test  # noqa: E402

ARGS = None  # --tuner, --work-dir


def load_plot_tool():
    loader = importlib.machinery.SourceFileLoader("plot_tool", os.path.join(TOOLS, "plot"))
    spec = importlib.util.spec_from_loader("plot_tool", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


PLOT = load_plot_tool()
from tunerpy import reports  # noqa: E402  (on the path once tools/plot is loaded)
import matplotlib.pyplot as plt  # noqa: E402  (Agg, as tunerpy.plots set it)


def tuner(*args, cwd):
    done = subprocess.run([ARGS.tuner, *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300)
    if done.returncode != 0:
        raise RuntimeError(f"tuner {' '.join(args)} failed: {done.stderr}")


def with_gid(artists, gid):
    return [a for a in artists if a.get_gid() == gid]


def axes_with_gid(figure, gid):
    """The cost axis ("cost") or the strip of penalty markers above it ("status")."""
    return next(a for a in figure.axes if a.get_gid() == gid)


class PlotMarksTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = ARGS.work_dir
        tool_test.fresh_folder(cls.work)
        w = cls.work
        # A run whose best gains still fall in the disturbance scenario at every entry (6
        # candidates, 3 iterations; the default M = 10 kg payload of that scenario knocks it).
        tuner("--controller", "ismc", "--optimizer", "mcs", "--population", "6", "--iterations",
              "3", "--scenario", "step", "--scenario", "disturbance", "--set", "M=3",
              "--threads", "1", "--quiet", "--report", "falls.json", cwd=w)
        # A constrained worst case over three scenarios under a 24 V limit: infeasible early,
        # feasible later.
        tuner("--controller", "ismc", "--optimizer", "mcs", "--max-evaluations", "1500",
              "--scenario", "step", "--scenario", "disturbance", "--scenario", "sine",
              "--set", "Vmax=24", "--aggregate", "max", "--cost", "ise+0.01*control_effort",
              "--constraint", "max_abs_theta<=0.3", "--constraint", "max_abs_u_commanded<=24",
              "--threads", "1", "--quiet", "--report", "constrained.json", cwd=w)
        tuner("simulate", "--from-report", "falls.json", "--scenario", "disturbance",
              "--summary", "fell.json", "--trajectory", "fell.csv", cwd=w)
        tuner("simulate", "--controller", "lqr", "--scenario", "sine", "--trajectory",
              "lqr-sine.csv", "--summary", "lqr-sine.json", cwd=w)
        cls.paths = {name: os.path.join(w, name) for name in
                     ("falls.json", "constrained.json", "fell.json", "lqr-sine.csv")}
        cls.loaded = {name: reports.load_input(p) for name, p in cls.paths.items()}

    def tearDown(self):
        plt.close("all")

    def figures(self, *names):
        return dict(PLOT.build_figures([(self.paths[n], self.loaded[n]) for n in names]))

    def test_convergence_axis_names_the_cost_aggregate_and_constraints(self):
        label = axes_with_gid(self.figures("constrained.json")["convergence_ismc"],
                              "cost").get_ylabel()
        flat = " ".join(label.split())
        self.assertIn("ise+0.01*control_effort", flat)
        self.assertIn("max over 3 scenarios", flat)
        self.assertIn("feasibility first (2 constraints)", flat)
        plain = axes_with_gid(self.figures("falls.json")["convergence_ismc"], "cost").get_ylabel()
        self.assertIn("ise (m$^2$ s), mean over 2 scenarios", " ".join(plain.split()))

    def test_falls_are_markers_not_costs(self):
        report = self.loaded["falls.json"][1]
        figure = self.figures("falls.json")["convergence_ismc"]
        axes = axes_with_gid(figure, "cost")
        falls = with_gid(axes_with_gid(figure, "status").lines, "band-fell")
        self.assertEqual(len(falls), 1)
        # Every entry's best falls here: each one is a marker, at its evaluation count.
        self.assertEqual(list(falls[0].get_xdata()), [h["evaluations"] for h in report["history"]])
        curve = [l for l in axes.lines if l.get_gid() is None]
        self.assertTrue(all(math.isnan(y) for l in curve for y in l.get_ydata()))
        self.assertLess(axes.get_ylim()[1], reports.FALL_COST)

    def test_constrained_bands_split_markers_and_curve(self):
        report = self.loaded["constrained.json"][1]
        figure = self.figures("constrained.json")["convergence_ismc"]
        axes = axes_with_gid(figure, "cost")
        strip = axes_with_gid(figure, "status")
        infeasible = [x for l in with_gid(strip.lines, "band-infeasible") for x in l.get_xdata()]
        # Independently of the plot code: with constraints, [1e9, 2e9) is infeasible.
        expected = [h["evaluations"] for h in report["history"] if 1e9 <= h["best_cost"] < 2e9]
        self.assertTrue(expected, "the run should start infeasible")
        self.assertEqual(infeasible, expected)
        curve = next(l for l in axes.lines if l.get_gid() is None)
        drawn = [y for y in curve.get_ydata() if not math.isnan(y)]
        self.assertTrue(drawn and max(drawn) < 1e9)
        self.assertEqual(min(drawn), report["result"]["best"]["cost"])

    def test_a_fall_is_marked_at_its_time_and_angle(self):
        episode = self.loaded["fell.json"][1]["episode"]
        self.assertEqual(episode["status"], "fell")
        figure = self.figures("falls.json", "fell.json")["response_disturbance"]
        tilt = figure.axes[1]
        markers = with_gid(tilt.lines, "fall-marker")
        self.assertEqual(len(markers), 2)  # the report's response and the simulated one
        for m in markers:
            self.assertEqual(m.get_xdata()[0], episode["end_time"])
            self.assertGreaterEqual(abs(m.get_ydata()[0]), 0.5)
        self.assertEqual(len(with_gid(tilt.lines, "fall-time")), 2)
        # One pair per response (both at the report's fall angle), one legend entry.
        angles = sorted(l.get_ydata()[0] for l in with_gid(tilt.lines, "fall-angle"))
        self.assertEqual(angles, [-0.5, -0.5, 0.5, 0.5])
        labels = tilt.get_legend_handles_labels()[1]
        self.assertEqual(labels.count("fall angle ±0.5"), 1)
        self.assertTrue(any(l.startswith(f"fell at t = {episode['end_time']:.4g} s") for l in labels))

    def test_pulse_limit_and_constraints_are_drawn(self):
        report = self.loaded["constrained.json"][1]
        figure = self.figures("constrained.json")["response_disturbance"]
        position, tilt, voltage, _ = figure.axes
        pulses = with_gid(position.patches, "pulse")
        self.assertEqual(len(pulses), 1)
        values = report["plant_values"]["disturbance"]
        xs = [x for x, _ in pulses[0].get_xy()]
        x0, x1 = min(xs), max(xs)
        self.assertAlmostEqual(x0, values["F_start"], places=2)
        self.assertAlmostEqual(x1, values["F_start"] + values["F_duration"], places=2)
        limits = sorted(l.get_ydata()[0] for l in with_gid(voltage.lines, "input-limit"))
        self.assertEqual(limits, [-24.0, 24.0])
        theta_bounds = sorted(l.get_ydata()[0] for l in with_gid(tilt.lines, "constraint"))
        self.assertEqual(theta_bounds, [-0.3, 0.3])
        # max_abs_u_commanded<=24 lies on the 24 V limit: one line, both in its legend entry.
        self.assertEqual(with_gid(voltage.lines, "constraint"), [])
        merged = [l.get_label() for l in with_gid(voltage.lines, "input-limit")
                  if not l.get_label().startswith("_")]
        self.assertEqual(len(merged), 1)
        self.assertIn("limit ±24 = max_abs_u_commanded<=24 (", merged[0])
        step = self.figures("constrained.json")["response_step"]
        self.assertEqual(with_gid(step.axes[0].patches, "pulse"), [])

    def test_simulate_summary_and_csv_are_plotted(self):
        figures = self.figures("fell.json", "lqr-sine.csv")
        self.assertEqual(sorted(figures), ["response_disturbance", "response_lqr-sine"])
        labels = figures["response_disturbance"].axes[0].get_legend_handles_labels()[1]
        self.assertIn("ismc simulated from falls.json", labels)
        csv_axes = figures["response_lqr-sine"].axes
        self.assertEqual(len(csv_axes), 4)
        self.assertEqual(len(csv_axes[1].lines), 1)  # a CSV knows no fall angle or limit

    def test_the_tool_writes_png_for_simulate_outputs(self):
        out = os.path.join(self.work, "figures")
        done = subprocess.run([sys.executable, os.path.join(TOOLS, "plot"),
                               os.path.join(self.work, "lqr-sine.json"), "-o", out],
                              capture_output=True, text=True, timeout=120)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(sorted(os.listdir(out)), ["response_sine.png", "response_sine.svg"])


if __name__ == "__main__":
    tool_test.run_tests(sys.modules[__name__])
