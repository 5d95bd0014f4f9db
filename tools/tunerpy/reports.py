"""Reading tuner's JSON reports (docs/report.md) and simulate's CSV time responses."""
import csv
import json
import math
import os
import re

# The cost tuner gives a fall (docs/report.md, "Cost and ranking"): every fall costs at least
# this, every episode that stays up less.
FALL_COST = 1e9
# A failed episode (a plugin fault) costs this (core/internal/tuner/objective.hpp).
FAILED_COST = 1e10
# With --constraint the candidate's cost is banded (core/internal/tuner/constraint.hpp): feasible
# below 1e9, infeasible from 1e9, fallen from 2e9, failed at 1e10.
CONSTRAINED_FALL_COST = 2e9
# The report schema this reader knows (docs/report.md, `schema_version`).
REPORT_SCHEMA = 1
CAMPAIGN_INDEX = "campaign-index.json"


class ReportError(Exception):
    """A file that is not a readable tuner report; the message names the file."""


def _load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise ReportError(f"{path}: cannot read ({e.strerror})") from None
    except json.JSONDecodeError as e:
        raise ReportError(f"{path}: not JSON ({e.msg} at line {e.lineno})") from None
    except UnicodeDecodeError:
        raise ReportError(f"{path}: not JSON (not UTF-8 text)") from None


def _check_keys(path, doc, keys, what):
    for key in keys:
        if key not in doc:
            raise ReportError(f"{path}: the {what} has no \"{key}\"")


def _check_schema(path, doc):
    version = doc.get("schema_version")
    if version != REPORT_SCHEMA:
        raise ReportError(f"{path}: schema_version {json.dumps(version)}, this tool reads "
                          f"schema_version {REPORT_SCHEMA}")


def _command(path):
    """The "command" of a JSON file, or None when it is no JSON object."""
    doc = _load_json(path)
    return doc.get("command") if isinstance(doc, dict) else None


def _index_reports(path):
    """The reports a campaign index lists (those written so far), beside it."""
    index = _load_json(path)
    folder = os.path.dirname(path)
    found = []
    for run in index.get("runs", []):
        name = run.get("report")
        if isinstance(name, str) and os.path.exists(os.path.join(folder, name)):
            found.append(os.path.join(folder, name))
    return found


def expand_inputs(paths):
    """The files tools/plot reads for its arguments: a folder gives its tune reports and simulate
    summaries (a campaign's output folder: every report in it); a campaign index gives the
    reports it lists, and is skipped among other files (a glob such as out/*.json catches it);
    a file named twice is read once."""
    files = []
    for path in paths:
        if os.path.isdir(path):
            for name in sorted(os.listdir(path)):
                inner = os.path.join(path, name)
                if name.endswith(".json") and name != CAMPAIGN_INDEX and \
                        _command(inner) in ("tune", "simulate"):
                    files.append(inner)
        elif path.endswith(".json") and os.path.isfile(path) and _command(path) == "campaign":
            if len(paths) == 1:
                files += _index_reports(path)
        else:
            files.append(path)
    unique = {}
    for path in files:
        unique.setdefault(os.path.realpath(path), path)
    if not unique:
        raise ReportError(f"no tune report or simulate output in {', '.join(paths)}")
    return list(unique.values())


def load_report(path):
    report = _load_json(path)
    if not isinstance(report, dict) or report.get("command") != "tune":
        raise ReportError(f"{path}: not a tuner tune report (no \"command\": \"tune\")")
    _check_schema(path, report)
    _check_keys(path, report, ("config", "history", "result", "parameters", "evaluations"),
                "report")
    return report


def load_input(path):
    """What tools/plot reads: ("tune", report), ("simulate", summary, columns) for a simulate
    summary with its CSV (the summary's `trajectory_csv`, found beside the summary or from the
    working folder), or ("csv", columns) for a simulate CSV alone."""
    if path.endswith(".csv"):
        try:
            return "csv", read_trajectory_csv(path)
        except OSError as e:
            raise ReportError(f"{path}: cannot read ({e.strerror})") from None
    doc = _load_json(path)
    command = doc.get("command") if isinstance(doc, dict) else None
    if command == "tune":
        return "tune", load_report(path)
    if command != "simulate":
        raise ReportError(f"{path}: not a tuner report, simulate summary or CSV (no \"command\": "
                          f"\"tune\" or \"simulate\")")
    _check_schema(path, doc)
    _check_keys(path, doc, ("scenario", "episode"), "simulate summary")
    csv_path = doc.get("trajectory_csv")
    if not isinstance(csv_path, str):
        raise ReportError(f"{path}: the summary names no trajectory CSV; plot the CSV itself")
    beside = os.path.join(os.path.dirname(path), csv_path)
    found = csv_path if os.path.isabs(csv_path) or not os.path.exists(beside) else beside
    try:
        return "simulate", doc, read_trajectory_csv(found)
    except OSError as e:
        raise ReportError(f"{path}: its trajectory {csv_path} cannot be read ({e.strerror})") \
            from None


def metric_unit(report, name):
    """The unit of a metric for the report's plant, from its shape's metric table (the engine's,
    docs/report.md), exponents raised for matplotlib ("m$^2$ s"); None if the report has none."""
    for metric in report.get("shape", {}).get("metrics", []):
        if metric.get("name") == name and metric.get("unit"):
            return re.sub(r"\^(\d+)", r"$^\1$", metric["unit"])
    return None


def objective_text(report):
    """The cost a report's history holds, as the axis names it: "ise+0.01*control_effort, max
    over 3 scenarios, feasibility first (2 constraints)"."""
    config = report["config"]
    cost = config.get("cost", "ise")
    unit = metric_unit(report, cost)
    text = f"{cost} ({unit})" if unit else cost
    scenarios = config.get("scenario", ["step"])
    if len(scenarios) > 1:
        text += f", {config.get('aggregate', 'mean')} over {len(scenarios)} scenarios"
    constraints = config.get("constraint", [])
    if constraints:
        text += f", feasibility first ({len(constraints)} constraint" + \
            ("s" if len(constraints) > 1 else "") + ")"
    return text


def cost_kind(report):
    """What decides a history cost's band: (scenarios, aggregate, constrained)."""
    config = report["config"]
    return (len(config.get("scenario", ["step"])), config.get("aggregate", "mean"),
            bool(config.get("constraint")))


def cost_band(cost, kind):
    """"up" (every scenario stayed up; with constraints, feasible), "infeasible", "fell" or
    "failed" for a candidate's cost. Under --aggregate mean over n scenarios a fall adds at least
    1e9/n and a failure 1e10/n, while every scenario that stays up costs less than 1e9: so a mean
    of n at least 1e9/n is read as a fall (a stay-up mean that high would need an ISE near 1e9/n)."""
    scenarios, aggregate, constrained = kind
    if constrained:  # banded after aggregation
        if cost >= FAILED_COST:
            return "failed"
        if cost >= CONSTRAINED_FALL_COST:
            return "fell"
        return "infeasible" if cost >= FALL_COST else "up"
    share = 1 if aggregate == "max" else scenarios
    if cost >= FAILED_COST / share:
        return "failed"
    return "fell" if cost >= FALL_COST / share else "up"


def group_key(report):
    """(controller, optimizer) of a report."""
    return report["config"]["controller"], report["config"]["optimizer"]


def input_limit(report):
    """(parameter name, {value, ...} over the report's scenarios) of its input limit (twsb's
    Vmax); a value of 0 means no limit."""
    name = (report.get("shape") or {}).get("input_limit_parameter") or "Vmax"
    values = {v[name] for v in (report.get("plant_values") or {}).values() if name in v}
    return name, values


def settings(report):
    """The settings that tell one run from another, as (name, text) pairs in a fixed order:
    the input limit, the scenarios and their aggregate, the cost, the constraints, the plant and
    scenario values set (--set), the budget. The seed is not among them: runs that differ only
    by seed are one group."""
    config = report["config"]
    out = []
    name, limits = input_limit(report)
    if limits:
        out.append((name, ", ".join("none" if v == 0 else f"{v:g}" for v in sorted(limits))))
    scenarios = config.get("scenario", ["step"])
    out.append(("scenarios", "+".join(scenarios)))
    if len(scenarios) > 1:
        out.append(("aggregate", config.get("aggregate", "mean")))
    out.append(("cost", config.get("cost", "ise")))
    if config.get("constraint"):
        out.append(("constraints", ", ".join(config["constraint"])))
    given = [f"{key}={value:g}" if isinstance(value, (int, float)) else f"{key}={value}"
             for key, value in sorted((config.get("set") or {}).items()) if key != name]
    if given:
        out.append(("set", ", ".join(given)))
    if config.get("max-evaluations") is not None:
        out.append(("evaluations", str(config["max-evaluations"])))
    return out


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
    if "t" not in header:
        raise ReportError(f"{path}: not a simulate trajectory (no column t)")
    columns = {name: [] for name in header}
    for number, row in enumerate(body, start=2):
        for name, value in zip(header, row):
            try:
                columns[name].append(float(value) if value not in ("", "nan") else math.nan)
            except ValueError:
                raise ReportError(f"{path}: line {number}: {name} = '{value}' is not a number") \
                    from None
    return columns


def report_responses(report):
    """scenario name -> the response of the report's best gains there, with what the figure
    marks: {"columns", "scenario", "episode", "plant_values", "shape"} (see response_context)."""
    scenarios = {s["name"]: s for s in report.get("scenarios", [])}
    metrics = report["result"].get("metrics", {})
    values = report.get("plant_values", {})
    return {name: {"columns": columns, "scenario": scenarios.get(name),
                   "episode": metrics.get(name), "plant_values": values.get(name),
                   "shape": report.get("shape")}
            for name, columns in report_trajectories(report).items()}


def simulate_response(summary, columns):
    """A simulate summary's episode with its CSV, in report_responses' form."""
    return {"columns": columns, "scenario": summary["scenario"], "episode": summary["episode"],
            "plant_values": summary.get("plant_values"), "shape": summary.get("shape")}
