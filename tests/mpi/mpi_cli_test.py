#!/usr/bin/env python3
"""The tuner's --evaluator mpi under mpirun (ctest -L mpi): the same report as --threads 1.

  identical      every bundled optimizer, -np 2 and -np 3, small budgets: identical result and
                 history (wall times aside); the report's evaluator
  issue          the issue's command: --controller ismc --optimizer pso --max-evaluations 600
                 --seed 3, -np 3 against --threads 1
  killed         a worker's process killed mid-run: one line naming rank and host within the
                 timeout, exit 3 (the rank's supervisor ends normally, so mpirun's status is
                 rank 0's), the checkpoint intact; --resume on --evaluator tbb, and on -np 2,
                 equals the uninterrupted run
  stopped        a worker stopped (SIGSTOP) mid-run: one line naming rank and host within the
                 timeout, exit 3
  missing        a plugin missing on one rank (its TUNER_PLUGIN_PATH, the request naming no
                 folder): one line naming the rank, host and plugin, exit 3
  interrupted    SIGTERM to mpirun: the interrupted report (exit 143), as without MPI
  version        a plugin of another version on one rank (its TUNER_PLUGIN_PATH): one line naming
                 the rank, host, plugin and both versions, exit 3
  refused        bad input under the fault-prone launch (orte_abort_on_non_zero_status 0, which
                 leaves mpirun at 0 when a rank merely exits non-zero): one line and exit 2;
                 --help and --version: printed once, exit 0
  root_killed    rank 0 SIGKILLed mid-run under that launch: the job ends within the worker
                 timeout plus 10 s, with a line from each worker ("no word from rank 0")
  campaign_root_killed   the same for a campaign, its workers inside runs
  supervisor_stopped     rank 1's supervisor SIGSTOPped: the finished run's mpirun still ends
  argv           the workers' own command line is not read: other options on ranks 1 and 2, the
                 serial run's report and rank 0's --threads; rank 0's plugin folders (--plugin-dir,
                 a --resume's checkpoint) reach workers whose environment names none
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def mpirun(args, np, keep_going=False):
    """keep_going: the fault tests' launch, as docs/distributed.md advises: mpirun does not abort
    the job when a rank dies, so rank 0 says which one, and -q keeps mpirun's own notes (its
    MPI_Abort banner) off stderr."""
    mca = ["-q", "--mca", "orte_abort_on_non_zero_status", "0"] if keep_going else []
    return [ARGS.mpirun, "--oversubscribe"] + mca + ["-np", str(np)] + args


def run(cmd, cwd, timeout=120):
    return subprocess.run(cmd, cwd=cwd, env=ENV, capture_output=True, text=True, timeout=timeout)


def without_wall(history):
    return [{k: v for k, v in e.items() if k != "wall_s"} for e in history]


def same_run(a, b, what):
    assert a["result"] == b["result"], f"{what}: result differs"
    assert without_wall(a["history"]) == without_wall(b["history"]), f"{what}: history differs"


def tune(cwd, options, report, np=None, extra=()):
    cmd = [ARGS.tuner] + options + ["--quiet", "--report", report] + list(extra)
    if np:
        cmd = cmd + ["--evaluator", "mpi"]
    return tune_with(cwd, cmd, np, report)


def tune_with(cwd, cmd, np, report):
    """Runs cmd (under mpirun on np ranks if np), which must succeed; returns its report."""
    if np:
        cmd = mpirun(cmd, np)
    r = run(cmd, cwd)
    assert r.returncode == 0, f"{' '.join(cmd)}: exit {r.returncode}\n{r.stderr}"
    with open(os.path.join(cwd, report)) as f:
        return json.load(f)


BUDGETS = {"mpso": 200, "mcs": 200, "pso": 200, "cs": 200, "cmaes": 200, "de": 200,
           "random": 200}


def test_identical(cwd):
    for optimizer, budget in BUDGETS.items():
        options = ["--optimizer", optimizer, "--max-evaluations", str(budget), "--seed", "5"]
        serial = tune(cwd, options + ["--threads", "1"], f"{optimizer}-serial.json")
        for np in (2, 3):
            doc = tune(cwd, options + ["--threads", "1"], f"{optimizer}-{np}.json", np=np)
            same_run(serial, doc, f"{optimizer} -np {np}")
            ev = doc["evaluator"]
            assert ev["backend"] == "mpi" and ev["ranks"] == np, ev
            assert ev["threads_per_rank"] == [1] * np and len(ev["rank_hosts"]) == np, ev
        assert serial["evaluator"] == {"backend": "tbb", "ranks": 1, "threads_per_rank": [1]}
        print(f"{optimizer}: identical at -np 2 and -np 3")


def test_issue(cwd):
    options = ["--controller", "ismc", "--optimizer", "pso", "--max-evaluations", "600",
               "--seed", "3"]
    serial = tune(cwd, options + ["--threads", "1"], "serial.json")
    doc = tune(cwd, options, "mpi.json", np=3)
    same_run(serial, doc, "the issue's command at -np 3")
    # Without --threads each rank takes its share of the host's cores, not all of them (the
    # oversubscribed launch binds no rank, so each sees every core this test sees).
    visible, host = len(os.sched_getaffinity(0)), os.cpu_count()
    share = visible if visible < host else max(1, visible // 3)
    assert doc["evaluator"]["threads_per_rank"] == [share] * 3, doc["evaluator"]
    # rank 0 only serving: the same again
    same_run(serial, tune(cwd, options, "mpi-noroot.json", np=3,
                          extra=["--mpi-root-evaluates", "false"]), "-np 3, rank 0 not evaluating")
    print("the issue's command: identical")


def rank_pids(tag, rank):
    """The pids of the processes of MPI rank `rank` whose environment holds `tag`."""
    pids = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                env = f.read().split(b"\0")
        except OSError:
            continue
        if tag.encode() in env and f"OMPI_COMM_WORLD_RANK={rank}".encode() in env:
            pids.append(int(pid))
    return pids


def parent_of(pid):
    with open(f"/proc/{pid}/stat") as f:
        return int(f.read().rsplit(")", 1)[1].split()[1])


def worker_pid(tag, rank):
    """The process that does rank `rank`'s work: the child of the rank's supervisor (the process
    mpirun started), which is the one of the two whose parent is the other."""
    pids = rank_pids(tag, rank)
    children = [p for p in pids if parent_of(p) in pids]
    assert len(pids) == 2 and len(children) == 1, f"rank {rank}: processes {pids}"
    return children[0]


def start_until_checkpoint(cmd, cwd, env, checkpoint):
    """Starts cmd and returns once it has written its first checkpoint (the run is under way)."""
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    path = os.path.join(cwd, checkpoint)
    deadline = time.time() + 30
    while not os.path.exists(path) and time.time() < deadline:
        time.sleep(0.05)
    assert os.path.exists(path), f"no checkpoint {checkpoint} within 30 s"
    return proc, path


KILLED_RUN = ["--optimizer", "mcs", "--max-evaluations", "2000", "--seed", "9", "--threads", "1"]


def signal_worker(cwd, sig, timeout, name, on_loss):
    """Runs KILLED_RUN on 3 ranks with --on-worker-loss `on_loss`, sends rank 1 `sig` once the
    first checkpoint is written, and returns (mpirun's exit status, stderr, seconds from the
    signal to the job's end, the checkpoint's path)."""
    tag = f"TUNER_MPI_TEST_TAG={os.getpid()}-{name}"
    var, value = tag.split("=")
    cmd = mpirun([ARGS.tuner] + KILLED_RUN + ["--quiet", "--evaluator", "mpi", "--checkpoint",
                                              f"{name}.ckpt", "--report", f"{name}.json",
                                              "--worker-timeout", str(timeout),
                                              "--on-worker-loss", on_loss], 3,
                 keep_going=True)
    cmd[1:1] = ["-x", var]
    proc, ckpt = start_until_checkpoint(cmd, cwd, dict(ENV, **{var: value}), f"{name}.ckpt")
    pid = worker_pid(tag, 1)
    os.kill(pid, sig)
    signalled_at = time.time()
    try:
        out, err = proc.communicate(timeout=60)
    finally:
        if sig == signal.SIGSTOP:  # never leave a stopped rank behind, whatever happened
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
    return proc.returncode, err, time.time() - signalled_at, ckpt


def lose_worker(cwd, sig, timeout, name):
    """signal_worker under --on-worker-loss abort, and what the user gets: stderr is rank 0's one
    line naming rank 1 and its host, within the timeout, and no report. Returns (mpirun's exit
    status, the checkpoint's path)."""
    returncode, err, took, ckpt = signal_worker(cwd, sig, timeout, name, "abort")
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("tuner: MPI rank 1 on host "), err
    assert took < timeout + 10, f"{took:.1f} s after the signal"
    assert not os.path.exists(os.path.join(cwd, f"{name}.json")), "a report after the loss"
    print(f"{name} worker: '{lines[0]}' after {took:.1f} s, mpirun exit {returncode}")
    return returncode, ckpt


def test_stopped(cwd):
    # no rank died: mpirun exits with rank 0's MPI_Abort status. 3 s, not less: on a loaded host
    # an oversubscribed rank that works can go a second without a word
    status, _ = lose_worker(cwd, signal.SIGSTOP, 3, "stopped")
    assert status == 3, f"exit {status}"


def test_survived(cwd):
    """The default, --on-worker-loss continue: rank 1 killed or stopped mid-run, its tasks go to
    the ranks left and the run completes with the uninterrupted run's report, exit 0, the lost
    rank named in one warning (the run's own warnings, about its gains, may follow) and in the
    report's evaluator.lost_ranks."""
    uninterrupted = tune(cwd, KILLED_RUN, "uninterrupted.json")
    for sig, name in ((signal.SIGKILL, "survived-killed"), (signal.SIGSTOP, "survived-stopped")):
        status, err, took, _ = signal_worker(cwd, sig, 3, name, "continue")
        assert status == 0, f"{name}: exit {status}\n{err}"
        lines = [line for line in err.splitlines() if "was lost" in line]
        assert len(lines) == 1 and lines[0].startswith("tuner: warning: MPI rank 1 on host "), err
        assert all(line.startswith("tuner: warning: ") for line in err.splitlines()), err
        with open(os.path.join(cwd, f"{name}.json")) as f:
            report = json.load(f)
        same_run(uninterrupted, report, name)
        lost = report["evaluator"]["lost_ranks"]
        assert [entry["rank"] for entry in lost] == [1], lost
        assert any("was lost" in w for w in report["warnings"]), report["warnings"]
        print(f"{name}: '{lines[0]}', exit 0 after {took:.1f} s; the report equals the "
              "uninterrupted run's")


def test_killed(cwd):
    # the rank's supervisor ends normally when its worker process is killed, so mpirun's status
    # is rank 0's MPI_Abort(3), as for a stopped worker (docs/distributed.md, Faults)
    status, ckpt = lose_worker(cwd, signal.SIGKILL, 3, "killed")
    assert status == 3, f"exit {status}"
    with open(ckpt) as f:  # intact: every line a JSON document
        assert all(json.loads(line) is not None for line in f if line.strip())
    uninterrupted = tune(cwd, KILLED_RUN, "uninterrupted.json")
    for label, extra, np in (("tbb", [], None), ("-np 2", [], 2)):
        copy = os.path.join(cwd, f"run-{np}.ckpt")
        with open(ckpt, "rb") as src, open(copy, "wb") as dst:
            dst.write(src.read())
        cmd = [ARGS.tuner, "--resume", copy, "--quiet", "--report", f"resumed-{np}.json",
               "--threads", "1"]
        r = run(mpirun(cmd + ["--evaluator", "mpi"], np) if np else cmd, cwd)
        assert r.returncode == 0, r.stderr
        same_run(uninterrupted, json.load(open(os.path.join(cwd, f"resumed-{np}.json"))),
                 f"resumed on {label}")
        print(f"resumed on {label}: equals the uninterrupted run")


def lose_root(cwd, command, name, timeout, ready):
    """Starts `command` on 3 ranks under the advised launch, SIGKILLs rank 0's process (the child
    of its supervisor, the one that computes) once `ready` (a path under cwd) exists, and checks that the job ends within the worker timeout plus 10 s with the
    workers' lines. Returns mpirun's exit status."""
    tag = f"TUNER_MPI_TEST_TAG={os.getpid()}-{name}"
    var, value = tag.split("=")
    cmd = mpirun(command, 3, keep_going=True)
    cmd[1:1] = ["-x", var]
    proc, _ = start_until_checkpoint(cmd, cwd, dict(ENV, **{var: value}), ready)
    os.kill(worker_pid(tag, 0), signal.SIGKILL)  # the process doing rank 0's work
    killed_at = time.time()
    try:
        _, err = proc.communicate(timeout=timeout + 10)
    except subprocess.TimeoutExpired:
        proc.kill()
        _, err = proc.communicate()
        raise AssertionError(f"the job still ran {timeout + 10} s after rank 0 was killed: {err}")
    took = time.time() - killed_at
    lines = [line for line in err.splitlines() if "no word from rank 0" in line]
    assert lines, err
    assert all(line.startswith("tuner: MPI rank ") for line in lines), err
    # mpirun's own status says nothing here: under orte_abort_on_non_zero_status 0 it is 0
    # whatever the ranks exit with (docs/distributed.md, Faults); the workers' lines are the news
    print(f"{name}: '{lines[0]}' after {took:.1f} s, mpirun exit {proc.returncode}")
    return proc.returncode


def test_root_killed(cwd):
    # rank 0 SIGKILLed under the advised launch: the workers hear nothing from it within the
    # worker timeout, say so on one line each and exit 3, so mpirun ends (it hung for ever)
    lose_root(cwd, [ARGS.tuner] + KILLED_RUN + ["--quiet", "--evaluator", "mpi", "--checkpoint",
                                                "root.ckpt", "--report", "root.json",
                                                "--worker-timeout", "3"],
              "root-killed", 3, "root.ckpt")
    assert not os.path.exists(os.path.join(cwd, "root.json")), "a report after the loss"


def test_campaign_root_killed(cwd):
    # the same for a campaign: its workers are inside runs, and hear rank 0 after every batch
    with open(os.path.join(cwd, "c.json"), "w") as f:
        json.dump({"output": "out", "grid": {"controller": ["ismc"], "seed": [1, 2, 3, 4]},
                   "options": {"max-evaluations": 3000, "threads": 1, "scenario": ["step"]}}, f)
    lose_root(cwd, [ARGS.tuner, "campaign", "c.json", "--quiet", "--worker-timeout", "3"],
              "campaign-root-killed", 3, "out/campaign-index.json")


def test_supervisor_stopped(cwd):
    # rank 1's supervisor SIGSTOPped mid-run: its child wakes it (SIGCONT) as it ends, so the
    # finished run's mpirun ends with the report instead of waiting for ever for a stopped process
    tag = f"TUNER_MPI_TEST_TAG={os.getpid()}-supervisor"
    var, value = tag.split("=")
    cmd = mpirun([ARGS.tuner] + KILLED_RUN + ["--quiet", "--evaluator", "mpi", "--checkpoint",
                                              "s.ckpt", "--report", "s.json"], 2, keep_going=True)
    cmd[1:1] = ["-x", var]
    proc, _ = start_until_checkpoint(cmd, cwd, dict(ENV, **{var: value}), "s.ckpt")
    supervisor = parent_of(worker_pid(tag, 1))
    os.kill(supervisor, signal.SIGSTOP)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        os.kill(supervisor, signal.SIGCONT)
        proc.kill()
        raise AssertionError("the run's mpirun waited for its stopped supervisor")
    assert proc.returncode == 0, err
    with open(os.path.join(cwd, "s.json")) as f:
        assert json.load(f)["status"] == "completed"
    print(f"stopped supervisor: mpirun exit {proc.returncode}, report completed")


def wrapper(cwd, name, lines):
    """A script mpirun starts on every rank in place of the tuner: the shell `lines` (which may
    test $OMPI_COMM_WORLD_RANK), then the tuner with the script's arguments."""
    path = os.path.join(cwd, name)
    with open(path, "w") as f:
        f.write("#!/bin/sh\n" + "".join(line + "\n" for line in lines)
                + f'exec "{ARGS.tuner}" "$@"\n')
    os.chmod(path, 0o755)
    return path


def rank_2_with_plugins(cwd, folder, note):
    """The rogue plant and controller over 3 ranks, the request naming no plugin folder: each
    rank finds them as a node of its own would, in its environment's TUNER_PLUGIN_PATH, which is
    `folder` on rank 2. The refusal's one line (exit 3), which must name rank 2 and its host."""
    script = wrapper(cwd, "per-rank-plugins.sh", [
        f"# rank 2 {note}",
        f'dir="{ARGS.rogue}"; [ "$OMPI_COMM_WORLD_RANK" = 2 ] && dir="{folder}"',
        'TUNER_PLUGIN_PATH="$dir"; export TUNER_PLUGIN_PATH'])
    r = run(mpirun([script, "--plant", "rogue", "--controller", "rogue", "--optimizer",
                    "random", "--max-evaluations", "50", "--quiet", "--evaluator", "mpi"], 3),
            cwd)
    lines = [l for l in r.stderr.splitlines() if l.startswith("tuner:")]
    assert r.returncode == 3, f"exit {r.returncode}\n{r.stderr}"
    assert len(lines) == 1 and lines[0].startswith("tuner: MPI rank 2 on host "), r.stderr
    return lines[0]


def test_missing(cwd):
    empty = os.path.join(cwd, "empty")
    os.makedirs(empty, exist_ok=True)
    line = rank_2_with_plugins(cwd, empty, "finds no rogue plugins")
    assert "rogue" in line, line
    print(f"missing plugin: '{line}'")


def test_interrupted(cwd):
    cmd = mpirun([ARGS.tuner, "--optimizer", "mcs", "--max-evaluations", "100000", "--seed", "2",
                  "--threads", "1", "--quiet", "--evaluator", "mpi", "--checkpoint", "i.ckpt",
                  "--report", "interrupted.json"], 2)
    proc, _ = start_until_checkpoint(cmd, cwd, ENV, "i.ckpt")
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=60)
    doc = json.load(open(os.path.join(cwd, "interrupted.json")))
    assert doc["status"] == "interrupted", doc["status"]
    # rank 0 exits 143 as without MPI; mpirun, signalled itself, exits non-zero with its own status
    assert proc.returncode != 0, f"exit {proc.returncode}\n{err}"
    assert "tuner: interrupted; the checkpoint is kept" in err, err
    print("SIGTERM to mpirun: the interrupted report")


def test_refused(cwd):
    for bad, says in ((["--max-evaluations", "-5"], "--max-evaluations -5"),
                      (["--plant", "nosuch"], "unknown plant 'nosuch'")):
        r = run(mpirun([ARGS.tuner, "--evaluator", "mpi", "--quiet"] + bad, 2, keep_going=True),
                cwd)
        assert r.returncode == 2, f"{bad}: exit {r.returncode}\n{r.stderr}"
        lines = r.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith("tuner: ") and says in lines[0], r.stderr
        print(f"refused under mpirun: '{lines[0]}', exit 2")
    # --help and --version print on rank 0 only, and its work queue then quits the workers, which
    # never read the command line: the job ends (within the run's timeout) with exit 0
    for option, says in (("--help", "Commands:"), ("--version", "tuner ")):
        r = run(mpirun([ARGS.tuner, "--evaluator", "mpi", option], 3), cwd, timeout=30)
        assert r.returncode == 0 and r.stdout.count(says) == 1, f"{option}: {r}"
        print(f"{option} under mpirun: printed once, exit 0")


def test_config(cwd):
    """A config file's "evaluator": "mpi" runs the job over its ranks, with the config's MPI
    settings, as --evaluator mpi does (issue 27: it ran oneTBB on every rank)."""
    options = ["--max-evaluations", "150", "--seed", "4", "--threads", "1"]
    serial = tune(cwd, options, "serial.json")
    with open(os.path.join(cwd, "mpi-config.json"), "w") as f:
        json.dump({"evaluator": "mpi", "worker-timeout": 77, "mpi-root-evaluates": "false",
                   "on-worker-loss": "abort"}, f)
    cmd = mpirun([ARGS.tuner, "--config", "mpi-config.json", "--quiet", "--report", "mpi.json"]
                 + options, 2)
    r = run(cmd, cwd)
    assert r.returncode == 0, f"{' '.join(cmd)}: exit {r.returncode}\n{r.stderr}"
    with open(os.path.join(cwd, "mpi.json")) as f:
        doc = json.load(f)
    ev = doc["evaluator"]
    assert ev["backend"] == "mpi" and ev["ranks"] == 2, ev
    assert ev["worker_timeout_s"] == 77 and ev["root_evaluates"] is False, ev
    assert ev["on_worker_loss"] == "abort" and ev["lost_ranks"] == [], ev
    same_run(serial, doc, "evaluator mpi from a config file")
    print("a config file's evaluator mpi: run over 2 ranks, identical")


# What the workers' command line says: launch detection (--evaluator mpi) and then options that
# would change the run, or refuse it, if a worker read them.
WORKER_ARGV = ["--evaluator", "mpi", "--seed", "99", "--threads", "1", "--max-evaluations", "-5",
               "--plugin-dir", "/nonexistent", "--plant", "nosuch"]


def test_argv(cwd):
    """A worker's own command line is not read: ranks 1 and 2 launched with WORKER_ARGV (another
    --seed and --threads; a --max-evaluations, --plugin-dir and --plant rank 0 would refuse)
    give the serial run's report, each rank with rank 0's --threads; plugin folders named by rank 0's
    request only (its --plugin-dir, then a --resume's checkpoint) reach the workers, whose
    environment names none."""
    script = wrapper(cwd, "worker-argv.sh", [
        "unset TUNER_PLUGIN_PATH",
        '[ "$OMPI_COMM_WORLD_RANK" = 0 ] || set -- ' + " ".join(WORKER_ARGV)])
    options = ["--max-evaluations", "150", "--seed", "4"]
    serial = tune(cwd, options + ["--threads", "1"], "serial.json")
    # --threads 2 on rank 0: neither the workers' --threads 1 nor their default (their share of
    # the cores at 3 ranks, 1 on 2 cores) if rank 0's did not reach them
    doc = tune_with(cwd, [script] + options + ["--threads", "2", "--evaluator", "mpi", "--quiet",
                                               "--report", "argv.json"], 3, "argv.json")
    same_run(serial, doc, "workers launched with other options")
    threads = [min(2, len(os.sched_getaffinity(0)))] * 3
    assert doc["evaluator"]["threads_per_rank"] == threads, doc["evaluator"]
    print(f"workers' own options ignored: the serial run's report, threads_per_rank {threads}")

    rogue = ["--plant", "rogue", "--controller", "rogue", "--optimizer", "random",
             "--max-evaluations", "50", "--threads", "1"]
    serial = tune(cwd, rogue + ["--plugin-dir", ARGS.rogue], "rogue-serial.json")
    doc = tune_with(cwd, [script] + rogue + ["--plugin-dir", ARGS.rogue, "--evaluator", "mpi",
                                             "--checkpoint", "rogue.ckpt", "--quiet",
                                             "--report", "rogue.json"], 3, "rogue.json")
    same_run(serial, doc, "rank 0's --plugin-dir")
    doc = tune_with(cwd, [script, "--resume", "rogue.ckpt", "--evaluator", "mpi", "--quiet",
                          "--report", "resumed.json"], 3, "resumed.json")
    same_run(serial, doc, "a --resume's plugin folder")
    print("plugin folders of rank 0's request (--plugin-dir, a --resume's) reach the workers")


def test_version(cwd):
    """Rank 2 loads plant 'rogue' 1.1.0 (tests/faults' plugins-v2), rank 0 and 1 have 1.0.0."""
    line = rank_2_with_plugins(cwd, ARGS.rogue + "-v2", "loads the other version of the rogue plant")
    for part in ("rogue", "1.0.0", "1.1.0"):
        assert part in line, f"{part} not in '{line}'"
    print(f"another plugin version: '{line}'")


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("mode", choices=["identical", "issue", "killed", "stopped", "missing",
                                         "survived",
                                         "interrupted", "refused", "version", "root_killed",
                                         "campaign_root_killed", "supervisor_stopped",
                                         "config", "argv"])
    parser.add_argument("--tuner", required=True)
    parser.add_argument("--mpirun", required=True)
    parser.add_argument("--rogue", default="")
    ARGS = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix=f"tuner-mpi-{ARGS.mode}-") as cwd:
        globals()["test_" + ARGS.mode](cwd)
