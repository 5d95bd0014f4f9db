#!/usr/bin/env python3
"""What the user gets when a worker is lost, for each way of launching mpirun: the table of
docs/distributed.md ("Faults"). Not a ctest entry (it runs 8 faulty jobs); run it by hand:

    tests/mpi/launch_table.py --tuner $PWD/build/bin/tuner --mpirun mpirun

Each job is mpi_cli_test.py's faulty run (3 ranks, --worker-timeout 3): once its first checkpoint
is written, rank 1's worker process gets SIGKILL (it dies) or SIGSTOP (it stops answering).
With --rank 0, rank 0's process gets the signal instead (the table's rank 0 rows); a job that
has not ended 30 s after the signal is killed and its row says so.
"""
import argparse
import os
import signal
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpi_cli_test as t  # noqa: E402

RANK = 1  # whose process gets the signal (--rank)
LAUNCHES = (["-q", "--mca", "orte_abort_on_non_zero_status", "0"],
            ["--mca", "orte_abort_on_non_zero_status", "0"], ["-q"], [])


def lose(sig, launch):
    with tempfile.TemporaryDirectory() as cwd:
        tag = f"TUNER_MPI_TEST_TAG={os.getpid()}-{sig.name}-{len(launch)}"
        var, value = tag.split("=")
        cmd = ([t.ARGS.mpirun, "--oversubscribe", "-x", var] + launch + ["-np", "3", t.ARGS.tuner]
               + t.KILLED_RUN + ["--quiet", "--evaluator", "mpi", "--checkpoint", "k.ckpt",
                                 "--report", "k.json", "--worker-timeout", "3",
                                 "--on-worker-loss", "abort"])
        proc, _ = t.start_until_checkpoint(cmd, cwd, dict(t.ENV, **{var: value}), "k.ckpt")
        pid = t.worker_pid(tag, RANK)
        os.kill(pid, sig)
        at = time.time()
        hung = False
        try:
            _, err = proc.communicate(timeout=30)
        except t.subprocess.TimeoutExpired:
            hung = True
            proc.kill()
            _, err = proc.communicate()
        if sig == signal.SIGSTOP:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        lines = [line for line in err.splitlines() if line.strip()]
        tuner_lines = [line for line in lines if line.startswith("tuner: ")]
        report = os.path.exists(os.path.join(cwd, "k.json"))
        took = "no end within 30 s (killed)" if hung else f"{time.time() - at:.1f} s"
        return proc.returncode, took, tuner_lines, len(lines) - len(tuner_lines), report


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--tuner", required=True)
    parser.add_argument("--mpirun", required=True)
    parser.add_argument("--rank", type=int, default=1, choices=[0, 1])
    t.ARGS = parser.parse_args()
    RANK = t.ARGS.rank
    print(f"| rank {RANK}'s process | `mpirun` options | tuner lines | other stderr lines | exit | "
          "after | report |")
    print("|---|---|---|---|---|---|---|")
    for sig in (signal.SIGKILL, signal.SIGSTOP):
        for launch in LAUNCHES:
            status, took, tuner_lines, others, report = lose(sig, launch)
            said = "; ".join(f"`{line}`" for line in tuner_lines) or "none"
            print(f"| {sig.name} | `{' '.join(launch) or '(none)'}` | {said} | {others} | "
                  f"{status} | {took} | {'yes' if report else 'no'} |")
