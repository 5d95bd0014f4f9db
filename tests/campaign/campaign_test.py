"""tuner campaign: a 2x2x2 grid whose reports are byte for byte those of the same runs made by
tuner alone (wall times aside), an interrupted campaign (a test hook's SIGINT inside a run, and a
real SIGINT between runs) resumed to the same index and reports, a report of another run refused,
and the same reports and index under mpirun -np 2 and -np 3, workers that read no campaign file
included."""
import argparse
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import tool_test  # noqa: E402

ARGS = None  # --tuner, --work-dir, --mpirun

GRID = {"controller": ["ismc", "mismc"], "optimizer": ["pso", "mcs"], "seed": [1, 2]}
OPTIONS = {"max-evaluations": 150, "threads": 1, "scenario": ["step"]}
RUN_IDS = [f"{c}_{o}_s{s}" for c in GRID["controller"] for o in GRID["optimizer"]
           for s in GRID["seed"]]
# The fields that measure time: the only ones two runs of the same configuration may differ in.
WALL_TIMES = re.compile(rb'("(?:wall_s|cpu_s|episodes_per_s|steps_per_s|setup_s|evaluation_s'
                        rb'|best_s)": )[-+0-9.eE]+')
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def run(*args, cwd, env=None, launcher=()):
    return subprocess.run([*launcher, ARGS.tuner, *args], cwd=cwd, capture_output=True,
                          text=True, timeout=120, env=env)


def without_wall_times(path):
    with open(path, "rb") as f:
        return WALL_TIMES.sub(rb"\1 0", f.read())


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def load(path):
    with open(path) as f:
        return json.load(f)


def folder_digest(folder):
    """Every file's path and content hash: a refused campaign must leave the folder as it was."""
    out = {}
    for root, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            out[os.path.relpath(path, folder)] = hashlib.sha256(read_bytes(path)).hexdigest()
    return out


def write_campaign(folder, output, options=None):
    path = os.path.join(folder, "campaign.json")
    with open(path, "w") as f:
        json.dump({"output": output, "grid": GRID, "options": options or OPTIONS}, f)
    return path


class CampaignCase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tool_test.fresh_folder(os.path.join(ARGS.work_dir, cls.__name__))
        write_campaign(cls.work, "whole")
        done = run("campaign", "campaign.json", "--quiet", cwd=cls.work)
        if done.returncode != 0:
            raise RuntimeError(f"tuner campaign failed: {done.stderr}")
        cls.whole = os.path.join(cls.work, "whole")
        cls.index = load(os.path.join(cls.whole, "campaign-index.json"))

    def assert_same_as_whole(self, folder):
        """The index byte for byte, and every report but for its wall times."""
        self.assertEqual(read_bytes(os.path.join(folder, "campaign-index.json")),
                         read_bytes(os.path.join(self.whole, "campaign-index.json")))
        for run_id in RUN_IDS:
            self.assertEqual(without_wall_times(os.path.join(folder, run_id + ".json")),
                             without_wall_times(os.path.join(self.whole, run_id + ".json")),
                             run_id)


class LocalCampaignTest(CampaignCase):
    def test_index_lists_every_run_completed_with_its_report(self):
        self.assertEqual([r["id"] for r in self.index["runs"]], RUN_IDS)
        self.assertEqual(self.index["left"], [])
        self.assertEqual(self.index["counts"]["completed"], 8)
        for entry in self.index["runs"]:
            report = load(os.path.join(self.whole, entry["report"]))
            self.assertEqual(entry["status"], "completed")
            self.assertEqual(entry["best_cost"], report["result"]["best"]["cost"])
            self.assertEqual(entry["evaluations"], report["evaluations"])
            self.assertEqual(entry["config"], report["config"])
            for axis, value in entry["grid"].items():
                self.assertEqual(report["config"][axis], value)

    def test_reports_are_those_of_the_runs_made_alone(self):
        alone = tool_test.fresh_folder(os.path.join(self.work, "alone"))
        for entry in self.index["runs"]:
            g = entry["grid"]
            done = run("--controller", g["controller"], "--optimizer", g["optimizer"],
                       "--seed", str(g["seed"]), "--max-evaluations", "150", "--threads", "1",
                       "--scenario", "step", "--quiet", "--report", entry["id"] + ".json",
                       cwd=alone)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertEqual(without_wall_times(os.path.join(alone, entry["id"] + ".json")),
                             without_wall_times(os.path.join(self.whole, entry["report"])),
                             entry["id"])

    def test_rerun_skips_completed_runs(self):
        again = os.path.join(self.work, "again")
        shutil.copytree(self.whole, again)
        before = folder_digest(again)
        done = run("campaign", "campaign.json", "--output", "again", cwd=self.work)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("8 done before, 0 to run", done.stdout)
        self.assertEqual(folder_digest(again), before)

    def test_run_interrupted_inside_resumes_from_its_checkpoint(self):
        # The hook's SIGINT comes after the second batch of the second run (ismc_pso_s2): the
        # first run's batches are its history's entries (pso: one batch an iteration).
        first = load(os.path.join(self.whole, RUN_IDS[0] + ".json"))
        env = dict(os.environ,
                   TUNER_TEST_CAMPAIGN_STOP_AFTER_BATCHES=str(len(first["history"]) + 2))
        cut = run("campaign", "campaign.json", "--output", "cut", cwd=self.work, env=env)
        self.assertEqual(cut.returncode, 130, cut.stderr)
        self.assertEqual(cut.stderr.count("\n"), 1, cut.stderr)
        self.assertIn("campaign interrupted: 7 of 8 runs left", cut.stderr)
        folder = os.path.join(self.work, "cut")
        index = load(os.path.join(folder, "campaign-index.json"))
        self.assertEqual([r["status"] for r in index["runs"]],
                         ["completed", "interrupted"] + ["pending"] * 6)
        self.assertEqual(index["left"], RUN_IDS[1:])
        self.assertEqual(load(os.path.join(folder, RUN_IDS[1] + ".json"))["status"],
                         "interrupted")
        self.assertTrue(os.path.exists(os.path.join(folder, RUN_IDS[1] + ".checkpoint")))
        self.assertFalse(os.path.exists(os.path.join(folder, RUN_IDS[2] + ".json")))
        # Resumed, the second run evaluates only the batches it had left: a SIGINT after one
        # batch more than those falls in the third run, which a restart would not reach.
        second = load(os.path.join(self.whole, RUN_IDS[1] + ".json"))
        env["TUNER_TEST_CAMPAIGN_STOP_AFTER_BATCHES"] = str(len(second["history"]) - 2 + 1)
        resumed = run("campaign", "campaign.json", "--output", "cut", cwd=self.work, env=env)
        self.assertEqual(resumed.returncode, 130, resumed.stderr)
        self.assertIn("1 done before, 7 to run", resumed.stdout)
        self.assertIn(RUN_IDS[1] + " (from its checkpoint): completed", resumed.stdout)
        self.assertIn(RUN_IDS[2] + ": interrupted", resumed.stdout)
        ended = run("campaign", "campaign.json", "--output", "cut", cwd=self.work)
        self.assertEqual(ended.returncode, 0, ended.stderr)
        self.assertIn("2 done before, 6 to run", ended.stdout)
        self.assert_same_as_whole(folder)

    def test_sigint_between_runs_ends_cleanly_and_resumes(self):
        write_campaign(self.work, "sigint")
        with subprocess.Popen([ARGS.tuner, "campaign", "campaign.json"], cwd=self.work,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) as p:
            for line in p.stdout:
                if "[1/8]" in line:
                    p.send_signal(signal.SIGINT)
                    break
            rest, err = p.communicate(timeout=60)
        self.assertEqual(p.returncode, 130, err)
        self.assertIn("runs left (listed in sigint/campaign-index.json)", err)
        index = load(os.path.join(self.work, "sigint", "campaign-index.json"))
        self.assertEqual(index["runs"][0]["status"], "completed")
        self.assertGreater(len(index["left"]), 0)
        self.assertEqual(index["left"],
                         [r["id"] for r in index["runs"] if r["status"] != "completed"])
        resumed = run("campaign", "campaign.json", cwd=self.work)
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assert_same_as_whole(os.path.join(self.work, "sigint"))

    def test_example_file_is_a_valid_campaign(self):
        # Every one of its 60 runs checked and planned; the hook stops the first after a batch.
        example = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs",
                               "campaign-example.json")
        env = dict(os.environ, TUNER_TEST_CAMPAIGN_STOP_AFTER_BATCHES="1")
        done = run("campaign", example, "--output", "example", cwd=self.work, env=env)
        self.assertEqual(done.returncode, 130, done.stderr)
        index = load(os.path.join(self.work, "example", "campaign-index.json"))
        self.assertEqual(len(index["runs"]), 2 * 3 * 5 * 2)
        self.assertEqual(index["runs"][1]["id"], "ismc_mpso_s1_step+sine+disturbance")
        self.assertEqual(index["runs"][1]["config"]["scenario"], ["step", "sine", "disturbance"])
        self.assertEqual(index["counts"], {"completed": 0, "failed": 0, "interrupted": 1,
                                           "pending": 59})

    def test_report_of_another_run_is_refused(self):
        folder = os.path.join(self.work, "swapped")
        shutil.copytree(self.whole, folder)
        shutil.copy(os.path.join(folder, RUN_IDS[1] + ".json"),
                    os.path.join(folder, RUN_IDS[0] + ".json"))
        before = folder_digest(folder)
        done = run("campaign", "campaign.json", "--output", "swapped", cwd=self.work)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertEqual(done.stderr.count("\n"), 1, done.stderr)
        self.assertIn(f"run '{RUN_IDS[0]}': report 'swapped/{RUN_IDS[0]}.json' is of another run:"
                      " config.seed is 2 there but 1 here", done.stderr)
        self.assertEqual(folder_digest(folder), before)


    def test_a_second_campaign_on_a_held_folder_is_refused_naming_the_holder(self):
        # A campaign long enough to be caught running: its lock file names it once it holds it.
        held = os.path.join(self.work, "held")
        long_options = dict(OPTIONS, **{"max-evaluations": 3000})
        with open(os.path.join(self.work, "held.json"), "w") as f:
            json.dump({"output": "held", "grid": GRID, "options": long_options}, f)
        first = subprocess.Popen([ARGS.tuner, "campaign", "held.json", "--quiet"],
                                 cwd=self.work, stdout=subprocess.DEVNULL,
                                 stderr=subprocess.PIPE, text=True)
        try:
            lock = os.path.join(held, ".campaign.lock")
            for _ in range(2000):
                if os.path.exists(lock) and os.path.getsize(lock) > 0 and os.path.exists(
                        os.path.join(held, "campaign-index.json")):
                    break
                time.sleep(0.01)
            # Stopped, so that the folder holds still while the others are refused.
            first.send_signal(signal.SIGSTOP)
            before = folder_digest(held)
            holder = rf"\(pid {first.pid} on host \S+\); wait for it to end"
            # The same campaign again, and another one (another grid) on the same folder.
            same = run("campaign", "held.json", cwd=self.work)
            other = os.path.join(self.work, "other.json")
            with open(other, "w") as f:
                json.dump({"output": "held", "grid": {"controller": ["lqr"], "seed": [5]},
                           "options": OPTIONS}, f)
            another = run("campaign", "other.json", cwd=self.work)
            self.assertIsNone(first.poll(), "the first campaign ended before the others began")
            self.assertEqual(folder_digest(held), before)
            for refused in (same, another):
                self.assertEqual(refused.returncode, 2, refused.stderr)
                self.assertEqual(refused.stderr.count("\n"), 1, refused.stderr)
                self.assertRegex(refused.stderr,
                                 r"^tuner: campaign file '(held|other)\.json': output 'held' "
                                 r"is in use by another campaign " + holder)
        finally:
            first.kill()
            first.wait()
        # The kernel released the killed holder's lock: the same campaign is taken up again (and
        # stopped by the test hook after its first batch).
        env = dict(os.environ, TUNER_TEST_CAMPAIGN_STOP_AFTER_BATCHES="1")
        again = run("campaign", "held.json", "--quiet", cwd=self.work, env=env)
        self.assertEqual(again.returncode, 130, again.stderr)
        self.assertIn("campaign interrupted", again.stderr)


class MpiCampaignTest(CampaignCase):
    def test_ranks_give_the_same_reports_and_index(self):
        for ranks in (["-np", "2"], ["-np", "3", "--oversubscribe"]):
            output = "ranks" + ranks[1]
            write_campaign(self.work, output)
            done = run("campaign", "campaign.json", cwd=self.work, env=MPI_ENV,
                       launcher=(ARGS.mpirun, *ranks))
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertEqual(done.stdout.count(": completed, best cost"), 8, done.stdout)
            self.assert_same_as_whole(os.path.join(self.work, output))

    def test_workers_need_no_campaign_file(self):
        """Rank 0 hands each run out as its request: workers started with a campaign file that
        does not exist, another --output and a --threads that would change every report (the
        options' is 1) run rank 0's runs, to the same reports and index."""
        write_campaign(self.work, "requests")
        worker = [ARGS.tuner, "campaign", "nosuch.json", "--output", "elsewhere", "--threads",
                  "2", "--quiet"]
        done = subprocess.run([ARGS.mpirun, "--oversubscribe", "-np", "1", ARGS.tuner,
                               "campaign", "campaign.json", "--quiet", ":", "-np", "2", *worker],
                              cwd=self.work, capture_output=True, text=True, timeout=120,
                              env=MPI_ENV)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assert_same_as_whole(os.path.join(self.work, "requests"))
        self.assertFalse(os.path.exists(os.path.join(self.work, "elsewhere")))

    KILL_HOOKS = ("-x", "TUNER_TEST_CAMPAIGN_STOP_AFTER_BATCHES", "-x",
                  "TUNER_TEST_CAMPAIGN_STOP_SIGNAL")

    @staticmethod
    def keep_going():
        return (ARGS.mpirun, "-q", "--mca", "orte_abort_on_non_zero_status", "0", "-np", "2")

    def run_with_worker_killed(self, output, *options):
        """The advised fault-prone launch; the one worker kills itself inside a run (test hook)."""
        write_campaign(self.work, output)
        env = dict(MPI_ENV, TUNER_TEST_CAMPAIGN_STOP_AFTER_BATCHES="9",
                   TUNER_TEST_CAMPAIGN_STOP_SIGNAL=str(int(signal.SIGKILL)))
        launcher = self.keep_going()[:1] + self.KILL_HOOKS + self.keep_going()[1:]
        return run("campaign", "campaign.json", "--quiet", "--worker-timeout", "2", *options,
                   cwd=self.work, env=env, launcher=launcher)

    def test_killed_worker_run_is_run_again_and_the_campaign_completes(self):
        # the default, --on-worker-loss continue: rank 0 runs the lost worker's run itself
        done = self.run_with_worker_killed("survived")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(done.stderr.count("\n"), 1, done.stderr)
        self.assertRegex(done.stderr, r"^tuner: warning: MPI rank 1 on host \S+ was lost \(no "
                                      r"answer within 2 s .*run again by another rank\n$")
        self.assert_same_as_whole(os.path.join(self.work, "survived"))

    def test_killed_worker_ends_the_campaign_and_a_rerun_completes_it(self):
        keep_going = self.keep_going()
        done = self.run_with_worker_killed("killed", "--on-worker-loss", "abort")
        self.assertEqual(done.returncode, 3, done.stderr)
        self.assertEqual(done.stderr.count("\n"), 1, done.stderr)
        self.assertRegex(done.stderr, r"^tuner: MPI rank 1 on host \S+: no answer within 2 s ")
        done = run("campaign", "campaign.json", "--quiet", cwd=self.work, env=MPI_ENV,
                   launcher=keep_going)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assert_same_as_whole(os.path.join(self.work, "killed"))


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--tuner", required=True)
    parser.add_argument("--work-dir", required=True)
    parser.add_argument("--mpirun", default="mpirun")
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest)
