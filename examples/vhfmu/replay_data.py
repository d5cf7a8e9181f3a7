"""What the 3-D replay page shows, computed from the runs' columns: the body's link poses at
every output instant (forward kinematics of the run's q with UrdfKinematics, tested against
Pinocchio), the sole corners, the frames the interaction ports act at, the series the page
draws or reads out, and the partners (replay_interaction); all as float32 in base64, for the
page's JSON."""
from __future__ import annotations

import base64
from typing import Mapping, Sequence

import numpy as np

from .kinematics import UrdfKinematics, quaternion_matrix
from .replay_interaction import (HANDS, INTERACTION_FRAMES, PARTNER_KINDS, box_partner,
                                  hand_target_quaternions)
from .urdf_visuals import matrix_quaternion, urdf_mass, urdf_visuals

GRAVITY = 9.81  # m/s^2, the model's (model/multibody/model.hpp)
FORCE_SCALE = 1.0  # m of arrow per body weight of contact force
# m of arrow per body weight of interaction force: twice the contact forces' scale, since a
# partner's forces are a fraction of the weight (a 5 kg box: 25 N in each hand, 7 cm).
INTERACTION_FORCE_SCALE = 2.0
INTERACTION_FORCE_THRESHOLD = 1.0  # N: a smaller interaction force draws no arrow
# The contact frames of contact.fn[1]..[8], in the FMU's order (model/plant/plant.cpp).
CORNER_LINKS = tuple(f"{side}foot_c{k}" for side in "lr" for k in range(1, 5))
# The page's series: name -> the columns it needs (all of them, or it is left out).
SERIES_COLUMNS = {
    "com": ("com.x", "com.y", "com.z"),
    "comTarget": ("target.com.x", "target.com.y", "target.com.z"),
    "radius": ("domain.radius",),
    "alpha": ("constraint.alpha",),
    "active": ("constraint.active",),
    "lhandForce": ("force.lhand.norm",),
    "rhandForce": ("force.rhand.norm",),
    "lhandTarget": ("target.lhand.x", "target.lhand.y", "target.lhand.z"),
    "rhandTarget": ("target.rhand.x", "target.rhand.y", "target.rhand.z"),
    "lhandTargetConstrained": ("target.lhand_constrained.x", "target.lhand_constrained.y",
                               "target.lhand_constrained.z"),
    "rhandTargetConstrained": ("target.rhand_constrained.x", "target.rhand_constrained.y",
                               "target.rhand_constrained.z"),
    "contactFn": tuple(f"contact.fn[{k}]" for k in range(1, 9)),
    "fallen": ("status.fallen",),
    "lhandInteraction": tuple(f"interaction.lhand.force.{a}" for a in "xyz"),
    "rhandInteraction": tuple(f"interaction.rhand.force.{a}" for a in "xyz"),
    "pelvisInteraction": tuple(f"interaction.pelvis.force.{a}" for a in "xyz"),
}
# The orientation targets (rotation vectors from the standing orientation): drawn as triads.
TARGET_ROTATION_COLUMNS = {hand: tuple(f"target.{hand}.rotation.{a}" for a in "xyz")
                           for hand in HANDS}


class MissingColumnError(ValueError):
    """A run lacks a column the page cannot do without (time, q[k])."""

    def __init__(self, column: str, source: str):
        super().__init__(f"{source}: no column {column!r}")
        self.column = column


def find_column(columns: Mapping, name: str):
    """The column `name`, or else the only one whose name ends in `.name` (OMSimulator and
    other tools prefix a variable with its instance's path); None if there is neither."""
    if name in columns:
        return columns[name]
    suffixed = [c for c in columns if c.endswith("." + name)]
    return columns[suffixed[0]] if len(suffixed) == 1 else None


def b64_float32(values) -> str:
    """The values, flattened in C order, as little-endian float32 in base64."""
    return base64.b64encode(np.ascontiguousarray(values, dtype="<f4").tobytes()).decode("ascii")


class ReplayModel:
    """The body the page draws: the URDF's visual shapes grouped by link, the links whose poses
    every frame carries, and the sole corners' frames."""

    def __init__(self, urdf: bytes):
        self.kinematics = UrdfKinematics(urdf)
        self.visuals = urdf_visuals(urdf)
        self.links = list(dict.fromkeys(v.link for v in self.visuals))
        missing = [c for c in CORNER_LINKS if c not in self.kinematics.links]
        if missing:
            raise ValueError(f"the URDF has no sole corner frames {missing}")
        missing = [f for f in INTERACTION_FRAMES if f not in self.kinematics.links]
        if missing:
            raise ValueError(f"the URDF has no interaction frames {missing}")
        self.body_weight = urdf_mass(urdf) * GRAVITY
        self.q_names = [f"q[{k}]" for k in range(1, self.kinematics.nq + 1)]

    def page_model(self) -> dict:
        """The JSON the viewer builds its scenes from."""
        index = {link: i for i, link in enumerate(self.links)}
        return {
            "links": self.links,
            "shapes": [{"link": index[v.link], "kind": v.kind, "size": list(v.size),
                        "position": [float(x) for x in v.translation],
                        "quaternion": [float(x) for x in matrix_quaternion(v.rotation)],
                        "colour": list(v.colour)} for v in self.visuals],
            "corners": len(CORNER_LINKS),
            "frames": list(INTERACTION_FRAMES),
            "bodyWeight": self.body_weight,
            "forceScale": FORCE_SCALE,
            "interactionForceScale": INTERACTION_FORCE_SCALE,
            "interactionForceThreshold": INTERACTION_FORCE_THRESHOLD,
        }

    def configurations(self, columns: Mapping, source: str) -> np.ndarray:
        """q at every sample, [n, nq], from the columns q[1]..q[nq]."""
        q = []
        for name in self.q_names:
            column = find_column(columns, name)
            if column is None:
                raise MissingColumnError(name, source)
            q.append(np.asarray(column, dtype=float))
        return np.column_stack(q)

    def poses(self, q: np.ndarray) -> tuple:
        """(link poses [n, links, 7]: position, quaternion x y z w; corner positions
        [n, 8, 3]; interaction frames' poses [n, 3, 7], as the links') at every sample."""
        n = len(q)
        poses = np.empty((n, len(self.links), 7))
        corners = np.empty((n, len(CORNER_LINKS), 3))
        frames = np.empty((n, len(INTERACTION_FRAMES), 7))
        for i in range(n):
            placed = self.kinematics.placements(q[i])
            for l, link in enumerate(self.links):
                poses[i, l] = _pose(placed[link])
            for c, link in enumerate(CORNER_LINKS):
                corners[i, c] = placed[link][1]
            for f, frame in enumerate(INTERACTION_FRAMES):
                frames[i, f] = _pose(placed[frame])
        return poses, corners, frames

    def hand_targets(self, columns: Mapping, frames: np.ndarray) -> dict:
        """The series of the hands' desired orientations, quaternions [n, 4], for the hands
        whose target.*hand.rotation.* the run has. R_0 is the hand's orientation at the first
        sample, from the forward kinematics (equal to exp(*hand.rotation) there, the FMU's
        output)."""
        series = {}
        for h, hand in enumerate(HANDS):
            found = [find_column(columns, c) for c in TARGET_ROTATION_COLUMNS[hand]]
            if all(f is not None for f in found):
                R0 = quaternion_matrix(frames[0, h, 3:])
                r = np.column_stack([np.asarray(f, dtype=float) for f in found])
                series[f"{hand}TargetOrientation"] = hand_target_quaternions(r, R0)
        return series

    def partners(self, partners: Sequence, time: np.ndarray, frames: np.ndarray,
                 source: str) -> list:
        """The partners the page draws with this run (see write_replay_page), float32 base64."""
        hands = frames[:, :2, :3]
        drawn = []
        for k, partner in enumerate(partners):
            kind = partner.get("kind")
            if kind not in PARTNER_KINDS:
                raise ValueError(f"{source}: partner {k}: kind {kind!r}, not one of "
                                 f"{PARTNER_KINDS}")
            box = box_partner(partner, time, hands, find_column, f"{source}, partner {k}")
            drawn.append({"kind": box["kind"], "size": box["size"],
                          "poses": b64_float32(box["poses"]), "grips": b64_float32(box["grips"])})
        return drawn

    def page_run(self, label: str, columns: Mapping, source: str,
                 partners: Sequence = ()) -> dict:
        """One run as the viewer reads it. time and q[1..nq] are required (MissingColumnError
        names the first one missing); every other series is there if all its columns are.
        `partners`: what the run carries (see write_replay_page)."""
        time = find_column(columns, "time")
        if time is None:
            raise MissingColumnError("time", source)
        time = np.asarray(time, dtype=float)
        if len(time) == 0:
            raise ValueError(f"{source}: no samples")
        q = self.configurations(columns, source)
        if not np.all(np.isfinite(q)):
            raise ValueError(f"{source}: q holds values that are not finite")
        poses, corners, frames = self.poses(q)
        series = {name: b64_float32(values)
                  for name, values in self.hand_targets(columns, frames).items()}
        for name, needed in SERIES_COLUMNS.items():
            found = [find_column(columns, c) for c in needed]
            if all(f is not None for f in found):
                series[name] = b64_float32(np.column_stack([np.asarray(f, dtype=float)
                                                            for f in found]))
        return {"label": label, "n": int(len(time)), "end": float(time[-1]),
                "time": b64_float32(time), "poses": b64_float32(poses),
                "corners": b64_float32(corners), "frames": b64_float32(frames),
                "series": series, "partners": self.partners(partners, time, frames, source)}

    def camera(self, columns: Mapping) -> dict:
        """The camera's first view: from the VH's front right, ~5 m away, looking at a point
        ahead of where it stands at the first sample (it reaches and falls forward in S1)."""
        x0 = float(find_column(columns, "q[1]")[0])
        y0 = float(find_column(columns, "q[2]")[0])
        target = [x0 + 0.5, y0, 0.75]
        return {"target": target, "position": [target[0] + 2.6, y0 - 3.9, 1.9]}


def _pose(placement) -> np.ndarray:
    """(R, p) as the page's 7 numbers: position, quaternion x y z w."""
    R, p = placement
    return np.concatenate([p, matrix_quaternion(R)])
