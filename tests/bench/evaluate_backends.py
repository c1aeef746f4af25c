#!/usr/bin/env python3
"""Times `smctune evaluate STUDY --threads 1 --backend scalar|batch` the way a user runs it.

The two commands alternate, `--repeats` times each (the machine is shared: one run's
ratios, interleaved, not two runs far apart). Per command it reports the in-process
time the command prints ("N simulations in X s": the evaluator's construction with its
baseline runs and the evaluation), the time it prints for writing its files and, unless
--no-report, its report with the gnuplot figure ("wrote ... in X s"; the same work for
either backend), and the wall time of the whole process (start-up included),
medians over the repeats, and the scalar/batch ratios of both. It also checks that both
backends give every scenario the same status (metrics.csv, column `status`).

  tests/bench/evaluate_backends.py [--smctune build/smctune] [--study studies/robust-pendulum.toml]
                                   [--repeats 5] [--no-report]

Python 3 standard library only; exit 1 when a command fails or a status differs.
"""
import argparse
import csv
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SIMULATIONS = re.compile(r"(\d+) simulations in ([0-9.]+) s")
WRITING = re.compile(r"^wrote .* in ([0-9.]+) s$", re.MULTILINE)


def run(smctune, study, backend, out, no_report):
    cmd = [smctune, "evaluate", study, "--threads", "1", "--backend", backend, "--out", str(out)]
    if no_report:
        cmd.append("--no-report")
    start = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {done.returncode}\n{done.stderr}")
    match = SIMULATIONS.search(done.stdout)
    writing = WRITING.search(done.stdout)
    if not match or not writing:
        sys.exit(f"{' '.join(cmd)}: no 'N simulations in X s' or 'wrote ... in X s' line in its output")
    return int(match.group(1)), float(match.group(2)), wall, float(writing.group(1))


def statuses(out):
    with open(out / "metrics.csv", newline="") as f:
        return [(row["law"], row["scenario"], row["status"]) for row in csv.DictReader(f)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--smctune", default="build/smctune")
    parser.add_argument("--study", default="studies/robust-pendulum.toml")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--no-report", action="store_true", help="pass --no-report (no figure, no report.md)")
    args = parser.parse_args()
    times = {"scalar": [], "batch": []}
    with tempfile.TemporaryDirectory() as tmp:
        outs = {b: Path(tmp) / b for b in times}
        for _ in range(args.repeats):
            for backend in ("scalar", "batch"):
                times[backend].append(run(args.smctune, args.study, backend, outs[backend], args.no_report))
        same = statuses(outs["scalar"]) == statuses(outs["batch"])
        count = len(statuses(outs["batch"]))
    med = {b: (statistics.median(t[1] for t in v), statistics.median(t[2] for t in v),
               statistics.median(t[3] for t in v)) for b, v in times.items()}
    print(f"{args.study}, --threads 1, {args.repeats} alternating runs each"
          f"{' (--no-report)' if args.no_report else ''}; medians")
    print(f"{'backend':8s} {'in-process s':>13s} {'outputs s':>10s} {'process wall s':>15s}"
          "   every run (in-process / wall)")
    for b, (inproc, wall, writing) in med.items():
        runs = ", ".join(f"{t[1]:.3f}/{t[2]:.3f}" for t in times[b])
        print(f"{b:8s} {inproc:13.3f} {writing:10.3f} {wall:15.3f}   {runs}")
    less = {b: statistics.median(t[2] - t[3] for t in v) for b, v in times.items()}
    print(f"ratio scalar/batch: in-process {med['scalar'][0] / med['batch'][0]:.2f}x, "
          f"process wall {med['scalar'][1] / med['batch'][1]:.2f}x, "
          f"process wall less outputs {less['scalar'] / less['batch']:.2f}x "
          f"({less['scalar']:.3f} / {less['batch']:.3f} s)")
    print(f"status of every run ({count} rows of metrics.csv): {'identical' if same else 'DIFFERENT'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
