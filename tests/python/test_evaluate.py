"""tuner.evaluate and tuner.Evaluator: the costs the command's evaluator computes, in parallel."""
import json
import sys
import threading
import time

import numpy as np
import pytest

import tuner
from conftest import FAULTY_PLUGINS, as_keyword, cli_report, run_cli

PROBLEM = dict(controller="ismc", scenarios=["step", "disturbance"], aggregate="max",
               cost="ise+0.01*control_effort", duration=3)
PROBLEM_OPTIONS = ["--controller", "ismc", "--scenario", "step", "--scenario", "disturbance",
                   "--aggregate", "max", "--cost", "ise+0.01*control_effort", "--duration", "3"]


def ordered_gains(report):
    """The report's best gains as a full vector in the controller's parameter order."""
    return [report["result"]["best"]["gains"][p["name"]] for p in report["parameters"]]


def box_samples(n, seed):
    """n gain vectors drawn in ismc's search box."""
    listing = tuner.plugins()
    params = next(p for p in listing["plugins"] if p["name"] == "ismc")["parameters"]
    rng = np.random.default_rng(seed)
    return rng.uniform([p["lower"] for p in params], [p["upper"] for p in params],
                       size=(n, len(params)))


def test_the_best_cost_of_a_tune_report_is_the_evaluated_cost_of_its_gains(tmp_path, in_tmp):
    report = cli_report(tmp_path, *PROBLEM_OPTIONS, "--optimizer", "pso",
                        "--max-evaluations", "120", "--seed", "6", "--fix", "phi=0.3")
    costs = tuner.evaluate([ordered_gains(report)], **PROBLEM)
    assert costs.shape == (1,) and costs[0] == report["result"]["best"]["cost"]


def test_each_cost_is_the_ise_tuner_simulate_measures_or_a_fall_ranked_by_its_time(tmp_path):
    gains = box_samples(8, seed=1)
    # One candidate at a time, as simulate runs it: the same doubles; and the lane path (the
    # default, as the command's) gives the same bits.
    costs = tuner.evaluate(gains, controller="ismc", scenarios=["step"], duration=3, lanes=False)
    lane_costs = tuner.evaluate(gains, controller="ismc", scenarios=["step"], duration=3)
    assert np.array_equal(lane_costs, costs)
    summary = tmp_path / "s.json"
    falls = []
    for row, cost in zip(gains, costs):
        status, _, err = run_cli("simulate", "--controller", "ismc", "--scenario", "step",
                                 "--duration", "3",
                                 "--gains=" + ",".join(repr(float(g)) for g in row),
                                 "--summary", str(summary), "--trajectory", str(tmp_path / "t.csv"))
        assert status == 0, err
        episode = json.loads(summary.read_text())["episode"]
        if episode["status"] == "completed":
            assert cost == episode["ise"]
        else:
            assert cost > 1e9
            falls.append((episode["end_time"], cost))
    # An earlier fall costs more.
    falls.sort()
    assert [c for _, c in falls] == sorted((c for _, c in falls), reverse=True)


def test_costs_do_not_depend_on_the_thread_count_or_on_the_other_rows():
    gains = box_samples(12, seed=2)
    one = tuner.Evaluator(**PROBLEM, threads=1)
    two = tuner.Evaluator(**PROBLEM, threads=2)
    assert one.threads == 1 and two.threads == 2
    costs = two(gains)
    assert np.array_equal(one(gains), costs)
    assert np.array_equal(two(gains[::-1]), costs[::-1])
    assert np.array_equal(two(gains[3:5]), costs[3:5])


def test_an_evaluator_takes_the_commands_defaults_and_names_its_columns():
    ev = tuner.Evaluator()
    assert ev.parameters == [p["name"] for p in next(
        p for p in tuner.plugins()["plugins"] if p["name"] == "mismc")["parameters"]]


def test_the_gil_is_released_while_a_batch_runs():
    # With a switch interval longer than the test, the interpreter never takes the GIL from a
    # running thread: this thread runs again before the worker's batch ends only if the batch
    # released it. (A batch of 60 ismc episodes lasts far longer than a thread takes to wake.)
    ev = tuner.Evaluator(controller="ismc")
    gains = box_samples(60, seed=3)
    progress = {"entered": False, "done": False}

    def batch():
        progress["entered"] = True
        ev(gains)
        progress["done"] = True

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        worker = threading.Thread(target=batch)
        worker.start()
        while not progress["entered"]:
            time.sleep(0)  # lets the worker take the GIL
        ran_during_the_batch = not progress["done"]
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    assert progress["done"]
    assert ran_during_the_batch, "this thread did not run until the batch had ended"


def test_a_failed_episode_costs_what_the_command_gives_it(tmp_path, in_tmp):
    # The faulty test controller throws from t = 0.5 s for mode 1.5 (tests/faults).
    report = cli_report(tmp_path, "--plugin-dir", FAULTY_PLUGINS, "--controller", "faulty",
                        "--optimizer", "pso", "--population", "4", "--iterations", "1",
                        "--duration", "1", "--set", "Vmax=12", "--bounds", "mode=1:2",
                        status=3)  # mode in [1, 2) always throws: every episode fails, exit 3
    costs = tuner.evaluate([[1.5], [0.5]], controller="faulty", plugin_dirs=[FAULTY_PLUGINS],
                           duration=1, set={"Vmax": 12})
    assert report["status"] == "failed"
    assert costs[0] == report["result"]["best"]["cost"] == 1e10
    assert costs[1] < 1e9


@pytest.mark.parametrize("gains, message", [
    (np.zeros((2, 3)), "gains: expected 9 columns, the controller's parameters in order "
                       "(lambda_x, lambda_theta, k_x, k_theta, l1_x, l2_x, l1_theta, l2_theta, "
                       "phi), got 3"),
    (np.zeros(9), "gains: expected an array of shape (n, 9), got 1 dimension(s)"),
    ([[0.0] * 9, [0.0] * 8 + [float("nan")]], "gains[1]: phi = nan is not a finite number"),
])
def test_bad_gains_raise_value_error(gains, message):
    with pytest.raises(ValueError) as raised:
        tuner.evaluate(gains, controller="ismc")
    assert str(raised.value) == message


def test_no_rows_give_no_costs():
    assert tuner.evaluate(np.zeros((0, 9)), controller="ismc").shape == (0,)


def test_bad_problem_keywords_raise_the_commands_errors():
    status, _, err = run_cli("--cost", "nope")
    with pytest.raises(ValueError) as raised:
        tuner.Evaluator(cost="nope")
    assert status == 2 and str(raised.value) == as_keyword(err.strip().splitlines()[-1][len("tuner: "):])


def test_the_engines_own_timing_of_a_batch_checks_it_as_the_evaluator_does():
    # bench/peers/python_evaluator.py compares the Evaluator with this on the same batch.
    evaluator = tuner.Evaluator(controller="state-feedback", duration=0.2, threads=1)
    gains = [[-10.0, -20.0, -90.0, -15.0]] * 3
    seconds = evaluator._evaluation.engine_seconds(np.asarray(gains), 2)
    assert 0.0 < seconds < 10.0
    with pytest.raises(ValueError, match="expected 4 columns"):
        evaluator._evaluation.engine_seconds(np.zeros((2, 3)), 1)
