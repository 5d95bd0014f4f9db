"""tuner simulate --from-report against real reports: the same episode as the report's time
response, the plant values recorded after --set, tune --samples (issue 17, points 2 and 3)."""
import json
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import tool_test  # noqa: E402

ARGS = None  # --tuner, --work-dir


def run(*args, cwd):
    return tool_test.run_tuner(ARGS.tuner, *args, cwd=cwd)


read_csv = tool_test.read_csv


def episode_metrics(episode):
    return {k: v for k, v in episode.items() if k != "message"}


class FromReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = ARGS.work_dir
        tool_test.fresh_folder(cls.work)
        # Two scenarios with a plant --set that the disturbance scenario also sets (M), a
        # constraint, every step kept: the report's responses are the full episodes.
        cls.report_path = os.path.join(cls.work, "report.json")
        done = run("--controller", "ismc", "--optimizer", "mcs", "--population", "6",
                   "--iterations", "3", "--scenario", "step", "--scenario", "disturbance",
                   "--set", "M=3", "--set", "Vmax=30", "--set", "model.M=1",
                   "--constraint", "max_abs_theta<=0.3", "--samples", "all", "--threads", "1",
                   "--quiet", "--report", cls.report_path, cwd=cls.work)
        if done.returncode != 0:
            raise RuntimeError(f"tuner failed: {done.stderr}")
        with open(cls.report_path) as f:
            cls.report = json.load(f)

    def simulate(self, scenario, *extra):
        out = os.path.join(self.work, scenario + "".join(extra).replace("=", "_"))
        os.makedirs(out, exist_ok=True)
        args = ["simulate", "--from-report", self.report_path, "--summary", "s.json",
                "--trajectory", "t.csv", *extra]
        if scenario:
            args += ["--scenario", scenario]
        done = run(*args, cwd=out)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(out, "s.json")) as f:
            return json.load(f), read_csv(os.path.join(out, "t.csv"))

    def test_metrics_equal_the_reports_for_each_scenario(self):
        for scenario in ("step", "disturbance"):
            summary, _ = self.simulate(scenario)
            self.assertEqual(summary["from_report"]["scenario"], scenario)
            self.assertEqual(episode_metrics(summary["episode"]),
                             episode_metrics(self.report["result"]["metrics"][scenario]), scenario)
            self.assertEqual(summary["gains"], self.report["result"]["best"]["gains"])
            self.assertEqual(summary["controller"], "ismc")

    def test_trajectory_is_the_reports_time_response_sample_for_sample(self):
        summary, columns = self.simulate("disturbance")
        recorded = self.report["result"]["trajectory"]["disturbance"]
        # --samples all: every step, as the CSV has them.
        self.assertEqual(len(recorded["t"]), summary["episode"]["steps"] + 1)
        for name in ("t", "x", "theta", "u", "disturbance"):
            got = columns[name]
            want = [float("nan") if v is None else v for v in recorded[name]]
            self.assertEqual(len(got), len(want), name)
            self.assertTrue(all(a == b or (a != a and b != b) for a, b in zip(got, want)), name)

    def test_default_scenario_is_the_reports_first(self):
        summary, _ = self.simulate("")
        self.assertEqual(summary["scenario"]["name"], "step")

    def test_plant_values_after_set_per_scenario_and_for_the_model(self):
        for scenario in ("step", "disturbance"):
            values = self.report["plant_values"][scenario]
            self.assertEqual(values["M"], 3.0, scenario)
            self.assertEqual(values["Vmax"], 30.0, scenario)
            summary, _ = self.simulate(scenario)
            self.assertEqual(summary["plant_values"], values)
            self.assertEqual(summary["model_values"]["M"], 1.0)
        self.assertEqual(self.report["model_values"]["M"], 1.0)
        # The disturbance scenario sets M = 10 itself; --set M=3 wins and the scenario says so.
        disturbance = next(s for s in self.report["scenarios"] if s["name"] == "disturbance")
        self.assertEqual(disturbance["plant"]["M"], 3.0)
        self.assertEqual(disturbance["plant"]["F"], 30.0)
        self.assertEqual(self.report["plant_values"]["disturbance"]["F"], 30.0)
        self.assertEqual(self.report["plant_values"]["step"]["F"], 0.0)

    def test_a_set_on_the_command_line_goes_over_the_reports(self):
        summary, _ = self.simulate("disturbance", "--set", "M=5")
        self.assertEqual(summary["plant_values"]["M"], 5.0)
        self.assertNotEqual(summary["episode"]["ise"],
                            self.report["result"]["metrics"]["disturbance"]["ise"])

    def test_constraints_of_the_report_are_checked_in_the_summary(self):
        summary, _ = self.simulate("step")
        self.assertEqual(summary["episode"]["constraints"],
                         self.report["result"]["metrics"]["step"]["constraints"])

    def test_summary_names_its_csv_beside_it(self):
        out = os.path.join(self.work, "step")
        self.simulate("step")
        with open(os.path.join(out, "s.json")) as f:
            self.assertEqual(json.load(f)["trajectory_csv"], "t.csv")

    def test_default_report_keeps_at_most_2001_samples(self):
        path = os.path.join(self.work, "default.json")
        done = run("--controller", "lqr", "--optimizer", "random", "--population", "4",
                   "--iterations", "1", "--threads", "1", "--quiet", "--report", path,
                   cwd=self.work)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(path) as f:
            report = json.load(f)
        self.assertEqual(len(report["result"]["trajectory"]["step"]["t"]), 2001)
        self.assertNotIn("samples", report["config"])
        self.assertEqual(self.report["config"]["samples"], "all")

    def test_a_changed_scenario_file_is_refused(self):
        folder = os.path.join(self.work, "changed")
        os.makedirs(folder, exist_ok=True)
        scenario = os.path.join(folder, "mine.json")
        with open(scenario, "w") as f:
            json.dump({"reference": {"kind": "step", "amplitude": 0.5}, "duration": 2}, f)
        done = run("--controller", "lqr", "--optimizer", "random", "--population", "4",
                   "--iterations", "1", "--scenario", "mine.json", "--threads", "1", "--quiet",
                   "--report", "r.json", cwd=folder)
        self.assertEqual(done.returncode, 0, done.stderr)
        same = run("simulate", "--from-report", "r.json", cwd=folder)
        self.assertEqual(same.returncode, 0, same.stderr)
        # From another folder, the relative scenario file is found beside the report.
        elsewhere = run("simulate", "--from-report", os.path.join(folder, "r.json"),
                        "--summary", os.path.join(folder, "elsewhere.json"),
                        "--trajectory", os.path.join(folder, "elsewhere.csv"), cwd=self.work)
        self.assertEqual(elsewhere.returncode, 0, elsewhere.stderr)
        with open(scenario, "w") as f:
            json.dump({"reference": {"kind": "step", "amplitude": 0.7}, "duration": 2}, f)
        os.remove(os.path.join(folder, "tuner-summary.json"))
        changed = run("simulate", "--from-report", "r.json", cwd=folder)
        self.assertEqual(changed.returncode, 2)
        self.assertIn("no longer builds as the report ran it: its reference differ",
                      changed.stderr)
        self.assertFalse(os.path.exists(os.path.join(folder, "tuner-summary.json")))


if __name__ == "__main__":
    tool_test.run_tests(sys.modules[__name__])
