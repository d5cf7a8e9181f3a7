#!/usr/bin/env python3
"""Writes the 3-D replay page of one or two runs from their CSVs.

    python examples/replay.py CSV [CSV2] --fmu PATH --out FILE.html [--title TEXT]
                              [--box BOX.csv [--box-size SX,SY,SZ]]

The same self-contained page as run_scenario.py writes (<scenario>.html), for runs saved as CSV
by any tool that recorded the FMU's q[1]..q[46] outputs: run_scenario.py, fmusim, OMSimulator
(whose column names carry the instance's path as a prefix, e.g. `model.root.vh.q[1]`: a column
is found by its name or, failing that, by the only name that ends in `.<name>`). A CSV needs a
`time` column and every q[k]; the rest is drawn or read out when there: com.*, target.com.*,
domain.radius, constraint.alpha, constraint.active, force.*hand.norm, target.*hand.*,
target.*hand_constrained.*, contact.fn[1..8], status.fallen, the interaction forces
interaction.{lhand,rhand,pelvis}.force.* (arrows at the hands and the pelvis) and the
orientation targets target.*hand.rotation.* (triads). A run is labelled by its
constraint.enabled column (with / without constraint) or else by its file name.

--box: the series of a partner Box FMU carried with the first run (box.{x,y,z},
box.rotation.{x,y,z}, and time: each of the run's instants takes the box's last sample at or
before it), drawn as a box of its size: --box-size, else the CSV's box.size.{x,y,z}, else
0.4 x 0.3 x 0.3 m. Its columns are found as the body's (by name or by the `.<name>` suffix).

The body comes from the URDF inside the FMU (--fmu; default $VH_FMU or build/fmu/VirtualHuman.fmu).

Exit status: 0 written; 1 the FMU is missing or the viewer is not built (scripts/setup.sh);
2 bad arguments or a CSV that cannot be read or lacks a column (named on stderr).
"""
from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import vhfmu  # noqa: E402

PROGRAM = "replay"


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", nargs="+", type=Path, metavar="CSV",
                        help="one or two runs (side by side)")
    parser.add_argument("--fmu", help="the FMU whose URDF draws the body "
                                      "(default $VH_FMU or build/fmu/VirtualHuman.fmu)")
    parser.add_argument("--out", type=Path, required=True, metavar="FILE.html")
    parser.add_argument("--title", help="the page's title (default: the CSVs' names)")
    parser.add_argument("--box", type=Path, metavar="BOX.csv",
                        help="a partner box's series, drawn with the first run")
    parser.add_argument("--box-size", type=box_size, metavar="SX,SY,SZ",
                        help="the box's sides, m (default: its CSV's box.size.*, or 0.4,0.3,0.3)")
    args = parser.parse_args(argv)
    if len(args.csv) > 2:
        parser.error(f"one or two CSVs, not {len(args.csv)}")
    if args.box_size is not None and args.box is None:
        parser.error("--box-size needs --box")
    return args


def box_size(text: str) -> tuple:
    """--box-size's three sides (argparse reports the ValueError as a usage error)."""
    sides = tuple(float(x) for x in text.split(","))
    if len(sides) != 3 or not all(s > 0 for s in sides):
        raise ValueError(text)
    return sides


def read_columns(path: Path) -> dict:
    """The CSV's columns ({name: float64 array}); ValueError if it cannot be read as numbers."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = [name.strip() for name in next(reader)]
        except StopIteration:
            raise ValueError(f"{path}: empty") from None
        rows = []
        for number, row in enumerate(reader, start=2):
            if not row:
                continue
            if len(row) != len(header):
                raise ValueError(f"{path}, line {number}: {len(row)} fields, the header has "
                                 f"{len(header)}")
            try:
                rows.append([float(x) for x in row])
            except ValueError as e:
                raise ValueError(f"{path}, line {number}: {e}") from None
    values = np.array(rows, dtype=float).reshape(-1, len(header))
    return {name: values[:, i] for i, name in enumerate(header)}


def run_label(columns: dict, path: Path) -> str:
    enabled = vhfmu.find_column(columns, "constraint.enabled")
    if enabled is not None and len(enabled) and np.all(enabled == enabled[0]):
        return "with constraint" if enabled[0] else "without constraint"
    return path.stem


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    runs = []
    partners = []
    try:
        for path in args.csv:
            columns = read_columns(path)
            runs.append((run_label(columns, path), columns, str(path)))
        if args.box is not None:
            partners.append({"kind": "box", "series": read_columns(args.box),
                             "size": args.box_size, "run": 0})
    except OSError as e:
        print(f"{PROGRAM}: cannot read {e.filename}: {e.strerror}", file=sys.stderr)
        return 2
    except ValueError as e:
        print(f"{PROGRAM}: {e}", file=sys.stderr)
        return 2
    if len(runs) == 2 and runs[0][0] == runs[1][0]:  # e.g. two runs with the constraint
        runs = [(path.stem, columns, source) for path, (_, columns, source) in zip(args.csv, runs)]
    fmu, _ = vhfmu.open_fmu(args.fmu, PROGRAM)  # exits with status 1 if it is missing
    title = args.title or " vs ".join(path.stem for path in args.csv)
    try:
        size = vhfmu.write_replay_page(args.out, vhfmu.urdf_source(fmu), runs, title,
                                       partners)
    except vhfmu.MissingColumnError as e:
        print(f"{PROGRAM}: {e} (the page needs time and q[1]..q[46])", file=sys.stderr)
        return 2
    except vhfmu.ViewerBundleError as e:
        print(f"{PROGRAM}: {e}", file=sys.stderr)
        return 1
    except ValueError as e:
        print(f"{PROGRAM}: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"{PROGRAM}: cannot write {args.out}: {e.strerror}", file=sys.stderr)
        return 2
    print(f"{PROGRAM}: wrote {args.out} ({size / 1e6:.1f} MB, {len(runs)} run(s))")
    return 0


if __name__ == "__main__":
    sys.exit(main())
