#!/usr/bin/env python3
"""A plant whose derivative turns NaN (the rogue plant's `plant.derivative.nan`): the episode
ends `non-finite` in the report, the run's summary and `tuner simulate`, never as the plant's
own terminal event ("fell") (issues 25 and 30).

    /usr/bin/python3 tests/cli/non_finite_test.py --tuner build/bin/tuner \\
        --plugin-dir build/tests/faults/plugins --work-dir DIR
"""
import argparse
import json
import os
import subprocess
import sys
import unittest

ARGS = None


def run(*args):
    env = dict(os.environ, TUNER_TEST_FAULT="plant.derivative.nan")
    return subprocess.run([ARGS.tuner, *args, "--plugin-dir", ARGS.plugin_dir, "--plant", "rogue",
                           "--controller", "rogue", "--duration", "0.1"],
                          capture_output=True, text=True, cwd=ARGS.work_dir, env=env)


class NonFinite(unittest.TestCase):
    def test_tune_reports_non_finite_not_fell(self):
        done = run("--optimizer", "rogue", "--quiet", "--report", "nan.json")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(ARGS.work_dir, "nan.json")) as f:
            step = json.load(f)["result"]["metrics"]["step"]
        self.assertEqual(step["status"], "non-finite")
        self.assertFalse(step["fell"])
        self.assertEqual(step["ended"], "became non-finite")
        self.assertIn("the state became non-finite in scenario 'step'", done.stdout + done.stderr)
        self.assertNotIn("the plant fell", done.stdout + done.stderr)

    def test_simulate_says_non_finite(self):
        done = run("simulate", "--trajectory", "nan.csv", "--summary", "nan-summary.json")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("rogue on step: non-finite at t = 0.001 s", done.stdout)
        with open(os.path.join(ARGS.work_dir, "nan-summary.json")) as f:
            self.assertEqual(json.load(f)["episode"]["status"], "non-finite")


def main():
    global ARGS
    ap = argparse.ArgumentParser()
    ap.add_argument("--tuner", required=True)
    ap.add_argument("--plugin-dir", required=True)
    ap.add_argument("--work-dir", required=True)
    ARGS, rest = ap.parse_known_args()
    ARGS.tuner, ARGS.plugin_dir = os.path.abspath(ARGS.tuner), os.path.abspath(ARGS.plugin_dir)
    os.makedirs(ARGS.work_dir, exist_ok=True)
    unittest.main(argv=[sys.argv[0], *rest])


if __name__ == "__main__":
    main()
