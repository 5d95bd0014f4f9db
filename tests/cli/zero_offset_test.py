#!/usr/bin/env python3
"""Zero-offset tracking on plants that do not rest at zero (issue 25): tuned lqr and
state-feedback on maglev complete every scenario with no end event and settle within 1 % of the
2 mm step; on a constant load the model does not know, the feedforward alone leaves an offset
that lqi's integral removes, on maglev and on the dc-motor.

    /usr/bin/python3 tests/cli/zero_offset_test.py --tuner build/bin/tuner --work-dir DIR
"""
import argparse
import json
import os
import subprocess
import sys
import unittest

TUNER = None
WORK = None
STEP = 0.002  # maglev's default step, m


def tune(name, *args):
    report = os.path.join(WORK, name + ".json")
    done = subprocess.run([TUNER, *args, "--quiet", "--threads", "1", "--seed", "1",
                           "--report", report], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"tuner {' '.join(args)} failed: {done.stderr}")
    with open(report) as f:
        return json.load(f)["result"]["metrics"]


class ZeroOffset(unittest.TestCase):
    def test_tuned_lqr_and_state_feedback_settle_on_maglev(self):
        for controller in ("lqr", "state-feedback"):
            metrics = tune("maglev-" + controller, "--plant", "maglev", "--controller",
                           controller, "--scenario", "step", "--scenario", "sine",
                           "--max-evaluations", "2000")
            for scenario, m in metrics.items():
                self.assertEqual(m["status"], "completed", f"{controller} {scenario}: {m}")
            # 1 % of the step; the sine's final error is its tracking lag, not an offset.
            self.assertLess(metrics["step"]["final_abs_error"], 0.01 * STEP, controller)

    def test_an_unknown_load_leaves_an_offset_that_lqi_removes(self):
        for plant, scale in (("maglev", STEP), ("dc-motor", 1.0)):
            lqr = tune(plant + "-load-lqr", "--plant", plant, "--controller", "lqr",
                       "--scenario", "load", "--max-evaluations", "300")["load"]
            lqi = tune(plant + "-load-lqi", "--plant", plant, "--controller", "lqi",
                       "--scenario", "load", "--max-evaluations", "300")["load"]
            self.assertEqual(lqr["status"], "completed", plant)
            self.assertEqual(lqi["status"], "completed", plant)
            # The feedforward is the model's: a load it does not know moves the set point.
            self.assertGreater(lqr["final_abs_error"], 0.01 * scale, plant)
            self.assertLess(lqi["final_abs_error"], 0.01 * scale, plant)


def main():
    global TUNER, WORK
    ap = argparse.ArgumentParser()
    ap.add_argument("--tuner", required=True)
    ap.add_argument("--work-dir", required=True)
    args, rest = ap.parse_known_args()
    TUNER, WORK = os.path.abspath(args.tuner), os.path.abspath(args.work_dir)
    os.makedirs(WORK, exist_ok=True)
    unittest.main(argv=[sys.argv[0], *rest])


if __name__ == "__main__":
    main()
