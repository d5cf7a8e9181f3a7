"""Helpers of tests/python/test_fmu.py and tests/benchmarks/fmu_overhead.py: VirtualHuman.fmu driven
through fmpy, the real client (fmpy.simulate_fmu and the low-level fmpy.fmi2.FMU2Slave), and the
C++ scenario runner (vh_run_scenario) as the reference.

Nothing here knows the FMU's internals: names come from its modelDescription.xml, the scenario
targets are computed from its calculated parameters with the formulas of
model/simulation/scenario.cpp.
"""
from __future__ import annotations

import csv
import subprocess
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

TARGET_NAMES = tuple(f"target.{task}.{axis}"
                     for task in ("com", "lhand", "rhand") for axis in "xyz")
SCENARIOS = ("front", "right", "ground")
FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL = range(5)


# --------------------------------------------------------------------------------------------
# Log capture


class LogCapture:
    """An fmi2CallbackLogger that keeps every message as (status, category, text).

    Use `callbacks()` for FMU2Slave.instantiate(callbacks=...) and `logger` for
    fmpy.simulate_fmu(logger=...). The FMU formats its messages itself (no variable arguments), so
    the text is taken as it comes; fmpy's proxy is not needed."""

    def __init__(self):
        self.messages: list[tuple[int, str, str]] = []

    def logger(self, component_environment, instance_name, status, category, message):
        def text(b):
            return b.decode("utf-8", "replace") if isinstance(b, bytes) else str(b)

        self.messages.append((int(status), text(category), text(message)))

    def callbacks(self):
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy import calloc, free

        cb = fmi2CallbackFunctions()
        self._logger_ref = fmi2CallbackLoggerTYPE(self.logger)  # kept alive with this object
        cb.logger = self._logger_ref
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._callbacks_ref = cb
        return cb

    def clear(self):
        self.messages.clear()

    def since(self, mark: int):
        return self.messages[mark:]

    def texts(self, mark: int = 0, min_status: int = 0):
        return [m for s, _, m in self.messages[mark:] if s >= min_status]

    def dump(self, mark: int = 0) -> str:
        return "\n".join(f"[{s}] {c}: {m}" for s, c, m in self.messages[mark:])


# --------------------------------------------------------------------------------------------
# The model description


def variables_by_name(md) -> dict:
    return {v.name: v for v in md.modelVariables}


def output_variables(md, types: Sequence[str] = ("Real", "Integer", "Boolean")):
    return [v for v in md.modelVariables if v.causality == "output" and v.type in types]


# --------------------------------------------------------------------------------------------
# Low-level sessions


class Slave:
    """One FMU2Slave instance on an extracted FMU, with its log captured and value references
    looked up by name."""

    def __init__(self, unzipdir: str | Path, md, name: str = "vh", logging_on: bool = False):
        from fmpy.fmi2 import FMU2Slave

        self.md = md
        self.vars = variables_by_name(md)
        self.log = LogCapture()
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(unzipdir),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self._instantiated = False
        self._logging_on = logging_on
        self.real_outputs = [v.valueReference for v in output_variables(self.md, ("Real",))]
        self.int_outputs = [v.valueReference for v in output_variables(self.md, ("Integer",))]
        self.bool_outputs = [v.valueReference for v in output_variables(self.md, ("Boolean",))]

    def instantiate(self):
        self.fmu.instantiate(callbacks=self.log.callbacks(), loggingOn=self._logging_on)
        self._instantiated = True
        return self

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    # values by name
    def set(self, values: Mapping[str, object]):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(value)])
            else:
                self.fmu.setString([v.valueReference], [str(value)])

    def get_real(self, name: str) -> float:
        return self.fmu.getReal([self.vr(name)])[0]

    def get_reals(self, names: Sequence[str]) -> list[float]:
        return self.fmu.getReal([self.vr(n) for n in names])

    def initialize(self, parameters: Mapping[str, object] = {}, inputs: Mapping[str, object] = {},
                   start_time: float = 0.0, stop_time: float | None = None):
        """setupExperiment, parameters while instantiated, enter, inputs, exit."""
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.set(parameters)
        self.fmu.enterInitializationMode()
        self.set(inputs)
        self.fmu.exitInitializationMode()
        return self

    def outputs(self) -> tuple:
        """Every output, as a tuple of Python numbers (compared with ==)."""
        return (tuple(self.fmu.getReal(self.real_outputs))
                + tuple(self.fmu.getInteger(self.int_outputs))
                + tuple(self.fmu.getBoolean(self.bool_outputs)))

    def run(self, t0: float, t1: float, h: float, record: bool = True) -> list[tuple]:
        """doStep from t0 to t1 with steps h (communication points t0 + k h); the outputs after
        each step, with the time first (rounded to 1e-12 s, so that runs split differently
        compare)."""
        n = int(round((t1 - t0) / h))
        rows = []
        for k in range(n):
            t = t0 + k * h
            # False: the tests set FMU states taken before the current point
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h,
                            noSetFMUStatePriorToCurrentPoint=False)
            if record:
                rows.append((round(t0 + (k + 1) * h, 12),) + self.outputs())
        return rows

    def free(self):
        if self._instantiated:
            self.fmu.freeInstance()
            self._instantiated = False


def initial_values(unzipdir, md, parameters: Mapping[str, object] = {}) -> dict:
    """The calculated parameters after initialization (initial.*, model.*): instantiate,
    enter/exit initialization mode, getReal, terminate."""
    names = [v.name for v in md.modelVariables if v.causality == "calculatedParameter"]
    s = Slave(unzipdir, md, name="initial").instantiate()
    try:
        s.initialize(parameters)
        values = dict(zip(names, s.get_reals(names)))
        s.fmu.terminate()
    finally:
        s.free()
    return values


# --------------------------------------------------------------------------------------------
# Scenarios


def scenario_targets(scenario: str, initial: Mapping[str, float],
                     distance: float | None = None) -> dict:
    """The 9 targets of model/simulation/scenario.cpp's scenarioTargets, from the FMU's calculated
    parameters (same double arithmetic)."""
    com = [initial[f"initial.com.{a}"] for a in "xyz"]
    lh = [initial[f"initial.lhand.{a}"] for a in "xyz"]
    rh = [initial[f"initial.rhand.{a}"] for a in "xyz"]
    sh = initial["model.shoulder_height"]
    if scenario == "front":
        d = 2.0 if distance is None else distance
        lh = [com[0] + d, lh[1], sh]
        rh = [com[0] + d, rh[1], sh]
    elif scenario == "right":
        d = 2.0 if distance is None else distance
        lh = [lh[0], -d, sh]
        rh = [rh[0], -d, sh]
    elif scenario == "ground":
        d = 0.35 if distance is None else distance
        lh = [com[0] + d, lh[1], 0.05]
        rh = [com[0] + d, rh[1], 0.05]
    else:
        raise ValueError(f"unknown scenario {scenario!r}")
    values = com + lh + rh
    return dict(zip(TARGET_NAMES, values))


def input_signal(targets: Mapping[str, float], stop_time: float | None = None) -> np.ndarray:
    """A constant input time series for fmpy: ONE row, at t = 0, which fmpy holds as it is.

    Not two rows (t = 0 and t = stop_time): between two rows fmpy interpolates as
    w0 * v0 + (1 - w0) * v1, which is not v0 when v0 == v1 but 1 ulp off at some instants
    (1.4290157337472593 became ...595 and ...59 at t = 0.18 and 0.21 s): the FMU then sees a
    target that changed, and the closed loop, sensitive at that level, drifts away from the
    C++ runner (1e-7 m by 3 s in S1) and from itself with another communication step."""
    dtype = [("time", np.float64)] + [(n, np.float64) for n in TARGET_NAMES]
    signal = np.zeros(1, dtype=dtype)
    signal["time"] = [0.0]
    for n in TARGET_NAMES:
        signal[n] = targets[n]
    return signal


def simulate(fmu_file, md, targets: Mapping[str, float], stop_time: float,
             output_interval: float = 0.01, start_values: Mapping[str, object] | None = None,
             output: Sequence[str] | None = None, log: LogCapture | None = None):
    """One run through fmpy.simulate_fmu with the targets as an input time series."""
    import fmpy

    return fmpy.simulate_fmu(
        str(fmu_file), model_description=md, start_time=0.0, stop_time=stop_time,
        output_interval=output_interval, input=input_signal(targets, stop_time),
        start_values=dict(start_values or {}), output=None if output is None else list(output),
        logger=None if log is None else log.logger)


# --------------------------------------------------------------------------------------------
# The C++ runner


def run_cpp_scenario(runner: Path, scenario: str, duration: float, out: Path,
                     constraint: bool = True,
                     timeout: float = 300.0) -> subprocess.CompletedProcess:
    args = [str(runner), scenario, "--duration", repr(duration), "--out", str(out)]
    if not constraint:
        args.append("--no-constraint")
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout)


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """Column name -> float array (the names as in the header: com.x, contact.fn[1], ...)."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(x) for x in row] for row in reader if row]
    data = np.array(rows, dtype=float).reshape(len(rows), len(header))
    return {name: data[:, i] for i, name in enumerate(header)}
