#!/usr/bin/env python3
"""The two scenarios beyond the paper (orientation in the energy bound, three priority levels)
through VirtualHuman.fmu with fmpy, each with the paper's task levels and with its own, and the
figure that shows the difference (docs/energy_bound.md).

    python examples/compare_levels.py [--duration S] [--out DIR] [--fmu PATH] [--no-html]

- S4 `palm`: the right hand reaches 0.45 m ahead at shoulder height and turns its palm by 180
  deg. Paper's levels (orientations outside the bound) against the hands' orientations on level 2.
- S5 `upright`: S2's out-of-reach targets to the right. Paper's levels (the waist unbounded)
  against three levels, CoM > waist (trunk upright) > hands and posture.

Written to DIR (out/): levels_<scenario>_<paper|extended>.csv (every output, 10 ms) and
levels_palm_upright.png: the CoM's distance from its target with the sphere's radius (S4, S5)
and the energy left below level 1, B_1 (S4), and the trunk's angle with its admissible angle
(S5); levels_<scenario>.html (not with --no-html): the 3-D replay page of both runs side by
side. Each run's figures are printed. Exit status: 0 done, 1 the FMU failed or is missing,
2 bad arguments.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import vhfmu  # noqa: E402

RUN_LABELS = {False: "paper's levels", True: "extended levels"}
SCENARIO_TITLES = {"palm": "S4 palm: orientation in the bound",
                   "upright": "S5 upright: CoM > trunk > hands"}


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--duration", type=float, default=10.0, help="simulated time, s (10)")
    parser.add_argument("--out", type=Path, default=Path("out"), help="output folder (out/)")
    parser.add_argument("--fmu", help="the FMU (default $VH_FMU or build/fmu/VirtualHuman.fmu)")
    parser.add_argument("--no-html", action="store_true",
                        help="do not write the 3-D replay pages levels_<scenario>.html")
    args = parser.parse_args(argv)
    if not args.duration > 0:
        parser.error("--duration must be positive")
    return args


def com_distance(data) -> np.ndarray:
    return np.sqrt(sum((data[f"com.{a}"] - data[f"target.com.{a}"]) ** 2 for a in "xyz"))


def summary(data) -> dict:
    """The figures that show what the extended levels change, over the whole run."""
    return {"max_com_distance": float(com_distance(data).max()),
            "max_waist_angle": float(np.max(data["waist.angle"])),
            "min_bound_1": float(np.min(data["energy.bound[1]"])),
            "mean_rhand_force": float(np.mean(data["force.rhand.norm"]))}


def run_all(fmu, duration: float) -> dict:
    """{(scenario, extended): RunResult} for both scenarios and both level assignments."""
    pose = vhfmu.read_initial_pose(fmu)
    runs = {}
    for scenario in vhfmu.LEVEL_SCENARIOS:
        for extended in (False, True):
            targets, start = vhfmu.level_scenario(scenario, pose, extended)
            runs[scenario, extended] = vhfmu.simulate(fmu, targets, True, duration, start)
    return runs


def plot(runs: dict, radius: float, waist_angle: float, path: Path):
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    colours = {False: "tab:orange", True: "tab:green"}
    for column, scenario in enumerate(vhfmu.LEVEL_SCENARIOS):
        top, bottom = axes[0][column], axes[1][column]
        for extended in (False, True):
            data = runs[scenario, extended].data
            top.plot(data["time"], 100 * com_distance(data), color=colours[extended],
                     label=RUN_LABELS[extended])
            if scenario == "palm":
                bottom.plot(data["time"], data["energy.bound[1]"], color=colours[extended],
                            label=RUN_LABELS[extended])
            else:
                bottom.plot(data["time"], np.degrees(data["waist.angle"]),
                            color=colours[extended], label=RUN_LABELS[extended])
        top.axhline(100 * radius, ls="--", color="k", lw=1, label=f"sphere radius {radius:g} m")
        top.set(ylabel="CoM from its target (cm)", title=SCENARIO_TITLES[scenario])
        if scenario == "palm":
            bottom.axhline(0.0, ls="--", color="k", lw=1, label="B_1 = 0: the guarantee ends")
            bottom.set(ylabel="energy left below level 1, B_1 (J)")
        else:
            bottom.axhline(np.degrees(waist_angle), ls="--", color="k", lw=1,
                           label=f"admissible angle {np.degrees(waist_angle):.1f} deg")
            bottom.set(ylabel="trunk (pelvis) angle from upright (deg)")
        bottom.set(xlabel="time (s)")
        for ax in (top, bottom):
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    fmu, md = vhfmu.open_fmu(args.fmu, "compare_levels")  # exits with status 1 if it is missing
    start = {v.name: v.start for v in md.modelVariables}
    args.out.mkdir(parents=True, exist_ok=True)
    try:
        runs = run_all(fmu, args.duration)
    except vhfmu.FmuRunError as e:
        print(f"compare_levels: the FMU failed: {e}", file=sys.stderr)
        return 1
    for (scenario, extended), result in runs.items():
        csv_path = args.out / f"levels_{scenario}_{'extended' if extended else 'paper'}.csv"
        vhfmu.write_csv(csv_path, result.data)
        s = summary(result.data)
        print(f"{scenario}, {RUN_LABELS[extended]}: CoM at most {100 * s['max_com_distance']:.2f} "
              f"cm from its target, trunk at most {s['max_waist_angle']:.4f} rad, smallest B_1 "
              f"{s['min_bound_1']:.3f} J, mean right hand force {s['mean_rhand_force']:.1f} N "
              f"({len(result.data)} samples, {result.wall_time:.1f} s) -> {csv_path}")
        if result.stopped_early:
            print(f"  note: {result.note()}")
    figure = args.out / "levels_palm_upright.png"
    plot(runs, float(start["domain.radius"]), float(start["domain.waist_angle"]), figure)
    print(f"figure: {figure}")
    if not args.no_html:
        urdf = vhfmu.urdf_source(fmu)
        for scenario in vhfmu.LEVEL_SCENARIOS:
            page = args.out / f"levels_{scenario}.html"
            replayed = [(RUN_LABELS[extended], {n: data[n] for n in data.dtype.names},
                         f"levels_{scenario}_{'extended' if extended else 'paper'}")
                        for extended in (False, True)
                        for data in [runs[scenario, extended].data]]
            try:
                size = vhfmu.write_replay_page(page, urdf, replayed, SCENARIO_TITLES[scenario])
            except vhfmu.ViewerBundleError as e:
                print(f"compare_levels: {e}", file=sys.stderr)
                return 1
            print(f"3-D replay: {page} ({size / 1e6:.1f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
