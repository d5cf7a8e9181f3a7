"""VirtualHuman.fmu through fmpy, the real client.

1. fmpy's validation and the modelDescription against DESIGN.md's Interface.
2. The paper's scenarios S1-S3 through fmpy.simulate_fmu (targets as an input time series):
   acceptance with the motion constraint, the unconstrained S1 falls (fmi2Discard, results up to
   the last successful time), and the same numbers as the C++ runner vh_run_scenario.
3. The communication step does not change the trajectory (1, 10, 25, 100 ms).
4. FMU states: get/set, serialized into a fresh instance, fmi2Reset, a state taken mid-period.
5. Four instances in four threads give the numbers of four serial runs.
6. Bad values and calls out of sequence: the right status, a logged message that names what is
   wrong, and an instance that still answers.
7. The packed binary: every library resolves with an empty LD_LIBRARY_PATH, none from a -dev
   package or one of the libraries linked in; its dynamic symbol table defines only fmi2*
   functions (global, default visibility), all of FMI 2.0's there. (test_fmu_binaries.py: glibc
   only, and no leak per load.)

The targets go in as a ONE-row input table (fmu_helpers.input_signal says why: fmpy's
interpolation between two equal rows is 1 ulp off at some instants, and the closed loop amplifies
that). With it the FMU gives the C++ runner's numbers to all 10 digits of its CSV and the same
trajectory, bit for bit, whatever the communication step.

Run alone: .venv/bin/python -m pytest -x -q tests/python/test_fmu.py (-s prints the measured
differences). About 1.5 min on the 2-core machine; the unconstrained S1 run (~15 s, CVODE's
steps shrink while the VH falls) is the longest single run.
"""
from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import threading
from ctypes import byref
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2CoSimulation, fmi2LastSuccessfulTime, fmi2ModelExchange, fmi2Terminated
from fmpy.validation import validate_fmu

import fmu_helpers as H

RADIUS = 0.05  # m, domain.radius, set explicitly in every run
SCENARIO_DURATION = 10.0  # s, all three scenarios in full
OUTPUT_INTERVAL = 0.01
SLIP_LIMIT = 5e-3  # m
FORCE_RATIO_LIMIT = 1.0 / 3.0
# FMU vs C++ runner: the same core and the same CVODE steps, so the only difference is the
# runner CSV's 10 significant digits (measured: 5e-11 m, 4.9e-10 relative).
COM_TOLERANCE_CPP = 1e-9  # m
FORCE_RTOL_CPP = 1e-8  # relative
# CVODE's steps do not depend on the communication points: the same bits for every step size.
SWEEP_TOLERANCE = 0.0  # m
FORCE_COLUMNS = ["force.lhand.norm", "force.rhand.norm", "force.com.norm"] + [
    f"contact.fn[{i}]" for i in range(1, 9)]
FMI2_FUNCTIONS = (
    # common
    "GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment "
    "EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean "
    "GetString SetReal SetInteger SetBoolean SetString GetFMUstate SetFMUstate FreeFMUstate "
    "SerializedFMUstateSize SerializeFMUstate DeSerializeFMUstate GetDirectionalDerivative "
    # model exchange
    "EnterEventMode NewDiscreteStates EnterContinuousTimeMode CompletedIntegratorStep SetTime "
    "SetContinuousStates GetDerivatives GetEventIndicators GetContinuousStates "
    "GetNominalsOfContinuousStates "
    # co-simulation
    "SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep GetStatus GetRealStatus "
    "GetIntegerStatus GetBooleanStatus GetStringStatus").split()
# None: NLopt, urdfdom, console_bridge and TinyXML are linked in (cmake/); test_fmu_binaries.py
# checks that the binary needs only glibc.
SHIPPED_LIBRARIES = ()
FORBIDDEN_SYSTEM_LIBRARIES = re.compile(r"sundials|nlopt|urdf|tinyxml|console_bridge|daqp", re.I)


# --------------------------------------------------------------------------------------------
# Fixtures


# fmu_file and runner (the built FMU and C++ runner): conftest.py


@pytest.fixture(scope="module")
def initial(unzipdir, md):
    """The calculated parameters after initialization (standing pose, shoulder height)."""
    return H.initial_values(unzipdir, md, {"domain.radius": RADIUS})


@pytest.fixture(scope="module")
def fmu_runs(fmu_file, unzipdir, md, initial):
    """Scenario runs through fmpy.simulate_fmu, each made once: (result, log, targets, slave).

    With the constraint: simulate_fmu on the .fmu file, as a user calls it (slave None).
    Without: simulate_fmu on an instance of ours (fmu_instance=, terminate=False), kept
    afterwards so that the test can ask it about the failed step (slave)."""
    cache, slaves = {}, []

    def get(scenario, constraint=True, stop_time=SCENARIO_DURATION):
        key = (scenario, constraint, stop_time)
        if key not in cache:
            targets = H.scenario_targets(scenario, initial)
            start_values = {"domain.radius": RADIUS}
            if constraint:
                log = H.LogCapture()
                result = H.simulate(fmu_file, md, targets, stop_time, OUTPUT_INTERVAL,
                                    start_values, log=log)
                cache[key] = (result, log, targets, None)
            else:
                start_values["constraint.enabled"] = False
                slave = H.Slave(unzipdir, md, name=f"{scenario}_unconstrained").instantiate()
                slaves.append(slave)
                result = fmpy.simulate_fmu(
                    str(unzipdir), model_description=md, fmu_instance=slave.fmu, terminate=False,
                    start_time=0.0, stop_time=stop_time, output_interval=OUTPUT_INTERVAL,
                    input=H.input_signal(targets), start_values=start_values)
                cache[key] = (result, slave.log, targets, slave)
        return cache[key]

    yield get
    for slave in slaves:
        slave.free()


@pytest.fixture(scope="module")
def cpp_runs(runner, tmp_path_factory):
    directory = tmp_path_factory.mktemp("vh_run_scenario")
    cache = {}

    def get(scenario, duration=SCENARIO_DURATION):
        key = (scenario, duration)
        if key not in cache:
            out = directory / f"{scenario}_{duration:g}.csv"
            done = H.run_cpp_scenario(runner, scenario, duration, out)
            assert done.returncode == 0, f"vh_run_scenario {scenario}: {done.stderr}"
            cache[key] = H.read_csv(out)
        return cache[key]

    return get


@pytest.fixture
def slave(unzipdir, md):
    """A fresh instance with its log captured; freed afterwards."""
    s = H.Slave(unzipdir, md, name="under_test").instantiate()
    yield s
    s.free()


def com_distance(result, targets):
    return np.sqrt(sum((result[f"com.{a}"] - targets[f"target.com.{a}"]) ** 2 for a in "xyz"))


# --------------------------------------------------------------------------------------------
# 1. Validation and the model description

INPUTS = [f"target.{t}.{a}" for t in ("com", "lhand", "rhand") for a in "xyz"]
PARAMETERS = ["com.kp", "com.kd", "hand.kp", "hand.kd", "hand.kp_rot", "hand.kd_rot", "weight.com",
              "weight.hand", "weight.contact", "weight.gravity", "domain.radius", "contact.mu",
              "contact.margin", "contact.stiffness", "contact.damping", "control.period",
              "solver.rtol", "solver.atol", "qp.solver", "model.urdf"]
OUTPUTS = (
    [f"com.{a}" for a in ("x", "y", "z", "vx", "vy", "vz")]
    + ["energy.kinetic", "energy.U_com", "energy.U_hands", "energy.U_hands_constrained",
       "energy.theta1", "energy.bound", "energy.balance_error", "constraint.alpha",
       "constraint.active"]
    + [f"target.{h}_constrained.{a}" for h in ("lhand", "rhand") for a in "xyz"]
    + ["force.lhand.norm", "force.rhand.norm", "force.com.norm"]
    + [f"tau[{i}]" for i in range(1, 40)] + [f"q[{i}]" for i in range(1, 47)]
    + [f"v[{i}]" for i in range(1, 46)] + [f"contact.fn[{i}]" for i in range(1, 9)]
    + ["contact.slip_max", "status.fallen", "status.com_in_domain", "qp.status"])
CALCULATED = (["model.shoulder_height"]
              + [f"initial.{p}.{a}" for p in ("com", "lhand", "rhand") for a in "xyz"])
TYPES = {"constraint.enabled": "Boolean", "model.urdf": "String", "constraint.active": "Boolean",
         "status.fallen": "Boolean", "status.com_in_domain": "Boolean", "qp.solver": "Integer"}


def test_fmpy_validation_finds_no_problem(fmu_file):
    assert validate_fmu(str(fmu_file)) == []


def test_interface_variables_and_causalities(md):
    variables = H.variables_by_name(md)
    expected = ([(n, "input") for n in INPUTS + ["constraint.enabled"]]
                + [(n, "parameter") for n in PARAMETERS] + [(n, "output") for n in OUTPUTS]
                + [(n, "calculatedParameter") for n in CALCULATED])
    missing = [n for n, _ in expected if n not in variables]
    assert not missing, f"variables of DESIGN.md's Interface missing: {missing}"
    wrong = [(n, c, variables[n].causality) for n, c in expected if variables[n].causality != c]
    assert not wrong, f"wrong causality (name, expected, got): {wrong}"
    types = [(n, t, variables[n].type) for n, t in TYPES.items() if variables[n].type != t]
    assert not types, f"wrong type (name, expected, got): {types}"
    for n in INPUTS + OUTPUTS:
        if n not in TYPES and n != "qp.status":
            assert variables[n].type == "Real", n
    assert variables["constraint.enabled"].start in ("true", True)
    assert variables["control.period"].variability == "fixed"
    assert float(variables["control.period"].start) == 0.01
    assert variables["model.urdf"].start in ("", None)
    solver = variables["qp.solver"]
    assert (solver.variability, int(solver.start), int(solver.min), int(solver.max)) \
        == ("fixed", 1, 1, 2)
    assert "1 = dual active set (DAQP" in solver.description and "2 = SQP" in solver.description
    names = [v.name for v in md.modelVariables]
    assert len(names) == len(set(names)), "duplicate variable names"
    assert sorted(v.valueReference for v in md.modelVariables) == list(range(len(names)))
    experiment = md.defaultExperiment
    assert (float(experiment.startTime), float(experiment.stopTime), float(experiment.stepSize)) \
        == (0.0, 10.0, 0.01)
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.modelExchange is None


def test_model_structure_lists_exactly_the_outputs_and_initial_unknowns(md):
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    listed = [u.variable.name for u in md.outputs]
    assert listed == outputs, "ModelStructure/Outputs is not the list of outputs in order"
    calculated = [v.name for v in md.modelVariables
                  if v.causality in ("output", "calculatedParameter")]
    initial_unknowns = [u.variable.name for u in md.initialUnknowns]
    assert sorted(initial_unknowns) == sorted(calculated)
    assert len(initial_unknowns) == len(set(initial_unknowns))


def test_target_start_values_are_the_standing_pose(md, initial):
    """Without inputs connected the VH stands still: the inputs' start values are the standing
    pose the calculated parameters report (bit for bit)."""
    variables = H.variables_by_name(md)
    for task in ("com", "lhand", "rhand"):
        for axis in "xyz":
            start = float(variables[f"target.{task}.{axis}"].start)
            assert start == initial[f"initial.{task}.{axis}"], f"target.{task}.{axis}"
    assert initial["model.shoulder_height"] > initial["initial.lhand.z"]
    assert abs(initial["model.mass"] - 70.0) < 1e-9


# --------------------------------------------------------------------------------------------
# 2. The paper's scenarios through fmpy.simulate_fmu


@pytest.mark.parametrize("scenario", H.SCENARIOS)
def test_scenario_with_constraint_keeps_balance(scenario, fmu_runs):
    result, log, targets, _ = fmu_runs(scenario)
    n = int(round(SCENARIO_DURATION / OUTPUT_INTERVAL)) + 1
    assert len(result) == n and result["time"][-1] == pytest.approx(SCENARIO_DURATION), \
        f"the run stopped at t = {result['time'][-1]}: {log.dump()}"
    assert not log.texts(min_status=H.FMI2_WARNING), log.dump()
    distance = com_distance(result, targets)
    worst = int(np.argmax(distance))
    print(f"\n{scenario}: max |com - target.com| = {distance[worst]:.6f} m at t = "
          f"{result['time'][worst]:.2f} s, min contact.fn = "
          f"{min(result[f'contact.fn[{i}]'].min() for i in range(1, 9)):.3f} N, slip_max = "
          f"{result['contact.slip_max'].max():.3e} m")
    assert np.all(distance <= RADIUS), \
        f"CoM out of the sphere: {distance[worst]} m at t = {result['time'][worst]}"
    np.testing.assert_allclose(result["com.distance"], distance, rtol=0, atol=1e-12)
    assert np.all(result["status.com_in_domain"])
    assert not np.any(result["status.fallen"])
    for i in range(1, 9):
        fn = result[f"contact.fn[{i}]"]
        assert np.all(fn > 0.0), \
            f"contact.fn[{i}] reaches {fn.min()} at t = {result['time'][np.argmin(fn)]}"
    assert result["contact.slip_max"].max() < SLIP_LIMIT
    assert np.all(result["qp.status"] != 2), "a QP failed (fallback)"


@pytest.mark.parametrize("scenario", ["front", "right"])
def test_unconstrained_falls_land_and_come_to_rest(scenario, fmu_runs):
    """The unconstrained S1 and S2: the CoM leaves the sphere, the VH falls, lands on its body
    and comes to rest; the run goes its full 10 s (no Discard). A fall is a fall (status.fallen
    with its time), no contact point sinks 2 cm, and the controller, relaxed after the fall,
    says so (qp.status 3). The constrained run's hand force is far below this one's."""
    free, log, targets, slave = fmu_runs(scenario, constraint=False)
    held, _, _, _ = fmu_runs(scenario)
    assert free["time"][-1] == pytest.approx(SCENARIO_DURATION, abs=1e-9), log.dump()
    assert not [m for st, _, m in log.messages if st == H.FMI2_DISCARD], log.dump()
    fallen = free["status.fallen"].astype(bool)
    fall_time = free["status.fall_time"][-1]
    print(f"\nunconstrained {scenario}: fallen at t = {fall_time:.2f} s (declared at "
          f"{free['time'][np.argmax(fallen)]:.2f} s), at rest with "
          f"{free['energy.kinetic'][-1]:.3g} J, deepest contact "
          f"{1e3 * free['contact.depth_max'].max():.1f} mm, body load at the end "
          f"{free['contact.body.fn_total'][-1]:.0f} N on {free['contact.body.count'][-1]} spheres")
    assert fallen[-1] and 0.1 <= fall_time <= 3.0
    assert np.all(free["status.fall_time"][~fallen] == -1.0)
    assert free["energy.kinetic"][-1] < 1.0  # at rest
    assert free["contact.depth_max"].max() < 0.02
    # (The energy bookkeeping through the fall: at rtol 1e-6 in controller_test.cpp's
    # UnconstrainedScenario; at this default rtol 1e-4 it is printed.)
    print(f"largest energy balance error {np.abs(free['energy.balance_error']).max():.3f} J")
    assert free["contact.body.count"][-1] > 0 and free["contact.body.fn_total"][-1] > 100.0
    assert free["com.z"][-1] < 0.4  # lying
    assert np.all(free["qp.status"][free["time"] > free["time"][np.argmax(fallen)] + 1e-9] == 3)
    assert np.all(np.isfinite([free[f"tau[{k}]"] for k in range(1, 40)]))
    distance = com_distance(free, targets)
    assert distance.max() > RADIUS
    for hand in ("lhand", "rhand"):
        name = f"force.{hand}.norm"
        before_fall = free["time"] < fall_time
        ratio = held[name].mean() / free[name][before_fall].mean()
        print(f"{name}: mean {held[name].mean():.3f} N (constrained), "
              f"{free[name][before_fall].mean():.3f} N (unconstrained, before the fall): "
              f"ratio {ratio:.4f}")
        assert ratio <= FORCE_RATIO_LIMIT
    slave.fmu.terminate()


def test_the_tolerance_is_the_users(fmu_file, md, initial):
    """fmi2SetupExperiment's tolerance replaces solver.rtol (the same run, bit for bit), and a
    tighter one is closer to a run at 1e-10; the default keeps the CoM within 1e-4 m of it."""
    import fmpy

    targets = H.scenario_targets("front", initial)
    stop = 2.0

    def run(tolerance=None, **parameters):
        return fmpy.simulate_fmu(str(fmu_file), model_description=md, stop_time=stop,
                                 output_interval=OUTPUT_INTERVAL, relative_tolerance=tolerance,
                                 input=H.input_signal(targets), output=["com.x", "com.y", "com.z"],
                                 start_values={"domain.radius": RADIUS, **parameters})

    def error(result):
        return max(np.abs(result[c] - reference[c]).max() for c in ("com.x", "com.y", "com.z"))

    reference = run(**{"solver.rtol": 1e-10, "solver.atol": 1e-12})
    default, tight = run(), run(1e-7)
    by_parameter = run(**{"solver.rtol": 1e-7})
    for c in ("com.x", "com.y", "com.z"):
        np.testing.assert_array_equal(tight[c], by_parameter[c])
    print(f"\nS1, {stop:g} s: CoM error against rtol 1e-10: default {error(default):.2e} m, "
          f"tolerance 1e-7 {error(tight):.2e} m")
    assert error(default) < 1e-4
    assert error(tight) < 0.5 * error(default)  # measured 0.3 (the closed loop amplifies)


def test_half_a_metre_to_the_right_without_the_constraint_is_no_fall(fmu_file, md, initial):
    """Once a false fall: the VH stepped on its toes and both feet left the ground for a moment,
    and status.fallen latched for good. It stands: no fall, and the controller never relaxed."""
    targets = H.scenario_targets("right", initial, distance=0.5)
    result = H.simulate(fmu_file, md, targets, SCENARIO_DURATION, OUTPUT_INTERVAL,
                        {"domain.radius": RADIUS, "constraint.enabled": False})
    assert not np.any(result["status.fallen"])
    assert np.all(result["status.fall_time"] == -1.0)
    assert np.all(result["qp.status"] != 3)
    assert result["com.z"].min() > 0.9
    soles = np.array([result[f"contact.fn[{k}]"] for k in range(1, 9)])
    assert np.all(soles[:, -1] > 0.0)  # every corner carries load at the end


def test_failed_integration_is_discarded_and_keeps_its_results(unzipdir, md, initial):
    """The unconstrained S1's landing needs more CVODE steps in a period than the fewest
    solver.max_steps allows: fmi2Discard with fmi2Terminated = true (FMI 2.0 section 4.2.3), the
    last successful time, the outputs there, and no further step."""
    slave = H.Slave(unzipdir, md, name="discard").instantiate()
    try:
        inputs = dict(H.scenario_targets("front", initial), **{"constraint.enabled": False})
        slave.initialize({"solver.max_steps": 200}, inputs)
        t = 0.0
        with pytest.raises(FMICallException) as discarded:
            while t < 5.0:
                slave.fmu.doStep(t, 0.1)
                t += 0.1
        assert discarded.value.status == H.FMI2_DISCARD, slave.log.dump()
        assert any("integration failed" in m for st, _, m in slave.log.messages
                   if st == H.FMI2_DISCARD), slave.log.dump()
        assert slave.fmu.getStatus(0) == H.FMI2_DISCARD  # fmi2DoStepStatus
        assert slave.fmu.getBooleanStatus(fmi2Terminated) is True
        t_end = slave.fmu.getRealStatus(fmi2LastSuccessfulTime)
        assert t <= t_end < t + 0.1
        assert any("solver.max_steps = 200" in m for m in slave.log.texts()), slave.log.dump()
        assert np.isfinite(slave.get_real("com.z"))
        messages = refused(slave, lambda: slave.fmu.doStep(t_end, OUTPUT_INTERVAL))
        assert any("illegal call" in m for m in messages), messages
        slave.fmu.terminate()
    finally:
        slave.free()


@pytest.mark.parametrize("scenario", H.SCENARIOS)
def test_same_numbers_as_the_cpp_runner(scenario, fmu_runs, cpp_runs):
    result, _, targets, _ = fmu_runs(scenario)
    cpp = cpp_runs(scenario)
    assert len(cpp["time"]) == len(result)
    np.testing.assert_allclose(result["time"], cpp["time"], rtol=0, atol=1e-9)
    for task in "xyz":  # the runner's targets are the ones computed here
        assert np.all(cpp[f"target.com.{task}"] == float(f"{targets[f'target.com.{task}']:.10g}"))
    com = np.sqrt(sum((result[f"com.{a}"] - cpp[f"com.{a}"]) ** 2 for a in "xyz"))
    report = [f"\n{scenario}: FMU vs vh_run_scenario (CSV with 10 significant digits): "
              f"max |com| diff {com.max():.3e} m at t = {result['time'][np.argmax(com)]:.2f} s"]
    failures = []
    if com.max() > COM_TOLERANCE_CPP:
        failures.append(f"CoM differs by {com.max():.3e} m at t = {result['time'][np.argmax(com)]}")
    for name in FORCE_COLUMNS + ["constraint.alpha", "energy.kinetic"]:
        a, b = result[name], cpp[name]
        rel = np.abs(a - b) / np.maximum(np.abs(b), 1e-300)
        k = int(np.argmax(rel))
        report.append(f"  {name}: max rel diff {rel[k]:.3e} at t = {result['time'][k]:.2f} s "
                      f"({a[k]:.10g} vs {b[k]:.10g}), max abs diff {np.abs(a - b).max():.3e}")
        if name in FORCE_COLUMNS and rel[k] > FORCE_RTOL_CPP:
            failures.append(f"{name}: relative difference {rel[k]:.3e} at "
                            f"t = {result['time'][k]:.2f} s "
                            f"(FMU {a[k]:.10g}, runner {b[k]:.10g})")
    # Where the two first differ in the CSV's 10 digits (com.y left out: it is ~1e-17 m, and at
    # t = 0 the runner prints the controller's CoM, computed in another order).
    texts = ["com.x", "com.z"] + FORCE_COLUMNS + ["constraint.alpha"]
    first = next((result["time"][k] for k in range(len(result))
                  if any(f"{result[n][k]:.10g}" != f"{cpp[n][k]:.10g}" for n in texts)), None)
    report.append(f"  first instant where com.x, com.z, forces or alpha differ in 10 digits: "
                  f"{first}")
    print("\n".join(report))
    assert not failures, "\n".join(failures)


# --------------------------------------------------------------------------------------------
# 3. The communication step does not change the trajectory


def test_communication_step_does_not_change_the_trajectory(fmu_file, md, initial):
    targets = H.scenario_targets("front", initial)
    runs = {}
    for step in (0.001, 0.01, 0.025, 0.1):
        result = H.simulate(fmu_file, md, targets, 2.0, step, {"domain.radius": RADIUS},
                            output=["com.x", "com.y", "com.z"])
        index = {int(round(t * 1000)): k for k, t in enumerate(result["time"])}
        rows = [index[ms] for ms in range(0, 2001, 100)]
        runs[step] = np.array([[result[f"com.{a}"][k] for a in "xyz"] for k in rows])
    reference = runs[0.01]
    report, worst = [], 0.0
    for step, com in runs.items():
        diff = np.abs(com - reference).max()
        worst = max(worst, diff)
        report.append(f"step {step * 1000:g} ms: max |com - com(10 ms)| = {diff:.3e} m"
                      f"{' (bit-identical)' if np.array_equal(com, reference) else ''}")
    print("\n" + "\n".join(report))
    assert worst <= SWEEP_TOLERANCE, "\n".join(report)


# --------------------------------------------------------------------------------------------
# 4. FMU states


def scenario_slave(unzipdir, md, initial, name, scenario="front", distance=None, qp_solver=1):
    s = H.Slave(unzipdir, md, name=name).instantiate()
    s.initialize({"domain.radius": RADIUS, "qp.solver": qp_solver},
                 H.scenario_targets(scenario, initial, distance))
    return s


@pytest.mark.parametrize("qp_solver", [1, 2])
def test_fmu_state_get_set_serialize_and_reset(unzipdir, md, initial, qp_solver):
    """With each QP engine (qp.solver)."""
    a = scenario_slave(unzipdir, md, initial, "a", qp_solver=qp_solver)
    b = scenario_slave(unzipdir, md, initial, "b", qp_solver=qp_solver)
    try:
        h = 0.01
        first = a.run(0.0, 1.0, h)
        state = a.fmu.getFMUstate()
        second = a.run(1.0, 2.0, h)
        a.fmu.setFMUstate(state)
        again = a.run(1.0, 2.0, h)
        assert again == second, "get state at 1 s, run to 2 s, set state, run again"

        blob = a.fmu.serializeFMUstate(state)
        a.fmu.freeFMUstate(state)
        copied = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(copied)
        b.fmu.freeFMUstate(copied)
        assert b.run(1.0, 2.0, h) == second, "serialized state in a fresh instance"

        a.fmu.reset()
        a.initialize({"domain.radius": RADIUS, "qp.solver": qp_solver},
                     H.scenario_targets("front", initial))
        assert a.run(0.0, 2.0, h) == first + second, "fmi2Reset, then the same run from scratch"
        assert not a.log.texts(min_status=H.FMI2_WARNING), a.log.dump()
        assert not b.log.texts(min_status=H.FMI2_WARNING), b.log.dump()
    finally:
        a.free()
        b.free()


def differing_outputs(slave, expected, got):
    names = ([v.name for v in H.output_variables(slave.md, ("Real",))]
             + [v.name for v in H.output_variables(slave.md, ("Integer",))]
             + [v.name for v in H.output_variables(slave.md, ("Boolean",))])
    return [n for n, x, y in zip(names, expected, got) if x != y]


def test_outputs_right_after_set_fmu_state(unzipdir, md, initial):
    """FMI 2.0: after fmi2SetFMUstate the instance is in that state, its outputs included. A
    state taken at a control instant (t = 1 s), set after running on to 2 s, in the same instance
    and deserialized into a fresh one (still at t = 0)."""
    a = scenario_slave(unzipdir, md, initial, "a")
    b = scenario_slave(unzipdir, md, initial, "b")
    try:
        a.run(0.0, 1.0, 0.01, record=False)
        expected = a.outputs()
        state = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(state)
        a.run(1.0, 2.0, 0.01, record=False)
        a.fmu.setFMUstate(state)
        stale_same = differing_outputs(a, expected, a.outputs())
        a.fmu.setFMUstate(state)
        stale_twice = differing_outputs(a, expected, a.outputs())
        copied = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(copied)
        stale_fresh = differing_outputs(b, expected, b.outputs())
        a.fmu.freeFMUstate(state)
        b.fmu.freeFMUstate(copied)
    finally:
        a.free()
        b.free()
    assert not (stale_same or stale_twice or stale_fresh), (
        f"outputs that are not those of the state right after fmi2SetFMUstate:\n"
        f"  same instance: {stale_same}\n  same instance, set a second time: {stale_twice}\n"
        f"  fresh instance: {stale_fresh}")


@pytest.mark.parametrize("qp_solver", [1, 2])
def test_fmu_state_taken_mid_period(unzipdir, md, initial, qp_solver):
    """Communication step 4 ms: t = 1.004 s is 0.4 of the way through a control period. The
    state goes into an instance with the other qp.solver: it brings its own."""
    a = scenario_slave(unzipdir, md, initial, "a", qp_solver=qp_solver)
    b = scenario_slave(unzipdir, md, initial, "b", qp_solver=3 - qp_solver)
    try:
        h = 0.004
        a.run(0.0, 1.004, h, record=False)
        state = a.fmu.getFMUstate()
        before = a.outputs()
        after = a.run(1.004, 1.5, h)
        a.fmu.setFMUstate(state)
        assert a.outputs() == before
        assert a.run(1.004, 1.5, h) == after, "state mid-period, same instance"
        blob = a.fmu.serializeFMUstate(state)
        copied = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(copied)
        assert b.run(1.004, 1.5, h) == after, "state mid-period, serialized into another instance"
        a.fmu.freeFMUstate(state)
        b.fmu.freeFMUstate(copied)
    finally:
        a.free()
        b.free()


# --------------------------------------------------------------------------------------------
# 5. Instances in parallel threads


def test_four_instances_in_four_threads_match_serial_runs(unzipdir, md, initial):
    distances = (2.0, 1.0, 0.6, 0.4)  # S1 with the hand targets at these distances

    def run(slave, distance):
        slave.instantiate()
        slave.initialize({"domain.radius": RADIUS}, H.scenario_targets("front", initial, distance))
        rows = slave.run(0.0, 1.0, 0.01)
        slave.fmu.terminate()
        return rows

    serial = []
    for i, d in enumerate(distances):
        s = H.Slave(unzipdir, md, name=f"serial{i}")
        try:
            serial.append(run(s, d))
        finally:
            s.free()
    assert len({r[-1] for r in serial}) == len(distances), "the targets change the runs"

    # fmpy's FMU2Slave constructor changes the working directory while it loads the library:
    # build the objects here, instantiate and run in the threads.
    slaves = [H.Slave(unzipdir, md, name=f"thread{i}") for i in range(len(distances))]
    results, errors = [None] * len(distances), []
    barrier = threading.Barrier(len(distances))

    def work(i):
        try:
            barrier.wait()
            results[i] = run(slaves[i], distances[i])
        except Exception as e:  # reported below
            errors.append((i, repr(e)))

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(distances))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in slaves:
        s.free()
    assert not errors, errors
    for i in range(len(distances)):
        assert results[i] == serial[i], f"thread {i} (distance {distances[i]} m) differs"


# --------------------------------------------------------------------------------------------
# 6. Bad values and calls out of sequence

NUMBER = r"[-+]?(?:nan|inf|\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)"


def refused(slave, call, status=H.FMI2_ERROR):
    """Runs call(), which must raise FMICallException with `status`; returns the messages the FMU
    logged meanwhile at that status or above."""
    mark = len(slave.log.messages)
    with pytest.raises(FMICallException) as info:
        call()
    assert info.value.status == status, f"{info.value}; log: {slave.log.dump(mark)}"
    messages = slave.log.texts(mark, min_status=status)
    assert messages, f"{info.value} without a logged message"
    return messages


def names_value(messages, name, value):
    """Some message names the variable and shows `name = value` (value as a number)."""
    pattern = re.compile(re.escape(name) + r"'?\s*=\s*'?(" + NUMBER + ")", re.I)
    for m in messages:
        for found in pattern.findall(m):
            x = float(found)
            if x == value or (math.isnan(x) and math.isnan(value)):
                return True
    return False


def step_works(slave, t=0.0, h=0.01):
    slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    assert math.isfinite(slave.get_real("com.z"))


BAD_PARAMETERS = [("hand.kp", -1.0), ("domain.radius", 0.0), ("contact.mu", 0.0),
                  ("control.period", 0.0), ("control.period", -0.01), ("control.period", 2.0),
                  ("weight.hand", 0.0), ("solver.rtol", 0.0), ("hand.kp", math.nan),
                  ("com.kp", math.inf)]
BAD_INPUTS = [("target.lhand.x", math.nan), ("target.com.z", math.inf),
              ("target.rhand.y", -math.inf)]


@pytest.mark.parametrize("name,value", BAD_PARAMETERS + BAD_INPUTS)
def test_bad_value_before_initialization_is_refused(slave, name, value):
    old = float(slave.vars[name].start)
    messages = refused(slave, lambda: slave.fmu.setReal([slave.vr(name)], [value]))
    assert names_value(messages, name, value), messages
    slave.initialize()  # still answers, and initializes with the old value
    assert slave.get_real(name) == old
    step_works(slave)


@pytest.mark.parametrize("name,value", [(n, v) for n, v in BAD_PARAMETERS
                                        if n not in ("control.period", "contact.mu", "solver.rtol")]
                         + BAD_INPUTS)
def test_bad_value_after_initialization_is_refused(slave, initial, name, value):
    slave.initialize(inputs=H.scenario_targets("front", initial))
    step_works(slave)
    old = slave.get_real(name)
    messages = refused(slave, lambda: slave.fmu.setReal([slave.vr(name)], [value]))
    assert names_value(messages, name, value), messages
    assert slave.get_real(name) == old
    step_works(slave, 0.01)


def test_refused_call_changes_nothing_even_with_good_values_in_it(slave):
    """setReal of [hand.kp = 300, domain.radius = 0]: refused as a whole."""
    refused(slave, lambda: slave.fmu.setReal([slave.vr("hand.kp"), slave.vr("domain.radius")],
                                             [300.0, 0.0]))
    slave.initialize()
    assert slave.get_real("hand.kp") == float(slave.vars["hand.kp"].start)


def test_unknown_value_reference_is_refused(slave):
    slave.initialize()
    messages = refused(slave, lambda: slave.fmu.getReal([99999]))
    assert any("99999" in m for m in messages), messages
    messages = refused(slave, lambda: slave.fmu.setReal([99999], [1.5]))
    assert any("99999" in m and "1.5" in m for m in messages), messages
    step_works(slave)


@pytest.mark.parametrize("name,value", [("control.period", 0.02), ("contact.mu", 0.8),
                                        ("solver.rtol", 1e-7)])
def test_fixed_parameter_after_initialization_is_refused(slave, name, value):
    """A valid value, but a fixed parameter after fmi2ExitInitializationMode. The message names
    the variable, the value, and says why."""
    slave.initialize()
    old = slave.get_real(name)
    messages = refused(slave, lambda: slave.fmu.setReal([slave.vr(name)], [value]))
    assert any(f"'{name}' = {value!r}" in m and "fixed" in m for m in messages), messages
    assert slave.get_real(name) == old
    step_works(slave)


def test_model_urdf_after_initialization_is_refused(slave, repo):
    slave.initialize()
    vr = slave.vr("model.urdf")
    urdf = str(repo / "model" / "urdf" / "virtual_human.urdf")
    messages = refused(slave, lambda: slave.fmu.setString([vr], [urdf]))
    assert any("model.urdf" in m and urdf in m and "fixed" in m for m in messages), messages
    assert slave.fmu.getString([vr]) == [b""]
    step_works(slave)


@pytest.mark.parametrize("value", [0, 3, -1])
def test_qp_solver_out_of_its_range_is_refused(slave, value):
    messages = refused(slave, lambda: slave.fmu.setInteger([slave.vr("qp.solver")], [value]))
    assert any(f"'qp.solver' = {value} is out of its range [1, 2]" in m for m in messages), messages
    slave.initialize()
    assert slave.fmu.getInteger([slave.vr("qp.solver")]) == [1]
    step_works(slave)


def test_qp_solver_after_initialization_is_refused(slave):
    slave.initialize({"qp.solver": 2})
    messages = refused(slave, lambda: slave.fmu.setInteger([slave.vr("qp.solver")], [1]))
    assert any("'qp.solver' = 1" in m and "fixed" in m for m in messages), messages
    assert slave.fmu.getInteger([slave.vr("qp.solver")]) == [2]
    step_works(slave)


def test_both_qp_engines_steer_the_vh_alike(unzipdir, md, initial):
    """S1 for 1 s with each qp.solver: the same trajectory to ~1e-8 (the QP solutions agree to
    ~1e-16 relative; the closed loop carries the difference along)."""
    rows = {}
    for qp_solver in (1, 2):
        s = scenario_slave(unzipdir, md, initial, f"engine{qp_solver}", qp_solver=qp_solver)
        try:
            rows[qp_solver] = np.array(s.run(0.0, 1.0, 0.01), dtype=float)
            assert not s.log.texts(min_status=H.FMI2_WARNING), s.log.dump()
        finally:
            s.free()
    difference = np.abs(rows[1] - rows[2]) / (1.0 + np.abs(rows[2]))
    print(f"largest relative difference of an output between the engines: {difference.max():.2e}")
    assert difference.max() < 1e-6


def test_tunable_parameter_after_initialization_is_accepted(slave, initial):
    slave.initialize(inputs=H.scenario_targets("front", initial))
    step_works(slave)
    mark = len(slave.log.messages)
    slave.fmu.setReal([slave.vr("hand.kp")], [300.0])
    assert slave.get_real("hand.kp") == 300.0
    step_works(slave, 0.01)
    assert not slave.log.texts(mark, min_status=H.FMI2_WARNING)


def test_missing_urdf_file_is_refused(slave, tmp_path):
    vr = slave.vr("model.urdf")
    missing = str(tmp_path / "no_such_body.urdf")
    messages = refused(slave, lambda: slave.fmu.setString([vr], [missing]))
    assert any("model.urdf" in m and missing in m for m in messages), messages
    slave.initialize()
    assert slave.fmu.getString([vr]) == [b""]
    step_works(slave)


def illegal(slave, call, function):
    messages = refused(slave, call)
    assert any("illegal call" in m and function in m for m in messages), messages


def test_do_step_before_initialization_is_illegal(slave):
    illegal(slave, lambda: slave.fmu.doStep(0.0, 0.01), "fmi2DoStep")
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    illegal(slave, lambda: slave.fmu.doStep(0.0, 0.01), "fmi2DoStep")
    assert math.isfinite(slave.get_real("com.z"))  # allowed in initialization mode
    slave.fmu.exitInitializationMode()
    step_works(slave)


def test_exit_initialization_twice_is_illegal(slave):
    slave.initialize()
    illegal(slave, slave.fmu.exitInitializationMode, "fmi2ExitInitializationMode")
    illegal(slave, slave.fmu.enterInitializationMode, "fmi2EnterInitializationMode")
    step_works(slave)


def test_setup_experiment_after_initialization_is_illegal(slave):
    slave.initialize()
    illegal(slave, lambda: slave.fmu.setupExperiment(startTime=0.0), "fmi2SetupExperiment")
    step_works(slave)


def test_do_step_after_terminate_is_illegal(slave):
    slave.initialize()
    step_works(slave)
    slave.fmu.terminate()
    illegal(slave, lambda: slave.fmu.doStep(0.01, 0.01), "fmi2DoStep")
    illegal(slave, lambda: slave.fmu.setReal([slave.vr("target.lhand.x")], [1.0]), "fmi2SetReal")
    assert math.isfinite(slave.get_real("com.z"))  # getReal is allowed after fmi2Terminate
    slave.fmu.reset()  # and the instance can start again
    slave.initialize()
    step_works(slave)


def test_do_step_at_the_wrong_time_is_refused(slave):
    slave.initialize()
    messages = refused(slave, lambda: slave.fmu.doStep(0.5, 0.01))
    assert any("0.5" in m for m in messages), messages
    messages = refused(slave, lambda: slave.fmu.doStep(0.0, -0.01))
    assert any("-0.01" in m for m in messages), messages
    step_works(slave)


def test_model_exchange_and_wrong_guid_instantiation_return_null(unzipdir, md):
    s = H.Slave(unzipdir, md, name="me")
    try:
        callbacks = s.log.callbacks()
        uri = (Path(unzipdir) / "resources").as_uri().encode()
        component = s.fmu.fmi2Instantiate(b"me", fmi2ModelExchange, md.guid.encode(), uri,
                                          byref(callbacks), 0, 0)
        assert component is None
        assert any("co-simulation" in m.lower() for m in s.log.texts(min_status=H.FMI2_ERROR)), \
            s.log.dump()
        s.log.clear()
        component = s.fmu.fmi2Instantiate(b"me", fmi2CoSimulation, b"{not-the-guid}", uri,
                                          byref(callbacks), 0, 0)
        assert component is None
        assert any("not-the-guid" in m for m in s.log.texts(min_status=H.FMI2_ERROR)), s.log.dump()
        component = s.fmu.fmi2Instantiate(b"me", fmi2CoSimulation, md.guid.encode(), uri,
                                          byref(callbacks), 0, 0)
        assert component is not None
        s.fmu.fmi2FreeInstance(component)
    finally:
        s.fmu.freeLibrary()


# --------------------------------------------------------------------------------------------
# 7. The packed binary


def test_packed_binary_resolves_its_libraries(unzipdir):
    binaries = (Path(unzipdir) / "binaries" / "linux64").resolve()
    library = binaries / "VirtualHuman.so"
    env = dict(os.environ, LD_LIBRARY_PATH="")
    ldd = subprocess.run(["ldd", str(library)], capture_output=True, text=True, env=env, check=True)
    resolved = {}
    for line in ldd.stdout.splitlines():
        line = line.strip()
        assert "not found" not in line, ldd.stdout
        m = re.match(r"(\S+) => (\S+) \(0x[0-9a-f]+\)", line)
        if m:
            resolved[m.group(1)] = Path(m.group(2))
    for name in SHIPPED_LIBRARIES:
        assert name in resolved, f"{name} is not a dependency: {ldd.stdout}"
        assert resolved[name].resolve().parent == binaries, f"{name} => {resolved[name]}"
    dpkg = shutil.which("dpkg")
    for name, path in resolved.items():
        if name in SHIPPED_LIBRARIES:
            continue
        assert not FORBIDDEN_SYSTEM_LIBRARIES.search(name), f"{name} => {path} is not shipped"
        if dpkg is None:
            continue
        packages = None
        # merged /usr: dpkg may know the file under /lib or /usr/lib only
        candidates = {str(path), str(path.resolve()), "/usr" + str(path),
                      str(path).replace("/usr/", "/", 1)}
        for candidate in candidates:
            found = subprocess.run([dpkg, "-S", candidate], capture_output=True, text=True)
            if found.returncode == 0:  # "libc6:amd64: /lib/..." or "a:amd64, b:amd64: /lib/..."
                owners = found.stdout.splitlines()[0].rsplit(": ", 1)[0]
                packages = [p.strip().split(":")[0] for p in owners.split(",")]
                break
        assert packages, f"{name} => {path} belongs to no Debian package"
        print(f"{name} => {path}: {', '.join(packages)}")
        for package in packages:
            assert not package.endswith("-dev"), f"{name} => {path} is from {package}"


def test_only_fmi2_symbols_are_exported_and_all_are_there(unzipdir):
    library = Path(unzipdir) / "binaries" / "linux64" / "VirtualHuman.so"
    readelf = subprocess.run(["readelf", "-W", "--dyn-syms", str(library)], capture_output=True,
                             text=True, check=True)
    symbols = set()
    others = []
    for line in readelf.stdout.splitlines():
        fields = line.split()
        # Num: Value Size Type Bind Vis Ndx Name; defined entries only (UND: imports)
        if len(fields) < 8 or not fields[0].rstrip(":").isdigit() or fields[6] == "UND":
            continue
        kind, bind, visibility, name = fields[3], fields[4], fields[5], fields[7]
        symbols.add(name)
        if not (name.startswith("fmi2") and (kind, bind, visibility) == ("FUNC", "GLOBAL",
                                                                          "DEFAULT")):
            others.append(f"{name} ({kind} {bind} {visibility})")
    assert not others, f"exported besides the fmi2* functions: {sorted(others)}"
    missing = sorted(f"fmi2{f}" for f in FMI2_FUNCTIONS if f"fmi2{f}" not in symbols)
    assert not missing, f"FMI 2.0 functions missing: {missing}"
