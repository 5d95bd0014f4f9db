"""docs/reproduction.md from the runs of tools/reproduce: the tables, the tests, the verdicts, and
the same verdicts in the plugins' default boxes beside uniform random search."""
import math
import os
import re
import subprocess

from . import paper, reports, stats

# Fixed cost targets on the step (cost = ISE in m^2 s while the robot stays up, >= 1e9 after a
# fall). Chosen once from a 5-seed pilot so that they span what the eight combinations reach:
# staying up at all, then ISEs from easy to hard.
TARGETS = ((reports.FALL_COST, "stays up"), (3.0, "ISE <= 3"), (1.5, "ISE <= 1.5"),
           (1.0, "ISE <= 1"), (0.8, "ISE <= 0.8"))

SIGNIFICANCE = 0.05

GAIN_ROWS = ("lambda_x", "lambda_theta", "k_x", "k_theta", "l1_x", "l2_x", "l1_theta",
             "l2_theta", "phi", "gamma", "weight_limit")

NAME = {"ismc": "ISMC", "mismc": "MISMC", "mpso": "MPSO", "mcs": "MCS", "pso": "PSO", "cs": "CS",
        "random": "random"}


def target_runtimes(group, target):
    """(runtimes, budgets) of a group of reports for one target (runtime inf: not reached)."""
    runtimes = [stats.runtime_to_target(reports.convergence(r), target) for r in group]
    return runtimes, [r["evaluations"] for r in group]


def fmt(x, digits=3):
    if x is None:
        return "-"
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    if x == 0:
        return "0"
    return f"{x:.{digits}g}"


def fmt_p(p):
    return f"{p:.2g}" if p >= 1e-4 else "< 1e-4"


def p_text(p):
    return f"p = {p:.2g}" if p >= 1e-4 else "p < 1e-4"


def miq(values, inf_word="inf"):
    """median [q1, q3]; inf, and fall costs (>= FALL_COST), shown as inf_word."""
    # A fall as inf, so that a quartile between a fall and a stand reads as a fall, not as a
    # number interpolated between an ISE and a fall cost.
    m, q1, q3 = stats.median_iqr([math.inf if v >= reports.FALL_COST else v for v in values])
    word = lambda v: inf_word if math.isinf(v) else fmt(v)  # noqa: E731
    return f"{word(m)} [{word(q1)}, {word(q3)}]"


def episode_rank_value(episode):
    """Lower is better, every fall worse than every stand, an earlier fall worse (as tuner's)."""
    if episode["fell"] or episode["status"] != "completed":
        return reports.FALL_COST * (2 - episode["end_time"] / episode["duration"]) + 1
    return episode["ise"]


def ise_or_inf(episode):
    return math.inf if episode["status"] != "completed" else episode["ise"]


def settling_or_inf(episode):
    t = episode.get("settling_time")
    return math.inf if t is None or episode["status"] != "completed" else t


class Data:
    """Per-combination views of the runs."""

    def __init__(self, d):
        self.d = d
        self.seeds = d["seeds"]
        self.n = len(self.seeds)

    def group(self, c, o):
        return [self.d["runs"][(c, o, s)] for s in self.seeds]

    def costs(self, c, o):
        return [reports.best_cost(r) for r in self.group(c, o)]

    def episodes(self, c, o, scenario):
        return [self.d["episodes"][(c, o, s, scenario)] for s in self.seeds]

    def scenario_values(self, c, o, scenario):
        """Values to rank on a scenario: the tuned cost on the step, the rank value elsewhere."""
        if scenario == "step":
            return self.costs(c, o)
        return [episode_rank_value(e) for e in self.episodes(c, o, scenario)]

    def cost_at(self, c, o, evaluations):
        """Each run's best cost after at most `evaluations` evaluations."""
        out = []
        for r in self.group(c, o):
            best = math.inf
            for e, cost in reports.convergence(r):
                if e <= evaluations:
                    best = cost
            out.append(best)
        return out

    def falls(self, c, o, scenario):
        return sum(1 for e in self.episodes(c, o, scenario) if e["status"] != "completed")


def reading(a, b, test):
    """Plain words for a two-sided test of a against b, lower is better."""
    if test.p >= SIGNIFICANCE:
        return f"no significant difference ({p_text(test.p)})"
    better = a if test.a_lower > 0.5 else b
    return f"{better} lower ({p_text(test.p)})"


def _table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def _git_commit(repo):
    try:
        done = subprocess.run(["git", "-C", repo, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, timeout=10)
        return done.stdout.strip() if done.returncode == 0 else "unknown"
    except OSError:
        return "unknown"


# ---- sections -------------------------------------------------------------------------------

def _box(box):
    return "" if box is None else f"[{box[0]:g}, {box[1]:g}]"


def section_settings(data):
    rows = []
    for o in data.d["optimizers"]:
        s = data.d["settings"][o]
        r = data.group(data.d["controllers"][0], o)[0]
        options = ", ".join(f"{k} {v:g}" for k, v in r["config"]["opt"].items())
        rows.append((NAME[o], s["population"], s["iterations"], r["evaluations"], options))
    return ("## Settings\n\n"
            "MPSO and MCS at the paper's Tables 2 and 3; PSO and CS, the standard algorithms, "
            "with the population and iterations (so the evaluations) of the modified one they "
            "are compared with. Cost: ISE of the position error on the 1 m step over 10 s "
            "(Eq. 50), falls ranked worse than any stand. The paper gives no search box: every run "
            "searches the boxes below (the plugins' default boxes when this reproduction was "
            "first made, passed explicitly with `--bounds`), uniformly in natural units "
            "(`--scale phi=linear`, and gamma for MISMC), from a first swarm drawn uniformly "
            "(`--no-warm-start`), whatever the plugins' defaults now are.\n\n"
            + _table(("gain", "ISMC box", "MISMC box"),
                     [(k, _box(paper.BOXES["ismc"].get(k)), _box(paper.BOXES["mismc"].get(k)))
                      for k in paper.BOXES["mismc"]]) + "\n\n"
            + _table(("optimizer", "population", "iterations", "evaluations per run",
                      "options (defaults)"), rows))


def section_paper_tables(data):
    out = ["## Tables 4 and 5: tuned gains, settling time, ISE\n\n"
           f"Median [first quartile, third quartile] over {data.n} seeds of each run's best "
           "gains and of their step response. The paper prints one run. `inf` settling time: "
           "x does not stay within 2 % of the step by 10 s. The last row runs the paper's "
           f"printed gains here (phi = {paper.PAPER_PHI}, which the paper does not give; "
           "MISMC's gamma and weight bound at the plugin's defaults)."]
    for o in data.d["optimizers"]:
        table = paper.TABLES.get(o)
        title = paper.TABLE_NAME.get(o, f"{NAME[o]} (standard; not in the paper)")
        header = ["", ]
        for c in data.d["controllers"]:
            if table:
                header.append(f"{NAME[c]} paper")
            header.append(f"{NAME[c]} here")
        rows = []
        extra = ("settling_time", "ise", "falls") + (("paper_gains",) if table else ())
        for name in GAIN_ROWS + extra:
            label = {"settling_time": "t_s (s)", "ise": "ISE (m^2 s)",
                     "falls": "runs whose best gains fall",
                     "paper_gains": "paper's gains run here"}.get(name, name)
            row = [label]
            for c in data.d["controllers"]:
                episodes = data.episodes(c, o, "step")
                group = data.group(c, o)
                if table:
                    row.append(_paper_cell(data, table, c, o, name))
                if name in GAIN_ROWS:
                    values = [r["result"]["best"]["gains"].get(name) for r in group]
                    row.append("-" if None in values else miq(values))
                elif name == "settling_time":
                    settled = sum(1 for e in episodes if not math.isinf(settling_or_inf(e)))
                    row.append(f"{miq([settling_or_inf(e) for e in episodes])} "
                               f"({settled}/{data.n} settle)")
                elif name == "ise":
                    row.append(miq([ise_or_inf(e) for e in episodes], "fell"))
                elif name == "falls":
                    row.append(f"{data.falls(c, o, 'step')}/{data.n}")
                else:
                    row.append("")
            rows.append(row)
        out.append(f"### {title}\n\n" + _table(header, rows))
    out.append("lambda_x and lambda_theta cancel out of the control law (docs/controllers.md "
               "section 2): their tuned values are arbitrary and their spread says nothing.")
    return "\n\n".join(out)


def _paper_cell(data, table, c, o, name):
    row = table[c]
    if name == "paper_gains":
        e = data.d["paper_episodes"][(c, o)]
        if e["status"] != "completed":
            return f"falls at t = {fmt(e['end_time'])} s"
        return f"ISE {fmt(e['ise'])}, t_s {fmt(e.get('settling_time'))}"
    if name == "falls":
        return ""
    return fmt(row.get(name))


def section_scenarios(data):
    rows = []
    for c in data.d["controllers"]:
        for o in data.d["optimizers"]:
            cells = [f"{NAME[c]}-{NAME[o]}"]
            for scenario in data.d["scenarios"]:
                eps = data.episodes(c, o, scenario)
                cells.append(f"{data.falls(c, o, scenario)}/{data.n}")
                cells.append(miq([ise_or_inf(e) for e in eps], "fell"))
            rows.append(cells)
    header = ["combination"]
    for scenario in data.d["scenarios"]:
        header += [f"{scenario}: falls", f"{scenario}: ISE"]
    return ("## Falls, and the tuned gains on the other scenarios\n\n"
            "Every run's best gains (tuned on the step only) run on the three scenarios of the "
            "paper. `falls`: runs whose best gains let the robot fall (|theta| >= 0.5 rad). "
            "ISE median [IQR] over the seeds, a fall counted as worse than any ISE (`fell`).\n\n"
            + _table(header, rows))


def section_median_seed(data):
    rows = []
    for c in data.d["controllers"]:
        for o in data.d["optimizers"]:
            seed = data.d["median_seed"][(c, o)]
            cells = [f"{NAME[c]}-{NAME[o]}", seed]
            for scenario in data.d["scenarios"]:
                e = data.d["episodes"][(c, o, seed, scenario)]
                if e["status"] != "completed":
                    cells.append(f"falls at {fmt(e['end_time'])} s")
                else:
                    ts = e.get("settling_time")
                    extra = ""
                    if scenario != "sine":
                        extra = ", not settled" if ts is None else f", t_s {fmt(ts)} s"
                    cells.append(f"ISE {fmt(e['ise'])}{extra}, max abs theta "
                                 f"{fmt(e['max_abs_theta'])}")
            rows.append(cells)
    return ("## The median seed of each combination (Figures 5-8)\n\n"
            "The seed whose step cost is the median of its combination (the lower of the two "
            "middle ones for an even count), its gains on the three scenarios. These are the "
            "responses in the figures.\n\n"
            + _table(["combination", "seed"] + list(data.d["scenarios"]), rows))


def rank_sum_rows(data):
    """[(claim, label, a, b, a_values, b_values)] of the comparisons of the paper's claims."""
    C, O = data.d["controllers"], data.d["optimizers"]
    rows = []
    mpso_budget = data.group(C[0], "mpso")[0]["evaluations"]
    for c in C:
        rows.append(("mcs_vs_mpso", f"{NAME[c]}, step, each at its paper budget", "MCS", "MPSO",
                     data.costs(c, "mcs"), data.costs(c, "mpso")))
        rows.append(("mcs_vs_mpso", f"{NAME[c]}, step, MCS stopped at {mpso_budget} "
                     "evaluations", "MCS", "MPSO", data.cost_at(c, "mcs", mpso_budget),
                     data.costs(c, "mpso")))
    for c in C:
        for modified, standard in paper.STANDARD_OF.items():
            rows.append(("modified_vs_standard", f"{NAME[c]}, step, equal evaluations",
                         NAME[modified], NAME[standard], data.costs(c, modified),
                         data.costs(c, standard)))
    for o in O:
        for scenario in data.d["scenarios"]:
            rows.append(("mismc_vs_ismc", f"{NAME[o]}-tuned, {scenario}", "MISMC", "ISMC",
                         data.scenario_values("mismc", o, scenario),
                         data.scenario_values("ismc", o, scenario)))
    return rows


def section_rank_sum(tests):
    rows = []
    for (claim, label, a, b, av, bv), t in tests:
        rows.append((f"{a} vs {b}", label, miq(av, "fell"), miq(bv, "fell"), fmt(t.u),
                     fmt_p(t.p), f"{t.a_lower:.2f}", reading(a, b, t)))
    return ("## Rank-sum tests\n\n"
            "Two-sided Mann-Whitney U test between the runs of two combinations (scipy's "
            "normal approximation with tie and continuity corrections at these sample sizes). "
            "Values: the tuned cost on the step (ISE while standing, falls worse), the "
            "scenario's ISE elsewhere (falls worse, an earlier fall worse still); lower is "
            "better. U counts the pairs where A's value is higher; P(A lower) = 1 - U/(n_A n_B) "
            f"is the chance that a run of A beats a run of B. Significance level "
            f"{SIGNIFICANCE}, no correction for the number of tests.\n\n"
            + _table(("comparison", "where", "A: median [IQR]", "B: median [IQR]", "U", "p",
                      "P(A lower)", "reading"), rows))


def art_table(data):
    """{(c, o): [(aRT, successes)] per target}."""
    out = {}
    for c in data.d["controllers"]:
        for o in data.d["optimizers"]:
            cells = []
            for target, _ in TARGETS:
                runtimes, budgets = target_runtimes(data.group(c, o), target)
                successes = sum(1 for r in runtimes if not math.isinf(r))
                cells.append((stats.average_runtime(runtimes, budgets), successes))
            out[(c, o)] = cells
    return out


def section_art(data, arts):
    parts = ["## Fixed-target runtimes (aRT)\n\n"
             "Evaluations needed to reach each cost target on the step, counted as COCO does: "
             "the average runtime aRT = (evaluations spent by all runs, an unsuccessful run its "
             "whole budget) / (runs that reached the target); `inf` when none did. A run's "
             "runtime is read from its history, one entry per iteration, so it is a multiple of "
             "the population for the swarms and of twice the population for the cuckoo "
             "searches (their two rounds per iteration). In brackets: runs that reached the "
             f"target, of {data.n}."]
    for c in data.d["controllers"]:
        rows = []
        for o in data.d["optimizers"]:
            rows.append([NAME[o]] + [f"{'inf' if math.isinf(a) else f'{a:.0f}'} ({s}/{data.n})"
                                     for a, s in arts[(c, o)]])
        parts.append(f"### {NAME[c]}\n\n" + _table(["optimizer"] + [n for _, n in TARGETS],
                                                  rows))
    return "\n\n".join(parts)


def section_figures(data):
    out = [f"## Figures\n\nWritten by the same command into `{_rel(data, data.d['figure_dir'])}`"
           " (SVG and PNG). `tools/plot REPORT.json... -o DIR` draws the convergence and "
           "response figures of any set of reports."]
    for stem, caption in data.d["figures"].items():
        out.append(f"![{caption}](figures/{stem}.svg)\n\n*{caption}.* "
                   f"([PNG](figures/{stem}.png))")
    return "\n\n".join(out)


def _rel(data, path):
    return os.path.relpath(path, data.d["repo"]) if path.startswith(data.d["repo"]) else path


# ---- verdicts -------------------------------------------------------------------------------

def _faster_count(arts, c, a, b):
    """Targets at which a's aRT is lower than b's, and the reverse (ties and inf-inf skipped)."""
    a_faster = b_faster = 0
    for (ra, _), (rb, _) in zip(arts[(c, a)], arts[(c, b)]):
        if ra < rb:
            a_faster += 1
        elif rb < ra:
            b_faster += 1
    return a_faster, b_faster


def _count_readings(tests, claim, a):
    a_wins = b_wins = ties = 0
    for (cl, _, name_a, _, _, _), t in tests:
        if cl != claim:
            continue
        if t.p >= SIGNIFICANCE:
            ties += 1
        elif t.a_lower > 0.5:
            a_wins += 1
        else:
            b_wins += 1
    return a_wins, b_wins, ties


def section_verdicts(data, tests, arts):
    return "\n".join(["## What reproduced and what did not\n"] + verdict_lines(data, tests, arts))


def verdict_lines(data, tests, arts):
    """One line per claim of the paper: '- *claim* **verdict** evidence'."""
    C = data.d["controllers"]
    lines = []

    # Claim 1: MCS converges faster (to an acceptable solution, in fewer iterations) than MPSO.
    detail, mcs_ahead, mpso_ahead = [], 0, 0
    for c in C:
        m_f, p_f = _faster_count(arts, c, "mcs", "mpso")
        mcs_ahead += m_f
        mpso_ahead += p_f
        readings = [reading("MCS", "MPSO", t) for (cl, label, *_), t in tests
                    if cl == "mcs_vs_mpso" and label.startswith(NAME[c] + ",")]
        detail.append(f"With {NAME[c]}, MCS has the lower aRT at {m_f} of {len(TARGETS)} "
                      f"targets and MPSO at {p_f}; final cost at the paper's budgets: "
                      f"{readings[0]}; with MCS stopped at MPSO's budget: {readings[1]}")
    wins = _count_readings(tests, "mcs_vs_mpso", "MCS")
    if mcs_ahead > mpso_ahead and wins[1] == 0:
        verdict = "**Supported.**"
    elif mpso_ahead > mcs_ahead or wins[1] > wins[0]:
        verdict = "**Not supported: MPSO reaches the targets in fewer evaluations" + (
            ", and ends significantly lower.**" if wins[1] > wins[0] else ".**")
    else:
        verdict = "**Not supported: no clear difference.**"
    lines.append(f"- *MCS converges faster than MPSO* (paper, section VII). {verdict} "
                 + ". ".join(detail) + ". Note that at the paper's settings MCS spends "
                 f"{data.group(C[0], 'mcs')[0]['evaluations']} evaluations and MPSO "
                 f"{data.group(C[0], 'mpso')[0]['evaluations']}: the paper counts iterations, "
                 "and an MCS iteration costs two evaluations per nest.")

    # Claim 2: MISMC better than ISMC, scenario by scenario over the four optimizers.
    verdicts, detail = {}, []
    for scenario in data.d["scenarios"]:
        m_w = i_w = 0
        for (cl, label, *_), t in tests:
            if cl == "mismc_vs_ismc" and label.endswith(", " + scenario) and t.p < SIGNIFICANCE:
                m_w += t.a_lower > 0.5
                i_w += t.a_lower < 0.5
        n_opt = len(data.d["optimizers"])
        if m_w * 2 >= n_opt and i_w == 0:
            verdicts[scenario] = "MISMC"
        elif i_w * 2 >= n_opt and m_w == 0:
            verdicts[scenario] = "ISMC"
        else:
            verdicts[scenario] = None
        m_f = sum(data.falls("mismc", o, scenario) for o in data.d["optimizers"])
        i_f = sum(data.falls("ismc", o, scenario) for o in data.d["optimizers"])
        detail.append(f"{scenario}: MISMC significantly lower with {m_w} of {n_opt} "
                      f"optimizers, ISMC with {i_w}; falls MISMC {m_f}, ISMC {i_f} of "
                      f"{data.n * n_opt}")
    better = [s for s, v in verdicts.items() if v == "MISMC"]
    worse = [s for s, v in verdicts.items() if v == "ISMC"]
    if len(better) == len(verdicts):
        verdict = "**Supported.**"
    elif better:
        verdict = (f"**Partly supported: MISMC is better on {', '.join(better)}, not on "
                   f"{', '.join(s for s in verdicts if s not in better)}.**")
    elif worse:
        verdict = (f"**Not supported: ISMC is better on {', '.join(worse)}, MISMC nowhere.**")
    else:
        verdict = "**Not supported: no consistent difference.**"
    ts = {}
    for c in C:
        values = [settling_or_inf(e) for o in data.d["optimizers"]
                  for e in data.episodes(c, o, "step")]
        settled = sum(1 for v in values if not math.isinf(v))
        ts[c] = f"{miq(values)} s ({settled} of {len(values)} runs settle)"
    lines.append(f"- *MISMC (Adaline) tracks better than ISMC* (Tables 4-5, Figures 5-8). "
                 f"{verdict} ISE of every run's gains, rank-sum test per optimizer ("
                 + "; ".join(detail) + f"). Step settling time (2 %) over all optimizers' "
                 f"runs: MISMC {ts['mismc']}, ISMC {ts['ismc']}; the paper: 2.3-2.37 s "
                 "against 3.1-3.76 s.")

    # Claim 3: the modified algorithms better than the standard ones.
    m_w, s_w, ties = _count_readings(tests, "modified_vs_standard", "modified")
    total = m_w + s_w + ties
    faster = [(c, mod, std) + _faster_count(arts, c, mod, std) for c in C
              for mod, std in paper.STANDARD_OF.items()]
    speed = "; ".join(f"with {NAME[c]}, {NAME[mod]} has the lower aRT at {a} of "
                      f"{len(TARGETS)} targets, {NAME[std]} at {b}"
                      for c, mod, std, a, b in faster)
    if m_w > 0 and s_w == 0 and m_w * 2 >= total:
        verdict = "**Supported.**"
    elif s_w > 0 and m_w == 0:
        verdict = ("**Not supported: where there is a significant difference, the standard "
                   "algorithm is better.**")
    else:
        verdict = "**Not supported in general.**"
    lines.append(f"- *The modified algorithms beat the standard ones* (the paper's motivation "
                 f"for Eqs. 43-49; it does not run PSO or CS). {verdict} At equal evaluations, "
                 f"final step cost: the modified one significantly lower in {m_w} of {total} "
                 f"comparisons, the standard one in {s_w}, neither in {ties}. Speed ({speed}).")

    # The headline: MISMC-MCS has the lowest ISE and settling time of the paper's four.
    paper_combos = [(c, o) for o in paper.TABLES for c in C]
    medians = sorted((stats.median_iqr(data.costs(c, o))[0], c, o) for c, o in paper_combos)
    ranking = ", ".join(f"{NAME[c]}-{NAME[o]} {fmt(m)}" for m, c, o in medians)
    best = medians[0]
    holds = (best[1], best[2]) == ("mismc", "mcs")
    lines.append(f"- *MISMC-MCS is the best of the paper's four combinations.* "
                 f"{'**Supported.**' if holds else '**Not supported.**'} Median step cost, "
                 f"best first: {ranking}.")
    lines.append("- *The printed numbers.* The paper's ISE values (0.0064-0.03 m^2 s) are not "
                 "reachable for a 1 m step with a 2-4 s settling time: an exponential approach "
                 "that settles to 2 % in 2.3 s has ISE = tau/2 = 0.29 m^2 s, and the robot, "
                 "which must roll back before it can lean forward, does worse; the engine's "
                 "ISEs are accordingly one to two orders of magnitude above the paper's. The paper's "
                 "printed gains, all positive, let the robot fall here (table rows \"paper's "
                 "gains run here\"; docs/controllers.md section 4 explains why no all-positive "
                 "gain vector is stable), so the tuned gains cannot be compared value by value "
                 "either: compare the rankings, the settling times and the falls.")
    return lines


# ---- the second comparison: the default boxes, and random search ----------------------------

_VERDICT = re.compile(r"^- \*(.+?)\*.*?\*\*(.+?)\*\*")


def _verdicts(lines):
    """{claim: verdict} of verdict_lines' output (the lines without a bold verdict skipped)."""
    out = {}
    for line in lines:
        m = _VERDICT.match(line)
        if m:
            out[m.group(1)] = m.group(2)
    return out


def _coarse(verdict):
    """Supported, Partly supported or Not supported: a verdict without its reason."""
    for word in ("Partly supported", "Not supported", "Supported"):
        if verdict.startswith(word):
            return word
    return verdict


def _analyse(data):
    tests = [(row, stats.RankSum(row[4], row[5])) for row in rank_sum_rows(data)]
    return tests, art_table(data)


def section_default_box(paper_data, paper_lines, d):
    """The paper's claims again in the plugins' default boxes, and each optimizer against
    uniform random search at the same budget."""
    data = Data(d)
    tests, arts = _analyse(data)
    lines = verdict_lines(data, tests, arts)
    before, after = _verdicts(paper_lines), _verdicts(lines)
    claims = [c for c in before if c in after]
    flipped = [c for c in claims if _coarse(before[c]) != _coarse(after[c])]
    reworded = [c for c in claims if c not in flipped and before[c] != after[c]]
    kept = [c for c in claims if before[c] == after[c]]
    C, base = d["controllers"], d["baseline"]
    any_report = data.group(C[-1], base)[0]
    boxes = {c: {p["name"]: p for p in data.group(c, base)[0]["parameters"]} for c in C}
    box_rows = [(name,) + tuple(f"[{boxes[c][name]['lower']:g}, {boxes[c][name]['upper']:g}]"
                                f" {boxes[c][name]['scale']}" if name in boxes[c] else "-"
                                for c in C)
                for name in dict.fromkeys(n for c in C for n in boxes[c])]
    change = lambda c: (f"*{c.rstrip('.')}*: {before[c]} (paper box) becomes {after[c]}"  # noqa
                        " (default box)")
    out = ["## The same comparison in the default boxes, beside random search\n\n"
           "The paper gives no search box, and its claims are about its optimizers, so they "
           "should not depend on the box. Here the whole grid is run again, seeds 1 to "
           f"{data.n}, the same populations and iterations, in the plugins' default boxes (`tuner plugins`, derived "
           "from a study of where the optima lie, docs/controllers.md) with their scales (phi "
           "and gamma searched in log10), still from a uniform first swarm (`--no-warm-start`), "
           f"and `{base}` (uniform random search in the box, population "
           f"{d['settings'][base]['population']}, {d['settings'][base]['iterations']} "
           f"iterations, {any_report['evaluations']} evaluations, the MCS budget) beside them. "
           "The boxes:\n\n"
           + _table(("gain",) + tuple(f"{NAME[c]} default box, scale" for c in C), box_rows),
           "### Verdicts in the default boxes\n\n"
           + ("**Verdicts that change with the box:** " + "; ".join(map(change, flipped)) + "."
              if flipped else "**No verdict changes with the box.**")
           + (" Same verdict, other evidence: " + "; ".join(map(change, reworded)) + "."
              if reworded else "")
           + (" Unchanged: " + "; ".join(f"*{c.rstrip('.')}*" for c in kept) + "."
              if kept else "")
           + "\n\n" + "\n".join(lines[:-1])]  # the printed-numbers note holds for both boxes
    rows, beats, loses = [], {c: [] for c in C}, {c: [] for c in C}
    paper_costs = {(c, o): paper_data.costs(c, o) for c in C for o in d["optimizers"]}
    for c in C:
        for o in d["optimizers"]:
            budget = data.group(c, o)[0]["evaluations"]
            ours, rnd = data.costs(c, o), data.cost_at(c, base, budget)
            rnd_evals = max(e for e, _ in reports.convergence(data.group(c, base)[0])
                            if e <= budget)
            t = stats.RankSum(ours, rnd)
            if t.p < SIGNIFICANCE:
                (beats if t.a_lower > 0.5 else loses)[c].append(NAME[o])
            rows.append((f"{NAME[c]}-{NAME[o]}", budget, miq(paper_costs[(c, o)], "fell"),
                         miq(ours, "fell"), f"{miq(rnd, 'fell')} (at {rnd_evals})",
                         fmt_p(t.p), f"{t.a_lower:.2f}", reading(NAME[o], base, t)))
        rows.append((f"{NAME[c]}-{base}", any_report["evaluations"], "-",
                     miq(data.costs(c, base), "fell"), "", "", "", ""))
    summary = " ".join(
        f"With {NAME[c]}, significantly better than random search: "
        f"{', '.join(beats[c]) or 'none'}; significantly worse: {', '.join(loses[c]) or 'none'}."
        for c in C)
    out.append("### Against random search\n\n"
               "Step cost of each run's best gains, median [IQR], in the paper's box (the "
               f"tables above, {paper_data.n} seeds) and in the default box ({data.n} seeds); random search in the "
               "default box stopped at the same budget (read from its history, so at the last "
               "multiple of its population of 25 within the budget, in brackets); the "
               "two-sided rank-sum test of the optimizer against random search in the default "
               f"box, and P(optimizer lower). {summary}\n\n"
               + _table(("combination", "evaluations", "paper box", "default box",
                         f"{base}, default box, same budget", "p", "P(optimizer lower)",
                         "reading"), rows))
    return "\n\n".join(out)


def write_document(path, d):
    data = Data(d)
    tests, arts = _analyse(data)
    minutes = d["wall_s"] / 60
    header = (
        "# Reproducing Karam & Mjeed 2018: Tables 4-5 and Figures 5-8\n\n"
        "<!-- Generated by tools/reproduce; edits are overwritten. -->\n\n"
        f"Generated by `{d['command']}` on {d['date']} from commit {_git_commit(d['repo'])}: "
        f"**{data.n} seeds** (1 to {data.n}) per combination, {len(d['controllers'])} "
        f"controllers x {len(d['optimizers'])} optimizers = "
        f"{len(d['controllers']) * len(d['optimizers']) * data.n} tuning runs, then every run's "
        f"gains on {len(d['scenarios'])} scenarios; {d['commands']} tuner processes, "
        f"{d['jobs']} at a time, single-threaded each. **Wall time {d['wall_s']:.0f} s "
        f"({minutes:.1f} min)** on this machine ({os.cpu_count()} cores; 1-minute load average "
        f"{d['load_at_start']:.1f} when it started), after the build"
        + (f"; {d['reused']} tuning reports were reused from an earlier run" if d["reused"]
           else "") + ". Rerun the command to regenerate this page and its figures.\n\n"
        "The paper tunes each controller once with each optimizer and prints that run. Here "
        "every combination runs over many seeds, so each number below is a median with its "
        "interquartile range, and differences are tested. The engine implements the paper's "
        "equations with their signs corrected (docs/plant.md, docs/controllers.md); read the paper's numbers "
        "beside ours for rankings and orders of magnitude, not digits.\n\n"
        "**Which box.** Every table up to the figures uses the paper's set-up: the boxes of "
        "the Settings section (the plugins' default boxes when this reproduction was first "
        "made), linear scales, a uniform first swarm. The last section runs the same grid in "
        "the plugins' current default boxes, with `random` search beside the paper's four "
        "optimizers, and says which verdicts change with the box.")
    body = [header, section_verdicts(data, tests, arts), section_settings(data),
            section_paper_tables(data), section_scenarios(data), section_median_seed(data),
            section_rank_sum(tests), section_art(data, arts), section_figures(data)]
    if d.get("default_box"):
        body.append(section_default_box(data, verdict_lines(data, tests, arts), d["default_box"]))
    text = "\n\n".join(body) + "\n"
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)
