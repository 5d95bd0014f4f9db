"""Shared by the Python module's tests: the build tree's module and the tuner binary to compare
it with (paths from the ctest entry, tests/python/CMakeLists.txt)."""
import json
import os
import re
import subprocess

import pytest

import tuner

TUNER = os.path.abspath(os.environ["TUNER_TEST_BIN"])
SOURCE_DIR = os.environ["TUNER_TEST_SOURCE_DIR"]
FAULTY_PLUGINS = os.path.abspath(os.environ["TUNER_TEST_FAULTY_PLUGINS"])

# The module under test is the build tree's, not an installed copy found first.
_expected = os.path.realpath(os.path.join(os.environ["TUNER_TEST_PYTHON_DIR"], "tuner"))
if os.path.realpath(os.path.dirname(tuner.__file__)) != _expected:
    raise ImportError(f"tuner was imported from {tuner.__file__}, not from {_expected}")


# In CI (CI=true, as .ci/run sets it) a skipped test fails the run: a skip there means a feature
# went untested, and the python_module entry would otherwise stay green.
_skipped = []


def pytest_runtest_logreport(report):
    if report.skipped:
        _skipped.append(report.nodeid)


def pytest_sessionfinish(session, exitstatus):
    if os.environ.get("CI") == "true" and _skipped and exitstatus == 0:
        print(f"\nCI=true: {len(_skipped)} skipped test(s) fail the run: {', '.join(_skipped)}")
        session.exitstatus = 1


def run_cli(*args, cwd=None):
    """The tuner command with these arguments: (exit status, stdout, stderr)."""
    done = subprocess.run([TUNER, *args], cwd=cwd, capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def cli_report(tmp_path, *args, status=0):
    """The report the command writes for these arguments; `status` is the exit it must give (3
    for a run in which every episode failed: its report is still written)."""
    report = tmp_path / "cli-report.json"
    got, _, err = run_cli(*args, "--quiet", "--report", str(report))
    assert got == status, err
    return json.loads(report.read_text())


def cli_error(*args):
    """The command's exit status and one-line message (without 'tuner: ') for bad input."""
    status, _, err = run_cli(*args)
    lines = err.strip().splitlines()
    assert status in (2, 3) and lines, (status, err)
    assert lines[-1].startswith("tuner: "), err
    return status, lines[-1][len("tuner: "):]


# Keywords whose option is not the keyword with '_' for '-'.
KEYWORD_OF_OPTION = {"scenario": "scenarios", "constraint": "constraints", "plugin-dir": "plugin_dirs"}


def as_keyword(message):
    """The command's message as the module gives it: the option it starts with ("--seed",
    "--set M=-1") named as the keyword instead ("keyword seed", "keyword set M=-1")."""
    return re.sub(r"^--([a-z0-9-]+)",
                  lambda m: "keyword " + KEYWORD_OF_OPTION.get(m[1], m[1].replace("-", "_")),
                  message)


def without_wall_times(report):
    """A report without what depends on the clock: history's wall_s and the timing block."""
    out = dict(report)
    out["history"] = [{k: v for k, v in h.items() if k != "wall_s"} for h in report["history"]]
    del out["timing"]
    return out


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    """Run in a fresh folder, so a file written by mistake lands there."""
    monkeypatch.chdir(tmp_path)
    return tmp_path
