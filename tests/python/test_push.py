"""Pushes at the pelvis through the interaction port, as the examples run them: S7 (run_scenario.py
push) writes its files and its CSV holds the push and its work; the push-recovery search finds
the first force that fells the body, and the motion constraint raises it where the reach leans
the body (backward, against the hands' pull)."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
sys.path.insert(0, str(EXAMPLES))
import vhfmu  # noqa: E402
from test_examples import run_script  # noqa: E402


def test_push_holds_its_force_over_its_steps():
    push = vhfmu.Push(force=100.0, direction=90.0, start=0.5, duration=0.1)
    assert push.forces_at(0.49) == dict.fromkeys(vhfmu.PELVIS_FORCE_INPUTS, 0.0)
    on = push.forces_at(0.5)
    assert on["interaction.pelvis.force.x"] == pytest.approx(0.0, abs=1e-12)
    assert on["interaction.pelvis.force.y"] == pytest.approx(100.0)
    assert push.forces_at(0.59)["interaction.pelvis.force.y"] == pytest.approx(100.0)
    assert push.forces_at(0.6)["interaction.pelvis.force.y"] == 0.0
    assert push.impulse == pytest.approx(10.0)
    for bad in (dict(force=math.nan), dict(force=-1.0), dict(duration=0.0), dict(start=-1.0)):
        with pytest.raises(ValueError):
            vhfmu.Push(**bad)


def test_run_scenario_push_writes_the_push_and_its_work(fmu_file, tmp_path):
    done = run_script("run_scenario.py", "push", "--fmu", fmu_file, "--out", tmp_path,
                      "--duration", 2, "--force", 120, "--direction", 0, "--no-html")
    assert done.returncode == 0, done.stderr
    for name in ("push_constrained.csv", "push_unconstrained.csv", "push_port_work.png",
                 "push_com.png", "push_snapshots.png"):
        assert (tmp_path / name).is_file(), name
    data = vhfmu.read_csv(tmp_path / "push_constrained.csv")
    # A sample records the inputs held over the step that ends there.
    t, force = data["time"], data["interaction.pelvis.force.x"]
    on = (t > 1.0 + 1e-9) & (t < 1.1 + 1e-9)
    assert on.sum() == 10 and np.all(force[on] == 120.0) and np.all(force[~on] == 0.0)
    # The port work is the push's: 0 before it, constant after it, positive (along the motion),
    # and F . dx of the pelvis over the push's steps (to the integrator's tolerance).
    work = data["energy.port_work"]
    before, during = t < 1.0 + 1e-9, (t > 1.0 - 1e-9) & (t < 1.1 + 1e-9)
    assert np.all(work[before] == 0.0)
    assert np.all(work[t > 1.1 - 1e-9] == work[-1]) and work[-1] > 0.5
    travel = np.diff(data["pelvis.x"][during])
    assert work[-1] == pytest.approx(120.0 * travel.sum(), rel=1e-3)
    assert not data["status.fallen"].any()


def test_push_recovery_finds_the_first_fall_and_the_constraint_raises_it(fmu_file):
    """A backward push while the hands reach 0.6 m ahead, 50 N steps then bisection to 25 N:
    the limit is bracketed by a force survived and one that fells the body, and the constraint
    (which keeps the CoM near its target while the hands pull forward) survives more."""
    with vhfmu.FmuSession(fmu_file) as session:
        targets = vhfmu.scenario_targets("front", session.initial_pose(), distance=0.6)
        limits = {c: vhfmu.largest_survived_push(session, 180.0, targets, c, resolution=25.0)
                  for c in (True, False)}
        for constrained, limit in limits.items():
            survived, fell = limit.bracket
            assert fell is not None and fell - survived <= 25.0
            assert vhfmu.survives(session, vhfmu.Push(survived, 180.0), targets, constrained)
            assert not vhfmu.survives(session, vhfmu.Push(fell, 180.0), targets, constrained)
    print(f"backward push limit: {limits[True].impulse:.1f} N s with the constraint, "
          f"{limits[False].impulse:.1f} N s without")
    assert limits[True].force > limits[False].force + 25.0
