"""The same SSP run by two existing co-simulation engines, libcosim (libcosimpy) and Ecos
(ecospy), and what fmpy's own SSP runner makes of it; each run recorded in the layout of the
Python master's result (one structured array per unit: time, then every scalar output), so that
the tests compare them column by column.

How each engine runs lift.ssp (the APIs as the installed packages have them):
- libcosim: `CosimExecution.from_ssp_file(path, step_size=NANOSECONDS)` (libcosim counts time in
  integer nanoseconds; without a step it takes the OSP annotation's). It applies each
  component's first parameter set. Its fixed-step algorithm is Jacobi: every unit steps from the
  outputs of t_k, then the values are transferred. The external inputs (the hand targets) go
  through an override manipulator (`CosimManipulator.create_override`,
  `slave_real_values`) before each `step()`; outputs are read after each step from a last-value
  observer (`CosimObserver.create_last_value`, `last_real_values`). It initializes inside the
  first `step()`, so its record starts at t_1.
- Ecos: `EcosSimulation(step_size=SECONDS, ssp_path=path)`, then `init(parameter_set="lift")`:
  Ecos applies a parameter set only when named. Its fixed-step algorithm is Jacobi too, it
  steps the units in parallel threads, and it sums its clock (t += h), so its communication
  points drift from k h by rounding; the input function is evaluated at its `get_time()`.
  After each step it exchanges at once (sets the next inputs) and reads every output again.
  Inputs go through `set_real("body::target.lhand.z", v)` before each `step()`, outputs come
  from `get_real("box::box.z")`.
- fmpy's `fmpy.ssp.simulation.simulate_ssp` cannot run this system; `fmpy_simulate_ssp` shows
  it and says why (examples/README.md says the same).
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable, Mapping

import numpy as np

from .cosim_master import _DTYPES, _TYPE_OF
from .ssd_read import read_system

NANOSECONDS = 1_000_000_000


def _scalar_outputs(md) -> list:
    return [v for v in md.modelVariables if v.causality == "output"
            and _TYPE_OF.get(v.type) in _DTYPES and not getattr(v, "dimensions", None)]


def _array(rows, names, types) -> np.ndarray:
    dtype = np.dtype([("time", np.float64)] + [(n, _DTYPES[t]) for n, t in zip(names, types)])
    return np.array([tuple(r) for r in rows], dtype=dtype)


def _steps(start, stop, h, output_interval):
    steps = int(round((stop - start) / h))
    every = max(1, int(round((output_interval or h) / h)))
    return steps, every


def _clock(start: float, h: float) -> Callable[[int], float]:
    """t_k as the Python master computes it (an integer nanosecond clock), so that the input
    function sees the same times in every engine."""
    start_ns, step_ns = int(round(start * NANOSECONDS)), int(round(h * NANOSECONDS))
    return lambda k: (start_ns + k * step_ns) / NANOSECONDS


def _model_descriptions(ssp):
    import fmpy

    system = read_system(ssp)
    return system, {c.name: fmpy.read_model_description(str(c.path)) for c in system.components}


def run_libcosim(ssp: str | Path, *, step_size: float = 1e-3, stop_time: float | None = None,
                 inputs: Callable[[float], Mapping[tuple, object]] | None = None,
                 output_interval: float | None = None) -> dict:
    """Run the .ssp with libcosim; {unit: structured array} from t_1 on."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    system, mds = _model_descriptions(ssp)
    stop = system.stop_time if stop_time is None else stop_time
    steps, every = _steps(system.start_time, stop, step_size, output_interval)
    step_ns = int(round(step_size * NANOSECONDS))
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=step_ns)
    observer = CosimObserver.create_last_value()
    manipulator = CosimManipulator.create_override()
    execution.add_observer(observer)
    execution.add_manipulator(manipulator)
    index = {c.name: execution.slave_index_from_instance_name(c.name) for c in system.components}
    getters = {"Real": observer.last_real_values, "Integer": observer.last_integer_values,
               "Boolean": observer.last_boolean_values}
    setters = {"Real": manipulator.slave_real_values, "Integer": manipulator.slave_integer_values,
               "Boolean": manipulator.slave_boolean_values}
    plan = {}
    for name, md in mds.items():
        outputs = _scalar_outputs(md)
        by_type = {}
        for i, v in enumerate(outputs):
            by_type.setdefault(_TYPE_OF[v.type], ([], []))
            by_type[_TYPE_OF[v.type]][0].append(v.valueReference)
            by_type[_TYPE_OF[v.type]][1].append(i)
        plan[name] = (outputs, by_type)
    variables = {name: {v.name: v for v in md.modelVariables} for name, md in mds.items()}
    rows = {name: [] for name in mds}
    clock = _clock(system.start_time, step_size)
    for k in range(steps):
        t = clock(k)
        if inputs is not None:
            for (component, variable), value in inputs(t).items():
                v = variables[component][variable]
                setters[_TYPE_OF[v.type]](index[component], [v.valueReference], [value])
        if not execution.step():
            raise RuntimeError(f"libcosim: step from t = {t} s failed: {execution.status()}")
        if (k + 1) % every == 0:
            for name, (outputs, by_type) in plan.items():
                values = [None] * len(outputs)
                for type_name, (vrs, pos) in by_type.items():
                    for p, value in zip(pos, getters[type_name](index[name], vrs)):
                        values[p] = value
                rows[name].append([round(clock(k + 1), 12)] + values)
    execution.stop()
    return {name: _array(rows[name], [v.name for v in plan[name][0]],
                         [_TYPE_OF[v.type] for v in plan[name][0]]) for name in mds}


def run_ecos(ssp: str | Path, *, step_size: float = 1e-3, stop_time: float | None = None,
             inputs: Callable[[float], Mapping[tuple, object]] | None = None,
             output_interval: float | None = None, parameter_set: str = "lift") -> dict:
    """Run the .ssp with Ecos; {unit: structured array} from t_0 on."""
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level("warn")
    system, mds = _model_descriptions(ssp)
    stop = system.stop_time if stop_time is None else stop_time
    steps, every = _steps(system.start_time, stop, step_size, output_interval)
    simulation = EcosSimulation(step_size=step_size, ssp_path=str(ssp))
    try:
        simulation.init(start_time=system.start_time, parameter_set=parameter_set)
        getters = {"Real": simulation.get_real, "Integer": simulation.get_integer,
                   "Boolean": simulation.get_bool}
        setters = {"Real": simulation.set_real, "Integer": simulation.set_integer,
                   "Boolean": simulation.set_bool}
        variables = {name: {v.name: v for v in md.modelVariables} for name, md in mds.items()}
        plan = {name: [(f"{name}::{v.name}", getters[_TYPE_OF[v.type]])
                       for v in _scalar_outputs(md)] for name, md in mds.items()}
        rows = {name: [] for name in mds}

        def record(t):
            for name, getters_ in plan.items():
                rows[name].append([round(t, 12)] + [get(identifier) for identifier, get in getters_])

        clock = _clock(system.start_time, step_size)
        record(clock(0))
        for k in range(steps):
            t = simulation.get_time()  # Ecos's own (summed) clock: what its FMUs are told
            if inputs is not None:
                for (component, variable), value in inputs(t).items():
                    v = variables[component][variable]
                    setters[_TYPE_OF[v.type]](f"{component}::{variable}", value)
            simulation.step()
            if (k + 1) % every == 0:
                record(clock(k + 1))
        simulation.terminate()
    finally:
        simulation.free()
    return {name: _array(rows[name], [v.name for v in _scalar_outputs(md)],
                         [_TYPE_OF[v.type] for v in _scalar_outputs(md)])
            for name, md in mds.items()}


def connected_inputs_only(ssp: str | Path, out: str | Path) -> Path:
    """A copy of the .ssp whose components keep only the input connectors that a connection
    ends at (outputs and parameters stay): the variant fmpy's simulate_ssp can at least load."""
    import zipfile

    from lxml import etree

    from .ssd_write import NS, SSD_NAME

    with zipfile.ZipFile(ssp) as zf:
        root = etree.fromstring(zf.read(SSD_NAME))
        fed = {(c.get("endElement"), c.get("endConnector"))
               for c in root.iterfind(".//ssd:Connection", NS)}
        for component in root.iterfind(".//ssd:Component", NS):
            for c in component.findall("ssd:Connectors/ssd:Connector", NS):
                if c.get("kind") == "input" and (component.get("name"), c.get("name")) not in fed:
                    c.getparent().remove(c)
        with zipfile.ZipFile(out, "w") as zo:
            for info in zf.infolist():
                zo.writestr(info, etree.tostring(root, xml_declaration=True, encoding="UTF-8")
                            if info.filename == SSD_NAME else zf.read(info))
    return Path(out)


def fmpy_simulate_ssp(ssp: str | Path, workdir: str | Path, *, step_size: float = 1e-3,
                      stop_time: float = 0.01):
    """What fmpy 0.3's `fmpy.ssp.simulation.simulate_ssp` makes of the system: (its outcome on
    the .ssp as it is, its outcome on `connected_inputs_only`), each the result or the
    exception it raised.

    Why it cannot simulate this system (fmpy/ssp/simulation.py and ssd.py, 0.3.32):
    1. `get_connections` expects a connection at every input connector of every component: for
       an unconnected one (the body's `target.*`, the box's unconnected inputs) it reuses the
       previous loop's `start_p` (a wrong connection) or, for the first, raises
       UnboundLocalError. SSP allows connectors without connections.
    2. `instantiate_fmu` enters and exits initialization mode with no input set, and every
       connector starts at 0.0 until after the first doStep: the box takes its initial pose from
       its start values, not from the body's hands, and in the first step it sees the hands at
       the origin: a grip force of about 1.5 kN, which the body refuses (fmi2SetReal: out of
       its declared range of 1 kN), where the box weighs 24.5 N per hand.
    3. The SSD's parameter bindings are ignored: only the `parameter_set` argument is applied
       (names prefixed with the component), and a Boolean is set as `value != 0.0` of the
       string, so 'false' becomes true.
    4. Its `input` argument drives only connectors of the root system, which libcosim and Ecos
       refuse as connection ends: the time-varying hand targets have no way in.
    5. FMI 1.0 and 2.0 only, Jacobi only, and the clock is summed (`time += step_size`); the
       result's `time` is the start of the step whose outputs the row holds.
    """
    from fmpy.ssp.simulation import simulate_ssp

    def attempt(path):
        try:
            return simulate_ssp(str(path), stop_time=stop_time, step_size=step_size)
        except Exception as e:  # noqa: BLE001 - the failure is what this function reports
            return e

    trimmed = connected_inputs_only(ssp, Path(workdir) / "connected_inputs_only.ssp")
    return attempt(ssp), attempt(trimmed)
