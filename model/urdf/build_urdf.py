#!/usr/bin/env python3
"""Writes virtual_human.urdf from the body data of shared/data/anthropometry.md.

The URDF is generated, not hand-edited, so that every figure in it has one place where it is
chosen and cited (this file), and left/right stay exact mirrors. A test regenerates the URDF and
checks that the checked-in file is byte-identical (tests/python/test_urdf_generated.py).

Usage: python3 model/urdf/build_urdf.py [OUTPUT]   (default: next to this script)

Frames: x forward, y left, z up (ROS REP 103). Zero posture: standing upright, arms hanging,
palms forward (anatomical position), feet flat. Every joint axis is chosen so that a positive
angle is the motion the joint's name says (flexion, abduction, internal rotation, inversion,
ulnar deviation, pronation; spine: forward flexion, side bend to the left, twist to the left).
"""
import math
import sys
from pathlib import Path

TOTAL_MASS = 70.0  # kg, ROBIO 2011
HEIGHT = 1.75  # m, ROBIO 2011 / anthropometry.md

# de Leva (1996) Table 4, male, as scaled in anthropometry.md: mass fraction (%), length L (m),
# CoM position (% of L from the first landmark), radii of gyration (% of L) about the
# sagittal (front-back, x) / transverse (left-right, y) / longitudinal (long, z) axes.
SEGMENTS = {
    "head": (6.94, 0.2442, 50.02, (30.3, 31.5, 26.1)),  # vertex -> C7
    "upper_trunk": (15.96, 0.1716, 29.99, (71.6, 45.4, 65.9)),  # suprasternale -> xiphoid
    "middle_trunk": (16.33, 0.2166, 45.02, (48.2, 38.3, 46.8)),  # xiphoid -> navel
    "lower_trunk": (11.17, 0.1465, 61.15, (61.5, 55.1, 58.7)),  # navel -> hip centres
    "upper_arm": (2.71, 0.2832, 57.72, (28.5, 26.9, 15.8)),  # shoulder -> elbow
    "forearm": (1.62, 0.2703, 45.74, (27.6, 26.5, 12.1)),  # elbow -> wrist
    "hand": (0.61, 0.0866, 79.00, (62.8, 51.3, 40.1)),  # wrist -> 3rd knuckle
    "thigh": (14.16, 0.4244, 40.95, (32.9, 32.9, 14.9)),  # hip -> knee
    "shank": (4.33, 0.4362, 44.59, (25.5, 24.9, 10.3)),  # knee -> lateral malleolus
    "foot": (1.37, 0.2594, 44.15, (25.7, 24.5, 12.4)),  # heel -> toe tip
}

# Our choices (not in the sources), named here so they are easy to find:
HIP_HALF_WIDTH = 0.085  # m, hip joint centres at +-y; ~0.097 H hip width (Winter's 0.191 H bi-trochanteric minus soft tissue)
SHOULDER_HALF_WIDTH = 0.18  # m, shoulder joint centres at +-y; ~0.206 H between centres (Winter: biacromial 0.259 H, joint centres inside it)
SHOULDER_HEIGHT = 0.818 * HEIGHT  # Winter: 0.818 H = 1.43 m
TOE_MASS_FRACTION = 0.10  # of the foot mass carried by the toe segment (MTP joint onwards)
MTP_FROM_ANKLE = (0.13, 0.0, -0.048)  # Winter/anthropometry.md: MTP ~0.13 m in front of the ankle; 2 cm above the sole
ANKLE_HEIGHT = 0.068  # anthropometry.md: ankle centre 0.068 m above the sole (0.039 H)
HEEL_BEHIND_ANKLE = 0.05  # anthropometry.md
PALM_CENTRE_FRACTION = 0.5  # palm centre halfway from the wrist to the 3rd knuckle

# Sole corners, right foot, in the ankle frame (anthropometry.md); the left foot mirrors y.
RIGHT_SOLE_CORNERS = [
    ("c1", (-0.05, -0.03, -0.068)),  # heel lateral
    ("c2", (-0.05, +0.03, -0.068)),  # heel medial
    ("c3", (+0.13, -0.045, -0.068)),  # forefoot lateral
    ("c4", (+0.15, +0.045, -0.068)),  # forefoot medial
]

# Joint ranges (degrees) from the "normal" (clinical) column of anthropometry.md unless noted.
# (lower, upper) in the positive-means-named-motion convention of this file.
# effort (N m) and velocity (rad/s) are URDF-mandatory; the plant uses the effort as a
# torque scale only. Our choices, in the range of adult peak joint torques.
LEG_JOINTS = [
    # name, axis (right side), range (deg), effort
    ("hip_flex", (0, -1, 0), (-30, 125), 250.0),  # flexion 125 / extension 30
    ("hip_abd", (-1, 0, 0), (-25, 45), 200.0),  # abduction 45 / adduction 25
    ("hip_rot", (0, 0, 1), (-60, 40), 100.0),  # internal 40 / external 60
    ("knee_flex", (0, 1, 0), (0, 140), 250.0),  # flexion 0 .. 140
    ("ankle_flex", (0, -1, 0), (-45, 20), 200.0),  # dorsiflexion 20 / plantarflexion 45
    ("ankle_inv", (1, 0, 0), (-25, 35), 100.0),  # subtalar inversion 35 / eversion 25
    ("ankle_rot", (0, 0, 1), (-25, 50), 60.0),  # foot internal/external rotation, human-gazebo -25 .. 50
    ("toe_flex", (0, 1, 0), (-80, 30), 40.0),  # MTP flexion 30 / extension 80
]
ARM_JOINTS = [
    ("shoulder_flex", (0, -1, 0), (-50, 180), 120.0),  # flexion 180 / extension 50
    ("shoulder_abd", (-1, 0, 0), (-30, 180), 120.0),  # abduction 180 / adduction ~30
    ("shoulder_rot", (0, 0, 1), (-90, 90), 60.0),  # internal 90 / external 90
    ("elbow_flex", (0, -1, 0), (0, 145), 80.0),  # flexion 0 .. 145
    ("forearm_pro", (0, 0, 1), (-85, 80), 20.0),  # pronation 80 / supination 85
    ("wrist_flex", (0, -1, 0), (-70, 80), 20.0),  # flexion 80 / extension 70
    ("wrist_dev", (1, 0, 0), (-20, 45), 20.0),  # ulnar deviation 45 / radial 20
]
# Spine: normal totals (thoracic + lumbar) flexion 90, extension 30, side bend 30, twist 30,
# about 2/3 of flexion at the lumbar joint, most twist at the thoracic one (anthropometry.md).
# Side bend: positive to the left (axis -x); twist: positive to the left (axis +z).
SPINE_JOINTS = {
    "thorax": [("flex", (0, 1, 0), (-20, 60), 300.0), ("bend", (-1, 0, 0), (-15, 15), 300.0),
               ("twist", (0, 0, 1), (-10, 10), 200.0)],
    "chest": [("flex", (0, 1, 0), (-10, 30), 300.0), ("bend", (-1, 0, 0), (-15, 15), 300.0),
              ("twist", (0, 0, 1), (-20, 20), 200.0)],
    # normal neck: flexion 45, extension 45, side bend 45, rotation 80
    "head": [("flex", (0, 1, 0), (-45, 45), 50.0), ("bend", (-1, 0, 0), (-45, 45), 50.0),
             ("twist", (0, 0, 1), (-80, 80), 30.0)],
}
VELOCITY_LIMIT = 10.0  # rad/s, URDF-mandatory, not used by the plant


def seg_mass(name):
    return SEGMENTS[name][0] / 100.0 * TOTAL_MASS


def seg_length(name):
    return SEGMENTS[name][1]


def seg_inertia(name, mass=None, axes="xyz"):
    """Principal moments m (r L)^2; axes says which of x, y, z is sagittal, transverse, long."""
    _, length, _, radii = SEGMENTS[name]
    m = seg_mass(name) if mass is None else mass
    moments = {axis: m * (r / 100.0 * length) ** 2 for axis, r in zip(axes, radii)}
    return moments["x"], moments["y"], moments["z"]


def fmt(x):
    s = f"{x:.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(v):
    return " ".join(fmt(c) for c in v)


class Urdf:
    def __init__(self):
        self.lines = []
        self.joint_count = 0

    def link(self, name, mass=0.0, com=(0, 0, 0), inertia=None):
        if mass <= 0.0:
            self.lines.append(f'  <link name="{name}"/>')
            return
        ixx, iyy, izz = inertia
        self.lines += [
            f'  <link name="{name}">',
            "    <inertial>",
            f'      <origin xyz="{vec(com)}" rpy="0 0 0"/>',
            f'      <mass value="{fmt(mass)}"/>',
            f'      <inertia ixx="{fmt(ixx)}" ixy="0" ixz="0" iyy="{fmt(iyy)}" iyz="0" izz="{fmt(izz)}"/>',
            "    </inertial>",
            "  </link>",
        ]

    def revolute(self, name, parent, child, xyz, axis, rng_deg, effort):
        lo, hi = (math.radians(a) for a in rng_deg)
        self.joint_count += 1
        self.lines += [
            f'  <joint name="{name}" type="revolute">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{child}"/>',
            f'    <origin xyz="{vec(xyz)}" rpy="0 0 0"/>',
            f'    <axis xyz="{vec(axis)}"/>',
            f'    <limit lower="{fmt(lo)}" upper="{fmt(hi)}" effort="{fmt(effort)}" velocity="{fmt(VELOCITY_LIMIT)}"/>',
            "  </joint>",
        ]

    def fixed(self, name, parent, child, xyz):
        self.lines += [
            f'  <joint name="{name}" type="fixed">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{child}"/>',
            f'    <origin xyz="{vec(xyz)}" rpy="0 0 0"/>',
            "  </joint>",
        ]

    def chain(self, prefix, parent, origin, joints, body, body_mass, body_com, body_inertia,
              mirror=False):
        """Joints in series through massless links; the last one carries the segment."""
        link = parent
        for k, (jname, axis, rng, effort) in enumerate(joints):
            last = k == len(joints) - 1
            child = body if last else f"{prefix}{jname}_link"
            if mirror:  # left side: mirror in the sagittal plane (y -> -y) for axial vectors
                axis = (-axis[0], axis[1], -axis[2])
            self.revolute(f"{prefix}{jname}", link, child, origin if k == 0 else (0, 0, 0),
                          axis, rng, effort)
            if last:
                self.link(child, body_mass, body_com, body_inertia)
            else:
                self.link(child)
            link = child
        return link


def mirror_point(p, mirror):
    return (p[0], -p[1], p[2]) if mirror else p


def build():
    u = Urdf()
    # Pelvis (lower trunk) frame at the hip centres' midpoint.
    lt_len = seg_length("lower_trunk")
    u.link("pelvis", seg_mass("lower_trunk"), (0, 0, (1 - 0.6115) * lt_len), seg_inertia("lower_trunk"))

    def leg(side):
        mirror = side == "l"
        p = f"{side}_"
        hip = mirror_point((0, -HIP_HALF_WIDTH, 0), mirror)
        thigh_len, shank_len = seg_length("thigh"), seg_length("shank")
        thigh_com = (0, 0, -0.4095 * thigh_len)
        u.chain(p, "pelvis", hip, LEG_JOINTS[:3], f"{p}thigh", seg_mass("thigh"), thigh_com,
                seg_inertia("thigh"), mirror)
        u.chain(p, f"{p}thigh", (0, 0, -thigh_len), LEG_JOINTS[3:4], f"{p}shank",
                seg_mass("shank"), (0, 0, -0.4459 * shank_len), seg_inertia("shank"), mirror)
        # Foot: de Leva's foot CoM at 44.15 % of the heel -> toe length from the heel; the toe
        # segment (our split) takes TOE_MASS_FRACTION of the mass, centred on its own length.
        foot_len, foot_m = seg_length("foot"), seg_mass("foot")
        toe_m = TOE_MASS_FRACTION * foot_m
        hind_m = foot_m - toe_m
        toe_len = -HEEL_BEHIND_ANKLE + foot_len - MTP_FROM_ANKLE[0]
        foot_com_x = -HEEL_BEHIND_ANKLE + 0.4415 * foot_len
        toe_com_x = MTP_FROM_ANKLE[0] + 0.5 * toe_len
        hind_com_x = (foot_m * foot_com_x - toe_m * toe_com_x) / hind_m
        foot_com_z = -0.5 * ANKLE_HEIGHT
        # the foot's long axis is x: radii sagittal/transverse/long -> z / y / x
        u.chain(p, f"{p}shank", (0, 0, -shank_len), LEG_JOINTS[4:7], f"{p}foot", hind_m,
                (hind_com_x, 0, foot_com_z), seg_inertia("foot", hind_m, axes="zyx"), mirror)
        toe_inertia = (toe_m * (0.2 * toe_len) ** 2, toe_m * (0.3 * toe_len) ** 2,
                       toe_m * (0.3 * toe_len) ** 2)
        u.chain(p, f"{p}foot", mirror_point(MTP_FROM_ANKLE, mirror), LEG_JOINTS[7:], f"{p}toe",
                toe_m, (0.5 * toe_len, 0, 0), toe_inertia, mirror)
        for cname, corner in RIGHT_SOLE_CORNERS:
            u.fixed(f"{side}foot_{cname}_fixed", f"{p}foot", f"{side}foot_{cname}",
                    mirror_point(corner, mirror))
            u.link(f"{side}foot_{cname}")

    def arm(side, chest_origin_z):
        mirror = side == "l"
        p = f"{side}_"
        shoulder = mirror_point((0, -SHOULDER_HALF_WIDTH, SHOULDER_HEIGHT - chest_origin_z), mirror)
        ua_len, fa_len, h_len = seg_length("upper_arm"), seg_length("forearm"), seg_length("hand")
        u.chain(p, "chest", shoulder, ARM_JOINTS[:3], f"{p}upper_arm", seg_mass("upper_arm"),
                (0, 0, -0.5772 * ua_len), seg_inertia("upper_arm"), mirror)
        # elbow flexion, then pronation about the forearm's long axis carries the forearm
        u.chain(p, f"{p}upper_arm", (0, 0, -ua_len), ARM_JOINTS[3:5], f"{p}forearm",
                seg_mass("forearm"), (0, 0, -0.4574 * fa_len), seg_inertia("forearm"), mirror)
        u.chain(p, f"{p}forearm", (0, 0, -fa_len), ARM_JOINTS[5:], f"{p}hand", seg_mass("hand"),
                (0, 0, -0.79 * h_len), seg_inertia("hand"), mirror)
        u.fixed(f"{side}hand_fixed", f"{p}hand", f"{side}hand", (0, 0, -PALM_CENTRE_FRACTION * h_len))
        u.link(f"{side}hand")

    # Children of the pelvis in the order urdfdom gives them (sorted by joint name), so that the
    # file reads in the same depth-first order as q: left leg, right leg, trunk.
    leg("l")
    leg("r")
    # Lumbar ("thorax") joints at the navel, the top of the lower trunk.
    mt_len = seg_length("middle_trunk")
    u.chain("thorax_", "pelvis", (0, 0, lt_len), [(n, a, r, e) for n, a, r, e in SPINE_JOINTS["thorax"]],
            "abdomen", seg_mass("middle_trunk"), (0, 0, (1 - 0.4502) * mt_len),
            seg_inertia("middle_trunk"))
    # Thoracic ("chest") joints at the xiphoid, the top of the middle trunk.
    ut_len = seg_length("upper_trunk")
    u.chain("chest_", "abdomen", (0, 0, mt_len), SPINE_JOINTS["chest"], "chest",
            seg_mass("upper_trunk"), (0, 0, (1 - 0.2999) * ut_len), seg_inertia("upper_trunk"))
    # Neck ("head") joints at the suprasternale, the top of the upper trunk.
    h_len = seg_length("head")
    u.chain("head_", "chest", (0, 0, ut_len), SPINE_JOINTS["head"], "head", seg_mass("head"),
            (0, 0, (1 - 0.5002) * h_len), seg_inertia("head"))
    # chest height above the ground when standing, for the shoulder placement
    hip_height = ANKLE_HEIGHT + seg_length("shank") + seg_length("thigh")
    chest_origin_z = hip_height + lt_len + mt_len
    arm("l", chest_origin_z)
    arm("r", chest_origin_z)
    return u


HEADER = """<?xml version="1.0"?>
<!-- Virtual human, 70 kg, 1.75 m: free-floating pelvis, 39 revolute joints.
     GENERATED by model/urdf/build_urdf.py - edit that file, not this one.
     Sources of the figures:
     - segment masses, lengths, CoM positions, radii of gyration: de Leva (1996), "Adjustments to
       Zatsiorsky-Seluyanov's segment inertia parameters", J. Biomech. 29(9), Table 4 (male),
       lengths scaled to 1.75 m, masses = fraction x 70 kg; principal moments I = m (r L)^2.
     - joint ranges: typical clinical normal ranges of motion (AAOS-style tables), foot rotation
       from robotology human-gazebo; spine split as in shared/data/anthropometry.md.
     - foot geometry, ankle height 0.068 m, sole corners, shoulder height 0.818 H: Winter,
       "Biomechanics and Motor Control of Human Movement", and de Leva.
     - DoF split (8 per leg, 7 per arm, 3+3+3 spine and neck): Liu et al., ROBIO 2011.
     - ours: hip half-width 0.085 m, shoulder half-width 0.18 m, toe mass 10 % of the foot,
       MTP 0.13 m ahead of and 0.02 m above the sole, palm centre at mid-hand, effort limits.
     Zero posture: upright, arms hanging, palms forward, feet flat; positive joint angles are
     the motions the joint names say (flexion, abduction, internal rotation, ...). -->
<robot name="virtual_human">
"""


def main():
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("virtual_human.urdf")
    u = build()
    assert u.joint_count == 39, u.joint_count
    out.write_text(HEADER + "\n".join(u.lines) + "\n</robot>\n")


if __name__ == "__main__":
    main()
