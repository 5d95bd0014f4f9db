"""Part (c) of docs/tuning.md: the convergence benchmark at a long budget, our optimizers against
pagmo2's, from the JSON of one `tuner_bench` process per benchmark (kept for --reuse)."""
import itertools
import json
import math
import os
import subprocess
import time

from . import stats

HEADING = "## (c) Convergence speed against pagmo2"
# Our cmaes and de at their defaults (pso and random, far behind in an earlier run, are left out
# to save CPU), and three configurations (bench/bench_support.cpp,
# convergence_optimizers): cmaes_p30 at pagmo2's cmaes settings, jde as pagmo2's sade runs jDE,
# jde_pb that jDE with JADE's current-to-pbest/1 mutation and archive.
OURS = ("cmaes", "cmaes_p30", "de", "jde", "jde_pb")
PAGMO = ("cmaes", "sade", "de1220", "pso_gen")
# The buildable problems (NAME_24V: 24 V, tilt and commanded-voltage constraints) are measured
# for the best of ours on the paper's problem, against all four of pagmo2's: CPU is scarce.
# cmaes_p30_1run is cmaes_p30 without restarts, which on the buildable problems stop runs still
# climbing out of the infeasible band; cmaes_p50_active is one run at population 50 with the
# active covariance update.
OURS_BUILDABLE = ("cmaes_p30", "cmaes_p30_1run", "cmaes_p50_active", "jde", "jde_pb")
PROBLEMS = ("ismc", "mismc", "ismc_24V", "mismc_24V")


class BenchFailed(Exception):
    pass


def ours_for(problem):
    return OURS_BUILDABLE if problem.endswith("_24V") else OURS


def benchmarks(problem):
    """(label, Google Benchmark name) of the comparison, ours and pagmo2's interleaved so that an
    interrupted run has some of both."""
    out = []
    for ours, theirs in itertools.zip_longest(ours_for(problem), PAGMO):
        if ours:
            out.append((ours, f"BM_Convergence/{problem}/{ours}"))
        if theirs:
            out.append((f"pagmo {theirs}", f"BM_Pagmo/{problem}/{theirs}"))
    return out


def bench_args(bench, name, evaluations, seeds):
    # One thread, ours and pagmo2's alike, at low priority: the machine is shared, so the CPU time
    # is the figure that carries over, and the wall time is what this machine gave.
    return ["nice", "-n", "10", bench, f"--tuner_max_evaluations={evaluations}",
            f"--tuner_seeds={seeds}", "--tuner_threads=1", f"--benchmark_filter=^{name}/",
            "--benchmark_format=json"]


def _load(path, name, evaluations, seeds):
    """The benchmark's entry of a complete JSON of the same settings, or None."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, json.JSONDecodeError):
        return None
    ctx = data.get("context", {})
    if (ctx.get("tuner_max_evaluations"), ctx.get("tuner_seeds"), ctx.get("tuner_threads"),
            ctx.get("tuner_build_type")) != (str(evaluations), str(seeds), "1", "Release"):
        return None
    runs = [b for b in data.get("benchmarks", []) if b["name"].startswith(name + "/")]
    if len(runs) != 1 or runs[0].get("error_occurred"):
        return None
    return dict(runs[0], load_avg=ctx.get("load_avg", [math.nan])[0])


def run_benchmarks(bench, work_dir, controllers, evaluations, seeds, reuse):
    """({(controller, label): benchmark entry}, how many were reused); runs what --reuse cannot
    keep, one at a time."""
    os.makedirs(work_dir, exist_ok=True)
    out, reused = {}, 0
    for c in controllers:
        for label, name in benchmarks(c):
            path = os.path.join(work_dir, name.replace("/", "_") + ".json")
            entry = _load(path, name, evaluations, seeds) if reuse else None
            reused += entry is not None
            if entry is None:
                started = time.monotonic()
                with open(path + ".tmp", "w", encoding="utf-8") as f:
                    done = subprocess.run(bench_args(bench, name, evaluations, seeds), stdout=f,
                                          stderr=subprocess.PIPE, text=True)
                if done.returncode != 0:
                    message = (done.stderr.strip().splitlines() or ["(no message)"])[-1]
                    raise BenchFailed(f"{' '.join(bench_args(bench, name, evaluations, seeds))}:"
                                      f" exit {done.returncode}: {message}")
                os.replace(path + ".tmp", path)
                entry = _load(path, name, evaluations, seeds)
                if entry is None:
                    raise BenchFailed(f"{path}: no result for {name} (did it report an error?)")
                print(f"[convergence] {name} {time.monotonic() - started:.0f} s", flush=True)
            out[(c, label)] = entry
    return out, reused


def targets(entry):
    return sorted((float(k.split("@")[1]) for k in entry if k.startswith("evals_to@")),
                  reverse=True)


def _key(t):
    return f"{t:g}"


def _finals(entry):
    return [entry[f"final_cost@seed{k}"] for k in range(1, int(entry["seeds"]) + 1)]


def _to(entry, what, t, digits):
    v = entry[f"{what}_to@{_key(t)}"]
    return "never" if v < 0 else f"{v:.{digits}f}"


def _fastest(rs, labels, t):
    reached = [(rs[label][f"evals_to@{_key(t)}"], label) for label in labels
               if rs[label][f"evals_to@{_key(t)}"] >= 0]
    if not reached:
        return f"{_key(t)}: none"
    best = min(v for v, _ in reached)
    return f"{_key(t)}: " + ", ".join(f"`{label}`" for v, label in reached if v == best) + \
        f" ({best:.0f})"


def _per_target(title, first, labels, rs, ts, first_cell, cell):
    """A table of one row per optimizer: `first` column, then one cell per target."""
    out = ["", f"### {title}", "", f"| optimizer | {first} | "
           + " | ".join(f"to {_key(t)}" for t in ts) + " |", "|---|---|" + "---|" * len(ts)]
    for label in labels:
        e = rs[label]
        out.append(f"| {label} | {first_cell(e)} | " + " | ".join(cell(e, t) for t in ts) + " |")
    return out


def part_c(bench, work_dir, controllers, evaluations, seeds, reuse, command):
    results, reused = run_benchmarks(bench, work_dir, controllers, evaluations, seeds, reuse)
    loads = [e["load_avg"] for e in results.values()]
    walls = [e["real_time"] for e in results.values()]
    cpus = [e["cpu_time"] for e in results.values()]
    shares = [c / w for c, w in zip(cpus, walls)]
    out = [HEADING, "",
           f"Generated by `{command}`: for each of {', '.join(controllers)}, one"
           f" `build/bin/tuner_bench` process per benchmark (the exact command:"
           f" `{' '.join(bench_args('build/bin/tuner_bench', 'NAME', evaluations, seeds))}`,"
           " NAME one of `BM_Convergence/C/{" + ",".join(OURS) + "}` (C_24V: `{"
           + ",".join(OURS_BUILDABLE) + "}`) and `BM_Pagmo/C/{"
           + ",".join(PAGMO) + "}`), its JSON kept in the work folder"
           + (f" ({reused} of {len(results)} reused from an earlier run of the same commands)"
              if reused else "") + ". The problem: the step"
           " tuning of the controller on its default box (bench/convergence_bench.cpp,"
           f" bench/pagmo_bench.cpp), a budget of {evaluations} evaluations, seeds 1 to {seeds},"
           " every run from a uniform first population (no warm start, for ours and pagmo2's"
           " alike); C_24V is the buildable one, the same step with `--set Vmax=24 --constraint"
           " max_abs_theta<=0.3 --constraint max_abs_u_commanded<=24`, whose cost both sides get"
           " from the engine's feasibility-first ranking. Ours run with the iterations the budget"
           " allows, `cmaes` and `de` at their defaults (`cmaes` with IPOP restarts; `pso` and"
           " `random`, far behind in an earlier run, are left out to save CPU), `cmaes_p30` as `--optimizer cmaes --population 30 --opt sigma0=0.5"
           " --opt start=1`, `cmaes_p30_1run` (C_24V only) as `cmaes_p30` with `--opt restarts=0`,"
           " `cmaes_p50_active` (C_24V only) as `cmaes_p30_1run` at `--population 50` with"
           " `--opt active=1` (the active covariance update, docs/optimizers.md),"
           " `jde` as `--optimizer de --population 20 --opt variant=2 --opt"
           " crossover=1 --opt bounds=1`, `jde_pb` as `jde` with `--opt mutation=1`"
           " (current-to-pbest/1 with an archive, docs/optimizers.md); pagmo2's at population 30 for"
           f" {(evaluations - 30) // 30} generations. The {len(results) * seeds} runs took"
           f" {sum(e['cpu_time'] for e in results.values()) / 60:.1f} min of CPU in all; each"
           f" benchmark process ({seeds} runs) took {min(walls) / 60:.0f}-{max(walls) / 60:.0f}"
           f" min of wall time for {min(cpus):.0f}-{max(cpus):.0f} s of CPU, that is"
           f" {100 * min(shares):.0f}-{100 * max(shares):.0f} % of a core"
           + ("; at that share more did not fit the time available"
              " (`--convergence-seeds`, `--convergence-controllers ismc,mismc` for more)."
              if seeds < 10 or len(controllers) < 2 else "."), "",
           "**How it was measured.** Everything runs on one thread (`--tuner_threads=1`), ours"
           " and pagmo2's, so pagmo2's serial `cmaes`, `sade` and `de1220` are not at a"
           " disadvantage. *Evaluations to a target* (the primary figure; it does not depend on"
           " the machine) are counted at the end of the iteration or generation that first"
           " reaches it, the median over the seeds; `never` when the median seed does not reach"
           " it, and in brackets how many seeds did. *CPU s* is the process's CPU time"
           " (std::clock) at that point, *wall s* the steady clock; the machine was shared with"
           " other work (1-minute load average at the start of the benchmark processes"
           f" {min(loads):.1f} to {max(loads):.1f} on 2 cores, and the runs at `nice -n 10`), so"
           " wall times are stretched by a varying factor and the CPU times are the figures to"
           " compare."]
    for c in controllers:
        labels = [label for label, _ in benchmarks(c)]
        rs = {label: results[(c, label)] for label in labels}
        ts = targets(rs[labels[0]])
        out += _per_target(f"{c}: evaluations to each target (step ISE, m^2 s)",
                           "evaluations per run", labels, rs, ts,
                           lambda e: f"{e['evaluations_per_run']:.0f}",
                           lambda e, t: f"{_to(e, 'evals', t, 0)}"
                                        f" ({e['reached@' + _key(t)]:.0f}/{seeds})")
        out += _per_target(f"{c}: CPU and wall time to each target, s (CPU / wall)",
                           "CPU ms per evaluation", labels, rs, ts,
                           lambda e: f"{1e3 * e['cpu_s_per_evaluation']:.2f}",
                           lambda e, t: f"{_to(e, 'cpu_s', t, 2)} / {_to(e, 'wall_s', t, 2)}")
        out += ["", "Fewest evaluations to each target (median seed): " + "; ".join(
            _fastest(rs, labels, t) for t in ts) + "."]
        out += ["", f"### {c}: final cost over {seeds} seeds", "",
                "| optimizer | median | best | worst |", "|---|---|---|---|"]
        for label in labels:
            e = rs[label]
            out.append(f"| {label} | {e['final_cost_median']:.4g} | {e['final_cost_best']:.4g} |"
                       f" {e['final_cost_worst']:.4g} |")
        ours = min(ours_for(c), key=lambda o: rs[o]["final_cost_median"])
        cmaes = min((o for o in ours_for(c) if o.startswith("cmaes")),
                    key=lambda o: rs[o]["final_cost_median"])
        theirs = min(PAGMO, key=lambda o: rs["pagmo " + o]["final_cost_median"])
        out += ["", _verdict(f"best of ours <= best of pagmo2's four), {c}", "Best of ours", ours,
                             rs[ours], "best of pagmo2's", theirs, rs["pagmo " + theirs], seeds)]
        out += ["", _verdict(f"our cmaes <= pagmo2's cmaes), {c}", "Ours", cmaes, rs[cmaes],
                             "pagmo2's", "cmaes", rs["pagmo cmaes"], seeds)]
    return out


def _verdict(what, ours_title, ours, a, theirs_title, theirs, b, seeds):
    """One target line: met when a's median final cost is <= b's, with the rank-sum test."""
    test = stats.RankSum(_finals(a), _finals(b))
    met = a["final_cost_median"] <= b["final_cost_median"]
    return (f"**Target (median final cost over {seeds} seeds, {what}: {'met' if met else 'not met'}"
            f".** {ours_title}: `{ours}`, median {a['final_cost_median']:.4g}; {theirs_title}:"
            f" `{theirs}`, median {b['final_cost_median']:.4g} (ours / pagmo2's ="
            f" {a['final_cost_median'] / b['final_cost_median']:.3f}). Two-sided rank-sum test of"
            f" the two sets of {seeds} final costs: p = {test.p:.2g},"
            f" P(ours lower) = {test.a_lower:.2f}.")
