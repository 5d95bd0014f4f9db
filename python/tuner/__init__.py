"""tuner in Python: tune, simulate and evaluate controllers in this process (docs/python.md).

Each function calls the engine the tuner command calls, with no command line between: its
keywords are the command's options (``max_evaluations=600`` is ``--max-evaluations 600``,
``scenarios=[...]`` is ``--scenario`` once per item), read from the same option table, so the
defaults and the validation are the command's. A keyword left at None is an option not given:
the command's default applies (or the value of a ``config`` file).

Errors: bad input raises ValueError and a run-time failure RuntimeError, each with the engine's
one-line message without the command's ``tuner: `` prefix; a value a keyword gave is named by the
keyword, as in ``keyword seed: 'x' is not a whole number`` (the command says ``--seed``). A
keyword value that has no text form (a dict where a number goes) raises TypeError.
"""
from __future__ import annotations

import json
import numbers
import os
import signal
import threading
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any, Optional, Union

from . import _engine

__version__: str = _engine.__version__

# NumPy is imported by the functions that return arrays, not here: tune() and plugins() work in
# an interpreter without it (a pyenv python3 of the same version, say).

__all__ = ["tune", "simulate", "evaluate", "Evaluator", "plugins", "__version__"]

# What a keyword takes: a number or a string in the command's form; a list option one or many;
# a NAME=VALUE option a mapping or such strings.
Scalar = Union[str, int, float]
Items = Union[Scalar, Iterable[Scalar]]
Assignments = Union[Mapping[str, Any], Iterable[str]]
Report = dict[str, Any]


def _text(value: Any, keyword: str) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        raise TypeError(f"{keyword}: expected a number or a string, not a bool")
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))  # the shortest text that reads back as the same double
    raise TypeError(f"{keyword}: expected a number or a string, not {type(value).__name__}")


def _items(value: Any, keyword: str) -> list[str]:
    """A list option's items: one string or number, or an iterable of them."""
    if isinstance(value, (str, numbers.Number)):
        return [_text(value, keyword)]
    if not isinstance(value, Iterable):
        raise TypeError(f"{keyword}: expected a list, not {type(value).__name__}")
    return [_text(v, keyword) for v in value]


def _assignments(value: Any, keyword: str, range_pairs: bool = False) -> list[str]:
    """NAME=VALUE items from a mapping ({"M": 10}), or items already in that form."""
    if not isinstance(value, Mapping):
        return _items(value, keyword)
    out = []
    for name, v in value.items():
        where = f"{keyword}[{name!r}]"
        if range_pairs and not isinstance(v, (str, numbers.Number)):
            pair = list(v) if isinstance(v, Iterable) else []
            if len(pair) != 2:
                raise ValueError(f"{where}: bounds must be (lower, upper), not {v!r}")
            out.append(f"{name}={_text(pair[0], where)}:{_text(pair[1], where)}")
        else:
            out.append(f"{name}={_text(v, where)}")
    return out


def _rows(value: Any, keyword: str) -> list[str]:
    """Starting candidates: each one a string ("V1,V2,..." or "NAME=V,...") or a sequence of
    numbers (every tuned gain, in order); one sequence of numbers is one candidate."""
    if isinstance(value, str):
        return [value]
    rows = list(value) if isinstance(value, Iterable) else [value]
    if rows and all(isinstance(v, numbers.Number) for v in rows):
        rows = [rows]
    return [r if isinstance(r, str) else ",".join(_items(r, keyword)) for r in rows]


# Options whose two values a bool gives (True is the first).
_SWITCHES = {"lanes": ("on", "off"), "mpi_root_evaluates": ("true", "false")}
# Keywords whose option is not the keyword with '-' for '_'.
_OPTION_NAMES = {"scenarios": "scenario", "constraints": "constraint", "plugin_dirs": "plugin-dir"}
# NAME=VALUE list options, and those of them whose value may be a (lower, upper) pair.
_ASSIGNMENTS = ("fix", "opt", "set", "scale")
_RANGES = ("bounds", "vary")
# Each command's options and their kinds (scalar, list, flag), from the engine's option table.
_KINDS = {command: dict(_engine.options(command)) for command in ("tune", "simulate", "plugins")}


def _given(command: str, options: Mapping[str, Any]) -> str:
    """The keywords given (None: not given) as the engine's given values: JSON text of
    [option, keyword, value], each value a text, a list of texts or a flag's bool."""
    given = []
    for keyword, value in options.items():
        if value is None:
            continue
        option = _OPTION_NAMES.get(keyword, keyword.replace("_", "-"))
        kind = _KINDS[command][option]
        if kind == "flag":  # False: not given, as a command line without it
            if value:
                given.append([option, keyword, True])
            continue
        if keyword in _SWITCHES and isinstance(value, bool):
            value = _SWITCHES[keyword][0 if value else 1]
        if keyword == "initial":
            item = _rows(value, keyword)
        elif option in _RANGES:
            item = _assignments(value, keyword, range_pairs=True)
        elif option in _ASSIGNMENTS:
            item = _assignments(value, keyword)
        elif kind == "list":
            item = _items(value, keyword)
        else:
            item = _text(value, keyword)
        given.append([option, keyword, item])
    return json.dumps(given)


def _config(options: dict[str, Any]) -> str:
    """Takes config out of the keywords: a file path stays the config option; a mapping is
    returned as JSON text, loaded by the engine as a config file's object (keywords win)."""
    config = options.get("config")
    if config is None or isinstance(config, (str, os.PathLike)):
        if config is not None:
            options["config"] = os.fspath(config)
        return ""
    if not isinstance(config, Mapping):
        raise TypeError(f"config: expected a dict or a file path, not {type(config).__name__}")
    del options["config"]
    try:
        return json.dumps(dict(config), allow_nan=False)
    except (TypeError, ValueError) as e:
        raise TypeError(f"config: not JSON ({e})") from None


def tune(controller: Optional[str] = None, optimizer: Optional[str] = None,
         scenarios: Optional[Items] = None, *, plant: Optional[str] = None,
         plant_card: Optional[str] = None,
         cost: Optional[str] = None, aggregate: Optional[str] = None,
         constraints: Optional[Items] = None, iterations: Optional[int] = None,
         population: Optional[int] = None, max_evaluations: Optional[int] = None,
         target_cost: Optional[float] = None, time_limit: Optional[float] = None,
         seed: Optional[int] = None, threads: Optional[int] = None,
         evaluator: Optional[str] = None, worker_timeout: Optional[float] = None,
         mpi_root_evaluates: Optional[Union[bool, str]] = None,
         on_worker_loss: Optional[str] = None,
         lanes: Optional[Union[bool, str]] = None,
         bounds: Optional[Assignments] = None, fix: Optional[Assignments] = None,
         scale: Optional[Assignments] = None,
         opt: Optional[Assignments] = None, set: Optional[Assignments] = None,
         duration: Optional[float] = None, dt: Optional[float] = None,
         theta0: Optional[float] = None, no_warm_start: Optional[bool] = None,
         initial: Optional[Any] = None, initial_from: Optional[str] = None,
         config: Optional[Union[str, "os.PathLike[str]", Mapping[str, Any]]] = None,
         checkpoint: Optional[str] = None, resume: Optional[str] = None,
         report: Optional[str] = None, quiet: Optional[bool] = None,
         verify_horizon: Optional[float] = None, require_verified: Optional[bool] = None,
         vary: Optional[Assignments] = None, vary_samples: Optional[int] = None,
         vary_corners: Optional[bool] = None, samples: Optional[Union[int, str]] = None,
         plugin_dirs: Optional[Items] = None,
         callback: Optional[Callable[[dict[str, Any]], Any]] = None,
         numpy: bool = True) -> Report:
    """Tune a controller's gains with an optimizer; return the report as a dict.

    The dict equals the JSON report ``tuner`` writes for the same options (docs/report.md), but
    no file is written unless ``report`` names one, and nothing is printed on stdout.
    The command's defaults apply to a keyword left at None: controller "mismc", optimizer
    "mcs", scenarios ["step"], plant "twsb", cost "ise", aggregate "mean", seed 1, threads all
    cores, iterations and population the optimizer's own.

    controller, optimizer, plant: plugin names (``tuner.plugins()`` lists them).
    scenarios: built-in names ("step", "sine", "disturbance") or scenario files (.json).
    cost: "ise", "iae", "itae" or a weighted sum such as "ise+0.01*control_effort".
    aggregate: "mean", "max" or "cvar:FRACTION" over the scenarios (and --vary sets).
    constraints: expressions, each passed as ``--constraint EXPR``.
    iterations, population, max_evaluations, target_cost, time_limit (s), seed, threads: as the
      command's options of the same names.
    bounds: {name: (lower, upper)}, the search box of controller parameters.
    fix: {name: value}, parameters held out of the search.
    opt: {name: value}, optimizer options.
    set: {key: value}, plant, scenario or controller-model ("model.M") values; duration, dt and
      theta0 are shorthands for three of them.
    config: a dict with the command's option names as keys, or a JSON file (a config file or a
      tune report, as ``--config``); keywords win over it.
    Every other long option of the command is a keyword of the same name with '_' for '-'
    (``no_warm_start=True``, ``initial=[[...], "k_x=-30"]``, ``initial_from="r.json"``,
    ``samples="all"``, ``lanes=False``, ``scale={"phi": "linear"}``, ``vary={"M": (1, 2)}``,
    ``vary_samples``, ``vary_corners``, ``verify_horizon``, ``require_verified``, ``plant_card``,
    ``evaluator``, ``worker_timeout``, ``mpi_root_evaluates``, ``on_worker_loss``):
    tests/python/test_keywords.py
    checks that the two lists are the same.
    checkpoint, resume: files, as ``--checkpoint`` and ``--resume``.
    report: also write the report to this file.  quiet: no progress line on a terminal.
    plugin_dirs: folders searched for plugins before the installed ones.
    callback: called after every iteration with that iteration's history entry (a dict, as in
      the report's "history"); a return value that is false but not None (False) stops the run
      after that iteration: status "interrupted", stop_reason "callback". An exception it raises
      stops the run the same way and is raised again.

    numpy: with True (the default), each column of result.trajectory is a NumPy float array,
      NaN where the JSON report has null (the voltage of a fallen episode's last sample), as
      simulate() gives it; with False, the JSON report's lists as they are.

    Ctrl-C (KeyboardInterrupt) stops the run at the end of the batch in flight and is raised
    once the engine has stopped; also in a process started with SIGINT ignored (a shell's
    background job), as the command does. Raises ValueError for bad input, RuntimeError for a
    failure.
    """
    options = dict(locals())
    callback = options.pop("callback")
    as_arrays = options.pop("numpy")
    config_text = _config(options)
    with _interruptible():
        result = _engine.tune(_given("tune", options), callback, config_text)
    return _with_arrays(result) if as_arrays else result


class _interruptible:
    """SIGINT raises KeyboardInterrupt while this lives, also in a process that was started with
    SIGINT ignored (a shell starts background jobs so, and Python then installs no handler):
    the command stops on SIGINT in that case too. Only in the main thread, where Python runs
    signal handlers."""

    def __enter__(self) -> None:
        self._saved = None
        if threading.current_thread() is threading.main_thread() and \
                signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
            self._saved = signal.signal(signal.SIGINT, signal.default_int_handler)

    def __exit__(self, *exc: object) -> None:
        if self._saved is not None:
            signal.signal(signal.SIGINT, self._saved)


def _with_arrays(report: Report) -> Report:
    """The report with each trajectory column a float array, null as NaN."""
    import numpy as np

    for columns in report.get("result", {}).get("trajectory", {}).values():
        for name, values in columns.items():
            columns[name] = np.array([np.nan if v is None else v for v in values], dtype=float)
    return report


def simulate(controller: Optional[str] = None, gains: Optional[Sequence[float]] = None,
             scenario: Optional[str] = None, *, plant: Optional[str] = None,
             set: Optional[Assignments] = None, duration: Optional[float] = None,
             dt: Optional[float] = None, theta0: Optional[float] = None,
             plugin_dirs: Optional[Items] = None,
             from_report: Optional[str] = None) -> dict[str, Any]:
    """Simulate one closed-loop episode; return its summary and time response.

    As ``tuner simulate``, whose defaults apply to a keyword left at None: controller "lqr",
    scenario "step", plant "twsb", gains the controller's defaults.
    gains: the controller's parameters in order (``tuner.plugins()`` lists them).
    scenario: one built-in name or scenario file. set, duration, dt, theta0, plugin_dirs: as
    for ``tune``. from_report: a tune report's path: its best gains with its plant, controller,
    settings and scenario (``scenario`` picks one of the report's), as ``--from-report``.

    Returns a dict equal to the summary JSON the command writes (its "episode" holds the
    metrics), plus "trajectory": {column: numpy array}, the columns of the command's CSV (t, x,
    x_dot, theta, theta_dot, u, x_ref, e_x, x_ref_dot, disturbance for twsb: the plant's states by name). An episode that fails (a plugin
    error, a non-finite voltage) raises RuntimeError, as the command exits 3.
    """
    if gains is not None:
        import numpy as np

        gains = ",".join(_text(float(g), "gains") for g in np.asarray(gains, dtype=float).ravel())
    return _engine.simulate(_given("simulate", dict(
        controller=controller, gains=gains, scenario=scenario, plant=plant, set=set,
        duration=duration, dt=dt, theta0=theta0, plugin_dirs=plugin_dirs,
        from_report=from_report)))


class Evaluator:
    """The costs of batches of gain vectors for one problem, built once and evaluated many times.

    Takes the problem keywords of ``tune`` (controller, scenarios, plant, cost, aggregate,
    constraints, set, duration, dt, theta0, threads, lanes, config, plugin_dirs) with its
    defaults and validation. Calling it with an array of shape (n, d) returns n costs, computed
    as ``tune``'s evaluator computes them: in parallel on the engine's oneTBB pool, with the GIL
    released, in lane groups where the plant and the controller offer lanes (``lanes=False``:
    one candidate at a time, as ``--lanes off``).
    A row is a full parameter vector in the controller's parameter order (``parameters``), as
    ``tuner simulate --gains`` takes it; no box applies (a gain outside the search box is
    simulated as given). Costs do not depend on the thread count.
    """

    def __init__(self, controller: Optional[str] = None, scenarios: Optional[Items] = None, *,
                 plant: Optional[str] = None, cost: Optional[str] = None,
                 aggregate: Optional[str] = None, constraints: Optional[Items] = None,
                 set: Optional[Assignments] = None, duration: Optional[float] = None,
                 dt: Optional[float] = None, theta0: Optional[float] = None,
                 threads: Optional[int] = None, lanes: Optional[Union[bool, str]] = None,
                 config: Optional[Union[str, "os.PathLike[str]", Mapping[str, Any]]] = None,
                 plugin_dirs: Optional[Items] = None) -> None:
        options = dict(locals())
        del options["self"]
        config_text = _config(options)
        self._evaluation = _engine.Evaluation(_given("tune", options), config_text)

    @property
    def parameters(self) -> list[str]:
        """The controller's parameter names: the columns of a gains array."""
        return self._evaluation.parameters

    @property
    def bounds(self) -> list[tuple[float, float]]:
        """The controller's default search box: [(lower, upper)] per parameter, in order."""
        return self._evaluation.bounds

    @property
    def threads(self) -> int:
        """The evaluator's worker threads."""
        return self._evaluation.threads

    def __call__(self, gains: Any) -> Any:
        """gains: array-like of shape (n, d); returns a numpy array of n costs."""
        import numpy as np

        return self._evaluation.costs(np.asarray(gains, dtype=float))


def evaluate(gains: Any, controller: Optional[str] = None, scenarios: Optional[Items] = None,
             **problem: Any) -> Any:
    """The costs of gain vectors: ``Evaluator(controller, scenarios, **problem)(gains)``.

    gains: array-like of shape (n, d), one full parameter vector of the controller per row.
    Returns a numpy array of n costs. Building the problem loads the plugins; to evaluate many
    batches of one problem, build an Evaluator once.
    """
    return Evaluator(controller, scenarios, **problem)(gains)


def plugins(plugin_dirs: Optional[Items] = None) -> dict[str, Any]:
    """The plugins the engine finds, with their parameters: ``tuner plugins --json`` as a dict.

    plugin_dirs: folders searched before the installed plugins (each entry of "plugins" says
    its kind, name, version, path and parameters; "warnings" lists files that were skipped).
    """
    return _engine.plugins(_given("plugins", dict(plugin_dirs=plugin_dirs)))
