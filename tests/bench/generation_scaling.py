#!/usr/bin/env python3
"""Generation-parallel evaluation, measured: `smctune tune` of a one-scenario study
(tests/bench/tune-one-scenario.toml: one scenario per evaluation, so only a CMA-ES
generation's candidates can share the cores) on 1 thread, 2 threads and, when mpirun is
found, 2 ranks x 1 thread; R paired runs (the layouts in turn), the tune's own wall time
(tuned.json provenance.wall_time_s), medians and ratios to 1 thread. Checks that every
layout wrote the same tuned.json outside its provenance.

    python3 tests/bench/generation_scaling.py [--smctune build/smctune] [--repeats 3] [--study FILE]

Standard library only. Prints a table; no assertion on times (the machine is shared).
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile


def run(command, out, env):
    subprocess.run(command + ["--quiet", "--no-report", "--out", out], check=True, env=env,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "tuned.json")) as f:
        doc = json.load(f)
    wall = doc["provenance"]["wall_time_s"]
    del doc["provenance"]
    return wall, json.dumps(doc, sort_keys=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--smctune", default="build/smctune")
    p.add_argument("--study", default="tests/bench/tune-one-scenario.toml")
    p.add_argument("--repeats", type=int, default=3)
    a = p.parse_args()
    smctune = os.path.abspath(a.smctune)
    layouts = [("1 process x 1 thread", [smctune, "tune", a.study, "--threads", "1"]),
               ("1 process x 2 threads", [smctune, "tune", a.study, "--threads", "2"])]
    mpirun = shutil.which("mpirun")
    if mpirun:
        layouts.append(("2 ranks x 1 thread", [mpirun, "--allow-run-as-root", "--oversubscribe", "--mca", "btl",
                                               "self,vader", "-np", "2", smctune, "tune", a.study, "--threads", "1"]))
    env = dict(os.environ, OMPI_MCA_btl_vader_single_copy_mechanism="none")
    walls = {name: [] for name, _ in layouts}
    documents = set()
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.repeats):
            for k, (name, command) in enumerate(layouts):
                wall, doc = run(command, os.path.join(tmp, f"{k}-{r}"), env)
                walls[name].append(wall)
                documents.add(doc)
    base = statistics.median(walls[layouts[0][0]])
    print(f"{a.study}: tune wall time (s), {a.repeats} paired runs")
    print(f"{'layout':<24} {'runs':<28} {'median':>8} {'vs 1 thread':>12}")
    for name, _ in layouts:
        runs = " ".join(f"{w:.2f}" for w in walls[name])
        m = statistics.median(walls[name])
        print(f"{name:<24} {runs:<28} {m:8.2f} {base / m:11.2f}x")
    print("tuned.json outside provenance:", "identical in every run" if len(documents) == 1 else
          f"{len(documents)} different documents")
    return 0 if len(documents) == 1 else 1


if __name__ == "__main__":
    sys.exit(main())
