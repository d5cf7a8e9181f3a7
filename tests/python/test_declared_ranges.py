"""Every input and parameter declares its range in modelDescription.xml, and the FMU refuses
exactly what lies outside it: the declared bounds are accepted, the next double (or integer)
beyond them is refused with fmi2Error and a message naming the variable, the value and the range.
Every corner of the declared ranges runs S1 without a refusal or an early discard."""
from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import fmu_helpers as H
import range_corners as RC


@pytest.fixture(scope="module")
def initial(unzipdir, md):
    return H.initial_values(unzipdir, md)


def test_every_input_and_parameter_declares_a_range(md):
    settable = [v for v in md.modelVariables if v.causality in ("parameter", "input")
                and v.type in ("Real", "Integer")]
    assert len(settable) >= 35
    for v in settable:
        assert v.min is not None and v.max is not None, v.name
        lo, hi = RC.declared(v)
        assert lo < hi and math.isfinite(lo) and math.isfinite(hi), v.name
        start = RC.declared(v)[0].__class__(v.start)
        assert lo <= start <= hi, (v.name, start)


def _set(slave, v, value):
    if v.type == "Integer":
        slave.fmu.setInteger([v.valueReference], [int(value)])
    else:
        slave.fmu.setReal([v.valueReference], [float(value)])


def _beyond(v, bound, direction):
    if v.type == "Integer":
        return bound + direction
    return float(np.nextafter(bound, direction * math.inf))


def test_refusal_boundaries_are_the_declared_ranges(unzipdir, md):
    slave = H.Slave(unzipdir, md, name="ranges").instantiate()
    try:
        for v in RC.ranged_variables(md):
            lo, hi = RC.declared(v)
            for inside in (lo, hi):
                _set(slave, v, inside)  # accepted (raises otherwise)
            for bound, direction in ((lo, -1), (hi, +1)):
                outside = _beyond(v, bound, direction)
                mark = len(slave.log.messages)
                with pytest.raises(FMICallException) as refused:
                    _set(slave, v, outside)
                assert refused.value.status == H.FMI2_ERROR, (v.name, outside)
                text = " ".join(slave.log.texts(mark))
                shown = str(outside) if v.type == "Integer" else repr(outside)
                assert v.name in text and shown in text and "out of its range" in text, (
                    v.name, shown, text)
            _set(slave, v, RC.declared(v)[0].__class__(v.start))
        # Non-finite values are refused for every Real, with the same kind of message.
        for v in RC.ranged_variables(md):
            if v.type != "Real":
                continue
            for bad in (math.nan, math.inf, -math.inf):
                with pytest.raises(FMICallException):
                    _set(slave, v, bad)
    finally:
        slave.free()


def test_every_corner_of_the_declared_ranges_runs(unzipdir, md, initial):
    """Each variable at its min and its max (the others at their start values), and the costly
    ends together: initialization is accepted, S1 runs 0.2 s without fmi2Discard or fmi2Error,
    and the outputs are finite. The corners that break the task levels' rule (level 1 holds the
    CoM or the waist: level.com at 0 or 5 with the waist at its start, 0) are refused at
    initialization with a message saying so."""
    failed, refused = [], 0
    for label, values in RC.corners(md):
        run = RC.run_corner(unzipdir, md, label, values, initial, duration=0.2)
        print(f"{label:<40} {run.status:<9} {run.wall_per_second:8.2f} s/s")
        expected = RC.refusal_expected(md, values)
        if expected is not None:
            refused += 1
            if run.status != "refused" or expected not in run.message:
                failed.append((label, f"{run.status}, expected a refusal: {expected}",
                               run.message[-400:]))
        elif run.status != "ok" or not run.finite:
            failed.append((label, run.status, run.message[-400:]))
    assert not failed, failed
    assert refused == 2, "level.com = 0 and = 5"
