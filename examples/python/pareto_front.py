#!/usr/bin/env python3
"""The speed-versus-chattering fronts of a Pareto study (docs/pareto.md), from Python.

    python3 examples/python/pareto_front.py                        # results/pareto-pendulum (committed)
    python3 examples/python/pareto_front.py --results DIR          # any pareto folder
    python3 examples/python/pareto_front.py STUDY [--out DIR]      # runs smctune.pareto(STUDY) first
    python3 examples/python/pareto_front.py tests/python/small_study.toml --out /tmp/front   # seconds

Prints every law's front (speed, chattering, the method that found the point) and its
hypervolume, and with matplotlib (Debian python3-matplotlib) draws them with the paper's
gains into --figure (default: <run folder>/pareto_front.png after a run,
./pareto_front.png for --results); without matplotlib, the printout alone. Run from the
repository root; the module is the installed one (cmake --install) or the build's
(PYTHONPATH=build/python). docs/python.md.
"""
import argparse
import json
import os
import sys


def front_of(folder):
    """pareto.json of a folder `smctune pareto` wrote."""
    with open(os.path.join(folder, "pareto.json"), encoding="utf-8") as f:
        return json.load(f)


def print_fronts(pareto):
    print(f"study {pareto['study']}: speed = {pareto['speed']}, chattering = {pareto['chattering']}")
    for law in pareto["laws"]:
        print(f"\n{law['law']}: {law['front_size']} points, hypervolume {law['hypervolume']:.6g}")
        print(f"  {'speed':>12} {'chattering':>14}  method")
        for point in sorted(law["front"], key=lambda p: p["speed"]):
            print(f"  {point['speed']:12.6g} {point['chattering']:14.6g}  {point['method']}")
    print(f"\nverdict: {pareto['verdict']['outcome']}: {pareto['verdict']['claim']}")


def plot_fronts(pareto, path):
    """pareto_front.png with matplotlib; False when matplotlib is not installed."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    figure, axes = plt.subplots(figsize=(7, 5))
    for law in pareto["laws"]:
        front = sorted(law["front"], key=lambda p: p["speed"])
        line, = axes.step([p["speed"] for p in front], [p["chattering"] for p in front], where="post",
                          marker="o", markersize=3, label=f"{law['law']} (HV {law['hypervolume']:.4g})")
        paper = law.get("paper")
        if paper:
            axes.plot([paper["speed"]], [paper["chattering"]], marker="x", markersize=9, linestyle="none",
                      color=line.get_color(), label=f"{law['law']}, paper's gains")
    axes.set_xlabel(f"{pareto['speed']} (s)")
    axes.set_ylabel(f"{pareto['chattering']}")
    axes.set_title(f"{pareto['study']}: fronts")
    axes.grid(True, alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", nargs="?", help="a study with [pareto]: run smctune.pareto on it first")
    parser.add_argument("--results", help="a folder `smctune pareto` wrote (default results/pareto-pendulum)")
    parser.add_argument("--out", help="the run folder of STUDY (default results/<study name>)")
    parser.add_argument("--figure", help="the PNG to draw (see above)")
    args = parser.parse_args()
    if args.study:
        import smctune
        run = smctune.pareto(args.study, out=args.out)
        pareto = run["pareto"]
        figure = args.figure or os.path.join(run["out"], "pareto_front.png")
    else:
        pareto = front_of(args.results or "results/pareto-pendulum")
        figure = args.figure or "pareto_front.png"
    print_fronts(pareto)
    if plot_fronts(pareto, figure):
        print(f"\nwrote {figure}")
    else:
        print("\n(matplotlib not installed: no figure; apt-get install python3-matplotlib)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
