"""A grid of tuner runs as `tuner campaign` files: runs that differ only in optimizer and seed
share a campaign (docs/campaigns.md), so a tool can run its grid as campaigns, locally or under
mpirun, instead of one tuner process per run."""
import json
import os
import shlex
import subprocess

from .runner import RunFailed


def options_args(options):
    """A config object ({"population": 30, "bounds": {"k_x": [-1, 1]}, "no-warm-start": True})
    as tuner's command line, the same run."""
    args = []
    for key, value in options.items():
        if value is True:
            args.append("--" + key)
        elif isinstance(value, dict):
            for name, v in value.items():
                item = f"{v[0]!r}:{v[1]!r}" if isinstance(v, (list, tuple)) else str(v)
                args += ["--" + key, f"{name}={item}"]
        elif isinstance(value, (list, tuple)):
            for v in value:
                args += ["--" + key, str(v)]
        else:
            args += ["--" + key, str(value)]
    return args


def plan_campaigns(runs, folder):
    """runs: [(key, optimizer, seed, options)], options a config object without optimizer and
    seed. Returns [(campaign file, campaign object, {key: report path})], one campaign per
    distinct options, its grid the optimizers and seeds of those runs (a full product)."""
    groups = {}
    for key, optimizer, seed, options in runs:
        text = json.dumps(options, sort_keys=True)
        group = groups.setdefault(text, {"options": options, "runs": []})
        group["runs"].append((key, optimizer, seed))
    campaigns = []
    for number, group in enumerate(groups.values(), 1):
        optimizers = list(dict.fromkeys(o for _, o, _ in group["runs"]))
        seeds = list(dict.fromkeys(s for _, _, s in group["runs"]))
        if len(group["runs"]) != len(optimizers) * len(seeds):
            raise ValueError(f"campaign {number}: its runs are no full grid of optimizers and seeds")
        name = f"campaign{number:02d}"
        output = os.path.join(folder, name)
        campaign = {"output": output, "grid": {"optimizer": optimizers, "seed": seeds},
                    "options": group["options"]}
        reports = {key: os.path.join(output, f"{o}_s{s}.json") for key, o, s in group["runs"]}
        campaigns.append((os.path.join(folder, name + ".json"), campaign, reports))
    return campaigns


def run_campaigns(tuner, campaigns, runner, mpirun=None):
    """Writes each campaign file and runs it: under `mpirun` (a command line, one campaign after
    the other, the ranks sharing it), or on the runner's processes, several campaigns at once.
    A campaign resumes what an earlier one left: its completed runs are kept."""
    for path, campaign, _ in campaigns:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            json.dump(campaign, f, indent=2)
            f.write("\n")
    if not mpirun:
        runner.run_all("campaign", [(os.path.basename(p), ["campaign", p, "--quiet"])
                                    for p, _, _ in campaigns])
        return
    for count, (path, _, _) in enumerate(campaigns, 1):
        command = shlex.split(mpirun) + [tuner, "campaign", path, "--quiet"]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            message = (done.stderr.strip().splitlines() or ["(no message)"])[-1]
            raise RunFailed(f"{' '.join(command)}: exit {done.returncode}: {message}")
        print(f"[campaign {count}/{len(campaigns)}] {os.path.basename(path)} under {mpirun}",
              flush=True)
