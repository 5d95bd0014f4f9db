"""Figures: convergence curves, time responses in the layout of the paper's Figures 5-8, ECDFs
of runtimes. Each figure is written as SVG and PNG."""
import math
import os
import textwrap

import matplotlib

matplotlib.use("Agg")  # files only, no display
matplotlib.rcParams["svg.hashsalt"] = "tuner"  # stable element ids: a rerun gives the same SVG
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402

from . import reports, stats  # noqa: E402

# The fixed metadata date keeps a rerun's SVG identical when its data are.
_SVG_METADATA = {"Date": None}
PNG_DPI = 110


FORMATS = ("png", "pdf", "svg")


def render(figure, out_dir, stem, formats=("svg", "png"), dpi=PNG_DPI):
    """Write the figure as stem.<format> for each format into out_dir, under temporary names:
    returns [(temporary path, final path)] for commit() or discard()."""
    written = []
    try:
        for ext in formats:
            path = os.path.join(out_dir, f"{stem}.{ext}")
            tmp = os.path.join(out_dir, f".{stem}.{ext}.{os.getpid()}.tmp")
            written.append((tmp, path))
            figure.savefig(tmp, format=ext, dpi=dpi,
                           metadata=_SVG_METADATA if ext == "svg" else None)
    except Exception:
        discard(written)
        raise
    finally:
        plt.close(figure)
    return written


def commit(written):
    """Rename every rendered file over its target; returns the targets."""
    for tmp, path in written:
        os.replace(tmp, path)
    return [path for _, path in written]


def discard(written):
    for tmp, _ in written:
        if os.path.exists(tmp):
            os.remove(tmp)


def save(figure, out_dir, stem, formats=("svg", "png"), dpi=PNG_DPI):
    """Write stem.<format> for each format into out_dir; returns the paths."""
    os.makedirs(out_dir, exist_ok=True)
    return commit(render(figure, out_dir, stem, formats, dpi))


def readable_log_axis(axis, low, high):
    """A log axis whose ticks can be read between the decades: within one decade, a labelled
    tick at every integer multiple of the power of ten (0.8, 0.9, 1, 2); over up to three
    decades, major ticks at 1, 2 and 5 times each power of ten, labelled as plain numbers (0.8, 2, 50), and
    unlabelled minor ticks at the other integers; over more, matplotlib's decades with minor
    ticks labelled where they fit."""
    if high <= 0 or low <= 0:
        return
    if math.log10(high / low) <= 1:  # within a decade: every integer multiple, labelled
        axis.set_major_locator(ticker.LogLocator(base=10, subs=tuple(range(1, 10))))
        axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_locator(ticker.LogLocator(base=10, subs=tuple(x / 2 for x in range(3, 20, 2))))
        axis.set_minor_formatter(ticker.NullFormatter())
    elif math.log10(high / low) <= 3:
        axis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_locator(ticker.LogLocator(base=10, subs=(3.0, 4.0, 6.0, 7.0, 8.0, 9.0)))
        axis.set_minor_formatter(ticker.NullFormatter())
    else:
        axis.set_minor_formatter(ticker.LogFormatterSciNotation(labelOnlyBase=False,
                                                                minor_thresholds=(4, 1)))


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


# A history entry whose best candidate does not stay up is a marker on a strip of its own above
# the cost axis (one row per kind), not a cost 1e9 times the others.
_BAND_MARKERS = {"fell": ("v", "falls"),
                 "infeasible": ("x", "breaks a constraint"),
                 "failed": ("X", "fails (plugin fault)")}
ISE_OBJECTIVE = ("ise (m$^2$ s)", (1, "mean", False))
# twsb's panels, as the paper's Figures 5-8 label them.
_PANELS = (
    ("x", "(a) position x (m)"),
    ("theta", "(b) tilt $\\theta$ (rad)"),
    ("u", "(c) voltage $V_a$ (V)"),
    ("e_x", "(d) position error $e_x$ (m)"),
)


def _band_series(groups, kind):
    """Per group: (label, color, n, grid, curve drawn where up, q1, q3, bands)."""
    out = []
    for number, group in enumerate(groups):
        label, curves = group[0], group[1]
        color = group[2] if len(group) > 2 else f"C{number}"
        grid, med, q1, q3 = convergence_band(curves)
        bands = [reports.cost_band(m, kind) if not math.isnan(m) else "up" for m in med]
        up = [m if b == "up" else math.nan for m, b in zip(med, bands)]
        out.append((label, color, len(curves), grid, up, q1, q3, bands))
    return out


def convergence_figure(groups, title, objective=ISE_OBJECTIVE, caption=None, xlim=None,
                       ylim=None):
    """groups: [(label, [curve, ...], color)] (color optional), a curve [(evaluations,
    best_cost)]; objective: (the cost as the y axis names it, its band kind, see
    reports.cost_kind). One line per group: the median over its runs, with the interquartile band
    when it has several, where the median candidate stays up (feasible); elsewhere a marker per
    entry on a strip above the cost axis, one row for each band (falls, infeasible, failures), so
    a penalty is never drawn as a cost. The cost axis has gid "cost", the strip "status"."""
    text, kind = objective
    series = _band_series(groups, kind)
    kinds = [b for b in _BAND_MARKERS if any(b in s[7] for s in series)]
    if kinds:
        figure, (strip, axes) = plt.subplots(
            2, 1, figsize=(7.0, 4.6), sharex=True, constrained_layout=True,
            gridspec_kw={"height_ratios": [0.35 + 0.25 * len(kinds), 5]})
        strip.set_gid("status")
        strip.set_yticks(range(len(kinds)), [f"best so far {_BAND_MARKERS[k][1]}" for k in kinds],
                         fontsize=7)
        strip.set_ylim(-0.6, len(kinds) - 0.4)
        strip.tick_params(axis="x", labelbottom=False)
        strip.grid(True, axis="x", alpha=0.3)
        strip.set_title(title)
    else:
        figure, axes = plt.subplots(figsize=(7.0, 4.2), constrained_layout=True)
        strip = None
        axes.set_title(title)
    axes.set_gid("cost")
    standing = []
    for label, color, n, grid, up, q1, q3, bands in series:
        axes.step(grid, up, where="post", label=f"{label} (n={n})", color=color)
        standing += [v for v in up if not math.isnan(v)]
        if n > 1:
            low = [v if b == "up" else math.nan for v, b in zip(q1, bands)]
            high = [min(v, reports.FALL_COST) if b == "up" else math.nan
                    for v, b in zip(q3, bands)]
            axes.fill_between(grid, low, high, step="post", alpha=0.2, color=color)
        for row, band in enumerate(kinds):
            xs = [e for e, b in zip(grid, bands) if b == band]
            if xs:
                strip.plot(xs, [row] * len(xs), linestyle="none", marker=_BAND_MARKERS[band][0],
                           markersize=5, color=color, gid=f"band-{band}")
    axes.set_yscale("log")
    if ylim:
        axes.set_ylim(*ylim)
    elif standing:
        axes.set_ylim(min(standing) / 1.15, max(standing) * 1.3)
    else:
        axes.annotate("the best candidate never stays up: every entry is a marker", (0.5, 0.5),
                      xycoords="axes fraction", ha="center", fontsize=9, color="0.4")
    readable_log_axis(axes.yaxis, *axes.get_ylim())
    if xlim:
        axes.set_xlim(*xlim)
    axes.set_xlabel("evaluations")
    axes.set_ylabel(textwrap.fill(f"best cost so far: {text}", 48), fontsize=9)
    axes.grid(True, which="major", alpha=0.35)
    axes.grid(True, which="minor", alpha=0.12)
    axes.legend(fontsize=8, loc="upper right")
    _caption(figure, caption)
    return figure


def _caption(figure, caption):
    """The settings line under a figure (gid "caption"), wrapped to its width."""
    if caption:
        width = int(figure.get_figwidth() * 17)
        figure.supxlabel(textwrap.fill(caption, width), fontsize=7, x=0.01, ha="left",
                         gid="caption")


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


def _mark(axes_by_role, panels, response, label, color):
    """The fall, fall angle, pulse, input limit and constraints of one response; the input limit
    and the constraints belong to the response's report: drawn in its colour, named after it."""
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
    # Lines at the same place on the same panel are one line with one legend entry (the input
    # limit and a constraint max_abs_u<=Vmax): [role, how, bound] -> [names, gid, broken].
    lines = {}
    drive_limit = _input_limit(response)
    if drive_limit:
        lines[("input", "band", drive_limit)] = [[f"limit ±{drive_limit:g}"], "input-limit", False]
    notes = []
    for k in episode.get("constraints", []):
        role, how = _constraint_target(k["metric"], panels)
        verdict = "holds" if k["holds"] else "broken"
        if role is None:
            notes.append(f"{label}: {k['constraint']} {verdict}")
            continue
        entry = lines.setdefault((role, how, k["bound"]), [[], "constraint", False])
        entry[0].append(f"{k['constraint']} ({verdict})")
        entry[2] = entry[2] or not k["holds"]
    for (role, how, bound), (names, gid, broken) in lines.items():
        ax = axes_by_role[role]
        style = {"color": color, "linewidth": 1.1 if broken else 0.9, "gid": gid,
                 "linestyle": "--" if gid == "input-limit" else (0, (5, 2, 1, 2))}
        text = f"{label}: {' = '.join(names)}"
        if how == "time":
            ax.axvline(bound, label=text, **style)
        else:
            ax.axhline(bound, label=text, **style)
            ax.axhline(-bound, **style)
    return notes


# The input axis is clipped when a response's peak is this many times larger than what the rest
# of the responses need (their 98th percentile, the limits and constraints drawn there): a
# 2 kV kick at t = 0 would flatten 24 V traces to a line.
_CLIP_RATIO = 5.0


def _clip_input_axis(ax, traces, column):
    """traces: [(label, columns)]. Clips the axis and says so on it (gid "clip-note")."""
    magnitudes, peaks = [], []
    for label, columns in traces:
        values = [(abs(v), v, t) for v, t in zip(columns.get(column, []), columns["t"])
                  if not math.isnan(v)]
        if values:
            magnitudes.append(stats.quantile([m for m, _, _ in values], 0.98))
            peaks.append((label, max(values, key=lambda v: v[0])))  # the first of equal peaks
    if not peaks:
        return
    marks = [abs(l.get_ydata()[0]) for l in ax.lines if l.get_gid() in ("input-limit", "constraint")]
    scale = max(magnitudes + marks)
    if scale <= 0 or max(p[1][0] for p in peaks) <= _CLIP_RATIO * scale:
        return
    bound = 1.25 * scale
    ax.set_ylim(-bound, bound)
    beyond = [f"{label} {value:.4g} V at t = {t:.3g} s" for label, (m, value, t) in peaks
              if m > bound]
    note = ax.set_title(textwrap.fill(f"axis clipped at ±{bound:.3g}; beyond: " + "; ".join(beyond),
                                      70), fontsize=6.5, loc="left", color="0.25")
    note.set_gid("clip-note")


def response_figure(responses, title, caption=None, xlim=None, ylims=None):
    """responses: [(label, response, color)] (color optional), a response as
    reports.report_responses gives it or just the {column: [floats]} of a CSV. The paper's
    Figures 5-8, position (with the reference), tilt, voltage, error, marking where the robot
    fell (time and angle), the fall angle, the disturbance pulse, and each report's voltage
    limit and constraints in its colour, as far as each response says. The voltage axis is
    clipped, with a note, when one response's peak dwarfs the rest. ylims: {column or role:
    (low, high)}. Each panel's gid is its role (tracked, terminal, input, error)."""
    responses = [(item[0], item[1] if "columns" in item[1] else {"columns": item[1]},
                  item[2] if len(item) > 2 else f"C{number}")
                 for number, item in enumerate(responses)]
    figure, axes = plt.subplots(2, 2, figsize=(9.0, 6.0), sharex=True, constrained_layout=True)
    panels = response_layout(responses[0][1]) if responses else \
        [(c, l, r) for (c, l), r in zip(_PANELS, ("tracked", "terminal", "input", "error"))]
    axes_by_role = {role: ax for (_, _, role), ax in zip(panels, axes.flat)}
    tracked = panels[0][0]
    if responses:
        # The reference of the longest response: a response that falls stops early.
        longest = max((r for _, r, _ in responses), key=lambda r: len(r["columns"]["t"]))
        reference = _reference(longest, tracked)
        if reference:
            axes_by_role["tracked"].plot(longest["columns"]["t"], longest["columns"][reference],
                                         color="k", linestyle="--", linewidth=1,
                                         label="reference")
    notes = []
    for label, response, color in responses:
        columns = response["columns"]
        for (column, _, role) in panels:
            if column in columns:
                axes_by_role[role].plot(columns["t"], columns[column], linewidth=1.1,
                                        label=label if role == "tracked" else None, color=color)
        notes += _mark(axes_by_role, panels, response, label, color)
    input_column = next(c for c, _, role in panels if role == "input")
    if not (ylims or {}).get(input_column) and not (ylims or {}).get("input"):
        _clip_input_axis(axes_by_role["input"], [(l, r["columns"]) for l, r, _ in responses],
                         input_column)
    for (column, ylabel, role), ax in zip(panels, axes.flat):
        ax.set_gid(role)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        wanted = (ylims or {}).get(column) or (ylims or {}).get(role)
        if wanted:
            ax.set_ylim(*wanted)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=6.5)
    if xlim:
        axes[0][0].set_xlim(*xlim)
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    if notes:
        caption = "; ".join(filter(None, [caption, "constraints " + ", ".join(dict.fromkeys(notes))]))
    _caption(figure, caption)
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
