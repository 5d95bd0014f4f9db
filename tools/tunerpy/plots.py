"""Figures: convergence curves, time responses in the layout of the paper's Figures 5-8, ECDFs
of runtimes. Each figure is written as SVG and PNG."""
import math
import os
import textwrap

import matplotlib

matplotlib.use("Agg")  # files only, no display
matplotlib.rcParams["svg.hashsalt"] = "tuner"  # stable element ids: a rerun gives the same SVG
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import transforms  # noqa: E402

from . import reports, stats  # noqa: E402

# The fixed metadata date keeps a rerun's SVG identical when its data are.
_SVG_METADATA = {"Date": None}
_PNG_DPI = 110


def save(figure, out_dir, stem):
    """Write stem.svg and stem.png into out_dir; returns the two paths."""
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for ext in ("svg", "png"):
        path = os.path.join(out_dir, f"{stem}.{ext}")
        tmp = path + ".tmp"
        if ext == "svg":
            figure.savefig(tmp, format="svg", metadata=_SVG_METADATA)
        else:
            figure.savefig(tmp, format="png", dpi=_PNG_DPI)
        os.replace(tmp, path)
        paths.append(path)
    plt.close(figure)
    return paths


def _step_value(curve, evaluations):
    """Best-so-far cost of a run after `evaluations` evaluations (nan before its first entry)."""
    value = math.nan
    for e, c in curve:
        if e > evaluations:
            break
        value = c
    return value


def convergence_band(curves):
    """Median, first and third quartile of best-so-far cost over runs, on the union of the
    runs' evaluation counts: (evaluations, median, q1, q3)."""
    grid = sorted({e for curve in curves for e, _ in curve})
    medians, lows, highs = [], [], []
    for e in grid:
        values = [v for v in (_step_value(c, e) for c in curves) if not math.isnan(v)]
        m, q1, q3 = stats.median_iqr(values)
        medians.append(m)
        lows.append(q1)
        highs.append(q3)
    return grid, medians, lows, highs


# Where a history entry whose best candidate does not stay up is drawn: a marker in a strip at
# the top of the axes (axes fraction), not a cost 1e9 times the others.
_BAND_MARKERS = {"fell": ("v", 0.95, "best so far falls"),
                 "infeasible": ("x", 0.89, "best so far breaks a constraint"),
                 "failed": ("X", 0.83, "best so far fails (plugin fault)")}
ISE_OBJECTIVE = ("ise (m$^2$ s)", (1, "mean", False))
# twsb's panels, as the paper's Figures 5-8 label them.
_PANELS = (
    ("x", "(a) position x (m)"),
    ("theta", "(b) tilt $\\theta$ (rad)"),
    ("u", "(c) voltage $V_a$ (V)"),
    ("e_x", "(d) position error $e_x$ (m)"),
)


def convergence_figure(groups, title, objective=ISE_OBJECTIVE):
    """groups: [(label, [curve, ...])], a curve [(evaluations, best_cost)]; objective: (the cost
    as the y axis names it, its band kind, see reports.cost_kind). One line per group: the median
    over its runs, with the interquartile band when it has several, where the median candidate
    stays up (feasible); elsewhere a marker per entry in the strip at the top, one kind for each
    band (falls, infeasible, failures), so a penalty is never drawn as a cost."""
    text, kind = objective
    figure, axes = plt.subplots(figsize=(7.0, 4.2), constrained_layout=True)
    strip = transforms.blended_transform_factory(axes.transData, axes.transAxes)
    standing = []
    for label, curves in groups:
        grid, med, q1, q3 = convergence_band(curves)
        bands = [reports.cost_band(m, kind) if not math.isnan(m) else "up" for m in med]
        up = [m if b == "up" else math.nan for m, b in zip(med, bands)]
        (line,) = axes.step(grid, up, where="post", label=f"{label} (n={len(curves)})")
        standing += [v for v in up if not math.isnan(v)]
        if len(curves) > 1:
            low = [v if b == "up" else math.nan for v, b in zip(q1, bands)]
            high = [min(v, reports.FALL_COST) if b == "up" else math.nan
                    for v, b in zip(q3, bands)]
            axes.fill_between(grid, low, high, step="post", alpha=0.2, color=line.get_color())
        for band, (marker, y, text_band) in _BAND_MARKERS.items():
            xs = [e for e, b in zip(grid, bands) if b == band]
            if not xs:
                continue
            axes.plot(xs, [y] * len(xs), linestyle="none", marker=marker, markersize=5,
                      color=line.get_color(), transform=strip, gid=f"band-{band}",
                      label=_once(axes, text_band))
    axes.set_yscale("log")
    if standing:
        axes.set_ylim(min(standing) / 1.5, max(standing) * 4)
    else:
        axes.annotate("the best candidate never stays up: every entry is a marker", (0.5, 0.5),
                      xycoords="axes fraction", ha="center", fontsize=9, color="0.4")
    axes.set_xlabel("evaluations")
    axes.set_ylabel(textwrap.fill(f"best cost so far: {text}", 48), fontsize=9)
    axes.set_title(title)
    axes.grid(True, which="major", alpha=0.3)
    axes.legend(fontsize=8, loc="center right")
    return figure


def _once(ax, label):
    """label, or None when the axes has it already (several responses share a limit)."""
    return None if label in ax.get_legend_handles_labels()[1] else label


def _first(names, columns):
    return next((n for n in names if n in columns), None)


def response_layout(response):
    """The four panels of a response: [(column, y label, role)], role one of tracked, terminal,
    input, error. Names and units come from the report's `shape` where it has one (a plant of
    another shape), else twsb's: x, theta, u, e_x."""
    columns = response["columns"]
    shape = response.get("shape") or {}
    states = shape.get("states") or []
    by_name = {s["name"]: s for s in states}
    tracked_name = (shape.get("tracked_output") or {}).get("state")
    tracked = by_name.get(tracked_name) or {"name": "x", "unit": "m"}
    terminal = shape.get("terminal") or {}
    tilt = by_name.get(terminal.get("state")) or {"name": "theta", "unit": "rad"}
    drive = shape.get("input") or {"name": "u", "unit": "V"}
    drive_column = _first((drive["name"], "u"), columns)
    error_column = _first((f"e_{tracked['name']}", "e_x", "error"), columns)
    panels = [(tracked["name"], f"(a) {tracked['name']} ({tracked['unit']})", "tracked"),
              (tilt["name"], f"(b) {tilt['name']} ({tilt['unit']})", "terminal"),
              (drive_column, f"(c) {drive['name']} ({drive['unit']})", "input"),
              (error_column, f"(d) error {error_column} ({tracked['unit']})", "error")]
    if tracked["name"] == "x" and tilt["name"] == "theta":  # the paper's labels
        panels = [(column, label, role) for (column, _, role), (_, label) in zip(panels, _PANELS)]
    return panels


def _reference(response, tracked):
    columns = response["columns"]
    return _first((f"{tracked}_ref", "x_ref", "reference"), columns)


def _pulses(columns):
    """[(start, end)] of the spans where the disturbance column is nonzero."""
    force = columns.get("force") or columns.get("disturbance")
    if not force:
        return []
    spans, start = [], None
    for t, f in zip(columns["t"], force):
        if f and not math.isnan(f) and start is None:
            start = t
        elif (not f or math.isnan(f)) and start is not None:
            spans.append((start, t))
            start = None
    if start is not None:
        spans.append((start, columns["t"][-1]))
    return spans


def _terminal_limit(response):
    """The fall angle (twsb's theta_fall, or the plant's terminal limit parameter), if known."""
    scenario = response.get("scenario") or {}
    values = response.get("plant_values") or {}
    terminal = (response.get("shape") or {}).get("terminal") or {}
    if terminal.get("limit_parameter") in values:
        return values[terminal["limit_parameter"]]
    return scenario.get("theta_fall")


def _input_limit(response):
    values = response.get("plant_values") or {}
    name = (response.get("shape") or {}).get("input_limit_parameter") or "Vmax"
    limit = values.get(name)
    return limit if limit and limit > 0 else None


def _constraint_target(metric, panels):
    """(role, how) a constraint on `metric` is drawn in: a ±bound band, a vertical line..."""
    names = {role: column for column, _, role in panels}
    if metric in ("max_abs_u", "max_abs_u_commanded"):
        return "input", "band"
    if metric == f"max_abs_{names['terminal']}":
        return "terminal", "band"
    if metric == f"max_abs_{names['tracked']}":
        return "tracked", "band"
    if metric == "settling_time":
        return "tracked", "time"
    if metric == "final_abs_error":
        return "error", "band"
    return None, None


def _mark(axes_by_role, panels, response, color):
    """The fall, fall angle, pulse, input limit and constraints of one response."""
    columns = response["columns"]
    episode = response.get("episode") or {}
    every = axes_by_role.values()
    for start, end in _pulses(columns):
        for ax in every:
            ax.axvspan(start, end, color="tab:orange", alpha=0.15, gid="pulse",
                       label=_once(ax, "disturbance pulse") if ax is axes_by_role["tracked"] else None)
    tilt = axes_by_role["terminal"]
    limit = _terminal_limit(response)
    if limit:
        for sign in (1, -1):
            tilt.axhline(sign * limit, color="0.35", linestyle="--", linewidth=0.8,
                         gid="fall-angle", label=_once(tilt, f"fall angle ±{limit:g}") if sign > 0 else None)
    drive_limit = _input_limit(response)
    if drive_limit:
        for sign in (1, -1):
            axes_by_role["input"].axhline(sign * drive_limit, color="0.35", linestyle="--",
                                          linewidth=0.8, gid="input-limit",
                                          label=_once(axes_by_role["input"], f"limit ±{drive_limit:g}")
                                          if sign > 0 else None)
    if episode.get("status") == "fell":
        end = episode["end_time"]
        for ax in every:
            ax.axvline(end, color=color, linestyle=":", linewidth=1.0, gid="fall-time")
        terminal_column = next(c for c, _, role in panels if role == "terminal")
        angle = next((v for v in reversed(columns.get(terminal_column, [])) if not math.isnan(v)),
                     None)
        if angle is not None:
            tilt.plot([end], [angle], marker="X", markersize=8, color=color, linestyle="none",
                      gid="fall-marker", label=f"fell at t = {end:.4g} s, {terminal_column} = {angle:.3g}")
    notes = []
    for k in episode.get("constraints", []):
        role, how = _constraint_target(k["metric"], panels)
        style = {"color": "tab:green" if k["holds"] else "tab:red", "linestyle": "-.",
                 "linewidth": 0.9, "gid": "constraint"}
        verdict = "holds" if k["holds"] else "broken"
        if role is None:
            notes.append(f"{k['constraint']} {verdict}")
            continue
        ax = axes_by_role[role]
        if how == "time":
            ax.axvline(k["bound"], label=_once(ax, f"{k['constraint']} ({verdict})"), **style)
        else:
            ax.axhline(k["bound"], label=_once(ax, f"{k['constraint']} ({verdict})"), **style)
            ax.axhline(-k["bound"], **style)
    return notes


def response_figure(responses, title):
    """responses: [(label, response)], a response as reports.report_responses gives it or just
    the {column: [floats]} of a CSV. The paper's Figures 5-8, position (with the reference),
    tilt, voltage, error, marking where the robot fell (time and angle), the fall angle, the
    disturbance pulse, the voltage limit and the constraints, as far as each response says."""
    responses = [(label, r if "columns" in r else {"columns": r}) for label, r in responses]
    figure, axes = plt.subplots(2, 2, figsize=(9.0, 6.0), sharex=True, constrained_layout=True)
    panels = response_layout(responses[0][1]) if responses else \
        [(c, l, r) for (c, l), r in zip(_PANELS, ("tracked", "terminal", "input", "error"))]
    axes_by_role = {role: ax for (_, _, role), ax in zip(panels, axes.flat)}
    tracked = panels[0][0]
    if responses:
        # The reference of the longest response: a response that falls stops early.
        longest = max((r for _, r in responses), key=lambda r: len(r["columns"]["t"]))
        reference = _reference(longest, tracked)
        if reference:
            axes_by_role["tracked"].plot(longest["columns"]["t"], longest["columns"][reference],
                                         color="k", linestyle="--", linewidth=1,
                                         label="reference")
    notes = []
    for label, response in responses:
        columns = response["columns"]
        color = None
        for (column, _, role) in panels:
            if column in columns:
                (line,) = axes_by_role[role].plot(columns["t"], columns[column], linewidth=1.1,
                                                  label=label if role == "tracked" else None,
                                                  color=color)
                color = line.get_color()
        notes += _mark(axes_by_role, panels, response, color)
    for (_, ylabel, role), ax in zip(panels, axes.flat):
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    if notes:
        figure.text(0.01, 0.005, "constraints: " + "; ".join(dict.fromkeys(notes)), fontsize=7)
    figure.suptitle(title)
    return figure


def ecdf_figure(panels, title):
    """panels: [(panel title, [(label, runtimes, budget)])]; runtimes over (run, target) pairs,
    inf when a target was not reached. COCO's runtime ECDF, x in evaluations (log)."""
    figure, axes = plt.subplots(1, len(panels), figsize=(5.0 * len(panels), 4.0), sharey=True,
                                constrained_layout=True, squeeze=False)
    for ax, (panel_title, series) in zip(axes[0], panels):
        for label, runtimes, budget in series:
            points = stats.ecdf(runtimes)
            xs = [1] + [e for e, _ in points] + [budget]
            ys = [0.0] + [f for _, f in points] + [points[-1][1] if points else 0.0]
            ax.step(xs, ys, where="post", label=label)
        ax.set_xscale("log")
        ax.set_xlim(left=10)
        ax.set_ylim(0, 1)
        ax.set_xlabel("evaluations")
        ax.set_title(panel_title)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    axes[0][0].set_ylabel("fraction of (run, target) pairs reached")
    figure.suptitle(title)
    return figure
