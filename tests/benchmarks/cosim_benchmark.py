#!/usr/bin/env python3
"""The cost of a communication step with the interaction ports through fmpy, side by side:

1. VirtualHuman.fmu alone over fmpy's FMU2Slave, holding 25 N in each hand
   (interaction.feedforward on): the wrench held, and changed at every step (a 5 Hz ripple, as a
   partner's grip gives), at 1, 2, 5 and 10 ms. Each step sets the two hand forces and reads
   the 12 hand-motion outputs, as a master coupling a partner does.
2. S6 `lift` (body + Box.fmu) through the Python master (examples/vhfmu/cosim_master.py),
   Jacobi, at the same steps.

Prints microseconds per step, the real-time factor, and for (1) the share of the FMI calls
(setReal + getReal measured apart from doStep). Figures only: no assertion, no timed test.

    .venv/bin/python tests/benchmarks/cosim_benchmark.py [--fmu PATH] [--box PATH] [--seconds S]
"""
from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples"))

from vhfmu import cosim_master, lift, ssd_read  # noqa: E402

MOTION = [f"{h}.{q}" for h in ("lhand", "rhand")
          for q in ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz")] + \
         [f"{h}.rotation.{a}" for h in ("lhand", "rhand") for a in "xyz"]


def body_alone(fmu: Path, h: float, seconds: float, changing: bool) -> dict:
    import fmpy
    from fmpy.fmi2 import FMU2Slave

    md = fmpy.read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = fmpy.extract(str(fmu))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="body")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.setBoolean([vr["interaction.feedforward"]], [True])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    forces = [vr["interaction.lhand.force.z"], vr["interaction.rhand.force.z"]]
    motion = [vr[n] for n in MOTION]
    steps = int(round(seconds / h))
    io = 0.0
    start = time.perf_counter()
    for k in range(steps):
        t = k * h
        mark = time.perf_counter()
        ripple = 2.0 * math.sin(2 * math.pi * 5.0 * t) if changing else 0.0
        slave.setReal(forces, [-25.0 + ripple, -25.0 - ripple])
        io += time.perf_counter() - mark
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        mark = time.perf_counter()
        slave.getReal(motion)
        io += time.perf_counter() - mark
    wall = time.perf_counter() - start
    slave.terminate()
    slave.freeInstance()
    return {"us_per_step": 1e6 * wall / steps, "x_real": seconds / wall, "io_share": io / wall}


def lift_through_master(body: Path, box: Path, h: float, seconds: float) -> dict:
    with tempfile.TemporaryDirectory() as directory:
        ssp = lift.make_lift_ssp(body, box, Path(directory) / "lift.ssp")
        system = ssd_read.read_system(ssp)
        master = cosim_master.CosimMaster(system, step_size=h,
                                          inputs=lift.lift_inputs(
                                              lift.parameter_set_targets(system)))
        result = master.run(seconds, max(h, 0.01))
    steps = int(round(seconds / h))
    return {"us_per_step": 1e6 * result.wall_time / steps, "x_real": seconds / result.wall_time}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", type=Path, default=REPO / "build" / "fmu" / "VirtualHuman.fmu")
    parser.add_argument("--box", type=Path, default=REPO / "build" / "fmu" / "Box.fmu")
    parser.add_argument("--seconds", type=float, default=2.0)
    args = parser.parse_args(argv)
    print(f"1. VirtualHuman.fmu alone through fmpy, 25 N in each hand, {args.seconds:g} s")
    print(f"{'step':>6}  {'wrench':<10} {'us/step':>9} {'x real':>8} {'FMI get/set share':>18}")
    for h in (0.001, 0.002, 0.005, 0.01):
        for changing in (False, True):
            r = body_alone(args.fmu, h, args.seconds, changing)
            print(f"{1e3 * h:4.0f} ms  {'changing' if changing else 'held':<10} "
                  f"{r['us_per_step']:9.1f} {r['x_real']:8.1f} {100 * r['io_share']:17.1f}%")
    print(f"\n2. S6 lift, body + Box.fmu through the Python master (Jacobi), {args.seconds:g} s")
    print(f"{'step':>6}  {'us/step':>9} {'x real':>8}")
    for h in (0.001, 0.002, 0.005, 0.01):
        r = lift_through_master(args.fmu, args.box, h, args.seconds)
        print(f"{1e3 * h:4.0f} ms  {r['us_per_step']:9.1f} {r['x_real']:8.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
