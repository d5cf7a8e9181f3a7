#!/usr/bin/env python3
"""Plots a scenario run with and without the motion constraint, from the CSV files that
vh_run_scenario writes: the hand task force over time, and the CoM in the horizontal plane with
the admissible sphere (as in Fig. 6-8 of Liu et al., ROBIO 2011).

Usage: plot_scenario.py CONSTRAINED.csv UNCONSTRAINED.csv OUTPUT.png [TITLE]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


def main(constrained_path, unconstrained_path, output, title="S1 front"):
    runs = {"with constraint": load(constrained_path), "without constraint": load(unconstrained_path)}
    fig, (forces, plane) = plt.subplots(1, 2, figsize=(11, 4.5))
    for label, run in runs.items():
        forces.plot(run["time"], 0.5 * (run["force.lhand.norm"] + run["force.rhand.norm"]), label=label)
        # paper frame: x right, y forward; here x forward, y left: paper x = -y, paper y = x
        plane.plot(-run["com.y"], run["com.x"], label=label)
    first = runs["with constraint"]
    centre = (-first["target.com.y"][0], first["target.com.x"][0])
    plane.add_patch(plt.Circle(centre, first["domain.radius"][0], fill=False, ls="--", color="k",
                               label="admissible sphere"))
    plane.plot(*centre, "k+", label="initial CoM")
    forces.set(xlabel="time (s)", ylabel="hand task force (N, mean of both hands)", yscale="symlog")
    plane.set(xlabel="CoM, right (m)", ylabel="CoM, forward (m)", aspect="equal")
    plane.set_xlim(centre[0] - 0.3, centre[0] + 0.3)
    plane.set_ylim(centre[1] - 0.3, centre[1] + 0.3)
    for ax in (forces, plane):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(output, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
