#!/usr/bin/env python3
"""Turns one run of bench/run_benchmarks.sh into the tables of docs/benchmarks.md: reads the JSON of
tuner_bench (--benchmark_format=json) and of bench/peers/twsb_scipy.py --json, derives what needs
two measurements of the same run (speedup and parallel efficiency, per-evaluation ratios against
pagmo2, per-episode ratios against Python, the engine against the plain scalar loop), and says for
each target of issues 6 and 15 whether it is met.

    summarize.py --bench tuner_bench.json --peer scipy.json [--default-run default_run.json]
                 [--load-start "..."] [--load-end "..."]

default_run.json is bench/time_runs.sh --json's (the default tuner run's wall time). The lanes row
of issue 15 reads BM_Lanes/ismc's candidate_steps/s counter when the build has it.

Exits 1 if a benchmark reported an error (a benchmark that could not measure what it should).
"""
import argparse
import json
import os
import platform
import re
import sys

TIME_UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
OURS = ["mpso", "mcs", "pso", "cs", "cmaes", "de", "random"]
PAGMO = ["pso_gen", "sade", "de1220", "cmaes"]
TUNED = ["ismc", "mismc"]


def machine():
    model = "unknown"
    with open("/proc/cpuinfo") as fh:
        for line in fh:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    ram_gib = 0.0
    with open("/proc/meminfo") as fh:
        for line in fh:
            if line.startswith("MemTotal:"):
                ram_gib = int(line.split()[1]) / 2 ** 20
                break
    return model, os.cpu_count(), ram_gib


def load_runs(path):
    with open(path) as fh:
        doc = json.load(fh)
    runs = {}
    for b in doc["benchmarks"]:
        # Google Benchmark appends the fixed settings: /iterations:1, /real_time.
        name = re.sub(r"/(iterations:\d+|real_time)", "", b["name"])
        runs[name] = b
    return doc["context"], runs


def seconds(run, field="real_time"):
    return run[field] * TIME_UNITS[run["time_unit"]]


def fmt(v, digits=3):
    if v is None:
        return "n/a"
    return f"{v:.{digits}g}"


def ms(v):
    return "n/a" if v is None else f"{1e3 * v:.3f}"


def verdict(ok):
    return "**met**" if ok else "**not met**"


class Report:
    def __init__(self):
        self.errors = []
        self.lines = []

    def out(self, text=""):
        self.lines.append(text)

    def table(self, header, rows):
        self.out("| " + " | ".join(header) + " |")
        self.out("|" + "|".join("---" for _ in header) + "|")
        for r in rows:
            self.out("| " + " | ".join(str(c) for c in r) + " |")
        self.out()

    def get(self, runs, name):
        run = runs.get(name)
        if run is None:
            return None
        if run.get("error_occurred"):
            self.errors.append(f"{name}: {run.get('error_message', 'error')}")
            return None
        return run


def summarize(args):
    context, runs = load_runs(args.bench)
    with open(args.peer) as fh:
        peer = json.load(fh)
    rep = Report()
    model, cpus, ram = machine()

    rep.out("## Machine and run")
    rep.out()
    rep.out(f"- CPU: {model}, {cpus} logical CPUs (nproc), {ram:.1f} GiB RAM; {platform.system()} "
            f"{platform.release()}")
    rep.out(f"- load average (1, 5, 15 min) at start: {args.load_start or 'n/a'}; at end: "
            f"{args.load_end or 'n/a'}")
    build_type = context.get("tuner_build_type", "?")
    if build_type != "Release":
        rep.out(f"- WARNING: tuner_bench was built as '{build_type}', not Release: its times mean "
                "nothing")
    rep.out(f"- tuner_bench: {build_type} build, seeds per convergence run "
            f"{context.get('tuner_seeds', '?')}, iterations "
            f"{context.get('tuner_iterations', '?')}; Python {peer.get('python', '?')}")
    rep.out()

    # Episode throughput.
    rep.out("## Episode throughput (one thread, dt = 1 ms, 10 s step, default gains)")
    rep.out()
    rows = []
    episode = {}

    def per_step(r, field):
        return 1e9 * seconds(r, field) / r["steps_per_episode"]

    for c in ["state-feedback", "lqr", "ismc", "mismc"]:
        r = rep.get(runs, f"BM_Episode/{c}")
        if r is None:
            continue
        episode[c] = r
        rows.append([c, ms(seconds(r)), ms(seconds(r, "cpu_time")),
                     f"{per_step(r, 'real_time'):.1f}", f"{per_step(r, 'cpu_time'):.1f}",
                     f"{r['steps/s'] / 1e6:.2f}", f"{r['episodes/s']:.0f}",
                     f"{r['allocations_per_episode']:.0f}", f"{r['allocations_per_step']:.3g}",
                     f"{r['ise']:.6g}"])
    rep.table(["controller", "ms/episode (wall)", "ms/episode (CPU)", "ns/step (wall)",
               "ns/step (CPU)", "Msteps/s", "episodes/s", "heap allocations/episode",
               "heap allocations/step", "ISE (m^2 s)"], rows)
    allocations_per_step = max((r["allocations_per_step"] for r in episode.values()), default=None)

    # The engine against a plain scalar loop of the same ISMC episode, in this one run.
    loop = rep.get(runs, "BM_ReferenceLoop/ismc")
    engine_vs_loop = None
    if loop is not None and "ismc" in episode:
        ismc = episode["ismc"]
        engine_ns = per_step(ismc, "real_time")
        engine_cpu_ns = per_step(ismc, "cpu_time")
        engine_vs_loop = per_step(loop, "real_time") / engine_ns
        rep.out("The same ISMC episode as a plain scalar loop (bench/reference_loop_bench.cpp: no "
                "engine types, RK4, analytic affine model, -O3; its ISE is checked against the "
                "engine's):")
        rep.out()
        rows = [["engine, BM_Episode/ismc", f"{engine_ns:.1f}", f"{engine_cpu_ns:.1f}",
                 f"{ismc['ise']:.12g}", "", "1", "1"]]
        for name, what in [("ismc", "plain loop"),
                           ("ismc_separate_model", "plain loop, model's sin/cos kept apart")]:
            r = rep.get(runs, f"BM_ReferenceLoop/{name}")
            if r is None:
                continue
            ns, cpu_ns = per_step(r, "real_time"), per_step(r, "cpu_time")
            rows.append([f"{what}, BM_ReferenceLoop/{name}", f"{ns:.1f}", f"{cpu_ns:.1f}",
                         f"{r['ise']:.12g}", f"{r['ise_relative_difference']:.2g}",
                         f"{ns / engine_ns:.3f}", f"{cpu_ns / engine_cpu_ns:.3f}"])
        rep.table(["implementation", "ns/step (wall)", "ns/step (CPU)", "ISE (m^2 s)",
                   "ISE relative difference", "engine / this (wall)", "engine / this (CPU)"], rows)
        rep.out(f"Engine / plain loop, steps per second (wall): **{engine_vs_loop:.3f}** "
                "(goal >= 1.0).")
        rep.out()

    rows = []
    for part in ["plant/derivative", "plant/rk4_step", "plant/affine", "update/state-feedback",
                 "update/lqr", "update/ismc", "update/mismc"]:
        r = rep.get(runs, f"BM_StepCost/{part}")
        if r is not None:
            rows.append([part, f"{1e9 * seconds(r):.1f}", f"{1e9 * seconds(r, 'cpu_time'):.1f}"])
    if rows:
        rep.out("Per-step pieces (one call each; an episode step is one rk4_step plus one update):")
        rep.out()
        rep.table(["call", "ns (wall)", "ns (CPU)"], rows)

    # Batch scaling, and pagmo's thread_bfe on the same batch.
    rep.out("## Batch of 30 candidates: 1 vs 2 threads, and pagmo2 thread_bfe on the same batch")
    rep.out()
    rep.out("Paired (the verdicts use these): each pair times the same batch back to back, the ratio "
            "is the median over the pairs; 'other cores' is how many cores other processes kept "
            "busy meanwhile (0 = a quiet machine).")
    rep.out()
    rows = []
    efficiency = {}
    bfe_ratio = {}
    for c in ["ismc", "lqr"]:
        sp = rep.get(runs, f"BM_Batch30Speedup/{c}")
        vs = rep.get(runs, f"BM_TunerVsThreadBfe30/{c}")
        if sp is None or vs is None:
            continue
        efficiency[c] = (sp["efficiency"], sp["other_processes_cores"])
        bfe_ratio[c] = (vs["tuner_over_pagmo"], vs["other_processes_cores"])
        rows.append([c, f"{sp['threads_1_ms']:.2f}", f"{sp['threads_2_ms']:.2f}",
                     f"{sp['speedup']:.3f}", f"{sp['efficiency']:.3f}",
                     f"{sp['other_processes_cores']:.2f}", f"{vs['tuner_ms'] / 30:.3f}",
                     f"{vs['pagmo_thread_bfe_ms'] / 30:.3f}", f"{vs['tuner_over_pagmo']:.3f}",
                     f"{vs['other_processes_cores']:.2f}", f"{int(sp['pairs'])}"])
    rep.table(["controller", "1 thread (ms/batch)", "2 threads (ms/batch)", "speedup",
               "efficiency", "other cores", "tuner ms/eval (2 thr)", "pagmo bfe ms/eval (2 thr)",
               "tuner / pagmo", "other cores", "pairs"], rows)
    rows = []
    for c in ["ismc", "lqr"]:
        one = rep.get(runs, f"BM_Batch30/{c}/threads:1")
        two = rep.get(runs, f"BM_Batch30/{c}/threads:2")
        p1 = rep.get(runs, f"BM_PagmoThreadBfe30/{c}/threads:1")
        p2 = rep.get(runs, f"BM_PagmoThreadBfe30/{c}/threads:2")
        if None in (one, two, p1, p2):
            continue
        t1, t2, pt1, pt2 = seconds(one), seconds(two), seconds(p1), seconds(p2)
        rows.append([c, ms(t1), ms(t2), f"{t1 / t2:.3f}", ms(pt1), ms(pt2), f"{pt1 / pt2:.3f}"])
    rep.out("Separate Google Benchmark runs (each one timed for 0.5 s, one after the other):")
    rep.out()
    rep.table(["controller", "tuner 1 thr (ms/batch)", "tuner 2 thr (ms/batch)", "tuner speedup",
               "pagmo bfe 1 thr (ms/batch)", "pagmo bfe 2 thr (ms/batch)", "pagmo speedup"], rows)
    rows = []
    for c in ["ismc", "lqr"]:
        one = rep.get(runs, f"BM_Batch30/{c}/threads:1")
        two = rep.get(runs, f"BM_Batch30/{c}/threads:2")
        if None not in (one, two):
            rows.append([c, f"{one['episodes/s']:.0f}", f"{two['episodes/s']:.0f}",
                         f"{two['episodes/s'] / one['episodes/s']:.3f}"])
    if rows:
        rep.out("Episodes per second of the engine's evaluator on the 30-candidate batch (wall time):")
        rep.out()
        rep.table(["controller", "1 thread (episodes/s)", "2 threads (episodes/s)", "2 / 1"], rows)

    # Optimizer overhead.
    rep.out("## Optimizer overhead (ISMC step tuning, 2 threads, default population x 20 iterations)")
    rep.out()
    rows = []
    overhead = {}
    for o in OURS:
        r = rep.get(runs, f"BM_OptimizerOverhead/{o}")
        if r is None:
            continue
        overhead[o] = r["overhead_percent"]
        rows.append([o, f"{r['ask_tell_us_per_iteration']:.1f}",
                     f"{r['evaluate_ms_per_iteration']:.2f}", f"{r['overhead_percent']:.4f}",
                     f"{r['loop_percent']:.4f}"])
    rep.table(["optimizer", "ask+tell (us/iteration)", "evaluation (ms/iteration)",
               "overhead (% of evaluation)", "rest of tune() (%)"], rows)

    # Whole runs on 1 and 2 threads, and where their wall time goes (issue 31).
    rows, parts = [], []
    for name, what in [("mpso_ismc_step_seed1", "mpso on ismc, step, seed 1 (lanes)"),
                       ("default", "default: mcs on mismc (scalar)")]:
        r = rep.get(runs, f"BM_RunScaling/{name}")
        if r is None:
            continue
        rows.append([what, f"{r['threads_1_command_ms']:.1f}", f"{r['threads_2_command_ms']:.1f}",
                     f"{r['speedup_command']:.3f}", f"{r['threads_1_search_ms']:.1f}",
                     f"{r['threads_2_search_ms']:.1f}", f"{r['speedup_search']:.3f}",
                     f"{r['other_processes_cores']:.2f}", f"{int(r['pairs'])}"])
        for t in (1, 2):
            k = f"threads_{t}_"
            parts.append([what, str(t)] + [f"{r[k + p + '_ms']:.1f}" for p in
                         ("setup", "search", "search_serial", "best", "report", "command")])
    if rows:
        rep.out("## Whole runs on 1 and 2 threads (BM_RunScaling)")
        rep.out()
        rep.out("Each pair runs the command in this process on 1 thread, then on 2 (plugins "
                "loaded, search, re-simulation of the best, report written); medians over the "
                "pairs, speedup = median of the per-pair ratios.")
        rep.out()
        rep.table(["run", "command 1 thr (ms)", "command 2 thr (ms)", "speedup", "search 1 thr "
                   "(ms)", "search 2 thr (ms)", "search speedup", "other cores", "pairs"], rows)
        rep.out("Where the wall time goes (ms, medians): set-up (timing.setup_s), search "
                "(timing.wall_s) and its serial part (wall_s - evaluation_s), re-simulation of "
                "the best (timing.best_s), report and summary (the rest of the command):")
        rep.out()
        rep.table(["run", "threads", "set-up", "search", "of it serial", "best", "report",
                   "command"], parts)

    # Convergence, ours and pagmo's.
    conv = {}
    for c in TUNED:
        entries = [(o, f"BM_Convergence/{c}/{o}") for o in OURS] + \
                  [("pagmo " + a, f"BM_Pagmo/{c}/{a}") for a in PAGMO]
        got = [(label, rep.get(runs, name)) for label, name in entries]
        got = [(label, r) for label, r in got if r is not None]
        if not got:
            continue
        targets = sorted({k.split("@", 1)[1] for _, r in got for k in r if k.startswith("evals_to@")},
                         key=float, reverse=True)
        seeds = int(got[0][1]["seeds"])
        rep.out(f"## Convergence on 2 threads: {c.upper()} step tuning, median over {seeds} seeds")
        rep.out()
        header = ["optimizer", "final cost (median)", "best", "worst"]
        for t in targets:
            header += [f"evals to {t} (reached)", f"wall s to {t}"]
        header += ["ms/eval", "steps/eval", "ns/step (wall)"]
        rows = []
        for label, r in got:
            row = [label, fmt(r["final_cost_median"], 4), fmt(r["final_cost_best"], 4),
                   fmt(r["final_cost_worst"], 4)]
            for t in targets:
                e, w = r[f"evals_to@{t}"], r[f"wall_s_to@{t}"]
                n = int(r[f"reached@{t}"])
                row += [("never" if e < 0 else f"{e:.0f}") + f" ({n}/{seeds})",
                        "never" if w < 0 else f"{w:.3f}"]
            row += [ms(r["wall_s_per_evaluation"]), f"{r['steps_per_evaluation']:.0f}",
                    f"{r['wall_ns_per_step']:.0f}"]
            rows.append(row)
        rep.table(header, rows)
        conv[c] = (got, targets)
        ours = [(label, r) for label, r in got if not label.startswith("pagmo")]
        theirs = [(label, r) for label, r in got if label.startswith("pagmo")]
        if ours and theirs:
            best_ours = min(ours, key=lambda x: x[1]["final_cost_median"])
            best_theirs = min(theirs, key=lambda x: x[1]["final_cost_median"])
            a, b = best_ours[1]["final_cost_median"], best_theirs[1]["final_cost_median"]
            who = "pagmo2 beats ours" if b < a else "ours is at least as good"
            rep.out(f"Best median final cost on {c}: ours {best_ours[0]} {a:.4g}, pagmo2 "
                    f"{best_theirs[0].split()[1]} {b:.4g}: {who}.")
            rep.out()

    # Python peers.
    rep.out("## The same episode in Python (state-feedback, default gains, 10 s step)")
    rep.out()
    rows = []
    ratios = {}
    sf = episode.get("state-feedback")
    if sf:
        tuner_step = seconds(sf) / sf["steps_per_episode"]
        tuner_step_cpu = seconds(sf, "cpu_time") / sf["steps_per_episode"]
        rows.append(["tuner (C++)", ms(seconds(sf)), ms(seconds(sf, "cpu_time")), "1", "1",
                     f"{sf['ise']:.12g}"])
    for v, r in peer["variants"].items():
        wall_step = r["episode_s_median"] / r["steps"]
        cpu_step = r["episode_cpu_s_median"] / r["steps"]
        if sf:
            ratios[v] = wall_step / tuner_step
        rows.append([v, ms(r["episode_s_median"]), ms(r["episode_cpu_s_median"]),
                     f"{wall_step / tuner_step:.0f}" if sf else "n/a",
                     f"{cpu_step / tuner_step_cpu:.0f}" if sf else "n/a", f"{r['ise']:.12g}"])
    rep.table(["implementation", "ms/episode (wall)", "ms/episode (CPU)", "times slower (wall)",
               "times slower (CPU)", "ISE"], rows)

    # The four targets of issue 6.
    rep.out("## Targets of issue 6")
    rep.out()
    rows = []
    if "ismc" in efficiency:
        e, others = efficiency["ismc"]
        rows.append(["parallel efficiency, 30-candidate ISMC batch, 2 cores", ">= 0.95",
                     f"{e:.3f} (other processes: {others:.2f} cores)", verdict(e >= 0.95)])
    if overhead:
        worst = max(overhead, key=overhead.get)
        rows.append(["optimizer overhead (ask + tell) / evaluation", "< 1 %",
                     f"{overhead[worst]:.4f} % (worst: {worst})", verdict(overhead[worst] < 1.0)])
    scipy = {v: x for v, x in ratios.items() if v.startswith("ivp")}
    if scipy:
        closest = min(scipy, key=scipy.get)
        rows.append(["per-episode speed vs SciPy solve_ivp", ">= 100 x",
                     f"{scipy[closest]:.0f} x (vs the faster SciPy variant, {closest})",
                     verdict(scipy[closest] >= 100)])
    if "ismc" in bfe_ratio:
        r, others = bfe_ratio["ismc"]
        rows.append(["wall time per evaluation vs pagmo2 thread_bfe (ISMC, 2 threads)",
                     "<= 1 (tuner / pagmo)", f"{r:.3f} (other processes: {others:.2f} cores)",
                     verdict(r <= 1.0)])
    rep.table(["target", "goal", "measured", "verdict"], rows)

    # The targets of issue 15.
    rows = []
    if engine_vs_loop is not None:
        rows.append(["engine scalar path / plain scalar loop, steps per second, twsb + ISMC, "
                     "1 thread", ">= 1.0", f"{engine_vs_loop:.3f}",
                     verdict(engine_vs_loop >= 1.0)])
    lanes = rep.get(runs, "BM_Lanes/ismc")
    if lanes is not None and loop is not None and "candidate_steps/s" in lanes:
        ratio = lanes["candidate_steps/s"] / loop["steps/s"]
        rows.append(["engine lanes / plain scalar loop, candidate-steps per second, twsb + ISMC, "
                     "1 thread", ">= 3.0", f"{ratio:.3f}", verdict(ratio >= 3.0)])
    else:
        rows.append(["engine lanes / plain scalar loop, candidate-steps per second, twsb + ISMC, "
                     "1 thread", ">= 3.0", "n/a (no lanes benchmark in this build)", "n/a"])
    if args.default_run:
        with open(args.default_run) as fh:
            d = json.load(fh)
        rows.append(["default `tuner` run (MCS on MISMC, 1,025 evaluations), wall", "<= 0.2 s",
                     f"{d['wall_s_min']:.3f} s (min of {d['runs']}; median "
                     f"{d['wall_s_median']:.3f} s; CPU {d['cpu_s_median']:.3f} s; load "
                     f"{d['load_average_start']:.2f})", verdict(d["wall_s_min"] <= 0.2)])
    if allocations_per_step is not None:
        rows.append(["heap allocations per step (BM_Episode, every controller)", "0",
                     f"{allocations_per_step:.3g}", verdict(allocations_per_step == 0)])
    rep.out("## Targets of issue 15")
    rep.out()
    rep.table(["target", "goal", "measured", "verdict"], rows)

    if rep.errors:
        rep.out("## Errors")
        rep.out()
        for e in rep.errors:
            rep.out(f"- {e}")
    print("\n".join(rep.lines))
    return 1 if rep.errors else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", required=True, help="tuner_bench --benchmark_format=json output")
    ap.add_argument("--peer", required=True, help="bench/peers/twsb_scipy.py --json output")
    ap.add_argument("--default-run", default="",
                    help="bench/time_runs.sh --json output (the default tuner run's wall time)")
    ap.add_argument("--load-start", default="")
    ap.add_argument("--load-end", default="")
    args = ap.parse_args()
    for path in (args.bench, args.peer) + ((args.default_run,) if args.default_run else ()):
        if not os.path.isfile(path):
            print(f"summarize.py: {path}: no such file", file=sys.stderr)
            return 2
    return summarize(args)


if __name__ == "__main__":
    sys.exit(main())
