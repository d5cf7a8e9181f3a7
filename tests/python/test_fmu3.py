"""VirtualHuman-fmi3.fmu through fmpy (fmpy.fmi3.FMU3Slave), against VirtualHuman.fmu.

1. fmpy's validation (validate_fmu and read_model_description's FMI 3 checks) reports nothing;
   the arrays, units, declared types and capability flags the issue asks for.
2. S1, S2, S3 (10 s, 10 ms steps): every output bit-identical to the FMI 2.0 FMU's at every
   output instant; tau read as one Float64 array equals the 39 FMI 2.0 scalars.
3. The nValues rule: a wrong count is refused with a message.
4. FMU states (get/set, serialized into a fresh instance), reset, step sizes 1/10/25/100 ms and
   four threads give the same numbers, as for FMI 2.0.
5. Bad inputs and calls out of sequence: fmi3Error (fmpy raises) with a logged message.
6. Only fmi3* symbols exported from the binary, and every function FMI 3.0 lists.
"""
from __future__ import annotations

import ctypes
import shutil
import subprocess
import threading
import zipfile
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

import fmu_helpers as H

ARRAYS = {"q": 46, "v": 45, "tau": 39, "contact.fn": 8, "constraint.alpha_levels": 5,
          "energy.theta_levels": 5, "energy.bound_levels": 5}
# FMI 2.0's constraint.alpha[k], energy.theta[k], energy.bound[k] (priority levels): their FMI 3.0
# arrays are "<base>_levels", because constraint.alpha and energy.bound are scalars there too.
LEVEL_ARRAYS = {"constraint.alpha": "constraint.alpha_levels", "energy.theta": "energy.theta_levels",
                "energy.bound": "energy.bound_levels"}
FMI3_FUNCTIONS = (
    "GetVersion SetDebugLogging InstantiateModelExchange InstantiateCoSimulation "
    "InstantiateScheduledExecution FreeInstance EnterInitializationMode ExitInitializationMode "
    "EnterEventMode Terminate Reset GetFloat32 GetFloat64 GetInt8 GetUInt8 GetInt16 GetUInt16 "
    "GetInt32 GetUInt32 GetInt64 GetUInt64 GetBoolean GetString GetBinary GetClock SetFloat32 "
    "SetFloat64 SetInt8 SetUInt8 SetInt16 SetUInt16 SetInt32 SetUInt32 SetInt64 SetUInt64 "
    "SetBoolean SetString SetBinary SetClock GetNumberOfVariableDependencies "
    "GetVariableDependencies GetFMUState SetFMUState FreeFMUState SerializedFMUStateSize "
    "SerializeFMUState DeserializeFMUState GetDirectionalDerivative GetAdjointDerivative "
    "EnterConfigurationMode ExitConfigurationMode GetIntervalDecimal GetIntervalFraction "
    "GetShiftDecimal GetShiftFraction SetIntervalDecimal SetIntervalFraction SetShiftDecimal "
    "SetShiftFraction EvaluateDiscreteStates UpdateDiscreteStates EnterContinuousTimeMode "
    "CompletedIntegratorStep SetTime SetContinuousStates GetContinuousStateDerivatives "
    "GetEventIndicators GetContinuousStates GetNominalsOfContinuousStates "
    "GetNumberOfEventIndicators GetNumberOfContinuousStates EnterStepMode GetOutputDerivatives "
    "DoStep ActivateModelPartition").split()


class Slave3:
    """One FMU3Slave on the extracted FMI 3.0 FMU, its messages kept, references by name."""

    def __init__(self, unzipdir, md3, name="vh3"):
        self.md = md3
        self.vars = {v.name: v for v in md3.modelVariables}
        self.messages = []
        self.fmu = FMU3Slave(guid=md3.guid, unzipDirectory=str(unzipdir),
                             modelIdentifier=md3.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(logMessage=self._log)
        outputs = [v for v in md3.modelVariables if v.causality == "output"]
        self.float_outputs = [v.valueReference for v in outputs if v.type == "Float64"]
        self.float_count = sum(self.count(v) for v in outputs if v.type == "Float64")
        self.int_outputs = [v.valueReference for v in outputs if v.type == "Int32"]
        self.bool_outputs = [v.valueReference for v in outputs if v.type == "Boolean"]

    def _log(self, environment, status, category, message):
        self.messages.append(message.decode())

    @staticmethod
    def count(v) -> int:
        return int(np.prod([int(d.start) for d in v.dimensions])) if v.dimensions else 1

    def logged(self, *parts) -> bool:
        return any(all(p in m for p in parts) for m in self.messages)

    def set(self, values):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Float64":
                self.fmu.setFloat64([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "Int32":
                self.fmu.setInt32([v.valueReference], [int(value)])
            else:
                self.fmu.setString([v.valueReference], [str(value)])

    def get(self, name):
        v = self.vars[name]
        return self.fmu.getFloat64([v.valueReference], self.count(v))

    def initialize(self, parameters={}, inputs={}):
        self.set(parameters)
        self.fmu.enterInitializationMode(startTime=0.0)
        self.set(inputs)
        self.fmu.exitInitializationMode()
        return self

    def outputs(self) -> tuple:
        """Every output in the FMI 2.0 order (arrays expanded), as Python numbers."""
        return (tuple(self.fmu.getFloat64(self.float_outputs, self.float_count))
                + tuple(self.fmu.getInt32(self.int_outputs))
                + tuple(self.fmu.getBoolean(self.bool_outputs)))

    def run(self, t0, t1, h):
        rows = []
        for k in range(int(round((t1 - t0) / h))):
            t = t0 + k * h
            event, terminate, early, last = self.fmu.doStep(t, h, False)
            assert (event, terminate, early, last) == (False, False, False, t + h), self.messages
            rows.append((round(t0 + (k + 1) * h, 12),) + self.outputs())
        return rows

    def free(self):
        self.fmu.freeInstance()


@pytest.fixture
def slave3(unzipdir3, md3):
    s = Slave3(unzipdir3, md3)
    yield s
    s.free()


def scenario_inputs(unzipdir, md, scenario):
    return H.scenario_targets(scenario, H.initial_values(unzipdir, md))


# --------------------------------------------------------------------------------------------
# 1. The model description


def test_fmpy_validation_reports_nothing(fmu3_file, md3):
    assert validate_fmu(str(fmu3_file)) == []
    assert md3.fmiVersion == "3.0"
    cs = md3.coSimulation
    assert cs.canHandleVariableCommunicationStepSize
    assert not cs.providesIntermediateUpdate and not cs.hasEventMode
    # fmpy does not read the FMU-state flags: the XML itself
    with zipfile.ZipFile(fmu3_file) as z:
        flags = ElementTree.fromstring(z.read("modelDescription.xml")).find("CoSimulation").attrib
    assert flags["canGetAndSetFMUState"] == flags["canSerializeFMUState"] == "true"
    assert flags["providesIntermediateUpdate"] == "false"
    names = {v.name: v for v in md3.modelVariables}
    for name, n in ARRAYS.items():
        assert [int(d.start) for d in names[name].dimensions] == [n], name
        assert f"{name}[1]" not in names
    for base in LEVEL_ARRAYS:
        assert f"{base}[1]" not in names
    assert names["constraint.alpha"].dimensions == [] and names["energy.bound"].dimensions == []
    assert names["tau"].declaredType.name == "Torque"
    assert names["contact.fn"].declaredType.name == "Force"
    assert names["energy.kinetic"].declaredType.name == "Energy"
    assert names["com.x"].declaredType.name == "Position"
    assert {t.name for t in md3.typeDefinitions} >= {"Position", "Force", "Energy", "Torque"}
    units = {u.name: u for u in md3.unitDefinitions}
    assert [d.name for d in units["rad"].displayUnits] == ["deg"]
    assert names["time"].causality == "independent"


def test_same_scalars_as_fmi2(md, md3):
    """Every FMI 2.0 name is an FMI 3.0 one, or an element k of an FMI 3.0 array with the
    array's value reference + k - 1."""
    names3 = {v.name: v for v in md3.modelVariables}
    for v in md.modelVariables:
        base, _, index = v.name.partition("[")
        if index:
            array = names3[LEVEL_ARRAYS.get(base, base)]
            assert array.valueReference + int(index[:-1]) - 1 == v.valueReference, v.name
        else:
            assert names3[v.name].valueReference == v.valueReference, v.name


# --------------------------------------------------------------------------------------------
# 2. S1-S3: bit-identical to FMI 2.0


@pytest.mark.parametrize("scenario", H.SCENARIOS)
def test_scenarios_bit_identical_to_fmi2(scenario, unzipdir, md, unzipdir3, md3):
    targets = scenario_inputs(unzipdir, md, scenario)
    parameters = {"domain.radius": 0.05}
    s2 = H.Slave(unzipdir, md, name="fmi2").instantiate()
    s3 = Slave3(unzipdir3, md3, name="fmi3")
    try:
        s2.initialize(parameters, targets)
        s3.initialize(parameters, targets)
        rows2 = s2.run(0.0, 10.0, 0.01)
        rows3 = s3.run(0.0, 10.0, 0.01)
        assert len(rows3) == len(rows2) == 1000
        for r2, r3 in zip(rows2, rows3):
            assert r3 == r2, f"first difference at t = {r2[0]}"
        # tau as one Float64 array: the 39 FMI 2.0 scalars
        tau2 = s2.get_reals([f"tau[{j}]" for j in range(1, 40)])
        assert list(s3.get("tau")) == list(tau2)
        assert list(s3.get("q")) == s2.get_reals([f"q[{j}]" for j in range(1, 47)])
    finally:
        s2.free()
        s3.free()


# --------------------------------------------------------------------------------------------
# 3. nValues


def test_wrong_number_of_values_is_refused(slave3):
    slave3.initialize()
    tau = slave3.vars["tau"].valueReference
    with pytest.raises(FMICallException):
        slave3.fmu.getFloat64([tau], 38)
    assert slave3.logged("fmi3GetFloat64: nValues = 38", "hold 39 value(s)")
    with pytest.raises(FMICallException):
        slave3.fmu.getFloat64([tau + 1], 1)
    assert slave3.logged("falls inside the array 'tau'")
    assert len(slave3.get("tau")) == 39  # still answers


# --------------------------------------------------------------------------------------------
# 4. States, reset, step sizes, threads


def s1_slave(unzipdir3, md3, targets, name="s1"):
    return Slave3(unzipdir3, md3, name=name).initialize({"domain.radius": 0.05}, targets)


def test_states_reset_and_step_sizes(unzipdir, md, unzipdir3, md3):
    targets = scenario_inputs(unzipdir, md, "front")
    s = s1_slave(unzipdir3, md3, targets)
    fresh = Slave3(unzipdir3, md3, name="fresh")
    try:
        s.run(0.0, 0.2, 0.01)
        state = s.fmu.getFMUState()
        first = s.run(0.2, 0.5, 0.01)
        s.fmu.setFMUState(state)
        assert s.run(0.2, 0.5, 0.01) == first
        blob = s.fmu.serializeFMUState(state)
        copy = fresh.fmu.deserializeFMUState(blob)
        fresh.fmu.setFMUState(copy)
        assert fresh.run(0.2, 0.5, 0.01) == first
        fresh.fmu.freeFMUState(copy)
        s.fmu.freeFMUState(state)
        # reset: the same run again
        s.fmu.reset()
        s.initialize({"domain.radius": 0.05}, targets)
        reference = s.run(0.0, 0.5, 0.01)
        assert reference[20:] == first
        # step sizes: the same trajectory at the common instants
        for h in (0.001, 0.025, 0.1):
            s.fmu.reset()
            s.initialize({"domain.radius": 0.05}, targets)
            rows = {r[0]: r[1:] for r in s.run(0.0, 0.5, h)}
            for r in reference:
                if r[0] in rows:
                    assert rows[r[0]] == r[1:], f"h = {h}, t = {r[0]}"
    finally:
        s.free()
        fresh.free()


def test_four_threads_give_the_serial_numbers(unzipdir, md, unzipdir3, md3):
    targets = scenario_inputs(unzipdir, md, "front")
    serial = s1_slave(unzipdir3, md3, targets, "serial")
    try:
        expected = serial.run(0.0, 0.5, 0.01)
    finally:
        serial.free()
    results = [None] * 4

    def work(k):
        s = s1_slave(unzipdir3, md3, targets, f"thread{k}")
        try:
            results[k] = s.run(0.0, 0.5, 0.01)
        finally:
            s.free()

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(r == expected for r in results)


# --------------------------------------------------------------------------------------------
# 5. Refusals


def test_bad_inputs_and_calls_out_of_sequence(slave3):
    s = slave3
    cases = [
        (lambda: s.fmu.doStep(0.0, 0.01), "illegal call: fmi3DoStep is not allowed"),
        (lambda: s.set({"domain.radius": float("nan")}), "'domain.radius' = nan is not a finite"),
        (lambda: s.set({"domain.radius": 9.0}), "out of its range [0.005, 0.5]"),
        (lambda: s.fmu.setFloat64([100000], [1.0]), "value reference 100000"),
        (lambda: s.fmu.getFloat64([s.vars["com.x"].valueReference]), "fmi3GetFloat64 is not "
         "allowed in state 'instantiated'"),
    ]
    for call, message in cases:
        with pytest.raises(FMICallException):
            call()
        assert s.logged(message), (message, s.messages)
    s.initialize()
    for call, message in [
        (lambda: s.set({"control.period": 0.02}), "can only be set before "
         "fmi3ExitInitializationMode"),
        (lambda: s.fmu.enterEventMode(), "fmi3EnterEventMode is not supported"),
        (lambda: s.fmu.doStep(1.0, 0.01), "currentCommunicationPoint = 1"),
        (lambda: s.fmu.setFloat64([s.vars["q"].valueReference], [0.0] * 46), "'q' is an output"),
    ]:
        with pytest.raises(FMICallException):
            call()
        assert s.logged(message), (message, s.messages)
    assert s.fmu.doStep(0.0, 0.01) == (False, False, False, 0.01)


# --------------------------------------------------------------------------------------------
# 6. The binary


def test_only_fmi3_symbols_exported(unzipdir3):
    nm = shutil.which("nm")
    if nm is None:
        pytest.fail("nm (binutils) is missing")
    binary = unzipdir3 / "binaries" / "x86_64-linux" / "VirtualHuman.so"
    out = subprocess.run([nm, "-D", "--defined-only", str(binary)], check=True,
                         capture_output=True, text=True).stdout
    symbols = {line.split()[-1] for line in out.splitlines() if line.split()[-2] in "TtWDdBbRr"}
    assert {s for s in symbols if not s.startswith("fmi3")} == set()
    assert symbols == {f"fmi3{f}" for f in FMI3_FUNCTIONS}
    library = ctypes.CDLL(str(binary))
    library.fmi3GetVersion.restype = ctypes.c_char_p
    assert library.fmi3GetVersion() == b"3.0"


# --------------------------------------------------------------------------------------------
# 7. The examples take either FMU


def test_examples_give_the_same_results_with_either_fmu(fmu_file, fmu3_file, repo):
    import sys

    sys.path.insert(0, str(repo / "examples"))
    import vhfmu

    pose = vhfmu.read_initial_pose(fmu3_file)
    assert pose == vhfmu.read_initial_pose(fmu_file)
    targets = vhfmu.scenario_targets("front", pose)

    def same(a, b):
        assert a.data.dtype.names == b.data.dtype.names
        for name in a.data.dtype.names:
            assert np.array_equal(a.data[name], b.data[name], equal_nan=True), name

    # fmpy.simulate_fmu (run_scenario.py): FMI 3.0's arrays recorded as name[k] columns
    same(vhfmu.simulate(fmu_file, targets, False, 0.3), vhfmu.simulate(fmu3_file, targets, False, 0.3))
    # one instance reused (sweep.py's workers)
    with vhfmu.FmuSession(fmu_file) as s2, vhfmu.FmuSession(fmu3_file) as s3:
        for constraint in (True, False):
            same(s2.run(targets, constraint, 0.3), s3.run(targets, constraint, 0.3))
        # a failed integration: both stop at the same last successful time with the same data
        few = {"solver.max_steps": 200}
        r2, r3 = s2.run(targets, False, 3.0, few), s3.run(targets, False, 3.0, few)
        assert r2.stopped_early and r3.stopped_early
        same(r2, r3)
