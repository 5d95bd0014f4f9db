"""tools/plot's figures fit for a paper (issue 29, part 1), checked on the matplotlib objects of
figures made from real reports of the built tuner: the README's robust worst case and its
constrained 24 V run in one figure, each report's limits and constraints in its own colour, the
settings (Vmax) in a caption, labels from the reports, readable log ticks, penalties on an axis
of their own, a clipped voltage axis that says so, a campaign folder or index as input, the
size, resolution and format options, and the bad input that writes nothing."""
import importlib.machinery
import importlib.util
import json
import math
import os
import struct
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")
PLOT_TOOL = os.path.join(TOOLS, "plot")
sys.path.insert(0, os.path.join(HERE, "..", "support"))
import tool_test  # noqa: E402

ARGS = None  # --tuner, --work-dir


def load_plot_tool():
    loader = importlib.machinery.SourceFileLoader("plot_tool", PLOT_TOOL)
    spec = importlib.util.spec_from_loader("plot_tool", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


PLOT = load_plot_tool()
from tunerpy import plots, reports  # noqa: E402  (on the path once tools/plot is loaded)
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

SMALL = ["--population", "8", "--iterations", "3", "--threads", "1", "--quiet"]


def tuner(*args, cwd):
    done = subprocess.run([ARGS.tuner, *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300)
    if done.returncode != 0:
        raise RuntimeError(f"tuner {' '.join(args)} failed: {done.stderr}")


def plot(*args, cwd):
    return subprocess.run([sys.executable, PLOT_TOOL, *args], cwd=cwd, capture_output=True,
                          text=True, timeout=300)


def with_gid(artists, gid):
    return [a for a in artists if a.get_gid() == gid]


def axes_with_gid(figure, gid):
    return next(a for a in figure.axes if a.get_gid() == gid)


def same_colour(a, b):
    return mcolors.to_rgba(a) == mcolors.to_rgba(b)


def png_size(path):
    with open(path, "rb") as f:
        header = f.read(24)
    return struct.unpack(">II", header[16:24])


def caption_text(figure):
    return " ".join(figure._supxlabel.get_text().split())


class PlotPaperTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tool_test.fresh_folder(ARGS.work_dir)
        w = cls.work
        # The README's two runs, small: the robust worst case (no voltage limit) and the
        # constrained 24 V run.
        tuner("--controller", "mismc", "--scenario", "step", "--scenario", "disturbance",
              "--scenario", "sine", "--aggregate", "max", *SMALL, "--report", "robust.json", cwd=w)
        tuner("--controller", "ismc", "--set", "Vmax=24", "--constraint", "max_abs_theta<=0.3",
              "--constraint", "max_abs_u_commanded<=24", *SMALL, "--report", "constrained.json",
              cwd=w)
        with open(os.path.join(w, "campaign.json"), "w") as f:
            json.dump({"output": "campaign-out", "grid": {"seed": [1, 2]},
                       "options": {"controller": "ismc", "population": 6, "iterations": 2,
                                   "threads": 1}}, f)
        tuner("campaign", "campaign.json", "--quiet", cwd=w)
        cls.paths = {n: os.path.join(w, n) for n in ("robust.json", "constrained.json")}
        cls.loaded = [(p, reports.load_input(p)) for p in cls.paths.values()]
        cls.figures = dict(PLOT.build_figures(cls.loaded))

    @classmethod
    def tearDownClass(cls):
        plt.close("all")

    def curve_colours(self, figure):
        """legend label -> colour of the position panel's curves."""
        position = axes_with_gid(figure, "tracked")
        return {l.get_label(): l.get_color() for l in position.lines
                if not l.get_label().startswith("_") and l.get_label() != "reference"}

    def test_limits_and_constraints_are_drawn_per_report_in_its_colour(self):
        figure = self.figures["response_step"]
        colours = self.curve_colours(figure)
        self.assertEqual(sorted(colours), ["ismc-mcs", "mismc-mcs"])  # not file names
        voltage = axes_with_gid(figure, "input")
        limits = with_gid(voltage.lines, "input-limit")
        # Only the constrained run has a 24 V limit (the robust one has Vmax = 0, none): one
        # pair, in its colour, with the constraint at the same place merged into its label.
        self.assertEqual(sorted(l.get_ydata()[0] for l in limits), [-24.0, 24.0])
        for line in limits:
            self.assertTrue(same_colour(line.get_color(), colours["ismc-mcs"]))
        labels = [l.get_label() for l in limits if not l.get_label().startswith("_")]
        self.assertEqual(len(labels), 1)
        self.assertTrue(labels[0].startswith("ismc-mcs: limit ±24 = max_abs_u_commanded<=24 ("))
        self.assertEqual(with_gid(voltage.lines, "constraint"), [])  # no second line on it
        tilt = axes_with_gid(figure, "terminal")
        bounds = with_gid(tilt.lines, "constraint")
        self.assertEqual(sorted(l.get_ydata()[0] for l in bounds), [-0.3, 0.3])
        for line in bounds:
            self.assertTrue(same_colour(line.get_color(), colours["ismc-mcs"]))
        with open(self.paths["constrained.json"]) as f:
            verdict = json.load(f)["result"]["metrics"]["step"]
        holds = next(k["holds"] for k in verdict["constraints"] if k["metric"] == "max_abs_theta")
        self.assertIn(f"ismc-mcs: max_abs_theta<=0.3 ({'holds' if holds else 'broken'})",
                      tilt.get_legend_handles_labels()[1])

    def test_the_caption_states_vmax_and_each_runs_settings(self):
        text = caption_text(self.figures["response_step"])  # both runs have the step
        self.assertIn("ismc-mcs: Vmax 24", text)
        self.assertIn("mismc-mcs: Vmax none", text)
        self.assertIn("max_abs_theta<=0.3, max_abs_u_commanded<=24", text)
        self.assertIn("aggregate max", text)
        # The disturbance is the robust run's only: its settings alone, shared by none.
        text = caption_text(self.figures["response_disturbance"])
        self.assertTrue(text.startswith("Vmax none; scenarios step+disturbance+sine"), text)
        # A convergence figure of one controller names only its own run's settings.
        text = caption_text(self.figures["convergence_ismc"])
        self.assertIn("Vmax 24", text)
        self.assertNotIn("none", text)

    def test_labels_from_the_option_replace_the_reports(self):
        figures = dict(PLOT.build_figures(self.loaded, PLOT.Options(labels=["robust", "24 V"])))
        self.assertEqual(sorted(self.curve_colours(figures["response_step"])), ["24 V", "robust"])
        with self.assertRaises(reports.ReportError):
            PLOT.build_figures(self.loaded, PLOT.Options(labels=["only one"]))

    def test_log_axis_labels_costs_between_the_decades(self):
        figure = self.figures["convergence_mismc"]
        cost = axes_with_gid(figure, "cost")
        self.assertEqual(cost.get_yscale(), "log")
        low, high = cost.get_ylim()
        figure.canvas.draw()
        labelled = [(t.get_loc(), t.label1.get_text()) for t in cost.yaxis.get_major_ticks()
                    if low <= t.get_loc() <= high and t.label1.get_text()]
        # Plain numbers, at least three inside the range, however narrow it is.
        self.assertGreaterEqual(len(labelled), 3, labelled)
        for loc, text in labelled:
            self.assertAlmostEqual(float(text), loc, delta=1e-9 * loc)
        # Within one decade every integer multiple is labelled (0.8 and 0.9 below 1).
        axis_figure, axes = plt.subplots()
        axes.set_yscale("log")
        axes.set_ylim(0.75, 3.5)
        plots.readable_log_axis(axes.yaxis, 0.75, 3.5)
        axis_figure.canvas.draw()
        texts = [t.label1.get_text() for t in axes.yaxis.get_major_ticks()
                 if 0.75 <= t.get_loc() <= 3.5]
        self.assertEqual(texts, ["0.8", "0.9", "1", "2", "3"])

    def test_penalties_are_markers_on_their_own_axis(self):
        report = self.loaded[0][1][1]  # robust: its first entries fall (or not)
        figure = self.figures["convergence_mismc"]
        cost = axes_with_gid(figure, "cost")
        self.assertEqual([l for l in cost.lines if (l.get_gid() or "").startswith("band-")], [])
        kind = reports.cost_kind(report)
        fell = [h["evaluations"] for h in report["history"]
                if reports.cost_band(h["best_cost"], kind) == "fell"]
        if fell:
            status = axes_with_gid(figure, "status")
            xs = [x for l in with_gid(status.lines, "band-fell") for x in l.get_xdata()]
            self.assertEqual(xs, fell)
            self.assertEqual([t.get_text() for t in status.get_yticklabels()],
                             ["best so far falls"])
        else:
            self.assertEqual([a for a in figure.axes if a.get_gid() == "status"], [])

    def test_a_peak_that_dwarfs_the_rest_clips_the_voltage_axis_and_says_so(self):
        t = [i * 0.01 for i in range(1001)]
        quiet = [10.0 * math.sin(x) for x in t]
        kicked = [-2000.0 if i < 3 else 8.0 * math.sin(x) for i, x in enumerate(t)]
        columns = lambda u: {"t": t, "x": [0.0] * len(t), "theta": [0.0] * len(t), "u": u,
                             "e_x": [0.0] * len(t)}
        figure = plots.response_figure([("quiet", columns(quiet)), ("kicked", columns(kicked))],
                                       "clip")
        voltage = axes_with_gid(figure, "input")
        low, high = voltage.get_ylim()
        self.assertLess(high, 20.0)  # the 10 V sine is readable, not a flat line under 2 kV
        self.assertGreaterEqual(high, 10.0)
        notes = [t for t in voltage.texts + [voltage._left_title] if t.get_gid() == "clip-note"]
        self.assertEqual(len(notes), 1)
        self.assertIn("kicked -2000 V at t = 0 s", " ".join(notes[0].get_text().split()))
        plain = plots.response_figure([("quiet", columns(quiet))], "no clip")
        self.assertGreater(axes_with_gid(plain, "input").get_ylim()[1], 10.0)
        self.assertNotEqual(axes_with_gid(plain, "input")._left_title.get_gid(), "clip-note")
        # An explicit --ylim wins and is not called clipped.
        mine = plots.response_figure([("kicked", columns(kicked))], "mine", ylims={"u": (-30, 30)})
        self.assertEqual(axes_with_gid(mine, "input").get_ylim(), (-30.0, 30.0))
        self.assertNotEqual(axes_with_gid(mine, "input")._left_title.get_gid(), "clip-note")

    def test_a_campaign_folder_glob_or_index_plots_every_report(self):
        out = os.path.join(self.work, "campaign-out")
        listed = sorted(os.listdir(out))
        self.assertIn("campaign-index.json", listed)
        glob = [os.path.join("campaign-out", n) for n in listed if n.endswith(".json")]
        for name, arguments in (("glob", glob), ("folder", ["campaign-out"]),
                                ("index", ["campaign-out/campaign-index.json"])):
            done = plot(*arguments, "-o", f"figs-{name}", cwd=self.work)
            self.assertEqual(done.returncode, 0, f"{name}: {done.stderr}")
            self.assertIn(os.path.join(f"figs-{name}", "convergence_ismc.png"), done.stdout)
        reports_in = [reports.load_input(os.path.join(self.work, p))
                      for p in reports.expand_inputs([os.path.join(self.work, "campaign-out")])]
        self.assertEqual(sorted(r[1]["seed"] for r in reports_in), [1, 2])
        figure = dict(PLOT.build_figures([(None, r) for r in reports_in]))["convergence_ismc"]
        self.assertEqual(caption_text(figure).count("seeds 1, 2"), 1)  # one group of two seeds

    def test_size_dpi_and_format(self):
        done = plot(self.paths["constrained.json"], "-o", "figs-size", "--size", "6,3", "--dpi",
                    "200", "--format", "png", "--format", "pdf", "--title", "A 24 V run",
                    cwd=self.work)
        self.assertEqual(done.returncode, 0, done.stderr)
        folder = os.path.join(self.work, "figs-size")
        names = sorted(os.listdir(folder))
        self.assertEqual({os.path.splitext(n)[1] for n in names}, {".png", ".pdf"})
        self.assertEqual(png_size(os.path.join(folder, "convergence_ismc.png")), (1200, 600))
        with open(os.path.join(folder, "convergence_ismc.pdf"), "rb") as f:
            self.assertEqual(f.read(5), b"%PDF-")
        figures = dict(PLOT.build_figures(self.loaded[1:], PLOT.Options(
            title="A 24 V run", xlim=(0, 5), ylims={"cost": (0.5, 5), "theta": (-0.4, 0.4)})))
        response = figures["response_step"]
        self.assertEqual(response._suptitle.get_text(), "A 24 V run")
        self.assertEqual(axes_with_gid(response, "tracked").get_xlim(), (0.0, 5.0))
        self.assertEqual(axes_with_gid(response, "terminal").get_ylim(), (-0.4, 0.4))
        self.assertEqual(axes_with_gid(figures["convergence_ismc"], "cost").get_ylim(), (0.5, 5))

    def test_bad_input_is_one_line_exit_2_and_writes_nothing(self):
        other = os.path.join(self.work, "schema2.json")
        with open(self.paths["constrained.json"]) as f:
            report = json.load(f)
        report["schema_version"] = 2
        with open(other, "w") as f:
            json.dump(report, f)
        empty = os.path.join(self.work, "empty-folder")
        os.makedirs(empty, exist_ok=True)
        cases = {
            "no report": ([empty], "no tune report or simulate output in"),
            "other schema": ([other], "schema_version 2, this tool reads schema_version 1"),
            "unwritable folder": ([self.paths["robust.json"], "-o",
                                   os.path.join(self.paths["robust.json"], "figs")],
                                  "cannot write there"),
            "unknown option": ([self.paths["robust.json"], "--colour", "red"],
                               "unrecognized arguments: --colour red"),
        }
        for what, (arguments, text) in cases.items():
            target = os.path.join(self.work, "refused-" + what.replace(" ", "-"))
            if "-o" not in arguments:
                arguments = arguments + ["-o", target]
            done = plot(*arguments, cwd=self.work)
            self.assertEqual(done.returncode, 2, what)
            self.assertEqual(done.stderr.count("\n"), 1, f"{what}: {done.stderr}")
            self.assertTrue(done.stderr.startswith("tools/plot: "), what)
            self.assertIn(text, done.stderr, what)
            self.assertEqual(done.stdout, "", what)
            self.assertFalse(os.path.exists(target), f"{what}: {target} was made")
        # A failure after some figures rendered leaves no file, not even a temporary one.
        folder = os.path.join(self.work, "half")
        os.makedirs(folder)
        written = plots.render(self.figures["convergence_ismc"], folder, "a")
        plots.discard(written)
        self.assertEqual(os.listdir(folder), [])


if __name__ == "__main__":
    tool_test.run_tests(sys.modules[__name__])
