"""examples/python and tools/independent_tuning run, on small budgets, and say what is true."""
import json
import os
import re
import subprocess
import sys

import tuner
from conftest import SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")


def run(script, *args, cwd):
    done = subprocess.run([sys.executable, script, *args], cwd=cwd, capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


def printed_gains(line):
    return {n: float(v) for n, v in re.findall(r"(\w+)=(\S+)", line)}


def cost_of(controller, gains):
    ev = tuner.Evaluator(controller=controller)
    return ev([[gains[n] for n in ev.parameters]])[0]


def test_differential_evolution_prints_a_cost_the_engine_gives_its_gains(in_tmp):
    out = run(os.path.join(EXAMPLES, "differential_evolution.py"), "--maxiter", "3", cwd=in_tmp)
    first, second = out.splitlines()[:2]
    cost = float(re.search(r"best cost (\S+) after (\d+) evaluations", first).group(1))
    assert re.search(r"after 180 evaluations in 4 batches", first), first  # (3 + 1) x 5 x 9
    assert cost == cost_of("ismc", printed_gains(second))


def test_nelder_mead_improves_on_its_starting_point(in_tmp):
    out = run(os.path.join(EXAMPLES, "nelder_mead.py"), "--tune-evaluations", "100",
              "--maxfev", "60", cwd=in_tmp)
    costs = [float(c) for c in re.findall(r"best cost (\S+) after", out)]
    assert len(costs) == 2 and costs[1] <= costs[0]
    assert costs[1] == cost_of("ismc", printed_gains(out.splitlines()[2]))


def test_tune_and_plot_writes_a_png(in_tmp):
    run(os.path.join(EXAMPLES, "tune_and_plot.py"), "--max-evaluations", "100", "-o", "t.png",
        cwd=in_tmp)
    data = (in_tmp / "t.png").read_bytes()
    assert data.startswith(b"\x89PNG") and len(data) > 10_000


def test_independent_tuning_reports_a_cost_the_engine_gives_its_gains(in_tmp):
    python_dir = os.path.dirname(os.path.dirname(tuner.__file__))
    out = run(os.path.join(SOURCE_DIR, "tools", "independent_tuning"), "--evaluations", "100",
              "--build", os.path.dirname(python_dir), cwd=in_tmp)
    result = json.loads(out)
    assert result["evaluations"] == 270  # popsize 15 x 9 parameters, 1 generation + the initial
    assert result["best_cost"] == cost_of("ismc", result["gains"])
