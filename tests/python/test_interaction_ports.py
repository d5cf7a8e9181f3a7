"""The interaction ports through fmpy, as a master coupling the body to a partner uses them:
wrench inputs at the hands and the pelvis (held over each step), the hands' and the pelvis's
motion outputs, energy.port_work, interaction.feedforward; no direct feedthrough from a wrench
to a motion output; bad values refused by name; FMU states that carry the ports; a push that
knocks the body over is a reported fall, not an error."""
from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import fmu_helpers as H

HANDS = ("lhand", "rhand")
FORCE_INPUTS = [f"interaction.{h}.force.{a}" for h in HANDS for a in "xyz"]
MOMENT_INPUTS = [f"interaction.{h}.moment.{a}" for h in HANDS for a in "xyz"]
PELVIS_INPUTS = [f"interaction.pelvis.force.{a}" for a in "xyz"]
PORT_INPUTS = FORCE_INPUTS + MOMENT_INPUTS + PELVIS_INPUTS
MOTION_OUTPUTS = ([f"{h}.{q}" for h in HANDS for q in ("vx", "vy", "vz", "wx", "wy", "wz")]
                  + [f"{h}.rotation.{a}" for h in HANDS for a in "xyz"]
                  + [f"{h}.{a}" for h in HANDS for a in "xyz"]
                  + [f"pelvis.{a}" for a in "xyz"] + [f"pelvis.v{a}" for a in "xyz"])
UNITS = {"force": "N", "moment": "N.m"}


@pytest.fixture()
def slave(unzipdir, md):
    s = H.Slave(unzipdir, md).instantiate()
    yield s
    s.free()


def test_ports_are_declared_with_units_ranges_and_zero_start(md):
    variables = H.variables_by_name(md)
    for name in PORT_INPUTS:
        v = variables[name]
        assert (v.causality, v.variability, v.type) == ("input", "continuous", "Real"), name
        assert v.unit == UNITS["moment" if ".moment." in name else "force"], name
        assert float(v.start) == 0.0
        assert v.min is not None and v.max is not None and float(v.min) == -float(v.max) > -1e5
    for name in MOTION_OUTPUTS + ["energy.port_work"]:
        assert variables[name].causality == "output", name
    feedforward = variables["interaction.feedforward"]
    assert (feedforward.type, feedforward.causality, feedforward.start) \
        == ("Boolean", "parameter", "false")


@pytest.mark.parametrize("fmi3", [False, True], ids=["fmi2", "fmi3"])
def test_no_motion_output_depends_directly_on_a_wrench(md, build_dir, fmi3):
    """ModelStructure (FMI 2.0) and the outputs' dependencies (FMI 3.0): a master sees no
    algebraic loop when it connects a partner's wrench to these inputs and its motion back."""
    import fmpy

    if fmi3:
        md = fmpy.read_model_description(str(build_dir / "fmu" / "VirtualHuman-fmi3.fmu"))
    by_name = {u.variable.name: u for u in md.outputs}
    for name in MOTION_OUTPUTS + ["energy.port_work"]:
        dependencies = by_name[name].dependencies
        assert dependencies is not None and len(dependencies) == 0, (name, dependencies)
    # The torques do depend on the wrenches (feedforward): declared, not hidden.
    tau = by_name["tau" if fmi3 else "tau[1]"]
    assert "interaction.pelvis.force.x" in [d.name for d in tau.dependencies]


BAD_PORT_VALUES = [("interaction.lhand.force.z", math.nan), ("interaction.rhand.moment.x", math.inf),
                   ("interaction.pelvis.force.y", -math.inf), ("interaction.pelvis.force.x", 1e5),
                   ("interaction.rhand.force.y", -500.5), ("interaction.lhand.moment.z", 101.0)]


@pytest.mark.parametrize("name,value", BAD_PORT_VALUES)
def test_bad_wrench_is_refused_by_name_and_the_state_is_kept(slave, name, value):
    from test_fmu import names_value, refused

    slave.initialize()
    slave.set({"interaction.pelvis.force.x": 10.0})
    slave.run(0.0, 0.05, 0.01, record=False)
    before = slave.outputs()
    old = slave.get_real(name)
    messages = refused(slave, lambda: slave.fmu.setReal([slave.vr(name)], [value]))
    assert names_value(messages, name, value), messages
    assert slave.get_real(name) == old
    assert slave.outputs() == before
    slave.run(0.05, 0.06, 0.01, record=False)  # and it steps on


def test_port_work_is_the_force_times_the_pelvis_travel(slave):
    """A 60 N push held over 1 ms steps: energy.port_work equals the master's sum of
    F . (p_end - p_start) of the pelvis to CVODE's tolerance (rtol 1e-4 by default)."""
    force = np.array([60.0, -20.0, 0.0])
    slave.initialize()
    slave.set(dict(zip(PELVIS_INPUTS, force)))
    pelvis = [f"pelvis.{a}" for a in "xyz"]
    start = np.array(slave.get_reals(pelvis))
    expected = 0.0
    for k in range(500):
        slave.fmu.doStep(currentCommunicationPoint=k * 0.001, communicationStepSize=0.001)
        end = np.array(slave.get_reals(pelvis))
        expected += float(force @ (end - start))
        start = end
    work = slave.get_real("energy.port_work")
    print(f"port work {work:.9f} J, from the outputs {expected:.9f} J, "
          f"relative difference {(work - expected) / expected:.1e}")
    assert expected > 0.1
    assert work == pytest.approx(expected, rel=1e-4)
    assert abs(slave.get_real("energy.balance_error")) < 1e-4 * 70 * 9.81


def test_hand_motion_outputs_are_the_frame_velocities(slave):
    """The hands' velocity outputs are the rate of their positions (a centred difference over
    1 ms steps, in a reach)."""
    slave.initialize(inputs={"target.rhand.x": 0.5, "target.rhand.z": 1.2})
    names = ["rhand.x", "rhand.y", "rhand.z", "rhand.vx", "rhand.vy", "rhand.vz"]
    rows = []
    for k in range(300):
        slave.fmu.doStep(currentCommunicationPoint=k * 0.001, communicationStepSize=0.001)
        rows.append(slave.get_reals(names))
    rows = np.array(rows)
    rate = (rows[2:, :3] - rows[:-2, :3]) / 0.002
    velocity = rows[1:-1, 3:]
    assert np.max(np.abs(velocity)) > 0.05
    assert np.max(np.abs(rate - velocity)) < 0.02 * np.max(np.abs(velocity))
    rotation = slave.get_reals([f"rhand.rotation.{a}" for a in "xyz"])
    assert 0.0 < np.linalg.norm(rotation) <= math.pi


def test_fmu_state_carries_the_ports(slave):
    """Get the state with wrenches set, step on with others, set the state back: the inputs read
    back as they were, and the same steps replay bit for bit, port work included."""
    slave.initialize()
    slave.set({"interaction.pelvis.force.x": 30.0, "interaction.lhand.moment.z": 0.5})
    slave.run(0.0, 0.023, 0.001, record=False)
    state = slave.fmu.getFMUstate()
    first = slave.run(0.023, 0.06, 0.001)
    slave.set({"interaction.pelvis.force.x": -80.0, "interaction.lhand.moment.z": 0.0})
    slave.run(0.06, 0.08, 0.001, record=False)
    slave.fmu.setFMUstate(state)
    assert slave.get_reals(["interaction.pelvis.force.x", "interaction.lhand.moment.z"]) \
        == [30.0, 0.5]
    again = slave.run(0.023, 0.06, 0.001)
    assert again == first
    assert slave.get_real("energy.port_work") != 0.0
    slave.fmu.freeFMUstate(state)


def test_a_knock_over_is_a_reported_fall_not_an_error(slave):
    """A 1000 N push for 0.2 s: every step succeeds, and status.fallen says what happened."""
    slave.initialize()
    slave.set({"interaction.pelvis.force.x": 1000.0})
    slave.run(0.0, 0.2, 0.01, record=False)
    slave.set({"interaction.pelvis.force.x": 0.0})
    slave.run(0.2, 3.0, 0.01, record=False)  # raises FMICallException on any non-OK status
    fallen = slave.fmu.getBoolean([slave.vr("status.fallen")])[0]
    assert fallen
    assert slave.get_real("status.fall_time") > 0.0


def test_feedforward_holds_a_load_in_the_hands(unzipdir, md):
    """25 N down on each hand for 1 s: with interaction.feedforward the hands sag far less."""
    sags = {}
    for feedforward in (False, True):
        s = H.Slave(unzipdir, md).instantiate()
        try:
            s.initialize(parameters={"interaction.feedforward": feedforward})
            start = np.array(s.get_reals(["lhand.z", "rhand.z"]))
            s.set({"interaction.lhand.force.z": -25.0, "interaction.rhand.force.z": -25.0})
            s.run(0.0, 1.0, 0.01, record=False)
            sags[feedforward] = float(np.max(start - np.array(s.get_reals(["lhand.z", "rhand.z"]))))
        finally:
            s.free()
    print(f"hand sag under 2 x 25 N after 1 s: {1e3 * sags[False]:.2f} mm without feedforward, "
          f"{1e3 * sags[True]:.2f} mm with")
    assert sags[True] < 0.2 * sags[False]
