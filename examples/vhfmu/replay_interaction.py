"""What the 3-D replay page draws of the body's interaction with a partner: the interaction
forces at the hands and the pelvis, the hands' orientation targets, and a partner box carried in
both hands (the Box FMU's series). Computed here rather than in the viewer so that the tests
can check, without a browser, that what the page carries is what the CSVs say."""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from .urdf_visuals import matrix_quaternion

# The frames the interaction ports act at, in the page's order (the FMU's lhand.*, rhand.*
# and pelvis.* outputs are these frames' origins; the forward kinematics gives them for a CSV
# that lacks those columns).
INTERACTION_FRAMES = ("lhand", "rhand", "pelvis")
HANDS = ("lhand", "rhand")
# The Box FMU's default size (m), for a box whose series and caller name none.
BOX_DEFAULT_SIZE = (0.4, 0.3, 0.3)
PARTNER_KINDS = ("box",)


def rotation_vector_matrix(r: Sequence[float]) -> np.ndarray:
    """exp([r]x), the rotation of angle |r| about r (Rodrigues); the FMU's rotation outputs
    and orientation targets are rotation vectors."""
    r = np.asarray(r, dtype=float)
    angle = np.linalg.norm(r)
    K = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
    if angle < 1e-9:  # second order: exact to double precision there
        return np.eye(3) + K + 0.5 * K @ K
    return (np.eye(3) + (np.sin(angle) / angle) * K
            + ((1.0 - np.cos(angle)) / angle ** 2) * (K @ K))


def hand_target_quaternions(targets: np.ndarray, R0: np.ndarray) -> np.ndarray:
    """Quaternions (x, y, z, w) [n, 4] of the hand's desired orientation R^d = exp(r) R_0 at
    every sample, `targets` [n, 3] the rotation vectors target.*hand.rotation.* (relative to
    the standing orientation R_0, the hand's at t = 0, as the FMU reads them)."""
    return np.array([matrix_quaternion(rotation_vector_matrix(r) @ R0) for r in targets])


def _column(columns: Mapping, name: str, find):
    found = find(columns, name)
    return None if found is None else np.asarray(found, dtype=float)


def _vectors(columns: Mapping, prefix: str, axes, find):
    """[n, len(axes)] of the columns prefix.axis, or None if one is missing."""
    found = [_column(columns, f"{prefix}.{a}", find) for a in axes]
    return None if any(f is None for f in found) else np.column_stack(found)


def _held(partner_time: np.ndarray, time: np.ndarray) -> np.ndarray:
    """For each of the run's instants, the partner's last sample at or before it (the first
    before its start): a partner recorded at another interval still lines up with the body."""
    index = np.searchsorted(partner_time, time + 1e-9, side="right") - 1
    return np.clip(index, 0, len(partner_time) - 1)


def box_size(partner: Mapping, series: Mapping, find) -> tuple:
    """The box's sides (m): the caller's `size`, else the series' box.size.{x,y,z} (the Box's
    parameters, recorded as columns), else the Box FMU's default."""
    if partner.get("size") is not None:
        size = tuple(float(x) for x in partner["size"])
    else:
        columns = _vectors(series, "box.size", "xyz", find)
        size = BOX_DEFAULT_SIZE if columns is None else tuple(float(x) for x in columns[0])
    if len(size) != 3 or not all(np.isfinite(size)) or min(size) <= 0:
        raise ValueError(f"box size {size}: three sides > 0 (m)")
    return size


def nearest_on_box(point: np.ndarray, centre: np.ndarray, R: np.ndarray, size) -> np.ndarray:
    """The point of the box (solid) nearest to `point`: where the page draws a hand's grip."""
    local = R.T @ (point - centre)
    half = 0.5 * np.asarray(size)
    return centre + R @ np.clip(local, -half, half)


def box_partner(partner: Mapping, time: np.ndarray, hands: np.ndarray, find,
                source: str) -> dict:
    """The box as the page draws it: its size, its pose [n, 7] (centre, quaternion x y z w
    from box.rotation.*) at each of the run's instants, and the grips [n, 2, 3], the points of
    the box nearest to the left and right hand (`hands` [n, 2, 3])."""
    series = partner["series"]
    centre = _vectors(series, "box", "xyz", find)
    rotation = _vectors(series, "box.rotation", "xyz", find)
    if centre is None or rotation is None:
        raise ValueError(f"{source}: the box needs box.{{x,y,z}} and box.rotation.{{x,y,z}}")
    partner_time = _column(series, "time", find)
    if partner_time is not None:
        index = _held(partner_time, time)
    elif len(centre) == len(time):
        index = np.arange(len(time))
    else:
        raise ValueError(f"{source}: {len(centre)} box samples without a time column, the run "
                         f"has {len(time)}")
    size = box_size(partner, series, find)
    poses = np.empty((len(time), 7))
    grips = np.empty((len(time), 2, 3))
    for i, k in enumerate(index):
        R = rotation_vector_matrix(rotation[k])
        poses[i, :3], poses[i, 3:] = centre[k], matrix_quaternion(R)
        for h in range(2):
            grips[i, h] = nearest_on_box(hands[i, h], centre[k], R, size)
    if not (np.all(np.isfinite(poses)) and np.all(np.isfinite(grips))):
        raise ValueError(f"{source}: the box's pose holds values that are not finite")
    return {"kind": "box", "size": list(size), "poses": poses, "grips": grips}
