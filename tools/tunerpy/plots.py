"""Figures: convergence curves, time responses in the layout of the paper's Figures 5-8, ECDFs
of runtimes. Each figure is written as SVG and PNG."""
import math
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display
matplotlib.rcParams["svg.hashsalt"] = "tuner"  # stable element ids: a rerun gives the same SVG
import matplotlib.pyplot as plt  # noqa: E402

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


def convergence_figure(groups, title):
    """groups: [(label, [curve, ...])], a curve [(evaluations, best_cost)]. One line per group:
    the median over its runs, with the interquartile band when it has several."""
    figure, axes = plt.subplots(figsize=(7.0, 4.2), constrained_layout=True)
    for label, curves in groups:
        grid, med, q1, q3 = convergence_band(curves)
        (line,) = axes.step(grid, med, where="post", label=f"{label} (n={len(curves)})")
        if len(curves) > 1:
            axes.fill_between(grid, q1, q3, step="post", alpha=0.2, color=line.get_color())
    axes.set_yscale("log")
    # Falls cost 1e9 and more; drawn to scale they would squash the ISE range into a sliver.
    standing = [c for _, curves in groups for curve in curves for _, c in curve
                if c < reports.FALL_COST]
    if standing:
        top = max(standing)
        axes.set_ylim(min(standing) / 1.5, top * 3)
        axes.annotate("curves leaving the top: best gains still fall (cost >= 1e9, off scale)",
                      (0.01, 0.99), xycoords="axes fraction", va="top", fontsize=8, color="0.4")
    axes.set_xlabel("evaluations")
    axes.set_ylabel("best cost so far (ISE, m$^2$ s)")
    axes.set_title(title)
    axes.grid(True, which="major", alpha=0.3)
    axes.legend(fontsize=8)
    return figure


_PANELS = (
    ("x", "(a) position x (m)"),
    ("theta", "(b) tilt $\\theta$ (rad)"),
    ("u", "(c) voltage $V_a$ (V)"),
    ("e_x", "(d) position error $e_x$ (m)"),
)


def response_figure(responses, title):
    """responses: [(label, {column: [floats]})] with columns t, x, theta, u, e_x, x_ref. The
    paper's Figures 5-8: position (with the reference), tilt, voltage, error."""
    figure, axes = plt.subplots(2, 2, figsize=(9.0, 6.0), sharex=True, constrained_layout=True)
    for (column, ylabel), ax in zip(_PANELS, axes.flat):
        if column == "x" and responses:
            # The reference of the longest response: a response that falls stops early.
            longest = max((columns for _, columns in responses), key=lambda c: len(c["t"]))
            ax.plot(longest["t"], longest["x_ref"], color="k", linestyle="--", linewidth=1,
                    label="reference")
        for label, columns in responses:
            ax.plot(columns["t"], columns[column], linewidth=1.1, label=label)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    axes[0][0].legend(fontsize=8)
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
