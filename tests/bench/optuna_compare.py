#!/usr/bin/env python3
"""Optuna's samplers against smctune's own tune pipeline on the same tuning problem.

Usage: tests/bench/optuna_compare.py [--smctune build/smctune] [--study studies/tune-pendulum.toml]
                                     [--evaluations 700] [--seeds 1 2 3] [--samplers cmaes tpe random]
                                     [--threads 0] [--csv FILE]

Each Optuna sampler minimises, over the unit box of the study's [tune] search space, the
feasibility-first scalar phi that `smctune cost` returns (the ranking `smctune tune`
uses: every point meeting all [requirements] before any that does not, feasible points
by cost J, the others by total violation), for --evaluations trials per seed, starting
from the study's gains where the sampler takes a start point (CMA-ES: x0 = the gains,
sigma0 = 0.1 of the box, the step of the study's first stage). Every evaluation goes
through `smctune cost STUDY` (one process kept open, points on stdin), i.e. exactly the
evaluation `tune` makes. smctune's side is `smctune tune STUDY --seed S` with the
study's own pipeline, capped at the same number of evaluations.

Printed: for each method and seed, the best point's cost J and whether it is feasible
(the best by the same rule), and the evaluations it took to get there. Needs
python3-optuna (Debian); not run by `make test` (minutes per seed).
"""
import argparse
import csv
import json
import subprocess
import sys
import tempfile


class CostServer:
    """`smctune cost STUDY`: the header line, then one JSON line per point."""

    def __init__(self, smctune, study, threads):
        cmd = [smctune, "cost", study]
        if threads:
            cmd += ["--threads", str(threads)]
        self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        self.header = json.loads(self.proc.stdout.readline())

    def __call__(self, y):
        self.proc.stdin.write(" ".join(repr(float(v)) for v in y) + "\n")
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            sys.exit("smctune cost ended early (exit %s)" % self.proc.wait())
        return json.loads(line)

    def close(self):
        self.proc.stdin.close()
        self.proc.wait()


def better(a, b):
    """Deb's rules: feasible first, then cost; infeasible by violation, then cost."""
    if b is None:
        return True
    if a["feasible"] != b["feasible"]:
        return a["feasible"]
    if a["feasible"]:
        return a["cost"] < b["cost"]
    return (a["violation"], a["cost"]) < (b["violation"], b["cost"])


def run_optuna(server, sampler_name, seed, evaluations):
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    n = server.header["dimension"]
    names = ["y%02d" % i for i in range(n)]
    x0 = dict(zip(names, server.header["baseline"]))
    if sampler_name == "cmaes":
        sampler = optuna.samplers.CmaEsSampler(x0=x0, sigma0=0.1, seed=seed)
    elif sampler_name == "tpe":
        sampler = optuna.samplers.TPESampler(seed=seed)
    elif sampler_name == "random":
        sampler = optuna.samplers.RandomSampler(seed=seed)
    else:
        sys.exit("unknown sampler " + sampler_name)
    study = optuna.create_study(direction="minimize", sampler=sampler)
    if sampler_name != "cmaes":
        study.enqueue_trial(x0)  # the study's gains first, as `tune` starts from them
    best, best_at = None, 0
    for k in range(evaluations):
        trial = study.ask()
        y = [trial.suggest_float(name, 0.0, 1.0) for name in names]
        r = server(y)
        study.tell(trial, r["phi"])
        if better(r, best):
            best, best_at = r, k + 1
    return best, best_at


def run_smctune(smctune, study, seed, evaluations, threads):
    with tempfile.TemporaryDirectory() as out:
        cmd = [smctune, "tune", study, "--seed", str(seed), "--out", out, "--quiet", "--no-report", "--json"]
        if threads:
            cmd += ["--threads", str(threads)]
        done = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)
        if done.returncode not in (0, 3):
            sys.exit("smctune tune failed (exit %d)" % done.returncode)
        tuned = json.loads(done.stdout)
    if tuned["evaluations"] > evaluations:
        sys.exit("the study's pipeline spends %d evaluations, more than %d" % (tuned["evaluations"], evaluations))
    return tuned


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smctune", default="build/smctune")
    ap.add_argument("--study", default="studies/tune-pendulum.toml")
    ap.add_argument("--evaluations", type=int, default=700)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--samplers", nargs="+", default=["cmaes"])
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--no-smctune", action="store_true", help="only the Optuna samplers")
    ap.add_argument("--csv", help="also write the table as CSV")
    a = ap.parse_args()
    rows = []
    if not a.no_smctune:
        for seed in a.seeds:
            tuned = run_smctune(a.smctune, a.study, seed, a.evaluations, a.threads)
            rows.append(("smctune tune", seed, tuned["cost"], tuned["status"] != "infeasible", tuned["evaluations"],
                         tuned["best_evaluation"] + 1))
            print("%-14s seed %d  J %.4f  feasible %s  (%d evaluations, best at %d)" % rows[-1], flush=True)
    for sampler in a.samplers:
        for seed in a.seeds:
            server = CostServer(a.smctune, a.study, a.threads)
            best, at = run_optuna(server, sampler, seed, a.evaluations)
            server.close()
            rows.append(("optuna " + sampler, seed, best["cost"], best["feasible"], a.evaluations, at))
            print("%-14s seed %d  J %.4f  feasible %s  (%d evaluations, best at %d)" % rows[-1], flush=True)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["method", "seed", "best_cost", "feasible", "evaluations", "best_at"])
            w.writerows(rows)


if __name__ == "__main__":
    main()
