"""A fixed-step co-simulation master over fmpy's FMU2Slave / FMU3Slave, for an SSP system.

Why our own master when libcosim and Ecos exist: it is the reference the tests can see into.
Every call it makes is in this file, so a result of another engine is compared with a known
sequence of calls (same algorithm, same step, same initialization), and the checks that need
the insides (each unit's port work, FMU states) have them.

The sequence, for step size h and communication points t_k = t_0 + k h (computed from an
integer nanosecond clock, as libcosim's, not summed):
- initialization: instantiate every unit, setupExperiment (FMI 2.0), the parameter set (start
  values, in the instantiated state), enterInitializationMode, the external inputs at t_0, then
  as many rounds of output -> input exchange as there are units (so that values pass through a
  chain of units), exitInitializationMode, one more exchange;
- Jacobi: every connected output is read at t_k (all of them before any input is set: an
  output with direct feedthrough, like the box's grip force, is read with the inputs it had
  during the step), then every input is set, then every unit steps. This is what libcosim's
  and Ecos's fixed-step algorithms do;
- Gauss-Seidel: the units step in order (the SSD's, or `order`), each first taking its inputs
  from the outputs as they are then: units earlier in the order already at t_{k+1};
- external inputs (signals no unit provides, e.g. the lift's hand targets) are an input function
  t -> {(component, variable): value}, evaluated at t_k and set before the step from t_k;
- outputs are recorded at t_0 and every `output_interval` (a multiple of h).

FMU states: `save_state()` / `restore_state()` take every unit's FMU state together with the
master's own (time, step count, the inputs last set), for a rollback-capable algorithm later.
"""
from __future__ import annotations

import dataclasses
import math
import os
import shutil
import time as _time
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np

from .ssd_read import SystemStructure, read_system

ALGORITHMS = ("jacobi", "gauss-seidel")
NANOSECONDS = 1_000_000_000
InputFunction = Callable[[float], Mapping[tuple, object]]


class CosimError(RuntimeError):
    """A unit refused a call; the message names the unit, the call and the time."""


_FMI3_GET = {"Real": "getFloat64", "Integer": "getInt32", "Boolean": "getBoolean",
             "String": "getString"}
_FMI3_SET = {"Real": "setFloat64", "Integer": "setInt32", "Boolean": "setBoolean",
             "String": "setString"}
_FMI2_GET = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean",
             "String": "getString"}
_FMI2_SET = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean",
             "String": "setString"}
_TYPE_OF = {"Float64": "Real", "Float32": "Real", "Int32": "Integer", "Int64": "Integer",
            "Real": "Real", "Integer": "Integer", "Boolean": "Boolean", "String": "String",
            "Enumeration": "Integer"}
_DTYPES = {"Real": np.float64, "Integer": np.int64, "Boolean": np.bool_}


class Unit:
    """One FMU instance of the system: its model description, value references by name, typed
    get/set of many variables by name, the FMI calls the master makes, and its log."""

    def __init__(self, name: str, fmu_path: str | os.PathLike, unzipdir: str | None = None):
        import fmpy

        self.name = name
        self.path = Path(fmu_path)
        self.md = fmpy.read_model_description(str(self.path))
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self._extracted = unzipdir is None  # removed again by free()
        self.unzipdir = unzipdir or fmpy.extract(str(self.path))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.log: list[tuple[int, str]] = []
        # fmpy keeps FMI 3.0's instantiationToken as md.guid and takes it as guid= for both
        kwargs = dict(guid=self.md.guid, unzipDirectory=self.unzipdir,
                      modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        if self.fmi3:
            from fmpy.fmi3 import FMU3Slave
            self.fmu = FMU3Slave(**kwargs)
        else:
            from fmpy.fmi2 import FMU2Slave
            self.fmu = FMU2Slave(**kwargs)
        self._get = _FMI3_GET if self.fmi3 else _FMI2_GET
        self._set = _FMI3_SET if self.fmi3 else _FMI2_SET
        # scalar outputs only (an FMI 3.0 array output is left out of the record)
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output"
                        and self.type_of(v.name) in _DTYPES and not getattr(v, "dimensions", None)]
        self._output_groups = self.groups([v.name for v in self.outputs])
        self._instantiated = False

    # --- names and types
    def type_of(self, name: str) -> str:
        return _TYPE_OF.get(self.variables[name].type, self.variables[name].type)

    def groups(self, names: Sequence[str]) -> list[tuple[str, list[int], list[int]]]:
        """(type, value references, positions in `names`) per type, for batched calls."""
        by_type: dict[str, tuple[list, list]] = {}
        for i, n in enumerate(names):
            if n not in self.variables:
                raise KeyError(f"{self.name}: no variable {n!r} in {self.path.name}")
            vrs, pos = by_type.setdefault(self.type_of(n), ([], []))
            vrs.append(self.variables[n].valueReference)
            pos.append(i)
        return [(t, vrs, pos) for t, (vrs, pos) in by_type.items()]

    # --- values
    def get_groups(self, groups, count: int) -> list:
        values = [None] * count
        for type_name, vrs, pos in groups:
            got = getattr(self.fmu, self._get[type_name])(vrs)
            for p, v in zip(pos, got):
                values[p] = v
        return values

    def set_groups(self, groups, values: Sequence) -> None:
        for type_name, vrs, pos in groups:
            getattr(self.fmu, self._set[type_name])(vrs, [_cast(values[p], type_name)
                                                          for p in pos])

    def get(self, names: Sequence[str]) -> list:
        return self.get_groups(self.groups(names), len(names))

    def set(self, values: Mapping[str, object]) -> None:
        names = list(values)
        self.set_groups(self.groups(names), [values[n] for n in names])

    def output_values(self) -> list:
        return self.get_groups(self._output_groups, len(self.outputs))

    # --- lifecycle
    def _logger(self, *args):
        status, message = args[-3], args[-1]
        self.log.append((int(status), message.decode("utf-8", "replace")
                         if isinstance(message, bytes) else str(message)))

    def instantiate(self, logging_on: bool = False):
        if self.fmi3:
            self.fmu.instantiate(loggingOn=logging_on, logMessage=self._logger)
        else:
            from fmpy import calloc, free
            from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                                   fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

            callbacks = fmi2CallbackFunctions()
            self._logger_ref = fmi2CallbackLoggerTYPE(
                lambda env, inst, status, cat, msg: self._logger(status, cat, msg))
            callbacks.logger = self._logger_ref
            callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
            callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
            self._callbacks = callbacks
            self.fmu.instantiate(callbacks=callbacks, loggingOn=logging_on)
        self._instantiated = True

    def exit_initialization(self):
        self.fmu.exitInitializationMode()

    def do_step(self, t: float, h: float):
        # False: the master may set a state saved before the current point (restore_state)
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h,
                        noSetFMUStatePriorToCurrentPoint=False)

    def get_state(self):
        return self.fmu.getFMUState() if self.fmi3 else self.fmu.getFMUstate()

    def set_state(self, state):
        return self.fmu.setFMUState(state) if self.fmi3 else self.fmu.setFMUstate(state)

    def free_state(self, state):
        return self.fmu.freeFMUState(state) if self.fmi3 else self.fmu.freeFMUstate(state)

    def free(self):
        if self._instantiated:
            try:
                self.fmu.terminate()
            except Exception:  # a unit that failed may refuse terminate; free it all the same
                pass
            self.fmu.freeInstance()
            self._instantiated = False
        if self._extracted:
            shutil.rmtree(self.unzipdir, ignore_errors=True)
            self._extracted = False

    def last_messages(self, count: int = 5) -> str:
        return "; ".join(m for _, m in self.log[-count:])


def _cast(value, type_name: str):
    if type_name == "Real":
        return float(value)
    if type_name == "Integer":
        return int(value)
    if type_name == "Boolean":
        return bool(value)
    return str(value)


@dataclasses.dataclass
class _Link:
    """The connections from one unit to another, batched per type."""
    source: Unit
    target: Unit
    source_groups: list
    target_groups: list
    count: int
    input_names: list  # the target's inputs, in connection order

    def read(self) -> list:
        return self.source.get_groups(self.source_groups, self.count)

    def write(self, values: list):
        try:
            self.target.set_groups(self.target_groups, values)
        except Exception as e:
            pairs = ", ".join(f"{n} = {v!r}" for n, v in zip(self.input_names, values))
            raise CosimError(f"{self.target.name} ({self.target.path.name}) refused its inputs "
                             f"from {self.source.name}: {e}; values {pairs}; log: "
                             f"{self.target.last_messages()}") from e

    def transfer(self):
        self.write(self.read())


def exchange(links: Sequence[_Link]):
    """Jacobi's exchange: every connected output read first, then every input set, so that no
    output is read after an input of its own unit changed (with direct feedthrough, as the
    box's grip force has from the hand position, the order would otherwise matter)."""
    values = [link.read() for link in links]
    for link, v in zip(links, values):
        link.write(v)


@dataclasses.dataclass
class CosimResult:
    """What a run gives back: per unit a structured array (time, then every scalar output and
    every input the master set), the summary figures, and the run's settings."""
    data: dict
    summary: dict
    step_size: float
    algorithm: str
    wall_time: float

    def series(self, unit: str, name: str) -> np.ndarray:
        return self.data[unit][name]


@dataclasses.dataclass
class MasterState:
    step: int
    time: float
    fmu_states: dict
    held_inputs: dict


class CosimMaster:
    """Runs a SystemStructure (read_system) with fixed step `step_size`, `algorithm` 'jacobi'
    or 'gauss-seidel'. `parameters` {component: {name: value}} override the SSD's parameter set;
    `fmus` {component: path} replace a component's FMU (e.g. the FMI 3.0 one); `inputs` is the
    input function for signals no unit provides."""

    def __init__(self, system: SystemStructure | str | os.PathLike, *, step_size: float = 1e-3,
                 algorithm: str = "jacobi", inputs: InputFunction | None = None,
                 parameters: Mapping[str, Mapping[str, object]] | None = None,
                 fmus: Mapping[str, str | os.PathLike] | None = None,
                 order: Sequence[str] | None = None, logging_on: bool = False,
                 clock: str = "integer"):
        if not isinstance(system, SystemStructure):
            system = read_system(system)
        if algorithm not in ALGORITHMS:
            raise ValueError(f"algorithm {algorithm!r}: one of {', '.join(ALGORITHMS)}")
        if not step_size > 0:
            raise ValueError("step_size must be positive")
        self.system = system
        # The clock is integer nanoseconds, as libcosim keeps it: t_k = (t_0 + k h) / 1e9 is the
        # correctly rounded decimal time, with no drift and no k * 0.001 rounding.
        self.step_ns = int(round(float(step_size) * NANOSECONDS))
        if not math.isclose(self.step_ns, float(step_size) * NANOSECONDS, rel_tol=1e-9):
            raise ValueError(f"step {step_size} s is not a whole number of nanoseconds")
        self.step_size = self.step_ns / NANOSECONDS
        # "summed": t_{k+1} = t_k + h in double, as Ecos keeps time; only to show that Ecos's
        # differences from the master come from its clock (tests/python/test_cosim.py)
        if clock not in ("integer", "summed"):
            raise ValueError(f"clock {clock!r}: 'integer' or 'summed'")
        self.clock = clock
        self._summed_time = None
        self.algorithm = algorithm
        self.inputs = inputs
        self.logging_on = logging_on
        fmus = dict(fmus or {})
        self.units = {c.name: Unit(c.name, fmus.get(c.name, c.path)) for c in system.components}
        self.parameters = {c.name: dict(c.parameters) for c in system.components}
        for name, values in (parameters or {}).items():
            self.parameters.setdefault(name, {}).update(values)
        self.order = list(order) if order else [c.name for c in system.components]
        self.links = self._links()
        self.incoming = {name: [l for l in self.links if l.target.name == name]
                         for name in self.units}
        self.recorded_inputs = {name: [] for name in self.units}  # connected inputs
        for link in self.links:
            self.recorded_inputs[link.target.name] += link.input_names
        self.external_names: dict[str, list[str]] = {name: [] for name in self.units}
        self.t0 = system.start_time
        self.t0_ns = int(round(system.start_time * NANOSECONDS))
        self.k = 0
        self.held_inputs: dict[tuple, object] = {}
        self._initialized = False

    def _links(self) -> list[_Link]:
        grouped: dict[tuple, list] = {}
        for se, sc, ee, ec in self.system.connections:
            grouped.setdefault((se, ee), []).append((sc, ec))
        links = []
        for (se, ee), pairs in grouped.items():
            source, target = self.units[se], self.units[ee]
            for sc, ec in pairs:
                if source.type_of(sc) != target.type_of(ec):
                    raise ValueError(f"connection {se}.{sc} -> {ee}.{ec}: types differ")
            links.append(_Link(source, target, source.groups([p[0] for p in pairs]),
                               target.groups([p[1] for p in pairs]), len(pairs),
                               [p[1] for p in pairs]))
        return links

    @property
    def time(self) -> float:
        if self.clock == "summed":
            return self.t0 if self._summed_time is None else self._summed_time
        return (self.t0_ns + self.k * self.step_ns) / NANOSECONDS

    # --- the run
    def _apply_inputs(self, t: float):
        if self.inputs is None:
            return
        per_unit: dict[str, dict] = {}
        for (component, name), value in self.inputs(t).items():
            if component not in self.units:
                raise KeyError(f"input {component}.{name}: no component {component!r}")
            per_unit.setdefault(component, {})[name] = value
            if (component, name) not in self.held_inputs:
                if self._initialized:
                    raise KeyError(f"input {component}.{name} first given after t_0: the input "
                                   "function must give the same variables at every time")
                self.external_names[component].append(name)
            self.held_inputs[(component, name)] = value
        for component, values in per_unit.items():
            self.units[component].set(values)

    def _call(self, unit: Unit, what: str, function, *args):
        try:
            return function(*args)
        except Exception as e:
            raise CosimError(f"{unit.name} ({unit.path.name}): {what} at t = {self.time:.6g} s "
                             f"failed: {e}; log: {unit.last_messages()}") from e

    def initialize(self):
        start = self.t0
        stop = self.system.stop_time
        for unit in self.units.values():
            unit.instantiate(self.logging_on)
            if not unit.fmi3:
                self._call(unit, "setupExperiment", unit.fmu.setupExperiment, None, start, stop)
            if self.parameters.get(unit.name):
                self._call(unit, "the parameter set", unit.set, self.parameters[unit.name])
            if unit.fmi3:
                self._call(unit, "enterInitializationMode", unit.fmu.enterInitializationMode,
                           None, start, stop)
            else:
                self._call(unit, "enterInitializationMode", unit.fmu.enterInitializationMode)
        self._apply_inputs(start)
        for _ in range(len(self.units)):
            exchange(self.links)
        for unit in self.units.values():
            self._call(unit, "exitInitializationMode", unit.exit_initialization)
        exchange(self.links)
        self._initialized = True

    def step(self):
        """One communication step from t_k to t_{k+1}."""
        t = self.time
        # t_{k+1} - t_k in double (libcosim's to_double_duration), not h: t + h then lands
        # exactly on the next communication point, which FMUs that check or sum time see
        if self.clock == "summed":
            h = self.step_size
        else:
            h = (self.t0_ns + (self.k + 1) * self.step_ns) / NANOSECONDS - t
        self._apply_inputs(t)
        if self.algorithm == "jacobi":
            exchange(self.links)
            for name in self.order:
                unit = self.units[name]
                self._call(unit, "doStep", unit.do_step, t, h)
        else:
            for name in self.order:
                for link in self.incoming[name]:
                    link.transfer()
                unit = self.units[name]
                self._call(unit, "doStep", unit.do_step, t, h)
        self.k += 1
        if self.clock == "summed":
            self._summed_time = t + h

    def run(self, stop_time: float | None = None, output_interval: float | None = None
            ) -> CosimResult:
        """Initialize, step to `stop_time` (default: the SSD's), record every `output_interval`
        (default: every step), free the units; the result with its summary."""
        stop = self.system.stop_time if stop_time is None else stop_time
        if stop is None:
            raise ValueError("no stop time: the SSD has no DefaultExperiment stopTime")
        h = self.step_size
        steps = int(round((stop - self.t0) / h))
        if abs(self.t0_ns + steps * self.step_ns - stop * NANOSECONDS) > 1:
            raise ValueError(f"the run {self.t0}..{stop} s is not a whole number of {h} s steps")
        interval = h if output_interval is None else output_interval
        every = int(round(interval / h))
        if every < 1 or not math.isclose(every * h, interval, rel_tol=1e-9):
            raise ValueError(f"output interval {interval} s is not a multiple of the step {h} s")
        rows = {name: [] for name in self.units}
        started = _time.perf_counter()
        try:
            self.initialize()
            self._record(rows)
            for _ in range(steps):
                self.step()
                if self.k % every == 0:
                    self._record(rows)
        finally:
            wall = _time.perf_counter() - started
            data = self._arrays(rows)
            self.free()
        return CosimResult(data, summarize(data), h, self.algorithm, wall)

    def _record(self, rows):
        t = round(self.time, 12)
        for name, unit in self.units.items():
            inputs = [self.held_inputs[(name, n)] for n in self.external_names[name]]
            connected = unit.get(self.recorded_inputs[name]) if self.recorded_inputs[name] else []
            rows[name].append([t] + unit.output_values() + connected + inputs)

    def _arrays(self, rows) -> dict:
        data = {}
        for name, unit in self.units.items():
            names = (["time"] + [v.name for v in unit.outputs] + self.recorded_inputs[name]
                     + self.external_names[name])
            types = ["Real"] + [unit.type_of(n) for n in names[1:]]
            seen, fields, keep = set(), [], []
            for i, (n, t) in enumerate(zip(names, types)):
                if n in seen:
                    continue
                seen.add(n)
                fields.append((n, _DTYPES.get(t, np.float64)))
                keep.append(i)
            table = [tuple(r[i] for i in keep) for r in rows[name]]
            data[name] = np.array(table, dtype=np.dtype(fields))
        return data

    # --- FMU states
    def save_state(self) -> MasterState:
        return MasterState(self.k, self.time, {n: u.get_state() for n, u in self.units.items()},
                           dict(self.held_inputs))

    def restore_state(self, state: MasterState):
        """Every unit back to the saved state, the master's clock and held inputs too (the
        connected inputs are part of each FMU's state)."""
        for n, u in self.units.items():
            u.set_state(state.fmu_states[n])
        self.k = state.step
        self._summed_time = state.time if self.clock == "summed" else None
        self.held_inputs = dict(state.held_inputs)

    def free_state(self, state: MasterState):
        for n, u in self.units.items():
            u.free_state(state.fmu_states[n])

    def free(self):
        for unit in self.units.values():
            unit.free()


def summarize(data: Mapping[str, np.ndarray]) -> dict:
    """Summary figures of a run: the end time; per unit the final `energy.port_work` and the
    largest |energy.balance_error| (where the unit has them); the sum of the units' port work
    (the work the coupling created or lost: 0 for an exact exchange); for a body, the largest
    CoM excursion from its target and whether it fell."""
    summary: dict = {"t_end": None, "units": {}}
    port_sum = None
    for name, array in data.items():
        if len(array) == 0:
            continue
        fields = array.dtype.names
        summary["t_end"] = float(array["time"][-1])
        unit: dict = {}
        if "energy.port_work" in fields:
            unit["port_work"] = float(array["energy.port_work"][-1])
            port_sum = unit["port_work"] + (port_sum or 0.0)
        if "energy.balance_error" in fields:
            unit["max_abs_balance_error"] = float(np.max(np.abs(array["energy.balance_error"])))
        if "com.distance" in fields:
            unit["max_com_distance"] = float(np.max(array["com.distance"]))
        if "status.fallen" in fields:
            unit["fell"] = bool(np.any(array["status.fallen"]))
        if "box.z" in fields:
            unit["box_z_rise"] = float(array["box.z"][-1] - array["box.z"][0])
        summary["units"][name] = unit
    summary["port_work_sum"] = port_sum
    return summary


def table_inputs(table: Mapping[tuple, tuple]) -> InputFunction:
    """An input function from a table {(component, variable): (times, values)}: linear
    interpolation, held constant outside the times."""
    arrays = {key: (np.asarray(ts, float), np.asarray(vs, float)) for key, (ts, vs) in table.items()}

    def inputs(t: float) -> dict:
        return {key: float(np.interp(t, ts, vs)) for key, (ts, vs) in arrays.items()}

    return inputs


def write_results(result: CosimResult, directory: str | os.PathLike, prefix: str = "") -> list:
    """One CSV per unit, `<prefix><unit>.csv`, doubles written to read back bit for bit."""
    from .csv_io import write_csv

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, array in result.data.items():
        path = directory / f"{prefix}{name}.csv"
        write_csv(path, array)
        paths.append(path)
    return paths
