#!/usr/bin/env python3
"""The largest push at the pelvis the body survives, in 8 horizontal directions, with and without
the motion constraint, through VirtualHuman.fmu's interaction port (fmpy).

    python examples/push_recovery.py [--fmu PATH] [--out DIR] [--reach M] [--push-duration S]
                                     [--directions N] [--resolution N] [--ceiling N]

The body stands with both hand targets `--reach` m ahead of its CoM at shoulder height (a reach
it holds without the constraint too), and at t = 1 s a horizontal force acts on its pelvis for
`--push-duration` s (0.1). For each direction the force is found by bisection, to within
`--resolution` N: the largest after which the body is still standing 2 s later (status.fallen
false). Written to DIR (out/): push_recovery.png, a polar plot of the largest impulse (N s)
against the direction (0 deg forward, 90 deg to the left), and push_recovery.csv. Exit status:
0 done, 1 the FMU failed or is missing, 2 bad arguments.
"""
from __future__ import annotations

import argparse
import csv
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import vhfmu  # noqa: E402

RUN_LABELS = {True: "with constraint", False: "without constraint"}


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", help="the FMU (default $VH_FMU or build/fmu/VirtualHuman.fmu)")
    parser.add_argument("--out", type=Path, default=Path("out"), help="output folder (out/)")
    parser.add_argument("--reach", type=float, default=0.6,
                        help="hand targets this far ahead of the CoM, m (0.6)")
    parser.add_argument("--push-duration", type=float, default=vhfmu.DEFAULT_PUSH_DURATION,
                        help="s (0.1)")
    parser.add_argument("--directions", type=int, default=8, help="evenly spaced (8)")
    parser.add_argument("--resolution", type=float, default=10.0, help="bisection's, N (10)")
    parser.add_argument("--ceiling", type=float, default=1000.0,
                        help="largest force tried, N (1000, the port's range)")
    args = parser.parse_args(argv)
    if not (args.directions >= 1 and args.resolution > 0 and args.ceiling > args.resolution
            and args.push_duration > 0 and abs(args.reach) <= 2.0):
        parser.error("--directions >= 1, --resolution > 0, --ceiling > --resolution, "
                     "--push-duration > 0 and |--reach| <= 2 m")
    return args


def plot(limits: dict, reach: float, duration: float, path: Path):
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="polar")
    for constrained, rows in limits.items():
        angles = np.radians([r.direction for r in rows] + [rows[0].direction])
        impulse = [r.impulse for r in rows] + [rows[0].impulse]
        ax.plot(angles, impulse, "-o" if constrained else "--s", ms=4,
                color="tab:green" if constrained else "tab:orange", label=RUN_LABELS[constrained])
    ax.set_theta_zero_location("N")  # forward up, left to the left: the view from above
    ax.set_theta_direction(1)
    ax.set_title(f"largest pelvis impulse survived (N s), {duration:g} s pushes\n"
                 f"hands reaching {reach:g} m ahead; 0 deg forward, 90 deg left", fontsize=10)
    ax.legend(loc="lower right", fontsize=8, bbox_to_anchor=(1.1, -0.1))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    fmu, _ = vhfmu.open_fmu(args.fmu, "push_recovery")  # exits with status 1 if it is missing
    args.out.mkdir(parents=True, exist_ok=True)
    directions = [360.0 * k / args.directions for k in range(args.directions)]
    limits = {}
    start = time.perf_counter()
    try:
        with vhfmu.FmuSession(fmu) as session:
            pose = session.initial_pose()
            targets = vhfmu.scenario_targets("front", pose, distance=args.reach)
            for constrained in (True, False):
                limits[constrained] = [
                    vhfmu.largest_survived_push(session, d, targets, constrained,
                                                args.push_duration, args.ceiling, args.resolution)
                    for d in directions]
                runs = session.runs
    except vhfmu.FmuRunError as e:
        print(f"push_recovery: the FMU failed: {e}", file=sys.stderr)
        return 1
    wall = time.perf_counter() - start
    print(f"largest {args.push_duration:g} s push survived (N, N s), hands {args.reach:g} m ahead "
          f"({runs} runs in {wall:.0f} s):")
    print(f"  {'direction':>9}  {'with constraint':>18}  {'without constraint':>18}")
    for k, d in enumerate(directions):
        row = [limits[c][k] for c in (True, False)]
        print(f"  {d:7.0f} deg  " + "  ".join(f"{r.force:7.0f} N {r.impulse:6.1f} N s"
                                             + (" (ceiling)" if r.bracket[1] is None else "")
                                             for r in row))
    csv_path = args.out / "push_recovery.csv"
    with open(csv_path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["direction_deg", "constraint", "force_N", "impulse_Ns", "fell_at_N"])
        for constrained, rows in limits.items():
            for r in rows:
                writer.writerow([r.direction, int(constrained), r.force, r.impulse,
                                 "" if r.bracket[1] is None else r.bracket[1]])
    figure = args.out / "push_recovery.png"
    plot(limits, args.reach, args.push_duration, figure)
    print(f"wrote {figure} and {csv_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
