"""The body drawn as a stick figure on a matplotlib axes, front or side view."""
from __future__ import annotations

from typing import Sequence

import numpy as np

from .kinematics import UrdfKinematics

# Views: which world axes go right and up on the page. Front: the viewer faces the VH (looks
# along -x), so its left (+y) is on the page's right. Side: seen from its right (looks along
# +y), forward (+x) to the right.
VIEWS = {"front": (1, 2), "side": (0, 2)}
VIEW_LABELS = {"front": ("y, left (m)", "z (m)"), "side": ("x, forward (m)", "z (m)")}


def _segment_colour(name: str) -> str:
    if name.startswith(("l_", "lfoot", "lhand")):
        return "tab:blue"
    if name.startswith(("r_", "rfoot", "rhand")):
        return "tab:red"
    return "0.2"


def draw_stick_figure(ax, kinematics: UrdfKinematics, q: Sequence[float], view: str = "front",
                      alpha: float = 1.0, linewidth: float = 1.6):
    """Draws the body at q on a matplotlib axes (left side blue, right red, trunk and head grey);
    returns the projected points (for the axes limits)."""
    i, k = VIEWS[view]
    points = []
    for name, a, b in kinematics.segments(q):
        ax.plot([a[i], b[i]], [a[k], b[k]], color=_segment_colour(name), lw=linewidth,
                alpha=alpha, solid_capstyle="round")
        points += [(a[i], a[k]), (b[i], b[k])]
    head = kinematics.inertial_origin.get("head")
    if head is not None and "head" in kinematics.links:
        R, p = kinematics.placements(q)["head"]
        centre = p + R @ head
        ax.plot(centre[i], centre[k], "o", ms=9, mfc="none", color="0.2", alpha=alpha)
    return np.array(points)
