"""tuner.tune against the tuner command: the same report, defaults, messages; callbacks and Ctrl-C."""
import json
import os
import signal
import threading
import time

import pytest

import tuner
from conftest import cli_error, cli_report, run_cli, without_wall_times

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
    assert str(raised.value) == message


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
    # Whatever the command answers to --constraint (a refusal while it has no such option), the
    # keyword gets the same answer.
    status, _, err = run_cli(*CONSTRAINT_OPTIONS, "--report", str(tmp_path / "r.json"))
    if status == 0:
        expected = json.loads((tmp_path / "r.json").read_text())
        assert without_wall_times(tuner.tune(**CONSTRAINT_KEYWORDS)) == without_wall_times(expected)
    else:
        with pytest.raises(ValueError) as raised:
            tuner.tune(**CONSTRAINT_KEYWORDS)
        assert str(raised.value) == err.strip().splitlines()[-1][len("tuner: "):]


def test_constraints_give_the_commands_report(tmp_path, in_tmp):
    if "--constraint" not in run_cli("--help")[1]:
        pytest.skip("the tuner command has no --constraint option yet (another issue adds it)")
    status, _, err = run_cli(*CONSTRAINT_OPTIONS, "--report", str(tmp_path / "r.json"))
    assert status == 0, f"the command refused {CONSTRAINT!r}: {err}"
    expected = json.loads((tmp_path / "r.json").read_text())
    assert without_wall_times(tuner.tune(**CONSTRAINT_KEYWORDS)) == without_wall_times(expected)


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


@pytest.mark.parametrize("with_callback", [False, True])
def test_ctrl_c_stops_the_run_after_the_batch_in_flight_and_raises(with_callback, in_tmp):
    # Without a callback, only the engine's check between batches sees the signal; with one,
    # Python code runs after every iteration and may see it first.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    seen = []
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # About a minute of work if nothing stopped it.
        tuner.tune(controller="ismc", optimizer="pso", population=20, iterations=1000,
                   quiet=True, callback=seen.append if with_callback else None)
    stopped_after = time.monotonic() - started
    timer.join()
    assert 0.5 <= stopped_after < 10
    assert len(seen) < 1000
    # Nothing runs on once it has raised: no Python thread, and no engine thread using the CPU.
    assert threading.active_count() == 1
    cpu = time.process_time()
    time.sleep(0.5)
    assert time.process_time() - cpu < 0.1
