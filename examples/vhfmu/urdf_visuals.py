"""The URDF's visual geometry (its <visual> elements with their materials' colours) and its total
mass, for the 3-D replay page."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

from .kinematics import _origin

DEFAULT_COLOUR = (0.6, 0.6, 0.6)  # a visual without a colour


@dataclass(frozen=True)
class UrdfVisual:
    """One <visual> element: a sphere (size = (radius,)), a cylinder along its frame's z
    (radius, length) or a box (x, y, z sides), placed in its link's frame, with its colour
    (r, g, b in 0..1)."""
    link: str
    kind: str
    rotation: np.ndarray
    translation: np.ndarray
    size: tuple
    colour: tuple


def _colour(material, named: dict) -> tuple:
    if material is None:
        return DEFAULT_COLOUR
    color = material.find("color")
    if color is not None:
        return tuple(float(x) for x in color.get("rgba").split()[:3])
    return named.get(material.get("name"), DEFAULT_COLOUR)


def urdf_visuals(urdf: bytes) -> list:
    """Every <visual> of the URDF, link by link in file order. Its colour is its material's,
    given inline or by the name of a material defined at the top level."""
    robot = ET.fromstring(urdf)
    named = {}
    for material in robot.findall("material"):
        color = material.find("color")
        if color is not None:
            named[material.get("name")] = tuple(float(x) for x in color.get("rgba").split()[:3])
    visuals = []
    for link in robot.findall("link"):
        for visual in link.findall("visual"):
            geometry = visual.find("geometry")
            rotation, translation = _origin(visual)
            colour = _colour(visual.find("material"), named)
            sphere, cylinder, box = (geometry.find(k) for k in ("sphere", "cylinder", "box"))
            if sphere is not None:
                kind, size = "sphere", (float(sphere.get("radius")),)
            elif cylinder is not None:
                kind = "cylinder"
                size = (float(cylinder.get("radius")), float(cylinder.get("length")))
            elif box is not None:
                kind, size = "box", tuple(float(x) for x in box.get("size").split())
            else:
                raise ValueError(f"link {link.get('name')}: a visual that is not a sphere, "
                                 f"cylinder or box")
            visuals.append(UrdfVisual(link.get("name"), kind, rotation, translation, size, colour))
    return visuals


def urdf_mass(urdf: bytes) -> float:
    """The sum of the links' masses, kg."""
    robot = ET.fromstring(urdf)
    return sum(float(link.find("inertial/mass").get("value")) for link in robot.findall("link")
               if link.find("inertial/mass") is not None)


def matrix_quaternion(rotation: np.ndarray) -> np.ndarray:
    """The unit quaternion (x, y, z, w) of a rotation matrix, w >= 0 (Shepperd's method: the
    largest of the four squares first, for accuracy)."""
    R = np.asarray(rotation, dtype=float)
    trace = np.trace(R)
    squares = [trace, R[0, 0], R[1, 1], R[2, 2]]
    k = int(np.argmax(squares))
    if k == 0:
        w = 0.5 * np.sqrt(1.0 + trace)
        q = [(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
             (R[1, 0] - R[0, 1]) / (4 * w), w]
    else:
        i, j, m = k - 1, k % 3, (k + 1) % 3
        v = [0.0, 0.0, 0.0]
        v[i] = 0.5 * np.sqrt(1.0 + R[i, i] - R[j, j] - R[m, m])
        v[j] = (R[j, i] + R[i, j]) / (4 * v[i])
        v[m] = (R[m, i] + R[i, m]) / (4 * v[i])
        w = (R[m, j] - R[j, m]) / (4 * v[i])
        q = v + [w]
    q = np.array(q)
    return -q if q[3] < 0 else q
