#!/usr/bin/python3
"""A seed sweep with mapcomm.simulate: u, as, fi and asw on one scenario, the runs spread over a
thread pool (simulate releases the GIL), and a matplotlib plot of each run's accumulated cost C
against the bits it sent B, with each framework's mean.

  PYTHONPATH=build/python examples/sweep.py [--scenario scenarios/earth/scenario.yaml] \
      [--seeds 1-20] [--jobs 2] [--out sweep.png] [--set key=value ...]
"""
import argparse
import concurrent.futures
import os
import sys

import matplotlib
matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import matplotlib.ticker
import numpy as np

import mapcomm

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STYLE = {"u": ("tab:gray", "o"), "as": ("tab:blue", "s"), "fi": ("tab:red", "^"), "asw": ("tab:green", "D")}


def seed_list(text):
    a, _, b = text.partition("-")
    return list(range(int(a), int(b or a) + 1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "earth", "scenario.yaml"))
    parser.add_argument("--seeds", default="1-20", help="a range, e.g. 1-20")
    parser.add_argument("--frameworks", default="u,as,fi,asw")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", default="sweep.png")
    parser.add_argument("--set", action="append", default=[], dest="overrides", help="a scenario override, key=value")
    args = parser.parse_args()
    scenario = mapcomm.load_scenario(args.scenario, args.overrides)  # loaded once, shared by the threads
    frameworks = args.frameworks.split(",")
    jobs = [(f, s) for f in frameworks for s in seed_list(args.seeds)]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        summaries = list(pool.map(lambda job: mapcomm.simulate(scenario, framework=job[0], seed=job[1]).summary, jobs))

    fig, ax = plt.subplots(figsize=(7, 4.5))
    print(f"{'framework':>9} {'runs':>5} {'mean C':>9} {'mean B':>10} {'reached':>8}")
    for f in frameworks:
        runs = [s for s in summaries if s["framework"] == f]
        cost = np.array([s["accumulated_cost"] for s in runs])
        bits = np.array([s["bits_total"] for s in runs], dtype=float)
        colour, marker = STYLE.get(f, ("black", "x"))
        ax.scatter(bits, cost, s=14, alpha=0.5, color=colour, marker=marker, label=f"{f} (one run per seed)")
        ax.scatter([bits.mean()], [cost.mean()], s=160, facecolors="none", edgecolors=colour, linewidths=2, marker=marker,
                   zorder=3)
        print(f"{f:>9} {len(runs):>5} {cost.mean():>9.2f} {bits.mean():>10.0f} {sum(s['reached_goal'] for s in runs):>8}")
    ax.set_xscale("symlog", linthresh=1000)  # u sends 0 bits
    ax.set_xlabel("bits sent B (symlog; u sends none)")
    ax.set_yscale("log")
    ax.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_yticks([25, 50, 100, 200, 400])
    ax.set_ylabel("accumulated cost C (log)")
    ax.set_title(f"{scenario.name}: seeds {args.seeds}; hollow markers: the means")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"sweep: {len(jobs)} runs; plot in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
