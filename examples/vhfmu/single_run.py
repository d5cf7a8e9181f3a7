"""One run through fmpy.simulate_fmu (`simulate`); FmuSession does many on one instance."""
from __future__ import annotations

import math
import os
import tempfile
import time
from typing import Mapping, Sequence

import numpy as np

from .fmu_file import fmi3_array_name, fmu_path, is_fmi3, model_description, scalar_names
from .results import FmuRunError, RunResult, _logger_recorder, _logger_recorder3
from .scenarios import OUTPUT_INTERVAL, input_signals, recorded_names


def simulate(fmu: str | os.PathLike | None, targets: Mapping[str, float], constraint: bool = True,
             duration: float = 10.0, parameters: Mapping[str, object] | None = None) -> RunResult:
    """One run through fmpy.simulate_fmu: the targets held constant, `parameters` as start
    values, a sample every 10 ms. When the FMU gives up (fmi2Discard with fmi2Terminated, as
    after a fall), fmpy returns the series up to the last successful time; that is reported in
    RunResult.stopped_early, not raised. An FMI error raises FmuRunError with the FMU's log."""
    import fmpy
    from fmpy.fmi1 import FMICallException

    path = fmu_path(fmu)
    md = model_description(path)
    messages: list = []
    start = time.perf_counter()
    # Extracted here rather than by simulate_fmu, which leaves its temporary folder behind when
    # an FMI call raises (a rejected parameter, say).
    with tempfile.TemporaryDirectory(prefix="vh_fmu_") as unzipdir:
        fmpy.extract(str(path), unzipdir)
        # FMI 3.0: fmpy records an array as one column of rows; the logger has no instance name.
        fmi3 = is_fmi3(md)
        recorded = recorded_names(md)
        asked = [v.name for v in md.modelVariables if scalar_names(v)[0] in recorded] if fmi3 \
            else recorded
        logger = (_logger_recorder3 if fmi3 else _logger_recorder)(messages)
        try:
            data = fmpy.simulate_fmu(
                unzipdir, start_time=0.0, stop_time=float(duration),
                output_interval=OUTPUT_INTERVAL, start_values=dict(parameters or {}),
                input=input_signals(targets, constraint, duration), output=asked,
                logger=logger, model_description=md)
        except FMICallException as e:
            raise FmuRunError(str(e), messages, e.status) from e
    wall = time.perf_counter() - start
    data = _reorder(np.asarray(data), ["time"] + recorded)
    stopped = not math.isclose(float(data["time"][-1]), float(duration), abs_tol=1e-9)
    return RunResult(data, float(duration), stopped, messages, wall)


def _reorder(data: np.ndarray, names: Sequence[str]) -> np.ndarray:
    """fmpy's recorder groups columns by type; put them in `names` order (a plain copy). An
    FMI 3.0 array's column "tau" (rows of 39) gives the columns "tau[1]".."tau[39]"."""

    def column(name):
        if name in data.dtype.names:
            return data[name]
        array, _, index = name.partition("[")
        return data[fmi3_array_name(array)][:, int(index[:-1]) - 1]

    columns = {n: column(n) for n in names}
    out = np.empty(data.shape, dtype=[(n, columns[n].dtype) for n in names])
    for n in names:
        out[n] = columns[n]
    return out
