#!/usr/bin/env python3
"""Write the lift system, examples/ssp/lift.ssp (SSP 1.0), from the two FMUs:

    .venv/bin/python examples/ssp/make_lift_ssp.py --body build/fmu/VirtualHuman.fmu \
        --box build/fmu/Box.fmu --out build/ssp/lift.ssp

The SSD (components `body` and `box`, every input, output and parameter as a connector with its
unit, the 24 + 12 connections by matching names, the parameter set `lift` (box.mass, the lift's
grip, interaction.feedforward, the hand targets at the standing pose), DefaultExperiment and
OMSimulator's vendor annotation) is generated from the FMUs' model descriptions and zipped with
them (resources/VirtualHuman.fmu, resources/Box.fmu); the binary .ssp is not checked in. An
--out without the .ssp suffix writes the same layout as a directory.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from vhfmu import lift  # noqa: E402


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--body", required=True, help="VirtualHuman.fmu (FMI 2.0)")
    parser.add_argument("--box", required=True, help="Box.fmu (FMI 2.0)")
    parser.add_argument("--out", required=True, help="lift.ssp (or a directory)")
    parser.add_argument("--box-mass", type=float, default=lift.BOX_MASS,
                        help="box.mass in the parameter set (kg; 0: no box)")
    parser.add_argument("--no-feedforward", action="store_true",
                        help="interaction.feedforward = false in the parameter set")
    parser.add_argument("--box-grip-defaults", action="store_true",
                        help="leave the Box FMU's own grip stiffness and damping (the set has "
                             "the lift's softer grip, vhfmu.lift.LIFT_GRIP, by default)")
    parser.add_argument("--stop-time", type=float, default=lift.STOP_TIME)
    parser.add_argument("--step", type=float, default=lift.STEP_SIZE,
                        help="the step written into the vendor annotations (s)")
    args = parser.parse_args(argv)
    import fmpy

    missing = lift.missing_ports(fmpy.read_model_description(args.body))
    if missing:
        print(f"note: {args.body} lacks the interaction ports ({', '.join(missing[:4])}, ...): "
              "the SSP connects only the names both FMUs have", file=sys.stderr)
    out = lift.make_lift_ssp(args.body, args.box, args.out, box_mass=args.box_mass,
                             feedforward=not args.no_feedforward, stop_time=args.stop_time,
                             step_size=args.step,
                             box_parameters={} if args.box_grip_defaults else None)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
