"""Runs for the replay page's interaction drawing, shared by its tests with and without a
browser: the standing body pushed at the pelvis while its hands carry a box's weight and turn to
orientation targets (through the FMU's interaction ports and orientation inputs), and a box's
series made up from the hands' positions (the Box FMU is built elsewhere: its columns are
synthesized as it records them)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "examples"))
import vhfmu  # noqa: E402

DURATION = 0.6  # s
PUSH = dict(force=150.0, direction=30.0, start=0.2, duration=0.2)  # N, degrees, s, s
HAND_FORCES = {"lhand": (3.0, 0.0, -12.0), "rhand": (-2.0, 1.0, -12.0)}  # N: the box's weight
ROTATION_TARGETS = {"target.lhand.rotation.z": -0.3, "target.rhand.rotation.x": 0.6}  # rad
BOX_SIZE = (0.3, 0.45, 0.25)  # m
BOX_AHEAD = 0.25  # m: the box's centre ahead of the hands' midpoint
BOX_YAW_RATE = 0.5  # rad/s about z, and a tilt of a fifth of it about x


def interaction_timed_inputs(push: "vhfmu.Push"):
    """The interaction inputs for the step that starts at t: the push and constant hand forces."""
    def inputs(t):
        values = push.forces_at(t)
        for hand, force in HAND_FORCES.items():
            values.update({f"interaction.{hand}.force.{a}": f for a, f in zip("xyz", force)})
        return values
    return inputs


def interaction_run(fmu_file) -> dict:
    """The body's run: {column: float array}, every input and output recorded."""
    targets = {**vhfmu.standing_targets(vhfmu.read_initial_pose(fmu_file)), **ROTATION_TARGETS}
    with vhfmu.FmuSession(fmu_file) as session:
        result = session.run(targets, True, DURATION,
                             timed_inputs=interaction_timed_inputs(vhfmu.Push(**PUSH)))
    return {name: result.data[name].astype(float) for name in result.data.dtype.names}


def box_series(run: dict, every: int = 1) -> dict:
    """A box ahead of the hands, turning, as the Box FMU records it (every `every`-th sample of
    the body's run): time, box.{x,y,z}, box.rotation.{x,y,z}, box.size.{x,y,z}."""
    t = run["time"][::every]
    mid = {a: 0.5 * (run[f"lhand.{a}"] + run[f"rhand.{a}"])[::every] for a in "xyz"}
    series = {"time": t, "box.x": mid["x"] + BOX_AHEAD, "box.y": mid["y"], "box.z": mid["z"],
              "box.rotation.x": 0.2 * BOX_YAW_RATE * t, "box.rotation.y": 0.0 * t,
              "box.rotation.z": BOX_YAW_RATE * t}
    series.update({f"box.size.{a}": np.full_like(t, s) for a, s in zip("xyz", BOX_SIZE)})
    return series


def write_columns(path, columns: dict):
    """A CSV as the FMUs' recorders write it: a header, then one row per sample."""
    names = list(columns)
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for row in zip(*[columns[n] for n in names]):
            f.write(",".join(repr(float(x)) for x in row) + "\n")
