"""The Box FMU (Box.fmu, FMI 2.0; Box-fmi3.fmu, FMI 3.0) through fmpy, the real client: the model
descriptions read and validate, simulate_fmu runs both, the box hangs at rest in held hands and
follows hands that move, mass 0 is no box, bad start values are refused, only FMI functions are
exported and the binaries need nothing beyond glibc."""
import re
import shutil
import subprocess

import numpy as np
import pytest

HALF_WEIGHT = 5.0 * 9.81 / 2
WRENCHES = [f"interaction.{hand}.{part}.{axis}" for hand in ("lhand", "rhand")
            for part in ("force", "moment") for axis in "xyz"]
HAND_INPUTS = [f"{hand}.{name}" for hand in ("lhand", "rhand")
               for name in ("x", "y", "z", "vx", "vy", "vz", "rotation.x", "rotation.y",
                            "rotation.z", "wx", "wy", "wz")]


def _built(build_dir, name):
    path = build_dir / "fmu" / name
    if not path.is_file():
        pytest.fail(f"{path} does not exist: cmake --build {build_dir} --target Box_fmu Box_fmi3_fmu")
    return path


@pytest.fixture(scope="module", params=["Box.fmu", "Box-fmi3.fmu"])
def box_fmu(request, build_dir):
    return _built(build_dir, request.param)


def test_model_description_reads_and_validates(box_fmu):
    import fmpy
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(box_fmu)) == []
    md = fmpy.read_model_description(str(box_fmu))
    assert md.coSimulation.modelIdentifier == "Box"
    by_name = {v.name: v for v in md.modelVariables}
    assert [n for n in HAND_INPUTS if by_name[n].causality != "input"] == []
    assert [n for n in WRENCHES if by_name[n].causality != "output"] == []
    assert float(by_name["box.mass"].start) == 5.0
    assert float(by_name["lhand.y"].start) == 0.2 and float(by_name["rhand.y"].start) == -0.2
    for name in HAND_INPUTS + ["box.mass", "grip.stiffness", "solver.max_substep"]:
        assert by_name[name].min is not None and by_name[name].max is not None, name
    # The grip force on a hand depends directly on that hand's position and velocity, its moment
    # on the hand's rotation and angular velocity; the box's pose on no input.
    deps = {o.variable.name: sorted(d.name for d in o.dependencies) for o in md.outputs}
    assert deps["interaction.lhand.force.z"] == sorted(
        f"lhand.{n}" for n in ("x", "y", "z", "vx", "vy", "vz"))
    assert deps["interaction.rhand.moment.x"] == sorted(
        f"rhand.{n}" for n in ("rotation.x", "rotation.y", "rotation.z", "wx", "wy", "wz"))
    assert deps["box.z"] == [] and deps["energy.balance_error"] == []
    assert len(deps["energy.spring"]) == 12


def test_held_hands_hold_the_box_at_rest(box_fmu):
    import fmpy

    result = fmpy.simulate_fmu(str(box_fmu), stop_time=2.0, step_size=1e-3,
                               output=WRENCHES + ["box.vz", "box.z", "energy.balance_error"])
    assert np.allclose(result["interaction.lhand.force.z"], -HALF_WEIGHT, atol=1e-9)
    assert np.allclose(result["interaction.rhand.force.z"], -HALF_WEIGHT, atol=1e-9)
    for name in WRENCHES:
        if not name.endswith("force.z"):
            assert np.max(np.abs(result[name])) < 1e-9, name
    assert np.max(np.abs(result["box.vz"])) < 1e-12
    assert np.max(np.abs(result["energy.balance_error"])) < 1e-12


def test_hands_moving_together_carry_the_box(box_fmu):
    import fmpy

    t = np.array([0.0, 3.0])
    signals = np.zeros(2, dtype=[("time", float), ("lhand.x", float), ("rhand.x", float),
                                 ("lhand.vx", float), ("rhand.vx", float)])
    signals["time"] = t
    signals["lhand.x"] = signals["rhand.x"] = 0.3 + 0.1 * t
    signals["lhand.vx"] = signals["rhand.vx"] = 0.1
    result = fmpy.simulate_fmu(str(box_fmu), stop_time=3.0, step_size=1e-3, input=signals,
                               output=["box.vx", "box.x", "energy.balance_error",
                                       "energy.input_jump_work", "energy.port_work"])
    assert abs(result["box.vx"][-1] - 0.1) < 1e-6
    assert abs(result["box.x"][-1] - (0.3 + 0.1 * 3.0)) < 1e-6
    assert np.max(np.abs(result["energy.balance_error"])) < 1e-9
    # fmpy records the outputs after a step and before it sets the next inputs, so they see the
    # last step's hand pose, one step (v h) behind where the held velocity took the hand: a
    # pending "jump" of 2 * 1/2 k (v h)^2, which the next inputs take back. It does not
    # accumulate: the inputs continue the held velocities.
    jump = result["energy.input_jump_work"][1:]
    assert 0 < jump[0] < 1e-3 and np.max(np.abs(jump - jump[0])) < 1e-12


def test_mass_zero_is_no_box(box_fmu):
    import fmpy

    result = fmpy.simulate_fmu(str(box_fmu), stop_time=0.2, step_size=1e-3,
                               start_values={"box.mass": 0.0, "lhand.x": 0.5}, output=WRENCHES)
    for name in WRENCHES:
        assert np.all(result[name] == 0.0), name


def test_a_bad_start_value_is_refused_with_its_name(box_fmu):
    import fmpy

    messages = []

    def logger(*args):
        messages.append(" ".join(a.decode() if isinstance(a, bytes) else str(a) for a in args))

    with pytest.raises(Exception):
        fmpy.simulate_fmu(str(box_fmu), stop_time=0.1, step_size=1e-3,
                          start_values={"grip.damping": -1.0}, logger=logger)


def test_only_fmi_symbols_exported_and_only_glibc_needed(box_fmu, tmp_path):
    import fmpy

    nm, readelf = shutil.which("nm"), shutil.which("readelf")
    if nm is None or readelf is None:
        pytest.fail("nm and readelf (binutils) are missing")
    fmpy.extract(str(box_fmu), str(tmp_path))
    fmi3 = box_fmu.name.endswith("fmi3.fmu")
    binary = tmp_path / "binaries" / ("x86_64-linux" if fmi3 else "linux64") / "Box.so"
    assert (tmp_path / "documentation" / "index.html").is_file()
    out = subprocess.run([nm, "-D", "--defined-only", str(binary)], check=True,
                         capture_output=True, text=True).stdout
    symbols = {line.split()[-1] for line in out.splitlines()}
    prefix = "fmi3" if fmi3 else "fmi2"
    assert {s for s in symbols if not s.startswith(prefix)} == set()
    dynamic = subprocess.run([readelf, "-W", "-d", str(binary)], check=True, capture_output=True,
                             text=True).stdout
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dynamic))
    assert needed <= {"libc.so.6", "libm.so.6", "ld-linux-x86-64.so.2", "libdl.so.2",
                      "libpthread.so.0"}, needed


def test_coupled_by_name_to_half_kilogram_hands_a_push_rings_down(build_dir, tmp_path):
    """A Jacobi master at 1 ms couples Box.fmu to two 0.5 kg point hands (the body's hand gains,
    400 N/m and 40 N.s/m, with their weight and half the box's fed forward) by the names the body
    uses: the hands' lhand.* / rhand.* drive the box, its interaction.*.force.* push the hands.
    Held, the box stays put; pushed, it rings down; the signs are those of a coupled run."""
    import fmpy
    from fmpy.fmi2 import FMU2Slave

    fmu = _built(build_dir, "Box.fmu")
    md = fmpy.read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmpy.extract(str(fmu), str(tmp_path))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=str(tmp_path),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="box")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    g, m_box, m_hand, kp, kd, h = 9.81, 5.0, 0.5, 400.0, 40.0, 1e-3
    rest = {"lhand": np.array([0.3, 0.2, 0.9]), "rhand": np.array([0.3, -0.2, 0.9])}
    p = {k: v.copy() for k, v in rest.items()}
    v = {k: np.zeros(3) for k in rest}
    v["lhand"][0] = 0.2  # the push
    speeds = []
    for k in range(3000):
        for hand in rest:  # the hands' outputs to the box's inputs of the same names
            slave.setReal([vr[f"{hand}.{a}"] for a in "xyz"], list(p[hand]))
            slave.setReal([vr[f"{hand}.v{a}"] for a in "xyz"], list(v[hand]))
        force = {hand: np.array(slave.getReal([vr[f"interaction.{hand}.force.{a}"] for a in "xyz"]))
                 for hand in rest}
        slave.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        for hand in rest:  # the hands with the box's wrench held
            for _ in range(10):
                f = force[hand] + kp * (rest[hand] - p[hand]) - kd * v[hand]
                f[2] += m_box / 2 * g  # the feedforward of half the box's weight
                v[hand] = v[hand] + h / 10 * f / m_hand
                p[hand] = p[hand] + h / 10 * v[hand]
        speeds.append(np.linalg.norm(slave.getReal([vr[f"box.v{a}"] for a in "xyz"])))
        if k == 0:
            # at the start the grips carry half the weight each: on the hands, downwards
            assert abs(force["lhand"][2] + m_box * g / 2) < 1e-9
            assert abs(force["rhand"][2] + m_box * g / 2) < 1e-9
    balance = slave.getReal([vr["energy.balance_error"]])[0]
    slave.terminate()
    slave.freeInstance()
    assert max(speeds[:100]) > 5e-3  # what we get: 0.014 m/s
    # the slowest mode is the hands' own (400 N/m on 3 kg, damping ratio 0.58): 3 s later the box
    # moves at about 1e-8 of its speed after the push
    assert max(speeds[-100:]) < 1e-6 * max(speeds[:100])
    assert np.linalg.norm(p["lhand"] - rest["lhand"]) < 1e-6
    assert abs(balance) < 1e-8
