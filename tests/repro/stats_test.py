"""tools/tunerpy/stats.py against values known independently of it."""
import itertools
import math
import os
import statistics
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from tunerpy import stats  # noqa: E402


def exact_two_sided_p(a, b):
    """Exact two-sided p of the rank-sum test by enumerating every split of the pooled sample
    (no ties): P(|U - n_a n_b / 2| >= |u - n_a n_b / 2|)."""
    pooled = a + b
    u_of = lambda xs, ys: sum(1 for x in xs for y in ys if x > y)  # noqa: E731
    centre = len(a) * len(b) / 2
    observed = abs(u_of(a, b) - centre)
    extreme = total = 0
    for chosen in itertools.combinations(range(len(pooled)), len(a)):
        xs = [pooled[i] for i in chosen]
        ys = [pooled[i] for i in range(len(pooled)) if i not in chosen]
        total += 1
        if abs(u_of(xs, ys) - centre) >= observed - 1e-12:
            extreme += 1
    return extreme / total


class RankSumTest(unittest.TestCase):
    # Ages at diagnosis of type II diabetes, 5 men and 4 women: the worked example of the
    # Mann-Whitney U test in SciPy's documentation (after Conover, Practical Nonparametric
    # Statistics). U = 17 and the exact two-sided p = 14/126 = 0.1111 (tables of U).
    MEN = [19, 22, 16, 29, 24]
    WOMEN = [20, 11, 17, 12]

    def test_textbook_example(self):
        test = stats.RankSum(self.MEN, self.WOMEN)
        self.assertEqual(test.u, 17)
        self.assertAlmostEqual(test.p, 14 / 126, places=12)
        self.assertAlmostEqual(test.a_lower, 1 - 17 / 20)

    def test_exact_p_matches_enumeration(self):
        a, b = [0.3, 2.2, 1.7, 5.0], [0.1, 0.9, 1.2, 0.4, 3.3]
        self.assertAlmostEqual(stats.RankSum(a, b).p, exact_two_sided_p(a, b), places=12)
        self.assertAlmostEqual(exact_two_sided_p(self.MEN, self.WOMEN), 14 / 126, places=12)

    def test_normal_approximation_with_ties_by_hand(self):
        # 12 against 10 with ties: the normal approximation with tie and continuity
        # corrections (Lehmann, Nonparametrics, 1.4), worked out here from the formula.
        a = [1, 2, 2, 3, 4, 4, 4, 5, 6, 7, 8, 9]
        b = [3, 4, 5, 5, 6, 7, 9, 9, 10, 11]
        n1, n2 = len(a), len(b)
        u = sum(1.0 if x > y else 0.5 if x == y else 0.0 for x in a for y in b)
        pooled = sorted(a + b)
        ties = [pooled.count(v) for v in set(pooled)]
        n = n1 + n2
        variance = n1 * n2 / 12 * ((n + 1) - sum(t ** 3 - t for t in ties) / (n * (n - 1)))
        z = (abs(u - n1 * n2 / 2) - 0.5) / math.sqrt(variance)
        p = 2 * (1 - statistics.NormalDist().cdf(z))
        test = stats.RankSum(a, b)
        self.assertEqual(test.u, u)
        self.assertAlmostEqual(test.p, p, places=10)
        self.assertLess(test.p, 0.1)  # a is visibly lower, but not overwhelmingly

    def test_identical_samples_are_not_different(self):
        test = stats.RankSum([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
                             [1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5])
        self.assertGreater(test.p, 0.5)

    def test_empty_sample_is_refused(self):
        with self.assertRaises(ValueError):
            stats.RankSum([], [1.0])


class QuantileTest(unittest.TestCase):
    def test_type_7_values(self):
        self.assertEqual(stats.median_iqr([1, 2, 3, 4]), (2.5, 1.75, 3.25))
        self.assertEqual(stats.median_iqr([5, 1, 3]), (3, 2, 4))
        self.assertEqual(stats.quantile([7], 0.3), 7)

    def test_infinite_values_stay_infinite(self):
        values = [1.0, 2.0, math.inf, math.inf]
        median, q1, q3 = stats.median_iqr(values)
        self.assertTrue(math.isinf(median))  # halfway between 2 and inf
        self.assertEqual(q1, 1.75)
        self.assertTrue(math.isinf(q3))
        self.assertEqual(stats.quantile([1.0, math.inf], 0.0), 1.0)

    def test_median_index_is_the_lower_median(self):
        self.assertEqual(stats.median_index([5.0, 1.0, 3.0]), 2)
        self.assertEqual(stats.median_index([4.0, 1.0, 3.0, 2.0]), 3)  # 2.0 is the lower middle
        self.assertEqual(stats.median_index([2.0, 2.0, 2.0]), 1)

    def test_bad_input(self):
        with self.assertRaises(ValueError):
            stats.quantile([], 0.5)
        with self.assertRaises(ValueError):
            stats.quantile([1.0], 1.5)


class RuntimeTest(unittest.TestCase):
    HISTORY = [(25, 1.9e9), (75, 40.0), (125, 3.0), (175, 0.9)]

    def test_runtime_to_target(self):
        self.assertEqual(stats.runtime_to_target(self.HISTORY, 1e9), 75)
        self.assertEqual(stats.runtime_to_target(self.HISTORY, 3.0), 125)  # reached at equality
        self.assertEqual(stats.runtime_to_target(self.HISTORY, 2.0), 175)
        self.assertTrue(math.isinf(stats.runtime_to_target(self.HISTORY, 0.5)))

    def test_average_runtime_of_a_hand_made_set(self):
        # Three runs reach the target after 100, 300 and 200 evaluations; two never do and
        # spend their budgets of 1000 and 600: (100 + 300 + 200 + 1000 + 600) / 3.
        runtimes = [100, math.inf, 300, 200, math.inf]
        budgets = [1000, 1000, 1000, 1000, 600]
        self.assertAlmostEqual(stats.average_runtime(runtimes, budgets), 2200 / 3)

    def test_average_runtime_edge_cases(self):
        self.assertEqual(stats.average_runtime([50, 70], [100, 100]), 60)
        self.assertTrue(math.isinf(stats.average_runtime([math.inf], [100])))
        with self.assertRaises(ValueError):
            stats.average_runtime([1], [1, 2])

    def test_ecdf(self):
        points = stats.ecdf([300, math.inf, 100, 300, math.inf])
        self.assertEqual(points, [(100, 0.2), (300, 0.6)])
        self.assertEqual(stats.ecdf([math.inf]), [])


if __name__ == "__main__":
    unittest.main()
