"""tuner.tune against the tuner command: the same report, defaults, messages; callbacks and Ctrl-C."""
import collections
import json
import os
import signal
import threading
import time

import pytest

import tuner
from conftest import as_keyword, cli_error, cli_report, run_cli, without_wall_times

# One problem with every kind of keyword, and the same as command-line options.
KEYWORDS = dict(controller="ismc", optimizer="pso", scenarios=["step", "sine"], aggregate="max",
                cost="ise+0.01*control_effort", max_evaluations=150, seed=4, threads=2,
                bounds={"k_x": (-30, 0)}, fix={"phi": 0.5}, opt={"c1": 1.8}, set={"M": 1.3},
                duration=4)
OPTIONS = ["--controller", "ismc", "--optimizer", "pso", "--scenario", "step", "--scenario",
           "sine", "--aggregate", "max", "--cost", "ise+0.01*control_effort",
           "--max-evaluations", "150", "--seed", "4", "--threads", "2", "--bounds", "k_x=-30:0",
           "--fix", "phi=0.5", "--opt", "c1=1.8", "--set", "M=1.3", "--duration", "4"]


def test_the_report_equals_the_commands_for_the_same_options(tmp_path, in_tmp):
    report = tuner.tune(**KEYWORDS, quiet=True, numpy=False)  # the JSON report's lists
    expected = cli_report(tmp_path, *OPTIONS)
    assert report["config"] == expected["config"]
    assert report["result"] == expected["result"]
    assert without_wall_times(report) == without_wall_times(expected)
    assert set(report["timing"]) == set(expected["timing"])
    assert os.listdir(in_tmp) == ["cli-report.json"]  # the module wrote no file


def test_the_issues_first_run_prints_the_commands_best_cost(in_tmp):
    report = tuner.tune(controller="ismc", optimizer="pso", max_evaluations=600, seed=3)
    status, out, _ = run_cli("--controller", "ismc", "--optimizer", "pso",
                             "--max-evaluations", "600", "--seed", "3", "--report", "none")
    assert status == 0
    line = next(l for l in out.splitlines() if l.strip().startswith("best cost"))
    assert repr(report["result"]["best"]["cost"]) == line.split()[2]


def test_keywords_left_out_take_the_commands_defaults(tmp_path, in_tmp):
    report = tuner.tune(iterations=1, quiet=True)
    expected = cli_report(tmp_path, "--iterations", "1")
    assert report["config"] == expected["config"]
    assert report["config"]["controller"] == "mismc" and report["config"]["optimizer"] == "mcs"
    assert report["threads"] == expected["threads"]


def test_a_report_file_is_written_only_when_asked(tmp_path, in_tmp):
    tuner.tune(controller="lqr", optimizer="pso", iterations=1, population=4, quiet=True)
    assert os.listdir(in_tmp) == []
    path = tmp_path / "r.json"
    returned = tuner.tune(controller="lqr", optimizer="pso", iterations=1, population=4,
                          quiet=True, report=str(path), numpy=False)
    assert json.loads(path.read_text()) == returned


@pytest.mark.parametrize("keywords, options", [
    (dict(seed="x"), ["--seed", "x"]),
    (dict(seed=-1), ["--seed=-1"]),
    (dict(controller="nope"), ["--controller", "nope"]),
    (dict(threads=0), ["--threads", "0"]),
    (dict(max_evaluations=3, optimizer="pso"), ["--max-evaluations", "3", "--optimizer", "pso"]),
    (dict(bounds={"k_x": (1, 0)}, controller="ismc"), ["--bounds", "k_x=1:0", "--controller", "ismc"]),
    (dict(bounds={"k_x": "1"}, controller="ismc"), ["--bounds", "k_x=1", "--controller", "ismc"]),
    (dict(fix={"nope": 1}, controller="ismc"), ["--fix", "nope=1", "--controller", "ismc"]),
    (dict(opt={"nope": 1}, optimizer="pso"), ["--opt", "nope=1", "--optimizer", "pso"]),
    (dict(cost="ise+x"), ["--cost", "ise+x"]),
    (dict(aggregate="median"), ["--aggregate", "median"]),
    (dict(scenarios=["no-such-scenario"]), ["--scenario", "no-such-scenario"]),
    (dict(set={"M": -1}), ["--set", "M=-1"]),
    (dict(report="/no/such/folder/r.json"), ["--report", "/no/such/folder/r.json"]),
    (dict(config="/no/such/config.json"), ["--config", "/no/such/config.json"]),
])
def test_bad_input_raises_value_error_with_the_commands_message(keywords, options, in_tmp):
    status, message = cli_error(*options)
    assert status == 2
    with pytest.raises(ValueError) as raised:
        tuner.tune(**keywords)
    assert str(raised.value) == as_keyword(message)


def test_several_bad_keywords_raise_one_value_error_naming_each(in_tmp):
    # One line per bad keyword, in the command's option order, each the command's own message
    # for that option given alone (the command stops at the first).
    alone = [cli_error("--iterations", "0"), cli_error("--seed", "x"), cli_error("--lanes", "maybe")]
    assert all(status == 2 for status, _ in alone)
    with pytest.raises(ValueError) as raised:
        tuner.tune(lanes="maybe", seed="x", iterations=0)
    assert str(raised.value).split("\n") == [as_keyword(message) for _, message in alone]


def test_a_run_time_failure_raises_runtime_error_with_the_commands_message(tmp_path, in_tmp):
    # A plugin folder holding a text file named like a plugin.
    folder = tmp_path / "not-a-plugin"
    folder.mkdir()
    (folder / "tuner-fake.so").write_text("not a library\n")
    status, message = cli_error("--plugin-dir", str(folder), "--controller", "fake")
    assert status == 3 and "not a shared object" in message
    with pytest.raises(RuntimeError) as raised:
        tuner.tune(plugin_dirs=[str(folder)], controller="fake")
    assert str(raised.value) == message


def test_a_value_with_no_text_form_raises_type_error():
    with pytest.raises(TypeError, match="seed"):
        tuner.tune(seed=[1])
    with pytest.raises(TypeError, match="scenarios"):
        tuner.tune(scenarios=3.5j)
    with pytest.raises(TypeError):
        tuner.tune(no_such_keyword=1)


CONSTRAINT = "max_abs_theta<=0.3"
CONSTRAINT_KEYWORDS = dict(controller="ismc", optimizer="pso", max_evaluations=100,
                           constraints=[CONSTRAINT], quiet=True, numpy=False)
CONSTRAINT_OPTIONS = ["--controller", "ismc", "--optimizer", "pso", "--max-evaluations", "100",
                      f"--constraint={CONSTRAINT}", "--quiet"]


def test_constraints_reach_the_command_as_constraint_options(tmp_path, in_tmp):
    # The command takes the constraint and records it, and the keyword gives the same report: a
    # command that refused --constraint, or a keyword that dropped it, fails here.
    status, _, err = run_cli(*CONSTRAINT_OPTIONS, "--report", str(tmp_path / "r.json"))
    assert status == 0, f"the command refused {CONSTRAINT!r}: {err}"
    expected = json.loads((tmp_path / "r.json").read_text())
    assert expected["config"]["constraint"] == [CONSTRAINT]
    report = tuner.tune(**CONSTRAINT_KEYWORDS)
    assert report["config"]["constraint"] == [CONSTRAINT]
    assert without_wall_times(report) == without_wall_times(expected)


def test_a_callback_gets_each_history_entry_and_false_stops_the_run(in_tmp):
    seen = []

    def callback(entry):
        seen.append(entry)
        return len(seen) < 3  # the third entry stops

    report = tuner.tune(controller="ismc", optimizer="pso", population=10, iterations=20,
                        seed=2, quiet=True, callback=callback)
    assert report["status"] == "interrupted" and report["stop_reason"] == "callback"
    assert seen == report["history"] and len(seen) == 3
    # None (a callback with no return) goes on to the end.
    full = tuner.tune(controller="ismc", optimizer="pso", population=10, iterations=5, seed=2,
                      quiet=True, callback=lambda entry: None)
    assert full["status"] == "completed" and len(full["history"]) == 6


def test_an_exception_in_the_callback_stops_the_run_and_is_raised(in_tmp):
    calls = []

    def callback(entry):
        calls.append(entry)
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        tuner.tune(controller="ismc", optimizer="pso", population=10, iterations=20, quiet=True,
                   callback=callback)
    assert len(calls) == 1


def iterations_recorded(checkpoint):
    """How many iterations a checkpoint journal records (its whole lines with best gains)."""
    if not checkpoint.exists():
        return 0
    lines = checkpoint.read_text().splitlines(keepends=True)
    return sum(1 for line in lines if line.endswith("\n") and '"best_gains"' in line)


def busy_threads(samples=50):
    """This process's threads but the caller that are runnable in most of `samples` looks at
    /proc over half a second: a thread still computing is runnable in nearly all of them."""
    me = threading.get_native_id()
    runnable = collections.Counter()
    for _ in range(samples):
        for tid in os.listdir("/proc/self/task"):
            try:
                with open(f"/proc/self/task/{tid}/stat") as f:
                    state = f.read().rsplit(")", 1)[1].split()[0]
            except OSError:
                continue  # the thread ended
            if int(tid) != me and state == "R":
                runnable[tid] += 1
        time.sleep(0.01)
    return sorted(tid for tid, n in runnable.items() if n > samples // 2)


@pytest.mark.parametrize("with_callback", [False, True])
def test_ctrl_c_stops_the_run_after_the_batch_in_flight_and_raises(with_callback, in_tmp,
                                                                   tmp_path, monkeypatch):
    # The run holds after its first iteration (the test hook TUNER_TEST_HOLD_FILE) until the
    # signal is sent, so the signal lands in a live run however fast the machine. The engine sees
    # it after the next batch: the run ends with its second iteration, of a thousand.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    hold, checkpoint = tmp_path / "hold", tmp_path / "ck.json"
    hold.write_text("the test removes this file to let the run go on\n")
    monkeypatch.setenv("TUNER_TEST_HOLD_FILE", str(hold))

    def interrupt_the_held_run():
        while iterations_recorded(checkpoint) < 1:
            time.sleep(0.001)
        os.kill(os.getpid(), signal.SIGINT)
        hold.unlink()

    helper = threading.Thread(target=interrupt_the_held_run)
    helper.start()
    seen = []
    try:
        with pytest.raises(KeyboardInterrupt):
            tuner.tune(controller="ismc", optimizer="pso", population=20, iterations=1000,
                       checkpoint=str(checkpoint), quiet=True,
                       callback=seen.append if with_callback else None)
    finally:
        hold.unlink(missing_ok=True)
        helper.join()
    assert iterations_recorded(checkpoint) == 2
    if with_callback:
        assert len(seen) == 1  # the callback is not called once the run is stopping
    # Nothing runs on once it has raised: no Python thread, and no engine thread using the CPU.
    assert threading.active_count() == 1
    assert busy_threads() == []
