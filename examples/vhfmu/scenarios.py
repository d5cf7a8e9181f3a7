"""The paper's scenarios as input targets (the same formulas as model/simulation/scenario.cpp),
the input signals that hold them, and what a run records."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from .fmu_file import scalar_names, variables

OUTPUT_INTERVAL = 0.01  # s; the controller's period, so every control instant is sampled
SCENARIOS = ("front", "right", "ground")
# Hand-target distance of each scenario when none is given (DESIGN.md: S1/S2 2 m, S3 0.35 m ahead).
SCENARIO_DISTANCE = {"front": 2.0, "right": 2.0, "ground": 0.35}
GROUND_TARGET_HEIGHT = 0.05  # m, S3's hand targets

TARGET_NAMES = tuple(f"target.{task}.{axis}" for task in ("com", "lhand", "rhand") for axis in "xyz")
# The hands' orientation targets (rotation vectors from the standing orientation, rad); a run
# that names none holds them at 0, the hands as they stand (the paper's scenarios).
ORIENTATION_NAMES = tuple(f"target.{hand}.rotation.{axis}" for hand in ("lhand", "rhand")
                          for axis in "xyz")
# The interaction ports (a partner's wrenches at the hands and the pelvis, world axes); a run
# that names none holds them at 0: no partner.
INTERACTION_NAMES = (tuple(f"interaction.{hand}.{kind}.{axis}" for hand in ("lhand", "rhand")
                           for kind in ("force", "moment") for axis in "xyz")
                     + tuple(f"interaction.pelvis.force.{axis}" for axis in "xyz"))
CONSTRAINT_INPUT = "constraint.enabled"
INPUT_NAMES = TARGET_NAMES + ORIENTATION_NAMES + INTERACTION_NAMES + (CONSTRAINT_INPUT,)
# Recorded besides the outputs so that a CSV says what the run was asked to do.
RECORDED_PARAMETERS = ("domain.radius",)


@dataclass(frozen=True)
class InitialPose:
    """The standing pose's numbers, read from the FMU's calculated parameters."""

    mass: float
    shoulder_height: float
    com: tuple
    lhand: tuple
    rhand: tuple


def scenario_targets(scenario: str, pose: InitialPose, distance: float | None = None) -> dict:
    """The 9 target inputs of a scenario, as model/simulation/scenario.cpp computes them.

    CoM target = initial CoM. front: both hand targets at x = initial CoM x + distance, each
    hand's own initial y, shoulder height. right: each hand's own initial x, y = -distance
    (absolute), shoulder height. ground: x = initial CoM x + distance, own y, z = 0.05 m.
    `distance` defaults to the paper's (2 m, 2 m, 0.35 m).
    """
    if scenario not in SCENARIOS:
        raise ValueError(f"unknown scenario {scenario!r}; one of {', '.join(SCENARIOS)}")
    d = SCENARIO_DISTANCE[scenario] if distance is None else float(distance)
    com, lhand, rhand, h = pose.com, pose.lhand, pose.rhand, pose.shoulder_height
    if scenario == "front":
        lt, rt = (com[0] + d, lhand[1], h), (com[0] + d, rhand[1], h)
    elif scenario == "right":
        lt, rt = (lhand[0], -d, h), (rhand[0], -d, h)
    else:
        lt = (com[0] + d, lhand[1], GROUND_TARGET_HEIGHT)
        rt = (com[0] + d, rhand[1], GROUND_TARGET_HEIGHT)
    values = tuple(com) + lt + rt
    return {name: float(value) for name, value in zip(TARGET_NAMES, values)}


def with_orientations(targets: Mapping[str, float]) -> dict:
    """The targets with every orientation and interaction input they do not name at 0."""
    return {**{n: 0.0 for n in ORIENTATION_NAMES + INTERACTION_NAMES}, **targets}


def input_signals(targets: Mapping[str, float], constraint: bool, duration: float) -> np.ndarray:
    """fmpy's input format: a structured array with 'time' and one field per input, here the
    inputs held constant from t = 0 on.

    Two identical rows, both at t = 0: past the end of its table fmpy holds the last row
    exactly. Rows at t = 0 and t = duration would be interpolated between, w0 v + (1 - w0) v,
    which moves a constant by an ulp at most instants (the FMU would not see exactly the
    targets computed here); and a single row, the natural form, makes fmpy 0.3.32 fail on the
    Boolean input (its discrete interpolation returns a 2-D table then)."""
    if not duration > 0:
        raise ValueError("the duration must be positive")
    targets = with_orientations(targets)
    real_inputs = TARGET_NAMES + ORIENTATION_NAMES + INTERACTION_NAMES
    dtype = [("time", np.float64)] + [(n, np.float64) for n in real_inputs] + [
        (CONSTRAINT_INPUT, np.bool_)]
    row = (0.0,) + tuple(float(targets[n]) for n in real_inputs) + (bool(constraint),)
    return np.array([row, row], dtype=dtype)


def recorded_names(md) -> list:
    """What a run records, in CSV column order: the inputs, domain.radius, then every output in
    the model description's order, by FMI 2.0 names (an FMI 3.0 array's elements as name[k])."""
    names = variables(md)
    missing = [n for n in INPUT_NAMES + RECORDED_PARAMETERS if n not in names]
    if missing:
        raise ValueError(f"the FMU lacks the variables {missing}")
    outputs = [n for v in md.modelVariables if v.causality == "output" for n in scalar_names(v)]
    return list(INPUT_NAMES + RECORDED_PARAMETERS) + outputs
