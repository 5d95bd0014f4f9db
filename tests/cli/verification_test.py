"""The verification of a tune result (issue 24, points 1, 2 and 5) through the built tuner: the
report's verdict over the longer horizon against the time response recomputed here from the CSV of
`tuner simulate --from-report --duration H` (tail error, settling band, input peaks), the same
verdict from simulate, --require-verified, and the input figures of the summary."""
import json
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import tool_test  # noqa: E402

ARGS = None  # --tuner, --work-dir

# A quick search of LQR's two weights on the unit step; LQR's own defaults start it.
LQR_RUN = ["--controller", "lqr", "--optimizer", "mcs", "--population", "6", "--iterations", "2",
           "--threads", "1"]


def run(*args, cwd):
    return tool_test.run_tuner(ARGS.tuner, *args, cwd=cwd)


read_csv = tool_test.read_csv


class Response:
    """What the verdict is made of, recomputed from a full time response (every step)."""

    def __init__(self, columns, duration, band):
        t, x, ref = columns["t"], columns["x"], columns["x_ref"]
        self.end = t[-1]
        self.completed = abs(t[-1] - duration) < 1e-9
        tail_start = 0.8 * duration
        tail = [abs(r - y) for ti, r, y in zip(t, ref, x) if ti >= tail_start]
        self.tail_abs_error = max(tail)
        self.settled = self.completed and self.tail_abs_error <= band
        # The input row k is held from t_k; the last row is the input it would apply next.
        self.max_abs_u = max(abs(u) for u in columns["u"][:-1])


class VerificationTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tool_test.fresh_folder(ARGS.work_dir)

    def tune(self, name, *extra, status=0, base=LQR_RUN):
        path = os.path.join(self.work, name + ".json")
        done = run(*base, *extra, "--report", path, cwd=self.work)
        self.assertEqual(done.returncode, status, done.stderr)
        with open(path) as f:
            return json.load(f), done

    def simulate(self, report, name, *extra):
        csv_path = os.path.join(self.work, name + ".csv")
        summary = os.path.join(self.work, name + "-summary.json")
        done = run("simulate", "--from-report", report, *extra, "--trajectory", csv_path,
                   "--summary", summary, cwd=self.work)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(summary) as f:
            return json.load(f), read_csv(csv_path), done

    def check_against_response(self, entry, columns):
        response = Response(columns, entry["horizon"], entry["settling_band"])
        self.assertEqual(entry["completed"], response.completed)
        self.assertEqual(entry["settled"], response.settled)
        self.assertAlmostEqual(entry["tail_abs_error"], response.tail_abs_error, delta=1e-9)
        self.assertAlmostEqual(entry["max_abs_u"], response.max_abs_u, delta=1e-9)
        return response

    def test_a_settling_lqr_holds_over_three_episodes_and_simulate_agrees(self):
        report, done = self.tune("holds")
        v = report["verification"]
        self.assertIs(v["skipped"], False)
        self.assertEqual(v["episodes"], 3.0)
        step = v["scenarios"]["step"]
        self.assertEqual(step["horizon"], 30.0)
        self.assertAlmostEqual(step["tail_start"], 24.0, delta=1e-12)
        self.assertEqual(step["settling_band"], 0.02)  # 2 % of the 1-m step
        self.assertIs(v["holds"], True)
        self.assertIn("verification over 30 s (3 episodes): holds in every scenario", done.stdout)
        # The verdict from the 30-s response, recomputed here: LQR settles and stays settled.
        summary, columns, out = self.simulate(os.path.join(self.work, "holds.json"), "holds-30",
                                              "--duration", "30")
        response = self.check_against_response(step, columns)
        self.assertTrue(response.settled)
        self.assertLess(response.tail_abs_error, 0.02)
        self.assertEqual(summary["verdict"]["holds"], True)
        self.assertEqual(summary["verdict"]["settled"], step["settled"])
        self.assertEqual(summary["episode"]["tail_abs_error"], step["tail_abs_error"])
        self.assertIn("verdict: holds", out.stdout)
        # The 10-s episode's own tail metrics, from the report's full response.
        metrics = report["result"]["metrics"]["step"]
        self.assertEqual(metrics["settled"], 1.0)

    def test_a_short_episode_is_not_verified_and_require_verified_exits_3(self):
        # A 0.5-s episode: even a fast LQR step takes longer than 1.5 s, so it is still moving.
        path = os.path.join(self.work, "short.json")
        report, done = self.tune("short", "--duration", "0.5")
        v = report["verification"]
        step = v["scenarios"]["step"]
        self.assertIs(v["holds"], False)
        self.assertEqual(step["horizon"], 1.5)
        self.assertIs(step["completed"], True)
        self.assertIs(step["settled"], False)
        self.assertIn("it does not stay settled over t >= 1.2 s", step["failure"])
        self.assertIn("verification over 1.5 s (3 episodes): does NOT hold in scenario 'step' "
                      "(warnings below)", done.stdout)
        self.assertIn("  warning: verification over 1.5 s: scenario 'step': it does not stay "
                      "settled over t >= 1.2 s", done.stdout)
        self.assertEqual(done.stderr, "")  # a warning, not an error
        self.assertTrue(any(w.startswith("verification over 1.5 s: scenario 'step'")
                            for w in report["warnings"]))
        summary, columns, out = self.simulate(path, "short-3", "--duration", "1.5")
        response = self.check_against_response(step, columns)
        self.assertGreater(response.tail_abs_error, 0.02)  # independently: out of the band
        self.assertEqual(summary["verdict"]["holds"], False)
        self.assertEqual(summary["verdict"]["failure"], step["failure"])
        self.assertIn("verdict: does NOT hold: it does not stay settled", out.stdout)
        # Required: exit 3 with one error line after the warning, the report still written.
        os.remove(path)
        _, done = self.tune("short", "--duration", "0.5", "--require-verified", status=3)
        self.assertTrue(os.path.exists(path))
        self.assertEqual(done.stderr, "tuner: --require-verified: the best gains do not pass "
                         f"their verification (report written: {path})\n")
        # A horizon of 30 s gives it time: the same run's verification holds.
        report, _ = self.tune("short-30", "--duration", "0.5", "--verify-horizon", "30")
        self.assertIs(report["verification"]["holds"], True)
        self.assertEqual(report["config"]["verify-horizon"], 30.0)
        # Skipped: no verdict, and --require-verified refuses to certify it.
        report, done = self.tune("skipped", "--verify-horizon", "0")
        self.assertIs(report["verification"]["skipped"], True)
        self.assertIsNone(report["verification"]["holds"])
        self.assertIn("verification: skipped", done.stdout)

    def test_the_issues_constrained_ismc_falls_after_its_episode_and_says_when(self):
        # The issue's command with de (the issue's second case; its cmaes, mended since, now
        # ends rolling away instead): feasible over its 10-s episode, fallen at 13.7 s.
        report, done = self.tune(
            "ismc", base=["--controller", "ismc", "--optimizer", "de", "--max-evaluations",
                          "5000", "--set", "Vmax=24", "--constraint", "max_abs_theta<=0.3",
                          "--constraint", "max_abs_u_commanded<=24", "--seed", "1",
                          "--threads", "1"])
        self.assertIs(report["result"]["feasible"], True)
        step = report["verification"]["scenarios"]["step"]
        self.assertIs(report["verification"]["holds"], False)
        self.assertEqual(step["status"], "fell")
        self.assertGreater(step["end_time"], 10.0)  # after the episode the search saw
        self.assertLess(step["end_time"], 30.0)
        self.assertEqual(step["failure"], f"the plant fell at t = {step['end_time']:.6g} s")
        self.assertTrue(all(not k["holds"] for k in step["constraints"]))
        self.assertIn(f"  warning: verification over 30 s: scenario 'step': the plant fell "
                      f"at t = {step['end_time']:.6g} s", done.stdout)
        # The 30-s simulation: its response ends where the verification says, past the fall
        # angle of the plant as the report recorded it.
        summary, columns, _ = self.simulate(os.path.join(self.work, "ismc.json"), "ismc-30",
                                            "--duration", "30")
        self.assertEqual(summary["verdict"]["failure"], step["failure"])
        self.assertAlmostEqual(columns["t"][-1], step["end_time"], delta=1e-9)
        theta_fall = report["plant_values"]["step"]["theta_fall"]
        self.assertGreaterEqual(abs(columns["theta"][-1]), theta_fall)
        self.assertTrue(all(abs(th) < theta_fall for th in columns["theta"][:-1]))

    def test_the_tail_constraint_steers_the_search(self):
        # Over a 3-s episode, a tail error at most 0.02 asks the step to settle by 2.4 s: the
        # search ranks candidates by it, and the best one's tail meets it or the run says not.
        report, done = self.tune("tail", "--duration", "3", "--constraint", "tail_abs_error<=0.02")
        metrics = report["result"]["metrics"]["step"]
        if report["result"]["feasible"]:
            self.assertLessEqual(metrics["tail_abs_error"], 0.02)
            self.assertEqual(metrics["settled"], 1.0)
        else:
            self.assertIn("infeasible", done.stdout)
        check = metrics["constraints"][0]
        self.assertEqual(check["value"], metrics["tail_abs_error"])

    def test_the_tail_metrics_weigh_in_a_cost(self):
        report, _ = self.tune("tail-cost", "--duration", "2", "--cost", "ise+10*tail_abs_error")
        m = report["result"]["metrics"]["step"]
        self.assertGreater(m["tail_abs_error"], 0.0)
        self.assertAlmostEqual(report["result"]["best"]["cost"],
                               m["ise"] + 10.0 * m["tail_abs_error"], delta=1e-12)

    def test_the_summary_tells_the_input_peaks_and_a_missing_limit(self):
        report, done = self.tune("input")
        m = report["result"]["metrics"]["step"]
        line = next(x for x in done.stdout.splitlines() if x.startswith("  step: "))
        self.assertIn(f"max |Va| {m['max_abs_u']:.4g} V applied, "
                      f"{m['max_abs_u_commanded']:.4g} V commanded", line)
        self.assertIn(f"  Va peaked at {m['max_abs_u_commanded']:.4g} V (scenario 'step'); the "
                      "plant has no input limit: --set Vmax=LIMIT for a real actuator",
                      done.stdout)
        report, done = self.tune("limited", "--set", "Vmax=24")
        m = report["result"]["metrics"]["step"]
        self.assertLessEqual(m["max_abs_u"], 24.0)
        self.assertNotIn("no input limit", done.stdout)


if __name__ == "__main__":
    tool_test.run_tests(sys.modules[__name__])
