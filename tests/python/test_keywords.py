"""tune()'s keywords are the tune command's long options (issue 27): the test reads the options
from `tuner --help` (the option table the command is built from) and fails on any difference,
then runs the keywords the module once lacked and config= as a dict against the command."""
import inspect
import json
import re

import pytest

import tuner
from conftest import cli_report, run_cli, without_wall_times

# Keywords that are no option of the command, and options that are no keyword.
NOT_OPTIONS = {"callback", "numpy"}
NOT_KEYWORDS = {"help", "version"}
# Keywords named for their list (one --scenario per item).
RENAMED = {"scenarios": "scenario", "constraints": "constraint", "plugin_dirs": "plugin-dir"}


def command_options():
    status, out, _ = run_cli("--help")
    assert status == 0
    return set(re.findall(r"^\s+(?:-\w, )?--([a-z0-9-]+)", out, re.M)) - NOT_KEYWORDS


def keyword_options():
    names = set(inspect.signature(tuner.tune).parameters) - NOT_OPTIONS
    return {RENAMED.get(n, n.replace("_", "-")) for n in names}


def test_every_long_option_of_the_command_is_a_keyword_and_no_more():
    options = command_options()
    assert len(options) > 30  # the help was read, not an empty page
    keywords = keyword_options()
    assert options - keywords == set(), "options without a keyword"
    assert keywords - options == set(), "keywords the command has no option for"


def test_the_keywords_are_the_engines_option_table():
    # The table the command's --help is declared from is the one the module hands values to.
    table = {name for name, _ in tuner._engine.options("tune")}
    assert keyword_options() == table - {"help", "version"}
    kinds = dict(tuner._engine.options("tune"))
    assert kinds["quiet"] == "flag" and kinds["scenario"] == "list" and kinds["seed"] == "scalar"
    simulate = {RENAMED.get(n, n.replace("_", "-")) for n in inspect.signature(tuner.simulate).parameters}
    assert simulate <= {name for name, _ in tuner._engine.options("simulate")}


QUICK = dict(controller="state-feedback", optimizer="pso", population=4, iterations=2,
             duration=0.5, seed=3)
QUICK_OPTIONS = ["--controller", "state-feedback", "--optimizer", "pso", "--population", "4",
                 "--iterations", "2", "--duration", "0.5", "--seed", "3"]


@pytest.mark.parametrize("keywords, options", [
    (dict(no_warm_start=True), ["--no-warm-start"]),
    (dict(samples=7), ["--samples", "7"]),
    (dict(samples="all"), ["--samples", "all"]),
    (dict(lanes=False), ["--lanes", "off"]),
    (dict(initial=[-30, -40, -250, -30]), ["--initial", "-30,-40,-250,-30"]),
    (dict(initial=["k_x=-20", [-30, -40, -250, -30]]),
     ["--initial", "k_x=-20", "--initial", "-30,-40,-250,-30"]),
    (dict(scale={"k_x": "linear"}), ["--scale", "k_x=linear"]),
    (dict(vary={"Mp": (5, 7)}, vary_samples=2, vary_corners=True),
     ["--vary", "Mp=5:7", "--vary-samples", "2", "--vary-corners"]),
    (dict(verify_horizon=1), ["--verify-horizon", "1"]),
])
def test_the_new_keywords_give_the_commands_report(keywords, options, tmp_path, in_tmp):
    report = tuner.tune(**QUICK, **keywords, quiet=True, numpy=False)
    expected = cli_report(tmp_path, *QUICK_OPTIONS, *options)
    assert report["config"] == expected["config"]
    assert report["result"] == expected["result"]


def test_initial_from_a_report(tmp_path, in_tmp):
    first = cli_report(tmp_path, *QUICK_OPTIONS)
    path = tmp_path / "first.json"
    path.write_text(json.dumps(first))
    report = tuner.tune(**QUICK, initial_from=str(path), quiet=True, numpy=False)
    assert len(report["config"]["initial"]) == 1
    best = first["result"]["best"]["gains"]
    row = [float(v) for v in report["config"]["initial"][0].split(",")]
    assert row == [best[k] for k in ("k_x", "k_x_dot", "k_theta", "k_theta_dot")]


def test_config_as_a_dict_is_a_config_file_and_keywords_win(tmp_path, in_tmp):
    config = dict(QUICK, samples=5, lanes="off")
    file = tmp_path / "c.json"
    file.write_text(json.dumps(config))
    from_dict = tuner.tune(config=config, seed=8, quiet=True, numpy=False)
    from_file = tuner.tune(config=str(file), seed=8, quiet=True, numpy=False)
    expected = cli_report(tmp_path, "--config", str(file), "--seed", "8")
    for report in (from_dict, from_file):
        assert report["config"] == expected["config"]
        assert report["result"] == expected["result"]
    assert from_dict["config"]["seed"] == 8 and from_dict["config"]["samples"] == "5"


def test_a_bad_config_dict_names_its_key():
    with pytest.raises(ValueError, match=r"^config=\{\.\.\.\}: unknown key 'colour'"):
        tuner.tune(config={"colour": "red"})
    with pytest.raises(ValueError, match=r"^config=\{\.\.\.\}: seed"):
        tuner.tune(config={"seed": "x"})
    with pytest.raises(TypeError, match="config"):
        tuner.tune(config=3)
