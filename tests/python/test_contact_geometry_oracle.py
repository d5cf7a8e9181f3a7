"""The contact geometry's narrow phase against coal's distance query, for random poses of every
pair type, and for capsules and boxes lying almost flat on the ground or a box's face.

The C++ side runs in tests/probe/vh_contact_geometry_probe (its header comment gives the file
layout). Separated pairs: the distance, the normal and both witness points (candidate 0) must
agree with coal's; penetrating pairs: the depth and normal against coal's EPA (signed distance),
except for a capsule whose segment enters the box, where ours is the least travel along the box's
face normals, never less than coal's least travel in any direction. Near-flat poses: ours against
the exact gap and lowest point, and how far coal's own distance is from it.
"""
import subprocess

import coal
import numpy as np
import pytest

PAIRS = ["sphere-plane", "capsule-plane", "box-plane", "sphere-box", "capsule-box", "box-box"]
POSES = 400  # per pair type
# Separated pairs: coal's analytic pairs (sphere/capsule/box against a halfspace, sphere-box)
# agree to rounding; capsule-box and box-box go through coal's GJK, whose result is accurate to
# its convergence criterion (set tight below).
SEPARATED_TOLERANCE = {
    "sphere-plane": 1e-12,
    "capsule-plane": 1e-12,
    "box-plane": 1e-12,
    "sphere-box": 1e-12,
    "capsule-box": 1e-9,
    "box-box": 1e-9,
}
# Flat-lying capsules and boxes: coal's GJK-EPA for two boxes stops short there (its criterion
# on the support gap), by up to about 1e-6 m at gaps and tilts of 1e-6.
NEAR_FLAT = ["capsule-plane", "box-plane", "capsule-box", "box-box"]
NEAR_FLAT_COAL_TOLERANCE = {"capsule-plane": 1e-15, "box-plane": 1e-15, "capsule-box": 1e-12,
                            "box-box": 2e-6}

# Penetrating pairs (capsule-box: only those whose segment stays outside the box) against
# coal's EPA or its analytic pairs.
PENETRATING_TOLERANCE = dict(SEPARATED_TOLERANCE)


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q @ np.diag(np.sign(np.diag(r)))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def rotation_to_z(direction):
    """A rotation whose third column is the unit direction."""
    z = direction / np.linalg.norm(direction)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def random_shape(kind, rng, center):
    if kind == "sphere":
        return {"center": center, "radius": rng.uniform(0.02, 0.2)}
    if kind == "capsule":
        half = rng.uniform(0.05, 0.3) * random_rotation(rng)[:, 0]
        return {"a": center - half, "b": center + half, "radius": rng.uniform(0.02, 0.15)}
    if kind == "box":
        return {"rotation": random_rotation(rng), "center": center,
                "half": rng.uniform(0.03, 0.3, size=3)}
    normal = random_rotation(rng)[:, 2]
    return {"normal": normal, "offset": float(normal @ center)}


def encode(kind, shape):
    record = np.zeros(15)
    if kind == "sphere":
        record[:4] = [*shape["center"], shape["radius"]]
    elif kind == "capsule":
        record[:7] = [*shape["a"], *shape["b"], shape["radius"]]
    elif kind == "box":
        record[:9] = shape["rotation"].ravel()
        record[9:12] = shape["center"]
        record[12:15] = shape["half"]
    else:
        record[:4] = [*shape["normal"], shape["offset"]]
    return record


def coal_object(kind, shape):
    if kind == "sphere":
        return coal.Sphere(shape["radius"]), coal.Transform3s(np.eye(3), shape["center"])
    if kind == "capsule":
        axis = shape["b"] - shape["a"]
        return (coal.Capsule(shape["radius"], np.linalg.norm(axis)),
                coal.Transform3s(rotation_to_z(axis), 0.5 * (shape["a"] + shape["b"])))
    if kind == "box":
        return (coal.Box(*(2.0 * shape["half"])),
                coal.Transform3s(shape["rotation"], shape["center"]))
    return coal.Halfspace(shape["normal"], shape["offset"]), coal.Transform3s()


def coal_distance(body, surface):
    request = coal.DistanceRequest()
    request.enable_signed_distance = True
    request.gjk_tolerance = 1e-15
    request.epa_tolerance = 1e-15
    request.gjk_max_iterations = 1000
    request.epa_max_iterations = 1000
    request.rel_err = 0.0
    request.abs_err = 0.0
    result = coal.DistanceResult()
    coal.distance(*body, *surface, request, result)
    # coal's normal points from the first object (the body) to the second.
    return (result.min_distance, -np.array(result.normal), np.array(result.getNearestPoint1()),
            np.array(result.getNearestPoint2()))


def pair_poses(pair, rng):
    body_kind, surface_kind = pair.split("-")
    poses = []
    for _ in range(POSES):
        surface = random_shape(surface_kind, rng, rng.uniform(-0.2, 0.2, size=3))
        body = random_shape(body_kind, rng, rng.uniform(-0.6, 0.6, size=3))
        poses.append((body_kind, body, surface_kind, surface))
    return poses


def rotation_about(axis, angle):
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * k @ k


def near_flat_poses(pair, rng):
    """A capsule or box lying almost flat just above (or in) the ground or a box's top face,
    over the face: tilt and roll from 1e-6 to 0.1 rad, gaps from -1 mm to 1 cm (the poses the
    contacts will live in). The exact distance is the gap of the lowest point, which the body
    keeps as exact_distance and exact_point."""
    body_kind, surface_kind = pair.split("-")
    poses = []
    for _ in range(POSES):
        if surface_kind == "plane":
            surface, top = {"normal": np.array([0.0, 0.0, 1.0]), "offset": 0.0}, 0.0
        else:
            surface = {"rotation": np.eye(3), "center": np.zeros(3),
                       "half": np.array([0.5, 0.3, 0.02])}
            top = 0.02
        tilt, roll = 10.0 ** rng.uniform(-6, -1, size=2)
        heading = rng.uniform(0, 2 * np.pi)
        axis = np.array([np.cos(heading), np.sin(heading), 0.0])
        lift = np.cross([0.0, 0.0, 1.0], axis)
        tilted = axis * np.cos(tilt) + [0.0, 0.0, np.sin(tilt)]
        rotation = rotation_about(tilted, roll) @ np.column_stack(
            [tilted, lift, np.cross(tilted, lift)])
        gap = max(rng.choice([-1.0, 1.0]) * 10.0 ** rng.uniform(-9, -2), -1e-3)
        center = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.1, 0.1), 0.0])
        if body_kind == "capsule":
            half, radius = rng.uniform(0.05, 0.15), rng.uniform(0.03, 0.06)
            a, b = center - half * rotation[:, 0], center + half * rotation[:, 0]
            lowest = min(a, b, key=lambda x: x[2]) - [0.0, 0.0, radius]
            shift = np.array([0.0, 0.0, top + gap - lowest[2]])
            body = {"a": a + shift, "b": b + shift, "radius": radius}
        else:
            half = np.array([0.13, 0.05, 0.03])
            corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
            vertices = (rotation @ (corners * half).T).T + center
            lowest = min(vertices, key=lambda x: x[2])
            shift = np.array([0.0, 0.0, top + gap - lowest[2]])
            body = {"rotation": rotation, "center": center + shift, "half": half}
        body["exact_distance"] = gap
        body["exact_point"] = lowest + shift
        poses.append((body_kind, body, surface_kind, surface))
    return poses


@pytest.fixture(scope="module")
def results(build_dir, tmp_path_factory):
    probe = build_dir / "tests" / "probe" / "vh_contact_geometry_probe"
    if not probe.is_file():
        pytest.fail(f"{probe} does not exist: cmake --build {build_dir} --target "
                    "vh_contact_geometry_probe")
    rng = np.random.default_rng(20260514)
    cases = [(pair, pose) for pair in PAIRS for pose in pair_poses(pair, rng)]
    cases += [(f"near-flat {pair}", pose)
              for pair in NEAR_FLAT for pose in near_flat_poses(pair, rng)]
    work = tmp_path_factory.mktemp("geometry_probe")
    records = [np.concatenate([[PAIRS.index(pair.removeprefix("near-flat "))],
                               encode(p[0], p[1]), encode(p[2], p[3])])
               for pair, p in cases]
    np.asarray(records, dtype="<f8").tofile(work / "in.bin")
    subprocess.run([str(probe), str(work / "in.bin"), str(work / "out.bin")], check=True)
    out = np.fromfile(work / "out.bin", dtype="<f8").reshape(len(cases), 41)
    return cases, out


def agreement(results, pair):
    """Largest differences to coal over the pair's separated and penetrating poses."""
    cases, out = results
    separated = {"distance": 0.0, "normal": 0.0, "points": 0.0, "count": 0}
    penetrating = {"distance": 0.0, "normal": 0.0, "count": 0}
    # A capsule whose segment enters the box: its face-normal travel is no less than the least
    # travel coal's EPA finds (which may be along an edge direction); only counted.
    segment_inside = {"count": 0, "extra_depth_min": 0.0, "extra_depth_max": 0.0}
    for (name, (bk, body, sk, surface)), row in zip(cases, out):
        if name != pair:
            continue
        assert row[0] >= 1, f"{pair}: no candidate"
        d, n, p_body, p_surface = row[1], row[2:5], row[5:8], row[8:11]
        np.testing.assert_allclose(p_body, p_surface + d * n, atol=1e-12)
        cd, cn, cp_body, cp_surface = coal_distance(coal_object(bk, body), coal_object(sk, surface))
        if d > 0.0:
            separated["count"] += 1
            separated["distance"] = max(separated["distance"], abs(d - cd))
            separated["normal"] = max(separated["normal"], np.linalg.norm(n - cn))
            separated["points"] = max(separated["points"], np.linalg.norm(p_body - cp_body),
                                      np.linalg.norm(p_surface - cp_surface))
        elif bk == "capsule" and sk == "box" and cd + body["radius"] <= 0.0:
            segment_inside["count"] += 1
            segment_inside["extra_depth_min"] = min(segment_inside["extra_depth_min"], cd - d)
            segment_inside["extra_depth_max"] = max(segment_inside["extra_depth_max"], cd - d)
        else:
            penetrating["count"] += 1
            penetrating["distance"] = max(penetrating["distance"], abs(d - cd))
            penetrating["normal"] = max(penetrating["normal"], np.linalg.norm(n - cn))
    return separated, penetrating, segment_inside


@pytest.mark.parametrize("pair", PAIRS)
def test_separated_pairs_agree_with_coal(results, pair):
    separated, penetrating, segment_inside = agreement(results, pair)
    print(f"\n{pair}: separated {separated}, penetrating {penetrating}, "
          f"capsule segment inside the box {segment_inside}")
    assert separated["count"] > POSES // 5
    tolerance = SEPARATED_TOLERANCE[pair]
    assert separated["distance"] <= tolerance
    assert separated["normal"] <= tolerance
    assert separated["points"] <= tolerance


@pytest.mark.parametrize("pair", PAIRS)
def test_penetrating_pairs_agree_with_coal_epa(results, pair):
    _, penetrating, segment_inside = agreement(results, pair)
    assert penetrating["count"] >= 20
    # The face-normal travel is never less than the least travel.
    assert segment_inside["extra_depth_min"] >= -1e-12
    assert penetrating["distance"] <= PENETRATING_TOLERANCE[pair]
    assert penetrating["normal"] <= PENETRATING_TOLERANCE[pair]


@pytest.mark.parametrize("pair", NEAR_FLAT)
def test_near_flat_pairs_are_exact_where_coal_is_not(results, pair):
    """Ours against the exact gap and lowest point; coal's distance against the exact gap,
    which is where coal's GJK (box-box) is the limit."""
    cases, out = results
    ours = {"distance": 0.0, "point": 0.0}
    coal_error = 0.0
    count = 0
    for (name, (bk, body, sk, surface)), row in zip(cases, out):
        if name != f"near-flat {pair}":
            continue
        count += 1
        ours["distance"] = max(ours["distance"], abs(row[1] - body["exact_distance"]))
        ours["point"] = max(ours["point"], np.linalg.norm(row[5:8] - body["exact_point"]))
        cd = coal_distance(coal_object(bk, body), coal_object(sk, surface))[0]
        coal_error = max(coal_error, abs(cd - body["exact_distance"]))
    print(f"\nnear-flat {pair}: {count} poses, ours {ours}, coal's distance {coal_error:.3g}")
    assert ours["distance"] <= 1e-15 and ours["point"] <= 1e-15
    assert coal_error <= NEAR_FLAT_COAL_TOLERANCE[pair]
