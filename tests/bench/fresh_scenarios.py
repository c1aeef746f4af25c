#!/usr/bin/env python3
"""Tuned gains against the study's own gains on fresh random scenarios, a check beyond the
held-out set: scenario sets the tuner never saw, drawn from the held-out distribution of
studies/pendulum-tuning.toml (x1(0) uniform in +-60 deg, m1 and L uniform within +-20 %, the four disturbance profiles none /
sine / step / noise, each noise scenario its own realisation) with seeds of their own,
simulated on the study's rig with `smctune evaluate`. Prints, per seed, the ratio tuned /
baseline of the scenario mean of each requirement's metric (and of the worst scenario
for peak force and overshoot), and the pendulum settling ratio per disturbance profile
with the number of scenarios that never settle (settling time = horizon).

    python3 tests/bench/fresh_scenarios.py [--smctune build/smctune]
        [--run results/tune-pendulum] [--seeds 99 123 7 2027] [--samples 96]
        [--baseline-set NAME=VALUE ...] [--tuned-set NAME=VALUE ...]

--baseline-set and --tuned-set are `--set` overrides of one side, applied after its gains:
e.g. `--tuned-set velocity_tau=0.005` puts the tuned gains behind the reference rig's
filter, `--baseline-set velocity_tau=0.02` the paper's gains behind the tuned filter.

The run folder gives the study (its copy, `study`) and the tuned gains (`tuned.json`).
Standard library only; no assertion (the figures are for the closing notes and docs).
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import tomllib

METRICS = ["settling_time_x1", "settling_time_x3", "overshoot_x1", "max_abs_u", "final_abs_x3",
           "chattering_energy", "chattering_tv"]


def fresh_sets(seeds, samples):
    text = ""
    for seed in seeds:
        text += f"""
[[scenarios.sets.fresh{seed}]]
samples = {samples}
seed = {seed}
x1_deg = {{ uniform = [-60.0, 60.0] }}
disturbance = ["none", "sine", "step", "noise"]
m1 = {{ relative = 0.2 }}
L = {{ relative = 0.2 }}
"""
    return text


def evaluate(smctune, study, scenario_set, law, overrides, out):
    command = [smctune, "evaluate", study, "--scenarios", scenario_set, "--law", law, "--out", out,
               "--quiet", "--no-report"]
    for name, value in overrides:
        command += ["--set", f"{name}={value!r}" if not isinstance(value, str) else f"{name}={value}"]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "scenarios.csv")) as f:
        scenarios = {row["id"]: row for row in csv.DictReader(f)}
    with open(os.path.join(out, "metrics.csv")) as f:
        rows = [row for row in csv.DictReader(f) if row["law"] == law]
    return scenarios, rows


def study_horizon(path):
    """[simulation] horizon of a study file, following its `extends` chain (the derived
    file's value wins; the simulation default of 10 s when no file gives one)."""
    while path:
        with open(path, "rb") as f:
            doc = tomllib.load(f)
        horizon = doc.get("simulation", {}).get("horizon")
        if horizon is not None:
            return float(horizon)
        base = doc.get("study", {}).get("extends")
        path = os.path.join(os.path.dirname(path), base) if base else None
    return 10.0


def mean(rows, metric):
    return sum(float(r[metric]) for r in rows) / len(rows)


def ratios_of(base, tune):
    ratios = [mean(tune, m) / mean(base, m) for m in METRICS]
    ratios.append(max(float(r["max_abs_u"]) for r in tune) / max(float(r["max_abs_u"]) for r in base))
    ratios.append(max(float(r["overshoot_x1"]) for r in tune) / max(float(r["overshoot_x1"]) for r in base))
    return ratios


def assignment(text):
    """NAME=VALUE for --baseline-set / --tuned-set (VALUE as `--set` takes it)."""
    name, sep, value = text.partition("=")
    if not sep or not name or not value:
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    return name, value


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--smctune", default="build/smctune")
    parser.add_argument("--run", default="results/tune-pendulum", help="a tune's run folder")
    parser.add_argument("--seeds", type=int, nargs="+", default=[99, 123, 7, 2027])
    parser.add_argument("--samples", type=int, default=96)
    parser.add_argument("--baseline-set", action="append", default=[], metavar="NAME=VALUE", type=assignment,
                        help="a --set override of the baseline's evaluations")
    parser.add_argument("--tuned-set", action="append", default=[], metavar="NAME=VALUE", type=assignment,
                        help="a --set override of the tuned gains' evaluations, after them")
    args = parser.parse_args()
    with open(os.path.join(args.run, "tuned.json")) as f:
        tuned = json.load(f)
    law = tuned["law"]
    gains = sorted(tuned["gains"].items()) + args.tuned_set
    baseline_overrides = args.baseline_set
    with open(os.path.join(args.run, "run.json")) as f:
        study_copy = os.path.abspath(os.path.join(args.run, json.load(f)["study"]))  # the copied study
    horizon = study_horizon(study_copy)  # a settling time equal to it: never settled
    with tempfile.TemporaryDirectory() as tmp:
        probe = os.path.join(tmp, "fresh.toml")
        with open(probe, "w") as f:
            f.write(f'[study]\nextends = "{study_copy}"\nname = "fresh-scenarios"\n')
            f.write(fresh_sets(args.seeds, args.samples))
        print(f"{args.run}: law {law}, {args.samples} fresh scenarios per seed, tuned / baseline"
              + "".join(f"; baseline --set {n}={v}" for n, v in args.baseline_set)
              + "".join(f"; tuned --set {n}={v}" for n, v in args.tuned_set))
        header = " | ".join(["seed"] + [m + " mean" for m in METRICS] + ["max_abs_u max", "overshoot_x1 max"])
        lines = []
        classes = []
        pooled_base, pooled_tune = [], []
        for seed in args.seeds:
            name = f"fresh{seed}"
            scenarios, base = evaluate(args.smctune, probe, name, law, baseline_overrides, os.path.join(tmp, f"b{seed}"))
            _, tune = evaluate(args.smctune, probe, name, law, gains, os.path.join(tmp, f"t{seed}"))
            lines.append(" | ".join([str(seed)] + [f"{x:.3f}" for x in ratios_of(base, tune)]))
            pooled_base += base
            pooled_tune += tune
            for profile in ["none", "sine", "step", "noise"]:
                b = [r for r in base if scenarios[r["scenario"]]["disturbance"] == profile]
                t = [r for r in tune if scenarios[r["scenario"]]["disturbance"] == profile]
                if not b:
                    continue
                never_b = sum(float(r["settling_time_x1"]) >= horizon - 1e-9 for r in b)
                never_t = sum(float(r["settling_time_x1"]) >= horizon - 1e-9 for r in t)
                classes.append(f"{seed} | {profile} | {len(b)} | {mean(t, 'settling_time_x1') / mean(b, 'settling_time_x1'):.3f}"
                               f" | {never_b} | {never_t}")
        if len(args.seeds) > 1:
            lines.append(" | ".join([f"all {len(pooled_base)}"] + [f"{x:.3f}" for x in ratios_of(pooled_base, pooled_tune)]))
        print("| " + header + " |")
        print("|" + "---|" * (len(METRICS) + 3))
        for line in lines:
            print("| " + line + " |")
        print()
        print("| seed | disturbance | scenarios | settling_time_x1 tuned / baseline | never settle, baseline | never settle, tuned |")
        print("|---|---|---|---|---|---|")
        for line in classes:
            print("| " + line + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
