"""tools/plot on small real reports from the built tuner; tools/reproduce's refusals."""
import os
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ElementTree

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")
sys.path.insert(0, os.path.join(HERE, "..", "support"))
import tool_test  # noqa: E402

ARGS = None  # --tuner, --work-dir


def run(command):
    return subprocess.run(command, capture_output=True, text=True, timeout=120)


class PlotTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = ARGS.work_dir
        tool_test.fresh_folder(cls.work)
        # Two seeds of one combination (an IQR band) and one of another, tiny budgets, two
        # scenarios so there are two response figures.
        cls.reports = []
        for controller, seed in (("mismc", 1), ("mismc", 2), ("ismc", 1)):
            path = os.path.join(cls.work, f"{controller}_{seed}.json")
            done = run([ARGS.tuner, "--controller", controller, "--optimizer", "mcs",
                        "--population", "4", "--iterations", "2", "--scenario", "step",
                        "--scenario", "sine", "--seed", str(seed), "--threads", "1", "--quiet",
                        "--report", path])
            if done.returncode != 0:
                raise RuntimeError(f"tuner failed: {done.stderr}")
            cls.reports.append(path)

    def plot(self, out, *reports):
        return run([sys.executable, os.path.join(TOOLS, "plot"), *reports, "-o", out])

    def test_writes_every_figure_as_svg_and_png(self):
        out = os.path.join(self.work, "figures")
        done = self.plot(out, *self.reports)
        self.assertEqual(done.returncode, 0, done.stderr)
        stems = ["convergence_ismc", "convergence_mismc", "response_step", "response_sine"]
        expected = sorted(f"{s}.{e}" for s in stems for e in ("svg", "png"))
        self.assertEqual(sorted(os.listdir(out)), expected)
        for stem in stems:
            png = os.path.join(out, stem + ".png")
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", png)
            self.assertGreater(os.path.getsize(png), 10000, png)
            root = ElementTree.parse(os.path.join(out, stem + ".svg")).getroot()
            self.assertTrue(root.tag.endswith("svg"))
            # Drawn lines are <path> elements; an empty axes has only a handful.
            paths = root.findall(".//{http://www.w3.org/2000/svg}path")
            self.assertGreater(len(paths), 20, stem)
        self.assertEqual(sorted(done.stdout.split()), sorted(os.path.join(out, e)
                                                             for e in expected))

    def test_same_reports_give_the_same_svg(self):
        first, second = (os.path.join(self.work, d) for d in ("again1", "again2"))
        for out in (first, second):
            self.assertEqual(self.plot(out, *self.reports).returncode, 0)
        with open(os.path.join(first, "convergence_mismc.svg"), "rb") as a, \
                open(os.path.join(second, "convergence_mismc.svg"), "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_bad_report_is_refused_and_nothing_written(self):
        bad = os.path.join(self.work, "not_a_report.json")
        with open(bad, "w") as f:
            f.write('{"command": "simulate"}')
        out = os.path.join(self.work, "refused")
        done = self.plot(out, self.reports[0], bad)
        self.assertEqual(done.returncode, 2)
        self.assertIn("not_a_report.json", done.stderr)
        self.assertEqual(len(done.stderr.strip().splitlines()), 1)
        self.assertFalse(os.path.exists(out))
        missing = self.plot(out, os.path.join(self.work, "missing.json"))
        self.assertEqual(missing.returncode, 2)
        self.assertIn("missing.json", missing.stderr)
        no_out = run([sys.executable, os.path.join(TOOLS, "plot"), self.reports[0]])
        self.assertEqual(no_out.returncode, 2)
        self.assertEqual(len(no_out.stderr.strip().splitlines()), 1, no_out.stderr)

    def test_reproduce_refuses_bad_options(self):
        script = os.path.join(TOOLS, "reproduce")
        for args, word in ((["--seeds", "0"], "--seeds 0"),
                           (["--tuner", "/nonexistent/tuner"], "/nonexistent/tuner"),
                           (["--jobs", "-1"], "--jobs -1"),
                           (["--default-box-seeds", "0"], "--default-box-seeds 0")):
            done = run([sys.executable, script, "--out-dir", os.path.join(self.work, "r"),
                        "--work-dir", os.path.join(self.work, "rw"), "--tuner", ARGS.tuner]
                       + args)
            self.assertEqual(done.returncode, 2, args)
            self.assertIn(word, done.stderr)
            self.assertEqual(len(done.stderr.strip().splitlines()), 1, done.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.work, "r")))

    def test_tuning_report_refuses_bad_options(self):
        script = os.path.join(TOOLS, "tuning_report")
        out = os.path.join(self.work, "tuning.md")
        for args, word in ((["--part", "c"], "does not exist"),
                           (["--part", "all", "--convergence-controllers", "lqr"], "'lqr'"),
                           (["--part", "all", "--convergence-seeds", "0"], "--convergence-seeds"),
                           (["--part", "c", "--bench", "/nonexistent/tuner_bench"],
                            "/nonexistent/tuner_bench")):
            done = run([sys.executable, script, "--out", out, "--tuner", ARGS.tuner,
                        "--work-dir", os.path.join(self.work, "tw")] + args)
            self.assertEqual(done.returncode, 2, args)
            self.assertIn(word, done.stderr)
            self.assertEqual(len(done.stderr.strip().splitlines()), 1, done.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    tool_test.run_tests(sys.modules[__name__])
