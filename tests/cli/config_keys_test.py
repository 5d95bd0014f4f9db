#!/usr/bin/env python3
"""Every key a config file accepts is honoured or refused, never ignored (issue 27).

The keys are the tune command's long options, read from `tuner --help`: a new option without an
entry in KEYS fails the test, so no key joins the config schema unaudited. Each key is written
into a config file on top of a quick run and the run's report (or its files, or its output)
must show it; the keys that only an mpirun job can honour (evaluator mpi, worker-timeout,
mpi-root-evaluates, on-worker-loss) are checked under mpirun by tests/mpi/mpi_cli_test.py's config mode, and
refused outside it by the error table.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

BASE = {"controller": "state-feedback", "optimizer": "pso", "population": 4, "iterations": 2,
        "duration": 0.5, "quiet": True, "report": "r.json"}
FIRST_REPORT = "first.json"  # a report of the base run, for initial-from


def config_of(key):
    return lambda r, out: r["config"][key]


# key -> (value in the config file, what shows it given (report, (folder, stdout)), expected)
KEYS = {
    "plugin-dir": (["PLUGINS"], lambda r, o: r["config"]["plugin-dir"], ["PLUGINS"]),
    "plant": ("cartpole", config_of("plant"), "cartpole"),
    "controller": ("lqr", config_of("controller"), "lqr"),
    "set": ({"Mp": 5.5}, lambda r, o: r["config"]["set"]["Mp"], 5.5),
    "duration": (0.4, lambda r, o: r["config"]["set"]["duration"], 0.4),
    "dt": (0.002, lambda r, o: r["config"]["set"]["dt"], 0.002),
    "theta0": (0.01, lambda r, o: r["config"]["set"]["theta0"], 0.01),
    "optimizer": ("random", config_of("optimizer"), "random"),
    "scenario": (["sine", "step"], config_of("scenario"), ["sine", "step"]),
    "aggregate": ("max", config_of("aggregate"), "max"),
    "cost": ("iae", config_of("cost"), "iae"),
    "constraint": (["max_abs_theta<=3"], config_of("constraint"), ["max_abs_theta<=3"]),
    "no-warm-start": (True, lambda r, o: r["warm_start"]["defaults"], False),
    "initial": (["-30,-40,-250,-30"], lambda r, o: len(r["config"]["initial"]), 1),
    "initial-from": (FIRST_REPORT, lambda r, o: len(r["config"]["initial"]), 1),
    "iterations": (3, config_of("iterations"), 3),
    "population": (5, config_of("population"), 5),
    "max-evaluations": (8, config_of("max-evaluations"), 8),
    "target-cost": (1e9, lambda r, o: r["stop_reason"], "target_cost"),
    "time-limit": (100, config_of("time-limit"), 100),
    "seed": (9, config_of("seed"), 9),
    "threads": (1, lambda r, o: r["threads"], 1),
    "evaluator": ("tbb", lambda r, o: r["evaluator"]["backend"], "tbb"),
    "lanes": ("off", lambda r, o: r["lanes"]["used"], False),
    "bounds": ({"k_x": [-40, 0]}, lambda r, o: r["config"]["bounds"]["k_x"], [-40, 0]),
    "fix": ({"k_x": -10}, config_of("fix"), {"k_x": -10}),
    "scale": ({"k_x": "linear"}, config_of("scale"), {"k_x": "linear"}),
    "opt": ({"w_max": 0.8}, lambda r, o: r["config"]["opt"]["w_max"], 0.8),
    "report": ("other.json", lambda r, o: os.path.exists(os.path.join(o[0], "other.json")), True),
    "checkpoint": ("c.json", lambda r, o: os.path.exists(os.path.join(o[0], "c.json")), True),
    "quiet": (False, lambda r, o: o[1] != "", True),
    "verify-horizon": (1, config_of("verify-horizon"), 1),
    "require-verified": (True, config_of("require-verified"), True),
    "vary": ({"Mp": [5, 7]}, lambda r, o: r["config"]["vary"]["Mp"], [5, 7]),
    "vary-samples": (3, lambda r, o: len(r["variations"]), 3),
    "vary-corners": (True, config_of("vary-corners"), True),
    "samples": (7, lambda r, o: len(r["result"]["trajectory"]["step"]["t"]), 7),
}
# Keys that need others to mean anything.
WITH = {"vary-samples": {"vary": {"Mp": [5, 7]}}, "vary-corners": {"vary": {"Mp": [5, 7]}}}
# Keys refused in a config file, with the refusal (plant-card names a file the run reads; the
# MPI evaluator's settings are honoured under mpirun only, by mpi_cli_test.py).
REFUSED = {
    "config": ("x.json", "unknown key 'config'"),
    "resume": ("x.json", "unknown key 'resume'"),
    "plant-card": ("missing-card.json", "plant-card: 'missing-card.json' is not a file"),
}
# The exit status a key gives the quick run (its verification fails), the report still written.
EXIT = {"require-verified": 3}
# The base run has this value already (tbb is the only evaluator outside mpirun).
DEFAULT_SHOWN = {"evaluator"}
MPI_ONLY = {"worker-timeout", "mpi-root-evaluates", "on-worker-loss"}
NOT_KEYS = {"help", "version"}


def shown_or_none(shown, report, folder):
    """What shows a key in the base run's report, None where the report has no such part."""
    try:
        return shown(report, (os.path.join(folder, "nowhere"), ""))
    except (KeyError, TypeError, IndexError):
        return None


def tune_options(tuner):
    text = subprocess.run([tuner, "--help"], capture_output=True, text=True, check=True).stdout
    return set(re.findall(r"^\s+(?:-\w, )?--([a-z0-9-]+)", text, re.M)) - NOT_KEYS


class ConfigKeys(unittest.TestCase):
    def run_config(self, folder, config):
        with open(os.path.join(folder, "config.json"), "w") as f:
            json.dump(config, f)
        return subprocess.run([ARGS.tuner, "--config", "config.json"], cwd=folder,
                              capture_output=True, text=True, timeout=120)

    def test_every_option_is_audited(self):
        options = tune_options(ARGS.tuner)
        audited = set(KEYS) | set(REFUSED) | MPI_ONLY
        self.assertEqual(options - audited, set(), "options no entry here audits")
        self.assertEqual(audited - options, set(), "entries for options the command lacks")

    def test_each_key_shows_in_the_run(self):
        with tempfile.TemporaryDirectory(prefix="tuner-config-keys-") as folder:
            r = self.run_config(folder, dict(BASE, report=FIRST_REPORT))
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(folder, FIRST_REPORT)) as f:
                base = json.load(f)
            for key, (value, shown, expected) in KEYS.items():
                with self.subTest(key=key):
                    value = [ARGS.plugins] if value == ["PLUGINS"] else value
                    expected = [ARGS.plugins] if expected == ["PLUGINS"] else expected
                    config = dict(BASE, **WITH.get(key, {}))
                    config[key] = value
                    r = self.run_config(folder, config)
                    self.assertEqual(r.returncode, EXIT.get(key, 0), f"{key}: {r.stderr}")
                    with open(os.path.join(folder, config["report"])) as f:
                        report = json.load(f)
                    self.assertEqual(shown(report, (folder, r.stdout)), expected, key)
                    if key not in DEFAULT_SHOWN:
                        self.assertNotEqual(shown_or_none(shown, base, folder), expected,
                                            f"{key}: the base run shows it already")

    def test_refused_keys_say_so_in_one_line(self):
        with tempfile.TemporaryDirectory(prefix="tuner-config-refused-") as folder:
            for key, (value, says) in REFUSED.items():
                with self.subTest(key=key):
                    r = self.run_config(folder, dict(BASE, **{key: value}))
                    self.assertEqual(r.returncode, 2, r.stderr)
                    self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
                    self.assertIn(says, r.stderr)

    def test_mpi_from_a_pipe_is_refused_not_ignored(self):
        r = subprocess.run([ARGS.tuner, "--config", "/dev/stdin", "--report", "none"],
                           input='{"evaluator": "mpi"}', capture_output=True, text=True,
                           timeout=60)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
        self.assertIn("evaluator: mpi where the job cannot see it before it starts", r.stderr)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--tuner", required=True)
    parser.add_argument("--plugins", required=True, help="a plugin folder (the rogue plugins)")
    ARGS, rest = parser.parse_known_args()
    ARGS.plugins = os.path.abspath(ARGS.plugins)
    ARGS.tuner = os.path.abspath(ARGS.tuner)
    unittest.main(argv=[sys.argv[0]] + rest)
