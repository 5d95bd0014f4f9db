"""What the Python tests of the built tools share: their command line and a fresh work folder."""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import unittest


def fresh_folder(path):
    """path, emptied (a rerun starts from nothing) and made."""
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def run_tuner(tuner, *args, cwd):
    """tuner with args in cwd, its output captured as text."""
    return subprocess.run([tuner, *args], cwd=cwd, capture_output=True, text=True, timeout=300)


def read_csv(path):
    """A CSV time response: column name to its values."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: [float(r[i]) for r in rows[1:]] for i, name in enumerate(rows[0])}


def run_tests(module):
    """Parses --tuner and --work-dir into module.ARGS, then runs the module's tests (the other
    arguments go to unittest: -v, a test name)."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--tuner", required=True)
    parser.add_argument("--work-dir", required=True)
    module.ARGS, rest = parser.parse_known_args()
    unittest.main(module=module, argv=[sys.argv[0]] + rest)
