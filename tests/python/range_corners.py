"""The corners of the FMU's declared ranges: every input and parameter that declares min and max
(read from modelDescription.xml, never from the code), each at its min and at its max with the
others at their start values, plus combined corners that pile up the costly ends. Each corner is
run as the paper's S1 (hands 2 m ahead, constraint on) through fmpy's FMU2Slave.

Used by tests/python/test_declared_ranges.py (no corner is refused or discarded early, but
those that break the task levels' rule, `refusal_expected`, which must be refused saying so) and
tests/benchmarks/range_corners.py (wall time per simulated second at each corner).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Mapping

import fmu_helpers as H


def ranged_variables(md) -> list:
    """Settable Real and Integer variables, each with its declared (min, max)."""
    return [v for v in md.modelVariables
            if v.causality in ("parameter", "input") and v.type in ("Real", "Integer")]


def declared(v) -> tuple[float, float]:
    cast = int if v.type == "Integer" else float
    return cast(v.min), cast(v.max)


# What makes a step expensive at its end of the range: more control instants, tighter
# tolerances, stiffer contacts and gains (the QP weights at both ends).
COSTLY_ENDS = {"control.period": "min", "solver.rtol": "min", "solver.atol": "min",
               "contact.stiffness": "max", "contact.body.stiffness": "max",
               "contact.damping": "max", "com.kp": "max", "com.kd": "max", "hand.kp": "max",
               "hand.kd": "max", "waist.kp": "max", "waist.kd": "max",
               "posture.frequency": "max", "qp.solver": "max"}


def refusal_expected(md, values: Mapping[str, object]) -> str | None:
    """What the FMU must answer a corner with, if it breaks the one rule that ties variables
    together (docs/energy_bound.md): level 1 holds the CoM or the waist, the admissible domain
    every bound below rests on. None if the corner is allowed."""
    start = {v.name: v.start for v in md.modelVariables}
    level = {n: int(values.get(n, start.get(n, 0))) for n in ("level.com", "level.waist")}
    if level["level.com"] != 1 and level["level.waist"] != 1:
        return "level 1 holds neither the CoM"
    return None


def corners(md) -> list[tuple[str, dict]]:
    """(label, {name: value}) for every one-variable corner and the combined ones."""
    out = []
    for v in ranged_variables(md):
        lo, hi = declared(v)
        out.append((f"{v.name} = min {lo:g}", {v.name: lo}))
        out.append((f"{v.name} = max {hi:g}", {v.name: hi}))
    by_name = {v.name: v for v in ranged_variables(md)}

    def end(name, which):
        lo, hi = declared(by_name[name])
        return lo if which == "min" else hi

    costly = {n: end(n, w) for n, w in COSTLY_ENDS.items() if n in by_name}
    out.append(("costly ends together", costly))
    out.append(("costly ends, SLSQP, weights at max",
                dict(costly, **{n: end(n, "max") for n in by_name if n.startswith("weight.")})))
    out.append(("costly ends, weights at min",
                dict(costly, **{n: end(n, "min") for n in by_name if n.startswith("weight.")})))
    return out


@dataclass
class CornerRun:
    label: str
    values: dict
    simulated: float = 0.0  # s reached
    wall: float = 0.0  # s
    status: str = "ok"  # ok, refused (fmi2Error), discarded (fmi2Discard)
    message: str = ""
    fell: bool = False
    finite: bool = True
    messages: list = field(default_factory=list)

    @property
    def wall_per_second(self) -> float:
        return self.wall / self.simulated if self.simulated > 0 else math.inf


def run_corner(unzipdir, md, label: str, values: Mapping[str, object], initial: Mapping[str, float],
               duration: float, step: float = 0.01) -> CornerRun:
    """S1 with these values for `duration` s: the wall time of the steps alone."""
    from fmpy.fmi1 import FMICallException

    run = CornerRun(label, dict(values))
    by_name = H.variables_by_name(md)
    targets = H.scenario_targets("front", initial)
    inputs = {n: values.get(n, targets[n]) for n in targets}
    parameters = {n: x for n, x in values.items() if by_name[n].causality == "parameter"}
    slave = H.Slave(unzipdir, md, name="corner").instantiate()
    try:
        try:
            slave.initialize(parameters, inputs)
        except FMICallException as e:
            run.status, run.message = "refused", slave.log.dump()
            return run
        t = 0.0
        n = int(round(duration / step))
        start = time.perf_counter()
        for k in range(n):
            try:
                slave.fmu.doStep(t, step)
            except FMICallException as e:
                run.status = "discarded" if e.status == H.FMI2_DISCARD else "refused"
                run.message = slave.log.dump()
                break
            t = (k + 1) * step
        run.wall = time.perf_counter() - start
        run.simulated = t
        reals = slave.get_reals(["com.x", "com.y", "com.z", "energy.kinetic"])
        run.finite = all(math.isfinite(x) for x in reals)
        run.fell = bool(slave.fmu.getBoolean([slave.vr("status.fallen")])[0])
        run.messages = list(slave.log.messages)
    finally:
        slave.free()
    return run
