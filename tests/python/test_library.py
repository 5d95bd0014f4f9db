"""The module behaves as a Python library (issue 29, part 3): a version, type hints a checker
reads (py.typed), float arrays with NaN for every trajectory, SIGINT honoured in a process that
was started with it ignored, as the command honours it."""
import inspect
import json
import os
import signal
import subprocess
import sys
import time
import typing

import numpy as np

import tuner
from conftest import TUNER, run_cli

# A run whose best gains still fall in the disturbance scenario (a 10 kg payload knocks the
# robot over; 6 candidates, 3 iterations): its trajectory there ends in a null voltage.
FALLS = dict(controller="ismc", optimizer="mcs", population=6, iterations=3,
             scenarios=["step", "disturbance"], set={"M": 3}, threads=1, quiet=True)


def test_the_version_is_the_commands():
    status, out, _ = run_cli("--version")
    assert status == 0
    assert out.startswith(f"tuner {tuner.__version__} (engine API ")
    assert "__version__" in tuner.__all__


def test_the_package_ships_type_hints():
    assert os.path.exists(os.path.join(os.path.dirname(tuner.__file__), "py.typed"))
    for function in (tuner.tune, tuner.simulate, tuner.evaluate, tuner.plugins,
                     tuner.Evaluator.__init__):
        hints = typing.get_type_hints(function)
        assert "return" in hints, function.__name__
        unannotated = [n for n in inspect.signature(function).parameters
                       if n not in hints and n not in ("self", "problem")]
        assert unannotated == [], (function.__name__, unannotated)
    assert typing.get_type_hints(tuner.tune)["numpy"] is bool


def test_every_trajectory_is_a_float_array_with_nan_where_the_report_has_null(in_tmp):
    listed = tuner.tune(**FALLS, numpy=False)
    arrays = tuner.tune(**FALLS)
    fell = listed["result"]["metrics"]["disturbance"]["status"]
    assert fell == "fell"
    for scenario, columns in listed["result"]["trajectory"].items():
        for name, values in columns.items():
            got = arrays["result"]["trajectory"][scenario][name]
            assert isinstance(got, np.ndarray) and got.dtype == np.float64, (scenario, name)
            nulls = [v is None for v in values]
            assert list(np.isnan(got)) == nulls, (scenario, name)
            assert np.array_equal(got[~np.isnan(got)], [v for v in values if v is not None])
    # The voltage of the fall's last sample is null in the report (none was applied): NaN
    # here, as simulate() gives it, and the array is float, not object.
    assert listed["result"]["trajectory"]["disturbance"]["u"][-1] is None
    assert np.isnan(arrays["result"]["trajectory"]["disturbance"]["u"][-1])
    # The rest of the report is the JSON one.
    assert arrays["result"]["best"] == listed["result"]["best"]


SLOW_TUNE = """
import sys, tuner
def started(entry):
    print("started", flush=True)
tuner.tune(controller="mismc", optimizer="pso", population=30, iterations=100000, threads=1,
           quiet=True, callback=started)
print("finished", flush=True)
"""


def start_with_sigint_ignored(command):
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN),
                            env=os.environ.copy())


def stopped_by_sigint(process, wait_for_line):
    if wait_for_line:
        assert process.stdout.readline().strip() == "started"
    else:
        time.sleep(1.0)
    process.send_signal(signal.SIGINT)
    try:
        out, err = process.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        process.kill()
        process.communicate()
        return None, ""
    return process.returncode, err


def test_sigint_stops_a_tune_started_in_the_background_as_it_stops_the_command(tmp_path):
    # The command, started with SIGINT ignored (a shell's background job), exits 130.
    command = start_with_sigint_ignored([TUNER, "--controller", "mismc", "--iterations", "100000",
                                         "--threads", "1", "--quiet", "--report",
                                         str(tmp_path / "r.json")])
    status, _ = stopped_by_sigint(command, wait_for_line=False)
    assert status == 130
    python = start_with_sigint_ignored([sys.executable, "-c", SLOW_TUNE])
    status, err = stopped_by_sigint(python, wait_for_line=True)
    assert status is not None, "SIGINT did not stop tuner.tune in a process started with it ignored"
    assert status != 0 and "KeyboardInterrupt" in err, err
    # Outside tune the process's own choice stands again: SIGINT is ignored after the call.
    after = subprocess.run(
        [sys.executable, "-c", "import signal, tuner; tuner.tune(controller='lqr', iterations=1,"
         " population=4, quiet=True); print(signal.getsignal(signal.SIGINT) == signal.SIG_IGN)"],
        capture_output=True, text=True, preexec_fn=lambda: signal.signal(signal.SIGINT,
                                                                          signal.SIG_IGN))
    assert after.stdout.strip() == "True", after.stderr
