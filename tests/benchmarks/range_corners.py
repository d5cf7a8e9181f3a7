#!/usr/bin/env python3
"""Cost at the corners of the declared ranges: the paper's S1 through fmpy with every input and
parameter at its min and at its max in turn, and the costly ends together. Prints the wall time
per simulated second of each corner (worst first), whether it fell or was discarded, and the
worst figure: what bounds the cost of any fmi2DoStep inside the declared ranges. Prints
figures; not a test.

    .venv/bin/python tests/benchmarks/range_corners.py [--duration 2] [--build-dir build]
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests" / "python"))
import fmu_helpers as H  # noqa: E402
import range_corners as RC  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=2.0, help="simulated s per corner")
    parser.add_argument("--build-dir", type=Path, default=REPO / "build")
    args = parser.parse_args()
    import fmpy

    fmu = args.build_dir / "fmu" / "VirtualHuman.fmu"
    if not fmu.is_file():
        print(f"{fmu} not found: build it (cmake --build build)", file=sys.stderr)
        return 2
    md = fmpy.read_model_description(str(fmu))
    with tempfile.TemporaryDirectory() as unzipdir:
        fmpy.extract(str(fmu), unzipdir)
        initial = H.initial_values(unzipdir, md)
        reference = RC.run_corner(unzipdir, md, "start values", {}, initial, args.duration)
        runs = [RC.run_corner(unzipdir, md, label, values, initial, args.duration)
                for label, values in RC.corners(md)]
    print(f"S1 (hands 2 m ahead, constraint on), {args.duration:g} s per corner through fmpy; "
          f"start values: {reference.wall_per_second:.3f} s wall per simulated s")
    print(f"{'corner':<44} {'s/s':>8} {'x start':>8} {'reached s':>10} {'status':>10} fell")
    for run in sorted(runs, key=lambda r: -r.wall_per_second):
        print(f"{run.label:<44} {run.wall_per_second:8.3f} "
              f"{run.wall_per_second / reference.wall_per_second:8.1f} {run.simulated:10.2f} "
              f"{run.status:>10} {'yes' if run.fell else 'no'}")
    worst = max(runs, key=lambda r: r.wall_per_second)
    print(f"worst: {worst.label}: {worst.wall_per_second:.3f} s wall per simulated second "
          f"({worst.wall_per_second / reference.wall_per_second:.1f}x the start values)")
    bad = [r.label for r in runs if r.status != "ok"]
    print(f"refused or discarded: {len(bad)}" + (f" ({', '.join(bad)})" if bad else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
