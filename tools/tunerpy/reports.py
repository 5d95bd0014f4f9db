"""Reading tuner's JSON reports (docs/report.md) and simulate's CSV time responses."""
import csv
import json
import math

# The cost tuner gives a fall (docs/report.md, "Cost and ranking"): every fall costs at least
# this, every episode that stays up less.
FALL_COST = 1e9


class ReportError(Exception):
    """A file that is not a readable tuner report; the message names the file."""


def load_report(path):
    try:
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
    except OSError as e:
        raise ReportError(f"{path}: cannot read ({e.strerror})") from None
    except json.JSONDecodeError as e:
        raise ReportError(f"{path}: not JSON ({e.msg} at line {e.lineno})") from None
    if not isinstance(report, dict) or report.get("command") != "tune":
        raise ReportError(f"{path}: not a tuner tune report (no \"command\": \"tune\")")
    for key in ("config", "history", "result", "parameters", "evaluations"):
        if key not in report:
            raise ReportError(f"{path}: the report has no \"{key}\"")
    return report


def group_key(report):
    """(controller, optimizer) of a report."""
    return report["config"]["controller"], report["config"]["optimizer"]


def best_cost(report):
    return report["result"]["best"]["cost"]


def convergence(report):
    """[(evaluations, best_cost)] per history entry."""
    return [(h["evaluations"], h["best_cost"]) for h in report["history"]]


def gain_vector(report):
    """The best gains in the controller's parameter order (what simulate --gains takes)."""
    gains = report["result"]["best"]["gains"]
    return [gains[p["name"]] for p in report["parameters"]]


def report_trajectories(report):
    """scenario name -> {column: [floats]} from result.trajectory (null voltage -> nan)."""
    out = {}
    for scenario, columns in report["result"].get("trajectory", {}).items():
        out[scenario] = {k: [math.nan if v is None else v for v in vs] for k, vs in columns.items()}
    return out


def read_trajectory_csv(path):
    """simulate's --trajectory CSV as {column: [floats]}."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        raise ReportError(f"{path}: no samples in the trajectory")
    header, body = rows[0], rows[1:]
    columns = {name: [] for name in header}
    for row in body:
        for name, value in zip(header, row):
            columns[name].append(float(value) if value not in ("", "nan") else math.nan)
    return columns
