"""The document generators on hand-made inputs: part (c) of docs/tuning.md from benchmark JSON
(tools/tunerpy/convergence_doc.py), and the verdict comparison of docs/reproduction.md."""
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from tunerpy import convergence_doc, reproduction_doc  # noqa: E402

EVALUATIONS, SEEDS = 1000, 3


def entry(name, finals, evals_to, reached):
    """A convergence benchmark's JSON entry with the counters bench_support.cpp publishes."""
    e = {"name": name + "/iterations:1/real_time", "real_time": 10.0, "cpu_time": 4.0,
         "seeds": SEEDS, "evaluations_per_run": EVALUATIONS, "cpu_s_per_evaluation": 0.001,
         "final_cost_median": sorted(finals)[1], "final_cost_best": min(finals),
         "final_cost_worst": max(finals)}
    for k, f in enumerate(finals, 1):
        e[f"final_cost@seed{k}"] = f
    for t in (1.0, 0.6):
        e[f"evals_to@{t:g}"] = evals_to[t]
        e[f"wall_s_to@{t:g}"] = -1 if evals_to[t] < 0 else evals_to[t] / 100
        e[f"cpu_s_to@{t:g}"] = -1 if evals_to[t] < 0 else evals_to[t] / 1000
        e[f"reached@{t:g}"] = reached[t]
    return e


def write(folder, name, e, evaluations=EVALUATIONS, threads="1"):
    context = {"tuner_max_evaluations": str(evaluations), "tuner_seeds": str(SEEDS),
               "tuner_threads": threads, "tuner_build_type": "Release", "load_avg": [1.5, 1, 1]}
    with open(os.path.join(folder, name.replace("/", "_") + ".json"), "w") as f:
        json.dump({"context": context, "benchmarks": [e]}, f)


class ConvergencePartTest(unittest.TestCase):
    def make(self, folder, de_finals, sade_finals=(0.7, 0.8, 0.9), cmaes_finals=(0.7, 0.8, 0.9)):
        for label, name in convergence_doc.benchmarks("ismc"):
            finals = {"de": de_finals, "pagmo sade": sade_finals, "cmaes": cmaes_finals,
                      "cmaes_p30": cmaes_finals}.get(label, [0.7, 0.8, 0.9])
            write(folder, name, entry(name, finals, {1.0: 60, 0.6: -1}, {1.0: 3, 0.6: 1}))

    def part(self, folder):
        # --reuse with every JSON present: no benchmark is run, so the binary is never called.
        return "\n".join(convergence_doc.part_c("/nonexistent/tuner_bench", folder, ["ismc"],
                                                EVALUATIONS, SEEDS, True, "CMD"))

    def test_target_met_when_the_best_of_ours_has_the_lower_median(self):
        with tempfile.TemporaryDirectory() as folder:
            self.make(folder, [0.5, 0.55, 0.6])
            text = self.part(folder)
        self.assertIn("ismc: met.** Best of ours: `de`, median 0.55", text)
        self.assertIn("| de | 1000 | 60 (3/3) | never (1/3) |", text)
        self.assertIn("| de | 1.00 | 0.06 / 0.60 | never / never |", text)
        self.assertIn("(median seed): 1: `cmaes`, `pagmo cmaes`, `cmaes_p30`, `pagmo sade`, `de`",
                      text)
        self.assertIn("; 0.6: none.", text)

    def test_target_not_met_when_pagmo_has_the_lower_median(self):
        with tempfile.TemporaryDirectory() as folder:
            self.make(folder, [0.85, 0.95, 0.99], sade_finals=[0.6, 0.7, 0.75])
            text = self.part(folder)
        self.assertIn("ismc: not met.** Best of ours: `cmaes`, median 0.8; best of pagmo2's:"
                      " `sade`, median 0.7 (ours / pagmo2's = 1.143)", text)

    def test_the_buildable_problem_compares_five_of_ours_with_pagmos_four(self):
        labels = [label for label, _ in convergence_doc.benchmarks("mismc_24V")]
        self.assertEqual(sorted(labels), ["cmaes_p30", "cmaes_p30_1run", "cmaes_p50_active",
                                          "jde", "jde_pb",
                                          "pagmo cmaes", "pagmo de1220", "pagmo pso_gen",
                                          "pagmo sade"])
        self.assertIn(("jde", "BM_Convergence/mismc_24V/jde"),
                      convergence_doc.benchmarks("mismc_24V"))

    def test_cmaes_against_pagmo_cmaes_is_its_own_target(self):
        with tempfile.TemporaryDirectory() as folder:
            self.make(folder, [0.5, 0.55, 0.6], cmaes_finals=[0.8, 0.9, 0.95])
            text = self.part(folder)
        self.assertIn("our cmaes <= pagmo2's cmaes), ismc: not met.** Ours: `cmaes`, median 0.9;"
                      " pagmo2's: `cmaes`, median 0.8 (ours / pagmo2's = 1.125)", text)
        with tempfile.TemporaryDirectory() as folder:
            self.make(folder, [0.5, 0.55, 0.6], cmaes_finals=[0.6, 0.7, 0.75])
            text = self.part(folder)
        self.assertIn("our cmaes <= pagmo2's cmaes), ismc: met.** Ours: `cmaes`, median 0.7", text)

    def test_reuse_refuses_json_of_other_settings(self):
        with tempfile.TemporaryDirectory() as folder:
            name = "BM_Convergence/ismc/de"
            e = entry(name, [0.5, 0.6, 0.7], {1.0: 1, 0.6: 1}, {1.0: 1, 0.6: 1})
            path = os.path.join(folder, name.replace("/", "_") + ".json")
            write(folder, name, e)
            self.assertIsNotNone(convergence_doc._load(path, name, EVALUATIONS, SEEDS))
            write(folder, name, e, evaluations=500)
            self.assertIsNone(convergence_doc._load(path, name, EVALUATIONS, SEEDS))
            write(folder, name, e, threads="2")
            self.assertIsNone(convergence_doc._load(path, name, EVALUATIONS, SEEDS))
            with self.assertRaises(convergence_doc.BenchFailed):
                self.part(folder)  # the others are missing and the binary does not exist


class VerdictTest(unittest.TestCase):
    def test_verdicts_are_read_per_claim(self):
        lines = ["- *MCS converges faster than MPSO* (paper). **Not supported: x.** With ...",
                 "- *The printed numbers.* The paper's ISE values ...",
                 "- *MISMC-MCS is the best.* **Supported.** Median ..."]
        self.assertEqual(reproduction_doc._verdicts(lines),
                         {"MCS converges faster than MPSO": "Not supported: x.",
                          "MISMC-MCS is the best.": "Supported."})

    def test_a_verdict_flips_only_when_supported_or_not_changes(self):
        coarse = reproduction_doc._coarse
        self.assertEqual(coarse("Not supported: MPSO reaches the targets first."), "Not supported")
        self.assertEqual(coarse("Supported."), "Supported")
        self.assertEqual(coarse("Not supported in general."), "Not supported")
        self.assertNotEqual(coarse("Partly supported: MISMC is better on sine."),
                            coarse("Not supported: no consistent difference."))


if __name__ == "__main__":
    unittest.main()
