#!/usr/bin/env python3
"""Run an SSP system (an .ssp, or a directory with SystemStructure.ssd) with the Python master
(examples/vhfmu/cosim_master.py, over fmpy), write one CSV per unit and print the summary:

    .venv/bin/python examples/cosim.py build/ssp/lift.ssp --step 0.001 --algorithm jacobi \
        --stop-time 5 --output-interval 0.01 --out out/lift

With a `body` and a `box` component it also writes the 3-D replay page DIR/system.html (the body
with its box; --no-html skips it).

For the lift system (a component `body`), the hand targets rise 0.20 m over 2 s (S6 `lift`,
vhfmu.lift); --no-lift keeps them at the parameter set's values. --set COMPONENT.NAME=VALUE
overrides a parameter (e.g. --set box.box.mass=0), --fmu COMPONENT=PATH runs another FMU for a
component (e.g. body=build/fmu/VirtualHuman-fmi3.fmu), --inputs CSV gives the unprovided inputs
as a table instead.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from vhfmu import cosim_master, lift, ssd_read  # noqa: E402


def _value(text: str):
    lowered = text.strip().lower()
    if lowered in ("true", "false"):
        return lowered == "true"
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


def _pairs(items, what):
    result = {}
    for item in items:
        key, sep, value = item.partition("=")
        component, dot, name = key.partition(".")
        if not sep or (what == "--set" and not dot):
            raise SystemExit(f"{what} {item!r}: expected {'COMPONENT.NAME' if what == '--set' else 'COMPONENT'}=VALUE")
        result.setdefault(component, {})[name] = value if what == "--fmu" else _value(value)
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("system", help="an .ssp file, or a directory with SystemStructure.ssd")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step (s)")
    parser.add_argument("--algorithm", choices=cosim_master.ALGORITHMS, default="jacobi")
    parser.add_argument("--stop-time", type=float, help="default: the SSD's DefaultExperiment")
    parser.add_argument("--output-interval", type=float, default=0.01,
                        help="recording interval (s), a multiple of the step")
    parser.add_argument("--out", default="out/cosim", help="directory of the CSVs")
    parser.add_argument("--set", action="append", default=[], metavar="COMPONENT.NAME=VALUE")
    parser.add_argument("--fmu", action="append", default=[], metavar="COMPONENT=PATH")
    parser.add_argument("--no-html", action="store_true",
                        help="do not write the 3-D replay page system.html (body and box)")
    parser.add_argument("--no-lift", action="store_true",
                        help="no time-varying hand targets for a `body` component")
    parser.add_argument("--inputs", metavar="CSV",
                        help="a table of inputs no unit provides: a `time` column and columns "
                             "COMPONENT.VARIABLE, linearly interpolated (replaces the lift's)")
    args = parser.parse_args(argv)

    system = ssd_read.read_system(args.system)
    fmus = {c: v[""] for c, v in _pairs(args.fmu, "--fmu").items()}
    inputs = None
    names = [c.name for c in system.components]
    if args.inputs:
        from vhfmu.csv_io import read_csv

        columns = read_csv(args.inputs)
        times = columns.pop("time")
        inputs = cosim_master.table_inputs(
            {tuple(name.split(".", 1)): (times, values) for name, values in columns.items()})
    elif lift.BODY in names and not args.no_lift:
        inputs = lift.lift_inputs(lift.parameter_set_targets(system))
    master = cosim_master.CosimMaster(system, step_size=args.step, algorithm=args.algorithm,
                                      inputs=inputs, parameters=_pairs(args.set, "--set"),
                                      fmus=fmus)
    result = master.run(args.stop_time, args.output_interval)
    paths = cosim_master.write_results(result, args.out)
    if {lift.BODY, lift.BOX} <= set(result.data) and not args.no_html:
        # The body and its box on the 3-D replay page (needs the viewer: scripts/setup.sh).
        from vhfmu.replay_page import ViewerBundleError

        body, box = result.data[lift.BODY], result.data[lift.BOX]
        page = Path(args.out) / "system.html"
        try:
            lift.write_lift_page(page, master.units[lift.BODY].path, master.units[lift.BOX].path,
                                 [(lift.BODY, {n: body[n] for n in body.dtype.names}, "body")],
                                 {n: box[n] for n in box.dtype.names}, Path(args.system).name)
            paths.append(page)
        except ViewerBundleError as e:
            print(f"cosim: no replay page: {e}", file=sys.stderr)
    summary = dict(result.summary, step=args.step, algorithm=args.algorithm,
                   wall_time_s=round(result.wall_time, 3), csv=[str(p) for p in paths])
    print(json.dumps(summary, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
