"""Plant uncertainty (--vary, issue 24 point 4) through the built tuner: the parameter sets are a
Latin hypercube of the ranges, every scenario runs on every set and the cost aggregates over them
all (recomputed here from the report's per-set metrics), every set's metrics are what
`tuner simulate --from-report R --set NAME=VALUE` gives for that plant, every constraint is judged
on every set, and the report is the same at any thread or rank count and in a campaign."""
import json
import math
import os
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import tool_test  # noqa: E402

ARGS = None  # --tuner, --work-dir

# A robust run of LQR's two weights: the step and the pushed, loaded step (the disturbance
# scenario), worst case; the payload varied over 0-10 kg. Short episodes keep it quick.
ROBUST_RUN = ["--controller", "lqr", "--optimizer", "mcs", "--scenario", "step", "--scenario",
              "disturbance", "--duration", "4", "--verify-horizon", "0", "--samples", "50",
              "--vary", "M=0:10", "--vary-samples", "8"]
# Its budget and aggregate, unless a test gives its own.
ROBUST_DEFAULTS = {"--population": "6", "--iterations": "2", "--aggregate": "max"}


def run(*args, cwd):
    return tool_test.run_tuner(ARGS.tuner, *args, cwd=cwd)


class PlantVariationsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tool_test.fresh_folder(ARGS.work_dir)

    def tune(self, name, *extra, base=ROBUST_RUN, status=0):
        path = os.path.join(self.work, name + ".json")
        if "--vary" in base:  # a run of its own, not a --config or --resume of one
            for option, value in ROBUST_DEFAULTS.items():
                if option not in extra:
                    extra = (*extra, option, value)
        done = run(*base, *extra, "--report", path, cwd=self.work)
        self.assertEqual(done.returncode, status, done.stderr)
        with open(path) as f:
            return json.load(f), path, done

    def simulate(self, report, scenario, *extra):
        summary = os.path.join(self.work, "sim-summary.json")
        done = run("simulate", "--from-report", report, "--scenario", scenario, *extra,
                   "--trajectory", os.path.join(self.work, "sim.csv"), "--summary", summary,
                   cwd=self.work)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(summary) as f:
            return json.load(f)

    def test_every_set_is_what_simulate_gives_for_its_plant(self):
        report, path, done = self.tune("robust", "--threads", "1")
        variations = report["variations"]
        self.assertEqual(len(variations), 8)
        for k, v in enumerate(variations):
            self.assertEqual(v["set"], k)
            self.assertEqual(sorted(v["metrics"]), ["disturbance", "step"])
            for scenario, metrics in v["metrics"].items():
                # repr() is the shortest text that reads back as the same double.
                summary = self.simulate(path, scenario, "--set", "M=" + repr(v["values"]["M"]))
                self.assertEqual(summary["plant_values"]["M"], v["values"]["M"])
                self.assertEqual(summary["episode"], metrics, f"set {k}, {scenario}")
        # The nominal plant (the disturbance scenario's own 10 kg) is result.metrics, as before.
        nominal = self.simulate(path, "disturbance")
        self.assertEqual(nominal["episode"], report["result"]["metrics"]["disturbance"])
        self.assertEqual(report["plant_values"]["disturbance"]["M"], 10.0)
        self.assertIn("plant variations: 8 sets of M: feasible on 8, not verified; worst ISE:", done.stdout)

    def test_the_sets_are_a_latin_hypercube_drawn_from_the_seed(self):
        report, _, _ = self.tune("design", "--threads", "1")
        masses = [v["values"]["M"] for v in report["variations"]]
        # One mass in each eighth of [0, 10], whatever the order.
        self.assertEqual(sorted(math.floor(m / 1.25) for m in masses), list(range(8)))
        again, _, _ = self.tune("design-again", "--threads", "1")
        self.assertEqual([v["values"]["M"] for v in again["variations"]], masses)
        other, _, _ = self.tune("design-seed", "--threads", "1", "--seed", "2")
        self.assertNotEqual(sorted(v["values"]["M"] for v in other["variations"]), sorted(masses))
        corners, _, _ = self.tune("design-corners", "--threads", "1", "--vary-corners")
        self.assertEqual([v["values"]["M"] for v in corners["variations"]],
                         masses + [0.0, 10.0])

    def test_the_cost_aggregates_over_scenarios_and_sets(self):
        def worst_quarter(c):  # CVaR at 0.25: the mean of the worst 4 of the 16
            return sum(sorted(c)[-4:]) / 4

        for aggregate, combine in (("max", max), ("mean", lambda c: sum(c) / len(c)),
                                   ("cvar:0.25", worst_quarter)):
            report, _, _ = self.tune("cost-" + aggregate.replace(":", "-"), "--threads", "1",
                                     "--aggregate", aggregate)
            costs = [m["ise"] for v in report["variations"] for m in v["metrics"].values()]
            self.assertEqual(len(costs), 16)
            self.assertAlmostEqual(report["result"]["best"]["cost"], combine(costs),
                                   delta=1e-12 * combine(costs))

    def test_every_constraint_is_judged_on_every_set(self):
        # The heavier the payload, the further the body tilts: a limit between the lightest and
        # the heaviest set's tilt holds on some sets and not on others. The step alone, so that
        # the nominal plant (no payload) keeps it and only the sets make the result infeasible.
        at = ROBUST_RUN.index("disturbance")
        step_run = ROBUST_RUN[:at - 1] + ROBUST_RUN[at + 1:]  # without "--scenario disturbance"
        report, _, _ = self.tune("tilt", "--threads", "1", base=step_run)
        tilts = sorted(m["max_abs_theta"] for v in report["variations"]
                       for m in [v["metrics"]["step"]])
        limit = 0.5 * (tilts[0] + tilts[-1])
        # The same gains again (all but r fixed, r in a box of width 1e-9 of its own), now
        # with the limit: whatever the search picks, it tilts as before.
        gains = report["result"]["best"]["gains"]
        held = []
        for name, value in gains.items():
            held += (["--bounds", f"{name}={value!r}:{value * (1 + 1e-9)!r}"] if name == "r"
                     else ["--fix", f"{name}={value!r}"])
        report, _, done = self.tune("tilt-limited", "--threads", "1", *held,
                                    "--constraint", f"step:max_abs_theta<={limit!r}",
                                    base=step_run)
        holds = []
        for v in report["variations"]:
            (k,) = v["metrics"]["step"]["constraints"]
            self.assertEqual(k["value"], v["metrics"]["step"]["max_abs_theta"])
            self.assertEqual(k["holds"], k["value"] <= limit)
            self.assertEqual(v["feasible"], k["holds"])
            holds.append(k["holds"])
        self.assertIn(True, holds)
        self.assertIn(False, holds)
        self.assertTrue(report["result"]["metrics"]["step"]["constraints"][0]["holds"])
        self.assertIs(report["result"]["feasible"], False)
        self.assertIn("infeasible", done.stdout)

    def test_the_report_is_the_same_at_any_thread_count(self):
        one, _, _ = self.tune("threads-1", "--threads", "1")
        two, _, _ = self.tune("threads-2", "--threads", "2")
        for key in ("variations", "verification", "plant_values", "config"):
            if key == "config":
                one[key].pop("threads", None)
                two[key].pop("threads", None)
            self.assertEqual(one[key], two[key], key)
        self.assertEqual(one["result"], two["result"])

    def test_a_report_runs_again_with_its_variations(self):
        _, path, _ = self.tune("rerun-source", "--threads", "1")
        with open(path) as f:
            first = json.load(f)
        self.assertEqual(first["config"]["vary"], {"M": [0.0, 10.0]})
        self.assertEqual(first["config"]["vary-samples"], 8)
        again, _, _ = self.tune("rerun", "--config", path, base=["--quiet"])
        self.assertEqual(again["variations"], first["variations"])
        self.assertEqual(again["result"]["best"], first["result"]["best"])

    def test_a_resumed_run_has_the_same_variations(self):
        checkpoint = os.path.join(self.work, "resume-checkpoint.json")
        first, _, _ = self.tune("resume-source", "--threads", "1", "--checkpoint", checkpoint)
        resumed, _, _ = self.tune("resumed", "--resume", checkpoint, base=["--quiet"])
        self.assertEqual(resumed["variations"], first["variations"])
        self.assertEqual(resumed["result"], first["result"])

    def test_a_campaign_and_mpi_give_the_same_report(self):
        tbb, _, _ = self.tune("same-tbb", "--threads", "1")
        campaign = os.path.join(self.work, "campaign.json")
        options = {"controller": "lqr", "optimizer": "mcs", "population": 6, "iterations": 2,
                   "scenario": ["step", "disturbance"], "aggregate": "max", "duration": 4,
                   "verify-horizon": 0, "samples": 50, "threads": 1, "vary": {"M": [0, 10]},
                   "vary-samples": 8}
        with open(campaign, "w") as f:
            json.dump({"output": "campaign-out", "grid": {"seed": [1]}, "options": options}, f)
        done = run("campaign", campaign, cwd=self.work)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(self.work, "campaign-out", "s1.json")) as f:
            run_report = json.load(f)
        self.assertEqual(run_report["variations"], tbb["variations"])
        self.assertEqual(run_report["result"], tbb["result"])
        mpirun = os.environ.get("TUNER_TEST_MPIRUN")
        if not mpirun:
            self.skipTest("built without MPI")
        path = os.path.join(self.work, "same-mpi.json")
        done = subprocess.run(
            [mpirun, "--oversubscribe", "-np", "2", ARGS.tuner, *ROBUST_RUN,
             *[x for kv in ROBUST_DEFAULTS.items() for x in kv], "--evaluator", "mpi",
             "--threads", "1", "--report", path], cwd=self.work, capture_output=True, text=True,
            timeout=300,
            env=dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1"))
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(path) as f:
            mpi = json.load(f)
        self.assertEqual(mpi["evaluator"]["ranks"], 2)
        self.assertEqual(mpi["variations"], tbb["variations"])
        self.assertEqual(mpi["result"], tbb["result"])


if __name__ == "__main__":
    tool_test.run_tests(sys.modules[__name__])
