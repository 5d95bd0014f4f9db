"""Statistics over independent optimizer runs: quantiles, rank-sum tests, COCO's aRT, ECDFs.

Runtimes are counted in evaluations (candidates evaluated), as COCO counts function evaluations.
An unsuccessful run has runtime math.inf in the ECDF and costs its whole budget in the aRT.
"""
import math

from scipy import stats as _scipy_stats


def quantile(values, q):
    """The q-quantile (0 <= q <= 1) with linear interpolation between order statistics
    (Hyndman & Fan type 7, numpy's default). Infinite values are allowed: an interpolation that
    touches an infinite order statistic with a non-zero weight is infinite."""
    if not values:
        raise ValueError("quantile of an empty list")
    if not 0.0 <= q <= 1.0:
        raise ValueError(f"quantile level {q} is outside [0, 1]")
    ordered = sorted(values)
    position = q * (len(ordered) - 1)
    below = math.floor(position)
    fraction = position - below
    if fraction == 0.0:
        return ordered[below]
    low, high = ordered[below], ordered[below + 1]
    if math.isinf(high) or math.isinf(low):
        return high if math.isinf(high) else low
    return low + fraction * (high - low)


def median_iqr(values):
    """(median, first quartile, third quartile)."""
    return quantile(values, 0.5), quantile(values, 0.25), quantile(values, 0.75)


def median_index(values):
    """Index of the lower median element: the run whose value is the median of an odd count,
    the lower of the two middle ones of an even count (ties broken by position)."""
    if not values:
        raise ValueError("median of an empty list")
    order = sorted(range(len(values)), key=lambda i: (values[i], i))
    return order[(len(values) - 1) // 2]


class RankSum:
    """Two-sided Mann-Whitney U test of sample a against sample b."""

    def __init__(self, a, b):
        if len(a) == 0 or len(b) == 0:
            raise ValueError("rank-sum test needs two non-empty samples")
        # scipy's 'auto' is exact for small samples without ties, otherwise the normal
        # approximation with tie correction and continuity correction.
        result = _scipy_stats.mannwhitneyu(a, b, alternative="two-sided", method="auto")
        self.u = float(result.statistic)  # U of a: pairs (a_i, b_j) with a_i > b_j, ties 1/2
        self.p = float(result.pvalue)
        # Probability that a run of a has a LOWER value than a run of b (ties count half):
        # the common-language effect size for "lower is better".
        self.a_lower = 1.0 - self.u / (len(a) * len(b))


def runtime_to_target(history, target):
    """Evaluations spent when the best-so-far cost first reached target (<=), or math.inf.
    history: [(evaluations, best_cost), ...] in order."""
    for evaluations, best_cost in history:
        if best_cost <= target:
            return evaluations
    return math.inf


def average_runtime(runtimes, budgets):
    """COCO's aRT: all evaluations spent over all runs (a successful run its runtime, an
    unsuccessful one its whole budget), divided by the number of successful runs; math.inf if
    none succeeded."""
    if len(runtimes) != len(budgets):
        raise ValueError("average_runtime: one budget per run")
    if not runtimes:
        raise ValueError("average_runtime of no runs")
    successes = sum(1 for r in runtimes if not math.isinf(r))
    spent = sum(b if math.isinf(r) else r for r, b in zip(runtimes, budgets))
    return spent / successes if successes else math.inf


def ecdf(runtimes):
    """The empirical distribution of runtimes as step points [(runtime, fraction <= runtime)],
    one per distinct finite runtime; unsuccessful runs (inf) count in the denominator only."""
    if not runtimes:
        raise ValueError("ecdf of no runtimes")
    finite = sorted(r for r in runtimes if not math.isinf(r))
    points = []
    for i, r in enumerate(finite):
        if i + 1 < len(finite) and finite[i + 1] == r:
            continue
        points.append((r, (i + 1) / len(runtimes)))
    return points
