"""Running many tuner commands at once, one progress line per finished command."""
import concurrent.futures
import subprocess
import time


class RunFailed(Exception):
    pass


class Runner:
    """Runs tuner commands on a pool of processes and prints one progress line per command."""

    def __init__(self, tuner, jobs):
        self.tuner = tuner
        self.jobs = jobs
        self.commands_run = 0

    def run_all(self, phase, tasks):
        """tasks: [(label, tuner arguments)]. Raises RunFailed with tuner's own message on the
        first failure."""
        start = time.monotonic()
        pool = concurrent.futures.ThreadPoolExecutor(max_workers=self.jobs)
        try:
            futures = {pool.submit(self._run, args): label for label, args in tasks}
            for count, future in enumerate(concurrent.futures.as_completed(futures), 1):
                label = futures[future]
                seconds = future.result()
                elapsed = time.monotonic() - start
                print(f"[{phase} {count}/{len(tasks)}] {label} {seconds:.1f} s "
                      f"(elapsed {elapsed:.0f} s)", flush=True)
        finally:
            pool.shutdown(wait=True, cancel_futures=True)  # the runs in flight finish
        self.commands_run += len(tasks)

    def _run(self, args):
        started = time.monotonic()
        done = subprocess.run([self.tuner] + args, capture_output=True, text=True)
        if done.returncode != 0:
            message = (done.stderr.strip().splitlines() or ["(no message)"])[-1]
            raise RunFailed(f"tuner {' '.join(args)}: exit {done.returncode}: {message}")
        return time.monotonic() - started
