"""What the Python tests of the built tools share: their command line and a fresh work folder."""
import argparse
import os
import shutil
import sys
import unittest


def fresh_folder(path):
    """path, emptied (a rerun starts from nothing) and made."""
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def run_tests(module):
    """Parses --tuner and --work-dir into module.ARGS, then runs the module's tests (the other
    arguments go to unittest: -v, a test name)."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--tuner", required=True)
    parser.add_argument("--work-dir", required=True)
    module.ARGS, rest = parser.parse_known_args()
    unittest.main(module=module, argv=[sys.argv[0]] + rest)
