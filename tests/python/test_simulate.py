"""tuner.simulate and tuner.plugins against `tuner simulate` and `tuner plugins --json`."""
import csv
import json

import numpy as np
import pytest

import tuner
from conftest import FAULTY_PLUGINS, as_keyword, cli_error, run_cli


def test_the_summary_and_the_time_response_equal_the_commands_files(tmp_path, in_tmp):
    params = next(p for p in tuner.plugins()["plugins"] if p["name"] == "state-feedback")
    gains = [1.1 * p["default"] for p in params["parameters"]]
    result = tuner.simulate(controller="state-feedback", gains=gains, scenario="sine",
                            set={"M": 1.2}, duration=2)
    assert result["episode"]["status"] == "completed"
    status, _, err = run_cli("simulate", "--controller", "state-feedback",
                             "--gains=" + ",".join(repr(g) for g in gains),
                             "--scenario", "sine", "--set", "M=1.2", "--duration", "2",
                             "--summary", str(tmp_path / "s.json"),
                             "--trajectory", str(tmp_path / "t.csv"))
    assert status == 0, err
    trajectory = result.pop("trajectory")
    written = json.loads((tmp_path / "s.json").read_text())
    assert written.pop("trajectory_csv") == "t.csv"  # the file beside it; in memory there is none
    assert result == written
    with open(tmp_path / "t.csv") as f:
        rows = list(csv.reader(f))
    assert list(trajectory) == rows[0]
    for j, name in enumerate(rows[0]):
        column = trajectory[name]
        assert isinstance(column, np.ndarray) and column.dtype == np.float64
        assert np.array_equal(column, [float(r[j]) for r in rows[1:]], equal_nan=True)
    assert sorted(in_tmp.iterdir()) == sorted([tmp_path / "s.json", tmp_path / "t.csv"])


def test_from_report_is_the_reports_episode(tmp_path):
    report_path = tmp_path / "r.json"
    status, _, err = run_cli("--controller", "lqr", "--optimizer", "random", "--population", "4",
                             "--iterations", "1", "--scenario", "step", "--scenario", "sine",
                             "--set", "M=2", "--quiet", "--report", str(report_path))
    assert status == 0, err
    report = json.loads(report_path.read_text())
    result = tuner.simulate(from_report=str(report_path), scenario="sine")
    assert result["episode"] == report["result"]["metrics"]["sine"]
    assert result["plant_values"] == report["plant_values"]["sine"]
    assert result["from_report"] == {"report": str(report_path), "scenario": "sine"}


def test_defaults_are_the_commands():
    result = tuner.simulate()
    assert result["controller"] == "lqr" and result["scenario"]["name"] == "step"


def test_bad_gains_raise_value_error_with_the_commands_message():
    status, message = cli_error("simulate", "--controller", "ismc", "--gains=1,2")
    with pytest.raises(ValueError) as raised:
        tuner.simulate(controller="ismc", gains=[1, 2])
    assert status == 2 and str(raised.value) == as_keyword(message)


def test_several_bad_keywords_raise_one_value_error_naming_each(in_tmp):
    # One line per bad keyword, in the command's order (a report's own keys first), each the
    # command's own message for that option given alone (the command stops at the first).
    alone = [cli_error("simulate", "--from-report", "r.json", "--plant", "twsb"),
             cli_error("simulate", "--duration", "long"),
             cli_error("simulate", "--theta0", "tilt")]
    assert all(status == 2 for status, _ in alone)
    with pytest.raises(ValueError) as raised:
        tuner.simulate(theta0="tilt", duration="long", plant="twsb", from_report="r.json")
    assert str(raised.value).split("\n") == [as_keyword(message) for _, message in alone]
    # One bad keyword alone is the command's one line.
    with pytest.raises(ValueError) as raised:
        tuner.simulate(duration="long")
    assert str(raised.value) == as_keyword(alone[1][1])


def test_a_failed_episode_raises_runtime_error_with_the_commands_message(in_tmp):
    status, message = cli_error("simulate", "--plugin-dir", FAULTY_PLUGINS, "--controller",
                                "faulty", "--gains=1.5", "--duration", "1")
    with pytest.raises(RuntimeError) as raised:
        tuner.simulate(plugin_dirs=[FAULTY_PLUGINS], controller="faulty", gains=[1.5], duration=1)
    assert status == 3 and str(raised.value) == message
    assert "faulty: mode 1.5 throws" in message


def test_plugins_equal_the_commands_json_listing():
    status, out, _ = run_cli("plugins", "--json")
    assert status == 0 and tuner.plugins() == json.loads(out)
    status, out, _ = run_cli("plugins", "--json", "--plugin-dir", FAULTY_PLUGINS)
    listing = tuner.plugins(plugin_dirs=[FAULTY_PLUGINS])
    assert listing == json.loads(out) and "faulty" in [p["name"] for p in listing["plugins"]]


def test_functions_have_docstrings():
    for f in (tuner.tune, tuner.simulate, tuner.evaluate, tuner.Evaluator, tuner.plugins):
        assert f.__doc__ and len(f.__doc__) > 100, f
