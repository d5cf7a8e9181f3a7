"""The scenarios beyond the paper for the FMU: S4 `palm` (orientation in the energy bound) and S5
`upright` (three priority levels), each run with the paper's task levels and with its own
(the same formulas and parameters as model/simulation/scenario.cpp; docs/energy_bound.md).

A run is given as (targets, start values): the target inputs (positions and the hands'
orientations) held as input signals, and the gains and levels as start values."""
from __future__ import annotations

import math

from .scenarios import InitialPose, scenario_targets

LEVEL_SCENARIOS = ("palm", "upright")
PALM_REACH = 0.45  # m in front of the CoM, at shoulder height (kPalmReach)
# S4's hand rotation gains (5 and 2 times ICRA 2011's 2 N m/rad, 0.1 N m s/rad): the 180 deg
# turn then stores 49 J, and the 10 ms sampled hand does not gain energy by itself.
PALM_GAINS = {"hand.kp_rot": 10.0, "hand.kd_rot": 0.2}
# The task levels of each scenario's extended run (level.* parameters); the paper's are the
# FMU's defaults.
EXTENDED_LEVELS = {
    "palm": {"level.lhand.orientation": 2, "level.rhand.orientation": 2},
    "upright": {"level.waist": 2, "level.lhand.position": 3, "level.rhand.position": 3,
                "level.posture": 3},
}


def level_scenario(scenario: str, pose: InitialPose, extended: bool) -> tuple[dict, dict]:
    """The target inputs and the start values (gains, levels) of S4 or S5,
    with the scenario's task levels (`extended`) or the paper's."""
    if scenario not in LEVEL_SCENARIOS:
        raise ValueError(f"unknown scenario {scenario!r}; one of {', '.join(LEVEL_SCENARIOS)}")
    start: dict = {}
    if scenario == "palm":
        targets = scenario_targets("front", pose)  # the CoM's and the left hand's targets
        targets["target.lhand.x"], targets["target.lhand.y"], targets["target.lhand.z"] = pose.lhand
        targets["target.rhand.x"] = pose.com[0] + PALM_REACH
        targets["target.rhand.y"] = pose.rhand[1]
        targets["target.rhand.z"] = pose.shoulder_height
        targets["target.rhand.rotation.x"] = math.pi  # the palm turned by 180 deg, forward axis
        start.update(PALM_GAINS)
    else:
        targets = scenario_targets("right", pose)  # S2's targets turn the trunk
    if extended:
        start.update(EXTENDED_LEVELS[scenario])
    return targets, start
