"""Scenario S6 `lift`: the body holds the partner Box FMU in both hands and lifts it.

The system (examples/ssp/lift.ssp): component `body` (VirtualHuman.fmu) and component `box`
(Box.fmu), coupled by name: the body's hand motion outputs (`lhand.{x,y,z}`, `lhand.{vx,vy,vz}`,
`lhand.rotation.{x,y,z}`, `lhand.{wx,wy,wz}`, the same for `rhand`: 24) go to the box's inputs
of the same names; the box's grip wrench on each hand (`interaction.{l,r}hand.{force,moment}.*`:
12) goes to the body's inputs of the same names. The box starts in equilibrium in the hands (it
computes its pose from its hand inputs at initialization).

The lift itself is a time-varying input that no unit provides: both hand targets rise 0.20 m over
2 s from the standing pose (a half-cosine ramp, so the targets start and stop without a jump in
velocity), then hold. The Python master takes it as an input function; libcosim and Ecos get it
set from Python before each step.
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Callable

from . import ssd_write

BODY, BOX = "body", "box"
BODY_SOURCE, BOX_SOURCE = "resources/VirtualHuman.fmu", "resources/Box.fmu"
PARAMETER_SET = "lift"
LIFT_HEIGHT = 0.20   # m
LIFT_DURATION = 2.0  # s
STOP_TIME = 5.0      # s
STEP_SIZE = 1e-3     # s
BOX_MASS = 5.0       # kg
# The grip in the lift's parameter set, softer than Box.fmu's defaults (5000 N/m, 50 N.s/m,
# 50 N.m/rad, 1 N.m.s/rad). Why: with those, the closed loop (the body's controller samples the
# held grip wrench every 10 ms control period and feeds it forward) oscillates in the wrists'
# pitch once the box is up, and the oscillation grows whatever the communication step (0.5, 1
# and 2 ms alike: it is the 10 ms sampling, not the coupling; a 2 ms control period holds it).
# A rotational grip of 5 N.m/rad holds at 1 ms, but Jacobi diverges at 2 ms (at 5 ms with
# 1000 N/m, 20 N.s/m, 5 N.m/rad, 0.5 N.m.s/rad). These values (a rotational grip as stiff
# as the hand's own orientation gain, hand.kp_rot = 2 N.m/rad) run stably at 1, 2, 5 and 10 ms
# with either algorithm; the box hangs m g / (2 k) = 4.9 cm below the hands.
LIFT_GRIP = {"grip.stiffness": 500.0, "grip.damping": 10.0, "grip.stiffness_rot": 2.0,
             "grip.damping_rot": 0.2}
HAND_TARGETS = tuple(f"target.{hand}.{axis}" for hand in ("lhand", "rhand") for axis in "xyz")

# The body's interaction ports (DESIGN.md, "Interaction ports"), as the coupling needs them.
HAND_MOTION = tuple(f"{hand}.{q}" for hand in ("lhand", "rhand")
                    for q in ("x", "y", "z", "vx", "vy", "vz", "rotation.x", "rotation.y",
                              "rotation.z", "wx", "wy", "wz"))
HAND_WRENCH = tuple(f"interaction.{hand}.{kind}.{axis}" for hand in ("lhand", "rhand")
                    for kind in ("force", "moment") for axis in "xyz")
PELVIS_MOTION = tuple(f"pelvis.{q}" for q in ("x", "y", "z", "vx", "vy", "vz"))
PELVIS_FORCE = tuple(f"interaction.pelvis.force.{axis}" for axis in "xyz")
BODY_PORT_OUTPUTS = HAND_MOTION + PELVIS_MOTION + ("energy.port_work",)
BODY_PORT_INPUTS = HAND_WRENCH + PELVIS_FORCE
FEEDFORWARD = "interaction.feedforward"
# The body starts holding: forearms forward, the hands (and so the box) in front of the pelvis.
HOLD_POSE = "model.hold_pose"


def missing_ports(md) -> list[str]:
    """The body's interaction variables its model description lacks (empty: the FMU has them)."""
    names = {v.name for v in md.modelVariables}
    return [n for n in BODY_PORT_OUTPUTS + BODY_PORT_INPUTS + (FEEDFORWARD,) if n not in names]


def initial_hand_targets(body_fmu: str | os.PathLike) -> dict:
    """The hand targets at the lift's start: the hands of the body's holding pose, in front of
    its pelvis (read from an initialization with model.hold_pose, as the FMU computes them)."""
    from .session import read_initial_pose

    pose = read_initial_pose(body_fmu, {HOLD_POSE: True})
    return {name: float(v) for name, v in zip(HAND_TARGETS, tuple(pose.lhand) + tuple(pose.rhand))}


def domain_radius(system) -> float:
    """The body's admissible sphere radius in a lift system: the parameter set's, else the body
    FMU's start value (the master records outputs and inputs, not parameters)."""
    from .fmu_file import model_description

    body = system.component(BODY)
    if "domain.radius" in body.parameters:
        return float(body.parameters["domain.radius"])
    start = {v.name: v.start for v in model_description(body.path).modelVariables}
    return float(start["domain.radius"])


def parameter_set_targets(system) -> dict:
    """The hand targets of a lift system's parameter set (ssd_read's System): where the lift
    starts, the one place a master and the engines take them from."""
    parameters = system.component(BODY).parameters
    return {name: float(parameters[name]) for name in HAND_TARGETS}


def ramp(t: float, duration: float = LIFT_DURATION) -> float:
    """0 at t <= 0, 1 at t >= duration, a half cosine between."""
    if t <= 0.0:
        return 0.0
    if t >= duration:
        return 1.0
    return 0.5 * (1.0 - math.cos(math.pi * t / duration))


def lift_inputs(initial_targets: dict, height: float = LIFT_HEIGHT,
                duration: float = LIFT_DURATION) -> Callable[[float], dict]:
    """The master's input function for the lift: t -> {(component, variable): value}, the hand
    targets' z risen by `height` * ramp(t); x and y stay."""
    def inputs(t: float) -> dict:
        lift = height * ramp(t, duration)
        values = {}
        for name in HAND_TARGETS:
            value = initial_targets[name]
            values[(BODY, name)] = value + lift if name.endswith(".z") else value
        return values

    return inputs


def body_parameters(body_md, hand_targets: dict, feedforward: bool = True) -> dict:
    """The body's part of the parameter set: the holding pose, interaction feedforward on (when
    the FMU has the parameters) and the hand targets at their start (the lift's first
    instant)."""
    names = {v.name for v in body_md.modelVariables}
    parameters = {}
    if HOLD_POSE in names:
        parameters[HOLD_POSE] = True
    if FEEDFORWARD in names:
        parameters[FEEDFORWARD] = bool(feedforward)
    parameters.update(hand_targets)
    return parameters


def build_lift_ssd(body_md, box_md, hand_targets: dict, *, box_mass: float = BOX_MASS,
                   feedforward: bool = True,
                   stop_time: float = STOP_TIME, step_size: float = STEP_SIZE,
                   box_parameters: dict | None = None):
    """(SSD tree, components, connections) of the lift system from the two model descriptions.
    The box's parameter set: `box.mass` and `box_parameters` (default LIFT_GRIP; {} keeps the
    Box FMU's own grip)."""
    if box_parameters is None:
        box_parameters = LIFT_GRIP
    body = ssd_write.ComponentSpec(BODY, BODY_SOURCE,
                                   ssd_write.connectors_from_model_description(body_md),
                                   body_parameters(body_md, hand_targets, feedforward))
    box = ssd_write.ComponentSpec(BOX, BOX_SOURCE,
                                  ssd_write.connectors_from_model_description(box_md),
                                  {"box.mass": float(box_mass), **box_parameters})
    connections = (ssd_write.connections_by_name(body, box)
                   + ssd_write.connections_by_name(box, body))
    units = ssd_write.units_used([body, box], body_md, box_md)
    tree = ssd_write.ssd_tree(PARAMETER_SET, [body, box], connections, units,
                              parameter_set=PARAMETER_SET, start_time=0.0, stop_time=stop_time,
                              step_size=step_size)
    return tree, [body, box], connections


def make_lift_ssp(body_fmu: str | os.PathLike, box_fmu: str | os.PathLike,
                  out: str | os.PathLike, **options) -> Path:
    """Write lift.ssp (or, for an `out` without .ssp, the same as a directory) from the two
    FMUs: the SSD from their model descriptions, zipped with both FMUs."""
    import fmpy

    body_md = fmpy.read_model_description(str(body_fmu))
    box_md = fmpy.read_model_description(str(box_fmu))
    for md, path in ((body_md, body_fmu), (box_md, box_fmu)):
        if not md.fmiVersion.startswith("2"):
            raise ValueError(f"{path}: FMI {md.fmiVersion}; the SSP takes the FMI 2.0 FMUs "
                             "(libcosim and Ecos load FMI 2.0)")
    tree, _, _ = build_lift_ssd(body_md, box_md, initial_hand_targets(body_fmu), **options)
    return ssd_write.write_ssp(out, ssd_write.ssd_bytes(tree),
                               {BODY_SOURCE: body_fmu, BOX_SOURCE: box_fmu})


def write_lift_page(page: str | os.PathLike, body_fmu: str | os.PathLike,
                    box_fmu: str | os.PathLike, runs, box_series: dict, title: str) -> int:
    """The 3-D replay page of a lift: `runs` as write_replay_page takes them (label, body
    columns, source), the box (`box_series`, its columns) drawn with the first, at the size
    Box.fmu declares. Returns the page's size in bytes (ViewerBundleError if the viewer is not
    built)."""
    from .fmu_file import model_description, urdf_source
    from .replay_page import write_replay_page

    start = {v.name: v.start for v in model_description(box_fmu).modelVariables}
    size = tuple(float(start[f"box.size.{a}"]) for a in "xyz")
    partners = [{"kind": "box", "series": box_series, "size": size, "run": 0}]
    return write_replay_page(page, urdf_source(body_fmu), runs, title, partners=partners)
