"""tuner in Python: tune, simulate and evaluate controllers in this process (docs/python.md).

Each function runs the tuner command's own code: its keywords become the command's options
(``max_evaluations=600`` is ``--max-evaluations 600``, ``scenarios=[...]`` is ``--scenario`` once
per item), so the defaults and the validation are the command's. A keyword left at None is an
option not given: the command's default applies (or the value of a ``config`` file).

Errors: bad input raises ValueError and a run-time failure RuntimeError, each with the command's
one-line message without its ``tuner: `` prefix (messages name the command's options, as in
``--seed: 'x' is not a whole number``). A keyword value that has no text form (a dict where a
number goes) raises TypeError.
"""
import numbers
from collections.abc import Iterable, Mapping

from . import _engine

# NumPy is imported by the functions that return arrays, not here: tune() and plugins() work in
# an interpreter without it (a pyenv python3 of the same version, say).

__all__ = ["tune", "simulate", "evaluate", "Evaluator", "plugins"]


def _text(value, keyword):
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        raise TypeError(f"{keyword}: expected a number or a string, not a bool")
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))  # the shortest text that reads back as the same double
    raise TypeError(f"{keyword}: expected a number or a string, not {type(value).__name__}")


def _items(value, keyword):
    """A list option's items: one string or number, or an iterable of them."""
    if isinstance(value, (str, numbers.Number)):
        return [_text(value, keyword)]
    if not isinstance(value, Iterable):
        raise TypeError(f"{keyword}: expected a list, not {type(value).__name__}")
    return [_text(v, keyword) for v in value]


def _assignments(value, keyword, range_pairs=False):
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


def _arguments(options, lists=(), assignments=(), ranges=(), flags=()):
    """The command's arguments for the keywords given (None: not given), as --name=value so a
    value that starts with '-' stays a value."""
    args = []
    for keyword, value in options.items():
        if value is None:
            continue
        option = "--" + _OPTION_NAMES.get(keyword, keyword.replace("_", "-"))
        if keyword in flags:
            if value:
                args.append(option)
            continue
        if keyword in ranges:
            items = _assignments(value, keyword, range_pairs=True)
        elif keyword in assignments:
            items = _assignments(value, keyword)
        elif keyword in lists:
            items = _items(value, keyword)
        else:
            items = [_text(value, keyword)]
        args += [f"{option}={item}" for item in items]
    return args


# Keywords whose option is not the keyword with '-' for '_'.
_OPTION_NAMES = {"scenarios": "scenario", "constraints": "constraint", "plugin_dirs": "plugin-dir"}
_PROBLEM_LISTS = ("scenarios", "constraints", "plugin_dirs")


def tune(controller=None, optimizer=None, scenarios=None, *, plant=None, cost=None,
         aggregate=None, constraints=None, iterations=None, population=None,
         max_evaluations=None, target_cost=None, time_limit=None, seed=None, threads=None,
         bounds=None, fix=None, opt=None, set=None, duration=None, dt=None, theta0=None,
         config=None, checkpoint=None, resume=None, report=None, quiet=None, plugin_dirs=None,
         callback=None):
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
    config: a JSON file with the command's option names as keys; keywords win over it.
    checkpoint, resume: files, as ``--checkpoint`` and ``--resume``.
    report: also write the report to this file.  quiet: no progress line on a terminal.
    plugin_dirs: folders searched for plugins before the installed ones.
    callback: called after every iteration with that iteration's history entry (a dict, as in
      the report's "history"); a return value that is false but not None (False) stops the run
      after that iteration: status "interrupted", stop_reason "callback". An exception it raises
      stops the run the same way and is raised again.

    Ctrl-C (KeyboardInterrupt) stops the run at the end of the batch in flight and is raised
    once the engine has stopped. Raises ValueError for bad input, RuntimeError for a failure.
    """
    options = dict(locals())
    callback = options.pop("callback")
    args = _arguments(options, lists=_PROBLEM_LISTS, assignments=("fix", "opt", "set"),
                      ranges=("bounds",), flags=("quiet",))
    return _engine.tune(args, callback)


def simulate(controller=None, gains=None, scenario=None, *, plant=None, set=None, duration=None,
             dt=None, theta0=None, plugin_dirs=None, from_report=None):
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
    args = _arguments(dict(controller=controller, gains=gains, scenario=scenario, plant=plant,
                           set=set, duration=duration, dt=dt, theta0=theta0,
                           plugin_dirs=plugin_dirs, from_report=from_report),
                      lists=("plugin_dirs",), assignments=("set",))
    return _engine.simulate(args)


class Evaluator:
    """The costs of batches of gain vectors for one problem, built once and evaluated many times.

    Takes the problem keywords of ``tune`` (controller, scenarios, plant, cost, aggregate,
    constraints, set, duration, dt, theta0, threads, config, plugin_dirs) with its defaults and
    validation. Calling it with an array of shape (n, d) returns n costs, computed as ``tune``'s
    evaluator computes them: in parallel on the engine's oneTBB pool, with the GIL released.
    A row is a full parameter vector in the controller's parameter order (``parameters``), as
    ``tuner simulate --gains`` takes it; no box applies (a gain outside the search box is
    simulated as given). Costs do not depend on the thread count.
    """

    def __init__(self, controller=None, scenarios=None, *, plant=None, cost=None, aggregate=None,
                 constraints=None, set=None, duration=None, dt=None, theta0=None, threads=None,
                 config=None, plugin_dirs=None):
        options = dict(locals())
        del options["self"]
        args = _arguments(options, lists=_PROBLEM_LISTS, assignments=("set",))
        self._evaluation = _engine.Evaluation(args)

    @property
    def parameters(self):
        """The controller's parameter names: the columns of a gains array."""
        return self._evaluation.parameters

    @property
    def bounds(self):
        """The controller's default search box: [(lower, upper)] per parameter, in order."""
        return self._evaluation.bounds

    @property
    def threads(self):
        """The evaluator's worker threads."""
        return self._evaluation.threads

    def __call__(self, gains):
        """gains: array-like of shape (n, d); returns a numpy array of n costs."""
        import numpy as np

        return self._evaluation.costs(np.asarray(gains, dtype=float))


def evaluate(gains, controller=None, scenarios=None, **problem):
    """The costs of gain vectors: ``Evaluator(controller, scenarios, **problem)(gains)``.

    gains: array-like of shape (n, d), one full parameter vector of the controller per row.
    Returns a numpy array of n costs. Building the problem loads the plugins; to evaluate many
    batches of one problem, build an Evaluator once.
    """
    return Evaluator(controller, scenarios, **problem)(gains)


def plugins(plugin_dirs=None):
    """The plugins the engine finds, with their parameters: ``tuner plugins --json`` as a dict.

    plugin_dirs: folders searched before the installed plugins (each entry of "plugins" says
    its kind, name, version, path and parameters; "warnings" lists files that were skipped).
    """
    return _engine.plugins(_arguments(dict(plugin_dirs=plugin_dirs), lists=("plugin_dirs",)))
