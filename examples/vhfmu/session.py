"""Many runs on one FMU instance reused with Reset (FmuSession, run_many), with the FMU's log
messages captured; the standing pose read from an initialization. Either FMU: VirtualHuman.fmu
(FMI 2.0, FMU2Slave) or VirtualHuman-fmi3.fmu (FMI 3.0, FMU3Slave; its arrays are read whole and
recorded under the FMI 2.0 names name[k])."""
from __future__ import annotations

import math
import os
import shutil
import time
from ctypes import byref, c_bool, c_double, c_int, c_uint
from typing import Callable, Iterable, Mapping

import numpy as np

from .fmu_file import (fmi3_array_name, fmu_path, is_fmi3, kind, model_description, scalar_names,
                       variables)
from .parameters import describe_parameters
from .results import (FMI2_DISCARD, FMI2_FATAL, FmuRunError, RunResult, _logger_recorder,
                      _logger_recorder3)
from .scenarios import (CONSTRAINT_INPUT, INPUT_NAMES, OUTPUT_INTERVAL, InitialPose, recorded_names,
                        with_orientations)


class FmuSession:
    """One FMU instance (FMU2Slave, or FMU3Slave for the FMI 3.0 FMU), instantiated once and
    reused for many runs with Reset.

    Every run starts with fmi2Reset (after which the instance is back in the "instantiated"
    state, whatever the previous run left: terminated, or the error state after a rejected
    value), then follows the call sequence of fmpy's simulate_fmu, so that a run here gives the
    same numbers as fmpy.simulate_fmu of the same inputs. The FMU's log messages are captured
    through the logger callback and returned with each run. Only an fmi2Fatal makes the
    instance unusable (`broken`); the sweep then builds a new session.
    """

    def __init__(self, fmu: str | os.PathLike | None = None, unzipdir: str | os.PathLike | None = None,
                 instance_name: str = "VirtualHuman"):
        import fmpy

        self.path = fmu_path(fmu)
        self.md = model_description(self.path)
        self._own_dir = unzipdir is None
        self.unzipdir = str(fmpy.extract(str(self.path), unzipdir))
        self.messages: list = []
        self.fmi3 = is_fmi3(self.md)
        if self.fmi3:
            self._instantiate3(instance_name)
        else:
            self._instantiate2(instance_name)
        self.broken = False
        self.runs = 0
        self._vars = variables(self.md)
        exp = self.md.defaultExperiment
        self._tolerance = None if exp is None or exp.tolerance is None else float(exp.tolerance)
        self._names = recorded_names(self.md)
        self._getters = self._make_getters(self._names)
        self._input_setters = self._make_setters(INPUT_NAMES)
        self._poses: dict = {}

    def _instantiate3(self, instance_name: str):
        from fmpy.fmi3 import FMU3Slave

        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=instance_name)
        self.fmu.instantiate(visible=False, loggingOn=False,
                             logMessage=_logger_recorder3(self.messages))

    def _instantiate2(self, instance_name: str):
        from fmpy import calloc, free
        from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

        # The callback structure and the ctypes wrapper must outlive the instance: keep them.
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(_logger_recorder(self.messages))
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:
            # The FMU's logger is variadic; fmpy's C proxy formats the message before Python sees it.
            from fmpy.logging import addLoggerProxy

            addLoggerProxy(byref(self._callbacks))
        except Exception:  # noqa: BLE001 - without the proxy we still get the unformatted text
            pass
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=instance_name)
        self.fmu.instantiate(visible=False, callbacks=self._callbacks, loggingOn=False)

    # -- value access through preallocated ctypes arrays (one FMI call per type and sample)

    def _make_getters(self, names):
        if self.fmi3:
            return self._make_getters3(names)
        by_type: dict = {}
        for column, name in enumerate(names):
            v = self._vars[name]
            by_type.setdefault(v.type, []).append((column, v.valueReference))
        getters = []
        for kind_, entries in by_type.items():
            cols = np.array([c for c, _ in entries])
            vrs = (c_uint * len(entries))(*[vr for _, vr in entries])
            values = ((c_double if kind_ == "Real" else c_int) * len(entries))()
            function = getattr(self.fmu, {"Real": "fmi2GetReal", "Boolean": "fmi2GetBoolean"}.get(
                kind_, "fmi2GetInteger"))
            getters.append((function, cols, vrs, values))
        return getters

    def _make_getters3(self, names):
        """FMI 3.0: one reference per array, its values in element order (nValues counts them)."""
        column = {name: i for i, name in enumerate(names)}
        by_type: dict = {}
        for v in self.md.modelVariables:
            elements = scalar_names(v)
            if elements[0] in column:
                by_type.setdefault(kind(v), []).append(
                    (v.valueReference, [column[e] for e in elements]))
        ctype = {"Real": c_double, "Integer": c_int, "Boolean": c_bool}
        getters = []
        for kind_, entries in by_type.items():
            cols = np.array([c for _, cs in entries for c in cs])
            vrs = (c_uint * len(entries))(*[vr for vr, _ in entries])
            values = (ctype[kind_] * len(cols))()
            function = getattr(self.fmu, {"Real": "fmi3GetFloat64", "Boolean": "fmi3GetBoolean"}
                               .get(kind_, "fmi3GetInt32"))
            getters.append((function, cols, vrs, values))
        return getters

    def _make_setters(self, names):
        # The inputs are scalars in both versions.
        setters = []
        fmi3_names = {"Real": "fmi3SetFloat64", "Integer": "fmi3SetInt32",
                      "Boolean": "fmi3SetBoolean"}
        ctype = {"Real": c_double, "Integer": c_int, "Boolean": c_bool if self.fmi3 else c_int}
        for kind_ in ("Real", "Integer", "Boolean"):
            chosen = [n for n in names if kind(self._vars[n]) == kind_]
            if chosen:
                vrs = (c_uint * len(chosen))(*[self._vars[n].valueReference for n in chosen])
                values = (ctype[kind_] * len(chosen))()
                function = fmi3_names[kind_] if self.fmi3 else f"fmi2Set{kind_}"
                setters.append((getattr(self.fmu, function), chosen, vrs, values))
        return setters

    def _sample(self, row: np.ndarray):
        component = self.fmu.component
        for function, cols, vrs, values in self._getters:
            if self.fmi3:
                function(component, vrs, len(vrs), values, len(values))
            else:
                function(component, vrs, len(vrs), values)
            row[cols] = values[:]

    def _set_inputs(self, inputs: Mapping[str, object], setters=None):
        component = self.fmu.component
        for function, names, vrs, values in setters or self._input_setters:
            for i, name in enumerate(names):
                values[i] = inputs[name]
            if self.fmi3:
                function(component, vrs, len(vrs), values, len(vrs))
            else:
                function(component, vrs, len(vrs), values)

    def _set_parameters(self, parameters: Mapping[str, object]):
        # In the model description's order, as fmpy's simulate_fmu sets start values, and one
        # call per variable, so that a rejected value is named in the exception too.
        unknown = [n for n in parameters if n not in self._vars]
        if unknown:
            raise ValueError(f"unknown parameters {unknown}\n{describe_parameters(self.md)}")
        order = {name: i for i, name in enumerate(self._vars)}
        for name in sorted(parameters, key=order.__getitem__):
            v, value = self._vars[name], parameters[name]
            if kind(v) == "Real":
                setter = self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal
                converted = float(value)
            elif kind(v) in ("Integer", "Enumeration"):
                setter = self.fmu.setInt32 if self.fmi3 else self.fmu.setInteger
                converted = int(value)
            elif kind(v) == "Boolean":
                setter, converted = self.fmu.setBoolean, bool(value)
            else:
                setter, converted = self.fmu.setString, str(value)
            self._call(f"setting {name} = {converted!r}", setter, [v.valueReference], [converted])

    # -- lifecycle

    def _call(self, what: str, function, *args):
        """Runs an FMI call; an fmi2Error/fmi2Fatal becomes FmuRunError with the log so far."""
        from fmpy.fmi1 import FMICallException

        try:
            return function(*args)
        except FMICallException as e:
            if e.status >= FMI2_FATAL:
                self.broken = True
            raise FmuRunError(f"{what}: {e}", self.messages, e.status) from e

    def _begin(self, parameters: Mapping[str, object], duration: float | None):
        """fmi2Reset, fmi2SetupExperiment and the parameters: the instance in 'instantiated'."""
        if self.broken:
            raise FmuRunError("the FMU instance is unusable after an earlier fmi2Fatal")
        self.messages.clear()
        self._call("Reset", self.fmu.reset)
        self._stop_time = duration
        if not self.fmi3:  # FMI 3.0 passes the experiment with fmi3EnterInitializationMode
            self._call("fmi2SetupExperiment", self.fmu.setupExperiment, self._tolerance, 0.0,
                       duration)
        self._set_parameters(parameters)

    def _enter_initialization(self):
        if self.fmi3:
            self._call("fmi3EnterInitializationMode", self.fmu.enterInitializationMode,
                       self._tolerance, 0.0, self._stop_time)
        else:
            self._call("fmi2EnterInitializationMode", self.fmu.enterInitializationMode)

    def initial_pose(self, parameters: Mapping[str, object] | None = None) -> InitialPose:
        """The standing pose (calculated parameters), from an initialization with `parameters`;
        cached per parameter set, as it costs one static-equilibrium solve."""
        parameters = dict(parameters or {})
        key = tuple(sorted((k, repr(v)) for k, v in parameters.items()))
        if key not in self._poses:
            self._begin(parameters, None)
            self._enter_initialization()
            self._call("ExitInitializationMode", self.fmu.exitInitializationMode)
            names = ["model.mass", "model.shoulder_height"] + [
                f"initial.{p}.{a}" for p in ("com", "lhand", "rhand") for a in "xyz"]
            values = self._call("reading the initial pose",
                                self.fmu.getFloat64 if self.fmi3 else self.fmu.getReal,
                                [self._vars[n].valueReference for n in names])
            self._call("Terminate", self.fmu.terminate)
            self._poses[key] = InitialPose(values[0], values[1], tuple(values[2:5]),
                                           tuple(values[5:8]), tuple(values[8:11]))
        return self._poses[key]

    def run(self, targets: Mapping[str, float], constraint: bool = True, duration: float = 10.0,
            parameters: Mapping[str, object] | None = None,
            stop_at_fall: bool = False,
            timed_inputs: Callable[[float], Mapping[str, float]] | None = None) -> RunResult:
        """One run on this instance; same call sequence and communication points as fmpy's
        simulate_fmu (its step sizes are differences of multiples of the output interval).
        With stop_at_fall, the stepping stops at the first sample whose status.fallen is true.
        `timed_inputs(t)`: further inputs (the interaction ports, say) for the step that starts
        at t, held over it; every name it gives must be the same at every call."""
        from fmpy.fmi1 import FMICallException

        start_wall = time.perf_counter()
        duration = float(duration)
        parameters = dict(parameters or {})
        inputs = with_orientations(targets)
        inputs[CONSTRAINT_INPUT] = bool(constraint)
        timed_setters, constant_setters = None, self._input_setters
        if timed_inputs is not None:
            first = dict(timed_inputs(0.0))
            unknown = [n for n in first if n not in self._vars]
            if unknown:
                raise ValueError(f"unknown timed inputs {unknown}")
            timed_setters = self._make_setters(list(first))
            constant_setters = self._make_setters([n for n in INPUT_NAMES if n not in first])
        steps = int(round(duration / OUTPUT_INTERVAL))
        rows = np.empty((steps + 2, 1 + len(self._names)))  # +1 for t = 0, +1 for a final sample

        self._begin(parameters, duration)
        self._enter_initialization()
        self._call("setting the inputs", self._set_inputs, inputs, constant_setters)
        if timed_setters is not None:
            self._call("setting the timed inputs", self._set_inputs, timed_inputs(0.0),
                       timed_setters)
        self._call("ExitInitializationMode", self.fmu.exitInitializationMode)
        self.runs += 1

        t, n, count, stopped, at_fall = 0.0, 0, 0, False, False
        fallen_column = 1 + self._names.index("status.fallen")
        rows[0, 0] = t
        self._sample(rows[0, 1:])
        count = 1
        while not (t > duration or math.isclose(t, duration)):
            next_point = (n + 1) * OUTPUT_INTERVAL
            if next_point > duration and not math.isclose(next_point, duration):
                next_point = duration
            self._call("setting the inputs", self._set_inputs, inputs, constant_setters)
            if timed_setters is not None:
                self._call("setting the timed inputs", self._set_inputs, timed_inputs(t),
                           timed_setters)
            try:
                self._do_step(t, next_point - t)
                t = next_point
            except FMICallException as e:
                terminated = e.status == FMI2_DISCARD and self._terminated()
                if not terminated:
                    if e.status >= FMI2_FATAL:
                        self.broken = True
                    raise FmuRunError(f"DoStep at t = {t:.4f} s: {e}", self.messages,
                                      e.status) from e
                # The FMU gave up (a fall drove the integrator out): keep what it reached.
                t = self._last_successful_time()
                stopped = True
            if count == len(rows):
                rows = np.concatenate([rows, np.empty_like(rows[:1])])
            rows[count, 0] = t
            self._sample(rows[count, 1:])
            count += 1
            if stopped:
                break
            if stop_at_fall and rows[count - 1, fallen_column]:
                at_fall = True
                break
            if math.isclose(t, (n + 1) * OUTPUT_INTERVAL):
                n += 1
        self._call("Terminate", self.fmu.terminate)
        data = self._structured(rows[:count])
        return RunResult(data, duration, stopped, list(self.messages),
                         time.perf_counter() - start_wall, at_fall)

    def _do_step(self, t: float, h: float):
        """DoStep; FMI 3.0's out arguments kept for _terminated and _last_successful_time (fmpy
        raises on fmi3Discard, after the FMU has written them)."""
        if not self.fmi3:
            self.fmu.doStep(t, h)
            return
        self._out = (c_bool(), c_bool(), c_bool(), c_double(t))
        event, terminate, early, last = self._out
        self.fmu.fmi3DoStep(self.fmu.component, t, h, True, byref(event), byref(terminate),
                            byref(early), byref(last))

    def _terminated(self) -> bool:
        if self.fmi3:
            return bool(self._out[1].value)
        from fmpy.fmi2 import fmi2Terminated

        return self._call("fmi2GetBooleanStatus", self.fmu.getBooleanStatus, fmi2Terminated)

    def _last_successful_time(self) -> float:
        if self.fmi3:
            return float(self._out[3].value)
        from fmpy.fmi2 import fmi2LastSuccessfulTime

        return self._call("fmi2GetRealStatus", self.fmu.getRealStatus, fmi2LastSuccessfulTime)

    def _structured(self, rows: np.ndarray) -> np.ndarray:
        kinds = {"Real": np.float64, "Integer": np.int32, "Enumeration": np.int32,
                 "Boolean": np.bool_}
        dtype = [("time", np.float64)] + [(n, kinds[self._kind(n)]) for n in self._names]
        out = np.empty(len(rows), dtype=dtype)
        for i, (name, _) in enumerate(dtype):
            out[name] = rows[:, i]
        return out

    def _kind(self, name: str) -> str:
        """The FMI 2.0 type of a recorded column (an array element's is its array's)."""
        v = self._vars.get(name) or self._vars[fmi3_array_name(name.partition("[")[0])]
        return kind(v)

    def close(self):
        """Frees the instance (unless it is broken: after fmi2Fatal no call is allowed) and
        removes the extracted FMU if this session extracted it."""
        if getattr(self, "fmu", None) is not None and not self.broken:
            try:
                self.fmu.freeInstance()
            except Exception:  # noqa: BLE001 - closing must not raise
                pass
        self.fmu = None
        if self._own_dir:
            shutil.rmtree(self.unzipdir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def read_initial_pose(fmu: str | os.PathLike | None = None,
                      parameters: Mapping[str, object] | None = None) -> InitialPose:
    """The standing pose: instantiate, initialize, read the calculated parameters, terminate."""
    with FmuSession(fmu) as session:
        return session.initial_pose(parameters)


def run_many(session: FmuSession, runs: Iterable[Mapping]) -> list:
    """Runs each `{targets, constraint, duration, parameters}` mapping on one session (one FMU
    instance, fmi2Reset between runs); returns RunResult or the FmuRunError of each run."""
    results = []
    for spec in runs:
        try:
            results.append(session.run(spec["targets"], spec.get("constraint", True),
                                       spec.get("duration", 10.0), spec.get("parameters"),
                                       spec.get("stop_at_fall", False)))
        except FmuRunError as e:
            results.append(e)
    return results
