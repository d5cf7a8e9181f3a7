"""Pushes at the pelvis through the interaction port: a horizontal force held for a while (S7
`push`), a run with it on an FmuSession, and the largest push the body survives in a direction
(bisection on the force), for the push-recovery figure."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

from .results import RunResult

PELVIS_FORCE_INPUTS = tuple(f"interaction.pelvis.force.{a}" for a in "xyz")
# How long the body is watched after the push ends: a fall it starts shows within this (a body
# tipping over from the edge of its feet is down in about 1 s).
RECOVERY_TIME = 2.0
# S7's push: forward, 0.1 s, at t = 1 s; 150 N for 0.1 s (15 N s) is a firm shove.
DEFAULT_PUSH_FORCE, DEFAULT_PUSH_DURATION, DEFAULT_PUSH_START = 150.0, 0.1, 1.0


@dataclass(frozen=True)
class Push:
    """A horizontal force on the pelvis, `force` N in the direction `direction` (degrees: 0
    forward, +x; 90 to the left, +y), from `start` for `duration` s."""

    force: float = DEFAULT_PUSH_FORCE
    direction: float = 0.0
    start: float = DEFAULT_PUSH_START
    duration: float = DEFAULT_PUSH_DURATION

    def __post_init__(self):
        if not (math.isfinite(self.force) and self.force >= 0):
            raise ValueError(f"push force {self.force!r} N: must be finite and >= 0")
        if not (math.isfinite(self.duration) and self.duration > 0):
            raise ValueError(f"push duration {self.duration!r} s: must be > 0")
        if not (math.isfinite(self.start) and self.start >= 0):
            raise ValueError(f"push start {self.start!r} s: must be >= 0")

    @property
    def impulse(self) -> float:
        return self.force * self.duration

    @property
    def end(self) -> float:
        return self.start + self.duration

    def forces_at(self, t: float) -> dict:
        """The pelvis force inputs for the step that starts at t (held over it)."""
        on = self.start - 1e-9 <= t < self.end - 1e-9
        angle = math.radians(self.direction)
        f = self.force if on else 0.0
        return dict(zip(PELVIS_FORCE_INPUTS, (f * math.cos(angle), f * math.sin(angle), 0.0)))


def standing_targets(pose) -> dict:
    """The 9 target inputs at the standing pose (an InitialPose): the body is asked to stand."""
    from .scenarios import TARGET_NAMES

    values = tuple(pose.com) + tuple(pose.lhand) + tuple(pose.rhand)
    return {name: float(value) for name, value in zip(TARGET_NAMES, values)}


def push_run(session, push: Push, targets: Mapping[str, float], constraint: bool = True,
             duration: float | None = None, parameters: Mapping[str, object] | None = None,
             stop_at_fall: bool = False) -> RunResult:
    """One run on `session` (an FmuSession) with the push; by default until RECOVERY_TIME after
    it ends."""
    if duration is None:
        duration = push.end + RECOVERY_TIME
    return session.run(targets, constraint, duration, parameters, stop_at_fall=stop_at_fall,
                       timed_inputs=push.forces_at)


def survives(session, push: Push, targets: Mapping[str, float], constraint: bool,
             parameters: Mapping[str, object] | None = None) -> bool:
    """No fall until RECOVERY_TIME after the push (the run stops at a fall)."""
    result = push_run(session, push, targets, constraint, parameters=parameters,
                      stop_at_fall=True)
    return not (result.stopped_at_fall or bool(result.data["status.fallen"][-1])
                or result.stopped_early)


@dataclass(frozen=True)
class PushLimit:
    direction: float  # degrees
    force: float      # N: the largest force survived for the push's duration
    impulse: float    # N s
    bracket: tuple    # (survived, fell) forces, N; fell is None if even the ceiling survived


def largest_survived_push(session, direction: float, targets: Mapping[str, float],
                          constraint: bool, duration: float = DEFAULT_PUSH_DURATION,
                          ceiling: float = 1000.0, resolution: float = 10.0,
                          coarse: float = 50.0,
                          parameters: Mapping[str, object] | None = None) -> PushLimit:
    """The largest force of a `duration` s push in `direction` below the first one that makes
    the body fall, to within `resolution` N (at most `ceiling` N, the port's range).

    Forces rise by `coarse` N until the first fall, then bisection between the last force
    survived and that one. Survival is not monotonic in the force: past about the body's weight
    times the friction coefficient the feet slide out under the push instead of the body tipping
    over them, and a body sliding on its feet can be upright 2 s later. The first fall is the
    limit a user means; a bisection over the whole range could land beyond it."""
    def push(force):
        return Push(force=force, direction=direction, duration=duration)

    def standing(force):
        return survives(session, push(force), targets, constraint, parameters)

    if not standing(0.0):
        return PushLimit(direction, 0.0, 0.0, (None, 0.0))
    low = 0.0
    while True:
        high = min(low + coarse, ceiling)
        if not standing(high):
            break
        low = high
        if low >= ceiling:
            return PushLimit(direction, ceiling, ceiling * duration, (ceiling, None))
    while high - low > resolution:
        middle = 0.5 * (low + high)
        if standing(middle):
            low = middle
        else:
            high = middle
    return PushLimit(direction, low, low * duration, (low, high))
