"""The lift as a co-simulation: VirtualHuman.fmu and the partner Box.fmu coupled through their
interaction ports, as an SSP (examples/ssp/lift.ssp, written by make_lift_ssp.py) run by the
Python master (examples/vhfmu/cosim_master.py), libcosim and Ecos.

1. The SSD validates against the SSP 1.0 schemas (fmpy's XSDs), its parameter set against
   SystemStructureParameterValues.xsd; every connector unit is defined; OMSimulator's vendor
   annotation is there; the FMUs are inside at their sources.
2. The connections are exactly the 24 hand-motion and 12 grip-wrench names.
3. The master runs body + box 5 s at 1 ms (Jacobi and Gauss-Seidel): the box rises with the
   hands, the body does not fall, one CSV per unit with every output.
4. A box of mass 0, coupled, gives the body's uncoupled run bit for bit.
5. Body port work + box port work -> 0 as the step shrinks (1, 2, 5, 10 ms): the table is
   printed, the order of the coupling error measured.
6. The box's own energy balance closes.
7. libcosim and Ecos run lift.ssp 5 s at 1 ms; their outputs equal the master's Jacobi:
   libcosim's bit for bit; Ecos's bit for bit with the master on Ecos's summed clock (every
   output but those fed through from an exchanged input, which Ecos reads after setting the
   next inputs); reading the body's outputs between setting its inputs and its step changes
   nothing (shown on the body alone).
8. fmpy's simulate_ssp fails on the SSP as the docstring of vhfmu.cosim_engines says.
9. FMU states through the master: a restored system replays bit for bit. FMI 3.0 units give the
   FMI 2.0 units' numbers.
10. make_lift_ssp.py and cosim.py from the command line, on an .ssp and on a directory.

Tests that need the interaction ports skip, naming the missing variables, while an FMU lacks them;
with both FMUs complete they run and must pass.
"""
from __future__ import annotations

import math
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
sys.path.insert(0, str(EXAMPLES))

from vhfmu import cosim_engines, cosim_master, lift, ssd_read, ssd_write  # noqa: E402

DURATION = 5.0
STEPS_MS = (1, 2, 5, 10)
BOX_INTERFACE = lift.HAND_MOTION + lift.HAND_WRENCH + (
    "box.z", "energy.kinetic", "energy.potential", "energy.spring", "energy.dissipated",
    "energy.port_work", "energy.balance_error", "box.mass")


def _missing_box(md) -> list:
    names = {v.name for v in md.modelVariables}
    return [n for n in BOX_INTERFACE if n not in names]


@pytest.fixture(scope="module")
def box_md(box_fmu_file):
    import fmpy

    if box_fmu_file is None:
        pytest.skip("no Box FMU: this checkout has no Box target yet (fmu/box/); set "
                    "VH_BOX_FMU_DIR to a build/fmu holding Box.fmu")
    return fmpy.read_model_description(str(box_fmu_file))


@pytest.fixture(scope="module")
def ports(md, box_md):
    """Skips while either FMU lacks the interaction ports, naming what is missing."""
    for name, missing in (("VirtualHuman.fmu", lift.missing_ports(md)),
                          ("Box.fmu", _missing_box(box_md))):
        if missing:
            pytest.skip(f"{name} lacks {len(missing)} interaction variables the coupling needs "
                        f"({', '.join(missing[:3])}, ...)")


@pytest.fixture(scope="module")
def lift_ssp(fmu_file, box_fmu_file, box_md, tmp_path_factory):
    return lift.make_lift_ssp(fmu_file, box_fmu_file,
                              tmp_path_factory.mktemp("ssp") / "lift.ssp")


@pytest.fixture(scope="module")
def lift_targets(lift_ssp):
    return lift.lift_inputs(lift.parameter_set_targets(ssd_read.read_system(lift_ssp)))


@pytest.fixture(scope="module")
def runs(lift_ssp, lift_targets):
    """run(algorithm, step_ms, box_mass=5, system=None) -> CosimResult, each made once."""
    cache = {}

    def run(algorithm="jacobi", step_ms=1, box_mass=lift.BOX_MASS, system=None,
            output_interval=0.01):
        key = (algorithm, step_ms, box_mass, system, output_interval)
        if key not in cache:
            structure = ssd_read.read_system(lift_ssp)
            if system == "body":
                structure = ssd_read.subsystem(structure, [lift.BODY])
                parameters = {}
            else:
                parameters = {lift.BOX: {"box.mass": box_mass}}
            master = cosim_master.CosimMaster(structure, step_size=step_ms / 1000,
                                              algorithm=algorithm, inputs=lift_targets,
                                              parameters=parameters)
            cache[key] = master.run(DURATION, output_interval)
        return cache[key]

    return run


def _float_columns(a, b, skip=()):
    return [n for n in a.dtype.names[1:] if n in b.dtype.names and n not in skip
            and a.dtype[n] == np.float64]


def _aligned(a, b):
    """Rows of a and b at their common times."""
    common = np.intersect1d(a["time"], b["time"])
    return a[np.searchsorted(a["time"], common)], b[np.searchsorted(b["time"], common)]


# --------------------------------------------------------------------------------------------
# 1, 2. The SSD


def test_ssd_validates_against_the_ssp_schemas(lift_ssp, md, box_md, fmu_file):
    import fmpy.ssp.ssd as fmpy_ssd

    ssd = fmpy_ssd.read_ssd(str(lift_ssp), validate=True)
    assert [e.name for e in ssd.system.elements] == [lift.BODY, lift.BOX]
    with zipfile.ZipFile(lift_ssp) as zf:
        names = set(zf.namelist())
        assert {"SystemStructure.ssd", lift.BODY_SOURCE, lift.BOX_SOURCE} <= names
        root = etree.fromstring(zf.read("SystemStructure.ssd"))
    ns = ssd_write.NS
    # the inline parameter sets, against the SSV schema (SSD's schema takes them laxly)
    schema = etree.XMLSchema(file=str(Path(fmpy_ssd.__file__).parent / "schema"
                                      / "SystemStructureParameterValues.xsd"))
    sets = root.findall(".//ssv:ParameterSet", ns)
    assert len(sets) == 2 and {s.get("name") for s in sets} == {lift.PARAMETER_SET}
    for pset in sets:
        assert schema.validate(etree.ElementTree(pset)), schema.error_log
    # every connector unit has its ssc:Unit
    units = {u.get("name") for u in root.findall("ssd:Units/ssc:Unit", ns)}
    used = {r.get("unit") for r in root.iterfind(".//ssc:Real", ns) if r.get("unit")}
    assert used and used <= units
    # connectors: every input, output and parameter of each FMU, with its FMU kind
    for element, model in ((lift.BODY, md), (lift.BOX, box_md)):
        component = root.find(f"ssd:System/ssd:Elements/ssd:Component[@name='{element}']", ns)
        kinds = {c.get("name"): c.get("kind")
                 for c in component.findall("ssd:Connectors/ssd:Connector", ns)}
        for v in model.modelVariables:
            if v.causality in ("input", "output", "parameter"):
                assert kinds.get(v.name) == v.causality, (element, v.name)
    # OMSimulator's vendor annotation on the root system, with the step
    master = root.find("ssd:System/ssd:Annotations/ssc:Annotation[@type='org.openmodelica']"
                       "/oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", ns)
    assert master is not None and master.get("description") == "oms-ma"
    assert float(master.get("stepSize")) == lift.STEP_SIZE
    experiment = root.find("ssd:DefaultExperiment", ns)
    assert float(experiment.get("startTime")) == 0 and float(experiment.get("stopTime")) == 5
    # the parameter set as the master reads it
    system = ssd_read.read_system(lift_ssp)
    assert system.component(lift.BOX).parameters == {"box.mass": lift.BOX_MASS, **lift.LIFT_GRIP}
    body = system.component(lift.BODY).parameters
    assert {k: body[k] for k in lift.HAND_TARGETS} == lift.initial_hand_targets(fmu_file)
    assert body[lift.HOLD_POSE] is True
    assert body["target.lhand.x"] > 0.3  # the holding pose: the hands in front of the pelvis
    if lift.FEEDFORWARD in {v.name for v in md.modelVariables}:
        assert body[lift.FEEDFORWARD] is True


def test_connections_are_the_ports_by_name(ports, lift_ssp):
    system = ssd_read.read_system(lift_ssp)
    expected = ({(lift.BODY, n, lift.BOX, n) for n in lift.HAND_MOTION}
                | {(lift.BOX, n, lift.BODY, n) for n in lift.HAND_WRENCH})
    assert len(lift.HAND_MOTION) == 24 and len(lift.HAND_WRENCH) == 12
    assert set(system.connections) == expected and len(system.connections) == 36


# --------------------------------------------------------------------------------------------
# 3-6. The master


@pytest.mark.parametrize("algorithm", cosim_master.ALGORITHMS)
def test_master_runs_the_lift(ports, runs, algorithm):
    result = runs(algorithm)
    body, box = result.data[lift.BODY], result.data[lift.BOX]
    assert body["time"][-1] == DURATION and len(body) == int(DURATION / 0.01) + 1
    assert not body["status.fallen"].any()
    rise = box["box.z"][-1] - box["box.z"][0]
    assert abs(rise - lift.LIFT_HEIGHT) < 0.03, rise  # the box follows the hands up
    # the grip carries the box: vertical hand forces sum to about -m g once it is held still
    fz = box["interaction.lhand.force.z"][-1] + box["interaction.rhand.force.z"][-1]
    assert fz == pytest.approx(-lift.BOX_MASS * 9.81, rel=0.02)
    print(f"\n{algorithm}: {result.wall_time:.2f} s wall for {DURATION} s; summary "
          f"{result.summary}")


def test_csvs_hold_every_output(ports, runs, md, box_md, tmp_path):
    result = runs("jacobi")
    paths = {p.stem: p for p in cosim_master.write_results(result, tmp_path)}
    for unit, model in ((lift.BODY, md), (lift.BOX, box_md)):
        header = paths[unit].read_text().splitlines()[0].split(",")
        outputs = [v.name for v in model.modelVariables if v.causality == "output"]
        assert header[0] == "time" and set(outputs) <= set(header), unit


def test_massless_box_gives_the_uncoupled_body(ports, runs):
    coupled = runs("jacobi", box_mass=0.0).data[lift.BODY]
    alone = runs("jacobi", system="body").data[lift.BODY]
    box = runs("jacobi", box_mass=0.0).data[lift.BOX]
    for name in lift.HAND_WRENCH:
        assert not np.any(box[name]), name  # a massless box pulls with exactly 0
    columns = [n for n in alone.dtype.names if n in coupled.dtype.names]
    assert len(columns) > 150
    differing = [n for n in columns if not np.array_equal(alone[n], coupled[n])]
    assert not differing, f"not bit for bit: {differing[:5]}"


def test_port_work_sum_shrinks_with_the_step(ports, runs):
    """Body port work + box port work is the energy the coupling creates (exchanging held
    values): it must shrink as the step does. The box's input jump work (spring energy created
    when a hand input lands off its held-velocity path) is the other part the coupling makes."""
    rows = []
    for algorithm in cosim_master.ALGORITHMS:
        for step_ms in STEPS_MS:
            result = runs(algorithm, step_ms, output_interval=0.01)
            body, box = result.data[lift.BODY], result.data[lift.BOX]
            pb, px = body["energy.port_work"][-1], box["energy.port_work"][-1]
            jump = box["energy.input_jump_work"][-1] if "energy.input_jump_work" in \
                box.dtype.names else 0.0
            peak = np.max(np.abs(body["energy.port_work"] + box["energy.port_work"]))
            rows.append((algorithm, step_ms, pb, px, pb + px, peak, jump))
    print("\nalgorithm     step  body port work  box port work   sum (5 s)   max|sum|   "
          "box jump work")
    for algorithm, step_ms, pb, px, total, peak, jump in rows:
        print(f"{algorithm:12s} {step_ms:3d} ms  {pb:13.6e}  {px:13.6e}  {total:10.3e}  "
              f"{peak:9.3e}  {jump:10.3e}")
    for algorithm in cosim_master.ALGORITHMS:
        peaks = [r[5] for r in rows if r[0] == algorithm]
        assert all(a < b for a, b in zip(peaks, peaks[1:])), (algorithm, peaks)
        order = math.log(peaks[-1] / peaks[0]) / math.log(STEPS_MS[-1] / STEPS_MS[0])
        print(f"{algorithm}: max|sum| ~ h^{order:.2f}")
        assert order > 0.8, order  # at least first order
        work = max(abs(r[2]) for r in rows if r[0] == algorithm)
        assert peaks[0] < 0.05 * work, (peaks[0], work)  # 1 ms: a small part of the work done


def test_box_energy_balance_closes(ports, runs):
    box = runs("jacobi").data[lift.BOX]
    stored = box["energy.kinetic"] + box["energy.potential"] + box["energy.spring"]
    jump = box["energy.input_jump_work"] if "energy.input_jump_work" in box.dtype.names else 0.0
    balance = stored - stored[0] + box["energy.dissipated"] - box["energy.port_work"] - jump
    np.testing.assert_allclose(balance, box["energy.balance_error"], rtol=0, atol=1e-9)
    scale = np.max(np.abs(box["energy.potential"] - box["energy.potential"][0]))
    assert scale > 5.0  # the box was lifted: about m g 0.2 m = 9.8 J
    assert np.max(np.abs(box["energy.balance_error"])) < 1e-6 * scale


# --------------------------------------------------------------------------------------------
# 7. The engines


@pytest.fixture(scope="module")
def libcosim_run(ports, lift_ssp, lift_targets):
    return cosim_engines.run_libcosim(lift_ssp, step_size=1e-3, stop_time=DURATION,
                                      inputs=lift_targets, output_interval=0.01)


@pytest.fixture(scope="module")
def ecos_run(ports, lift_ssp, lift_targets):
    return cosim_engines.run_ecos(lift_ssp, step_size=1e-3, stop_time=DURATION,
                                  inputs=lift_targets, output_interval=0.01)


def _worst(a, b, columns):
    worst = (0.0, None)
    for n in columns:
        scale = max(1.0, float(np.max(np.abs(a[n]))))
        d = float(np.max(np.abs(a[n] - b[n]))) / scale
        if d > worst[0]:
            worst = (d, n)
    return worst


def test_libcosim_matches_the_master(runs, libcosim_run):
    """libcosim's fixed-step algorithm is Jacobi on an integer nanosecond clock, stepping by
    t_{k+1} - t_k: the master does the same calls with the same numbers, so the body's (and
    the box's) outputs are equal bit for bit."""
    for unit in (lift.BODY, lift.BOX):
        ours, theirs = _aligned(runs("jacobi").data[unit], libcosim_run[unit])
        assert len(ours) == int(DURATION / 0.01)  # libcosim's record starts at t_1
        columns = _float_columns(ours, theirs)
        differing = [n for n in columns if not np.array_equal(ours[n], theirs[n])]
        print(f"\nlibcosim vs master (Jacobi, 1 ms), {unit}: largest relative difference "
              f"{_worst(ours, theirs, columns)}")
        assert not differing, differing[:5]


@pytest.fixture(scope="module")
def summed_clock_run(ports, lift_ssp, lift_targets):
    """The master's Jacobi on Ecos's clock (t_{k+1} = t_k + h in double)."""
    return cosim_master.CosimMaster(lift_ssp, step_size=1e-3, inputs=lift_targets,
                                    clock="summed").run(DURATION, 0.01)


def _fed_through(fmu, connected_inputs) -> tuple:
    """The outputs that depend directly on a connected input (ModelStructure): read after the
    inputs are set, they show the new inputs; read before, the old ones."""
    import fmpy

    md = fmpy.read_model_description(str(fmu))
    return tuple(u.variable.name for u in md.outputs
                 if any(d.name in connected_inputs for d in (u.dependencies or [])))


def test_ecos_matches_the_master(runs, ecos_run, summed_clock_run, fmu_file, box_fmu_file):
    """Ecos is Jacobi too, with two differences in how it calls the FMUs:
    - it sums its clock (t += h) and tells its FMUs (and our input function) those times: the
      master on the same summed clock (`clock="summed"`) removes that difference;
    - after each step it sets the exchanged inputs at once and reads every output again: the
      outputs with direct feedthrough from an exchanged input (the body's held controller
      outputs, whose control instant feeds the grip wrench forward; the box's grip wrench and
      spring energy) are recorded with the next step's inputs, so they are left out.
    Every other output, the trajectories of both units, is equal bit for bit over the run with
    the summed-clock master, and within 1e-2 relative (to max(1, |value|)) of the integer-clock
    master."""
    skips = {lift.BODY: _fed_through(fmu_file, lift.HAND_WRENCH),
             lift.BOX: _fed_through(box_fmu_file, lift.HAND_MOTION)}
    assert "tau[1]" in skips[lift.BODY] and "com.x" not in skips[lift.BODY]
    assert "interaction.lhand.force.z" in skips[lift.BOX]
    for unit in (lift.BODY, lift.BOX):
        ours, theirs = _aligned(summed_clock_run.data[unit], ecos_run[unit])
        assert len(ours) == int(DURATION / 0.01) + 1
        columns = _float_columns(ours, theirs, skips[unit])
        differing = [n for n in columns if not np.array_equal(ours[n], theirs[n])]
        assert not differing, (unit, differing[:5])
        integer, _ = _aligned(runs("jacobi").data[unit], ecos_run[unit])
        worst = _worst(integer, theirs, columns)
        print(f"\nEcos vs master (Jacobi, 1 ms), {unit}: bit for bit on Ecos's summed clock, "
              f"{len(columns)} outputs over {DURATION} s ({len(skips[unit])} fed through left "
              f"out); on the integer clock within {worst[0]:.2e} relative ({worst[1]})")
        assert worst[0] < 1e-2, worst


def test_body_reading_outputs_changes_nothing(ports, fmu_file):
    """fmi2GetReal is an observation: reading every output after setting an input and before
    doStep must leave the trajectory as it is. Two bodies get the same inputs (a grip force that
    grows step by step); one has its outputs read in between."""
    def run(read_between):
        unit = cosim_master.Unit("body", fmu_file)
        try:
            unit.instantiate()
            unit.fmu.setupExperiment(None, 0.0, None)
            unit.set({lift.FEEDFORWARD: True})
            unit.fmu.enterInitializationMode()
            unit.fmu.exitInitializationMode()
            for k in range(30):
                unit.output_values()
                unit.set({"interaction.lhand.force.z": -20.0 - 0.1 * k})
                if read_between:
                    unit.output_values()
                unit.do_step(k / 1000, (k + 1) / 1000 - k / 1000)
            return unit.output_values()
        finally:
            unit.free()

    assert run(False) == run(True)


# fmpy's attempts run in a child: fmpy 0.3.32's native logger proxy (fmpy/logging) has been seen
# to crash the process (SIGSEGV in its logMessage) when the body logs its refusal of the grip
# force, which would take pytest down with it.
FMPY_SSP_CHILD = """
import sys
sys.path.insert(0, sys.argv[1])
from fmpy.fmi1 import FMICallException
from vhfmu import cosim_engines, lift
full, trimmed = cosim_engines.fmpy_simulate_ssp(sys.argv[2], sys.argv[3], stop_time=0.005)
print("full", type(full).__name__, flush=True)
if isinstance(trimmed, Exception):
    print("trimmed", type(trimmed).__name__, "SetReal" in str(trimmed), flush=True)
else:
    print("trimmed", "result", abs(trimmed["box.interaction.lhand.force.x"][0]), flush=True)
"""


def test_fmpy_simulate_ssp_cannot_run_the_lift(ports, lift_ssp, tmp_path):
    done = subprocess.run([sys.executable, "-c", FMPY_SSP_CHILD, str(EXAMPLES),
                           str(lift_ssp), str(tmp_path)], capture_output=True, text=True,
                          timeout=600)
    lines = dict(line.split(" ", 1) for line in done.stdout.splitlines() if " " in line)
    if done.returncode < 0:  # fmpy crashed in its own logging (see above): it cannot run it
        print(f"\nfmpy's simulate_ssp died of signal {-done.returncode}: {done.stderr[-400:]}")
        return
    assert done.returncode == 0, done.stderr[-2000:]
    assert lines["full"] == "UnboundLocalError", lines  # the unconnected input connectors
    # with only connected inputs it runs into the uninitialized coupling: the box starts from
    # its start values and sees the hands at the origin, and the body refuses the grip force
    kind, *rest = lines["trimmed"].split()
    if kind != "result":
        assert kind == "FMICallException" and rest == ["True"], lines
    else:
        assert float(rest[0]) > 20 * lift.BOX_MASS * 9.81 / 2, rest


# --------------------------------------------------------------------------------------------
# 9. FMU states and FMI 3.0


def test_a_restored_system_replays_bit_for_bit(ports, lift_ssp, lift_targets):
    master = cosim_master.CosimMaster(lift_ssp, step_size=1e-3, inputs=lift_targets)
    try:
        master.initialize()
        for _ in range(300):
            master.step()
        state = master.save_state()
        for _ in range(200):
            master.step()
        first = {n: u.output_values() for n, u in master.units.items()}
        master.restore_state(state)
        assert master.time == pytest.approx(0.3)
        for _ in range(200):
            master.step()
        again = {n: u.output_values() for n, u in master.units.items()}
        master.free_state(state)
    finally:
        master.free()
    assert first == again


def test_fmi3_units_give_the_fmi2_numbers(ports, runs, lift_ssp, lift_targets, fmu3_file,
                                          box_fmu3_file):
    if box_fmu3_file is None:
        pytest.skip("no Box-fmi3.fmu in this checkout")
    fmi3 = cosim_master.CosimMaster(lift_ssp, step_size=1e-3, inputs=lift_targets,
                                    fmus={lift.BODY: fmu3_file, lift.BOX: box_fmu3_file}
                                    ).run(1.0, 0.01)
    fmi2 = runs("jacobi").data
    for unit in (lift.BODY, lift.BOX):
        ours, theirs = _aligned(fmi2[unit], fmi3.data[unit])
        columns = _float_columns(ours, theirs)
        assert len(ours) == 101 and len(columns) > 20
        differing = [n for n in columns if not np.array_equal(ours[n], theirs[n])]
        assert not differing, (unit, differing[:5])


def test_command_line_runs_an_ssp_and_a_directory(lift_ssp, fmu_file, box_fmu_file, tmp_path):
    """make_lift_ssp.py writes the system as a directory too; cosim.py runs either and writes
    one CSV per unit, the replay page of the body with its box, and the summary as JSON."""
    import json
    import subprocess

    directory = tmp_path / "lift"
    subprocess.run([sys.executable, str(EXAMPLES / "ssp" / "make_lift_ssp.py"), "--body",
                    str(fmu_file), "--box", str(box_fmu_file), "--out", str(directory)],
                   check=True, capture_output=True, text=True)
    assert (directory / "SystemStructure.ssd").is_file()
    for system in (lift_ssp, directory):
        out = tmp_path / f"out_{Path(system).name}"
        done = subprocess.run([sys.executable, str(EXAMPLES / "cosim.py"), str(system),
                               "--stop-time", "0.2", "--algorithm", "gauss-seidel",
                               "--out", str(out)], check=True, capture_output=True, text=True)
        summary = json.loads(done.stdout)
        assert summary["t_end"] == pytest.approx(0.2)
        assert sorted(p.name for p in out.iterdir()) == ["body.csv", "box.csv", "system.html"]
        assert str(out / "system.html") in summary["csv"]  # listed with the files written
        assert len((out / "box.csv").read_text().splitlines()) == 1 + 21


def test_feedforward_carries_the_box_within_the_domain(ports, runs, lift_ssp, lift_targets):
    """S6 with and without the body's interaction feedforward (Jacobi, 1 ms, 5 s): with it the
    CoM stays in its sphere and the hands follow their rising targets; without it the grip
    wrench is met only through the tasks' errors, and the hands sink under the box."""
    with_ff = runs("jacobi", 1)
    without = cosim_master.CosimMaster(lift_ssp, step_size=1e-3, inputs=lift_targets,
                                       parameters={lift.BODY: {lift.FEEDFORWARD: False}}
                                       ).run(DURATION, 0.01)

    def tracking_error(result):
        body = result.data[lift.BODY]
        errors = [np.hypot.reduce([body[f"target.{h}.{a}"] - body[f"{h}.{a}"] for a in "xyz"])
                  for h in ("lhand", "rhand")]
        return float(np.max(errors))

    errors = {True: tracking_error(with_ff), False: tracking_error(without)}
    com = {True: float(np.max(with_ff.data[lift.BODY]["com.distance"])),
           False: float(np.max(without.data[lift.BODY]["com.distance"]))}
    print(f"\nS6: hand tracking error at most {1e3 * errors[True]:.1f} mm with feedforward, "
          f"{1e3 * errors[False]:.1f} mm without; CoM at most {1e3 * com[True]:.1f} mm and "
          f"{1e3 * com[False]:.1f} mm from its target")
    radius = lift.domain_radius(ssd_read.read_system(lift_ssp))
    assert radius > 0.0
    assert com[True] < radius
    assert errors[True] < 0.5 * errors[False]
    assert not with_ff.data[lift.BODY]["status.fallen"].any()


def test_run_scenario_lift_writes_both_units_and_the_page(ports, fmu_file, box_fmu_file, tmp_path):
    """run_scenario.py lift: the master's runs with and without feedforward, their CSVs, the
    figure and the replay page with the box."""
    import subprocess

    done = subprocess.run([sys.executable, str(EXAMPLES / "run_scenario.py"), "lift", "--fmu",
                           str(fmu_file), "--box-fmu", str(box_fmu_file), "--duration", "0.5",
                           "--out", str(tmp_path)], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    for tag in ("feedforward", "no_feedforward"):
        for unit in ("body", "box"):
            assert (tmp_path / f"lift_{tag}_{unit}.csv").is_file()
    assert (tmp_path / "lift_box.png").is_file()
    page = (tmp_path / "lift.html").read_text()
    assert '"box"' in page  # the partner drawn (its data: tests/python/test_replay_page.py)
